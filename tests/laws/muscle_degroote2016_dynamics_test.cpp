// De Groote 2016 contraction dynamics with the normalised tendon force as state
// (laws/muscle_degroote2016_dynamics.hpp) against the static Hill muscle, De Groote et al. 2016,
// static solution,
// finite differences along synthetic trajectories, and Jet derivatives (De Groote et al. 2016,
// tendon force as state).
#include "laws/muscle_degroote2016_dynamics.hpp"

#include <gtest/gtest.h>

#include <array>
#include <random>

#include "law_test_util.hpp"
#include "muscle_degroote2016_reference.hpp"

namespace footbench {
namespace {

using hill::contraction_dynamics;
using hill::ContractionState;
using test::kRows;
using test::MuscleRow;
using test::params;

// At v_MT = 0 and dfT/dt = 0 the fibre does not move (v_M = 0, damping term 0), so the residual
// is the static one: same operations, equal to rounding (1e-15 on residuals of order 1).
TEST(DeGroote2016Dynamics, AtRestResidualEqualsStaticResidual) {
  for (const MuscleRow& r : kRows) {
    const HillParameters p = params(r);
    for (double a : {0.0, 0.01, 0.5, 1.0})
      for (double fT : {0.0, 0.05, 0.3, 1.2}) {
        const ContractionState<double> s = contraction_dynamics(p, a, fT, 0.0, r.l_mt, 0.0);
        EXPECT_NEAR(s.residual, hill::static_equilibrium_residual(p, r.l_mt, fT, a), 1e-15)
            << r.name << " a " << a << " fT " << fT;
        EXPECT_EQ(s.tendon_velocity, 0.0);
        EXPECT_EQ(s.fiber_velocity, 0.0);
        const hill::FiberState<double> f = hill::fiber_state(p, r.l_mt, fT);
        EXPECT_NEAR(s.fiber_length_norm, f.length_norm, 1e-15);
        EXPECT_NEAR(s.cos_pennation, f.cos_pennation, 1e-15);
      }
  }
}

// Bisection of the dynamic residual at rest, independent of hill::solve_static_equilibrium: the
// residual decreases in fT; bracket (sT - 0.25, 5], 200 halvings (to the double resolution).
double bisect_at_rest(const HillParameters& p, double l_mt, double a) {
  double lo = hill::min_tendon_force_norm(hill::tendon_shift(p.tendon_stiffness)) + 1e-12, hi = 5.0;
  auto g = [&](double fT) { return contraction_dynamics(p, a, fT, 0.0, l_mt, 0.0).residual; };
  EXPECT_GT(g(lo), 0.0);
  EXPECT_LT(g(hi), 0.0);
  for (int i = 0; i < 200 && hi - lo > 0.0; ++i) {
    const double m = 0.5 * (lo + hi);
    if (m == lo || m == hi) break;
    (g(m) > 0.0 ? lo : hi) = m;
  }
  return 0.5 * (lo + hi);
}

// De Groote et al. 2016, static solution F_T at a = 0 and 0.01 from the dynamic residual at rest
// (tolerance as in the static test: the table's rounding of l_MT and F_T).
TEST(DeGroote2016Dynamics, AtRestReproducesReferenceTendonForces) {
  test::expect_reference_tendon_forces(bisect_at_rest);
}

// Random states (fixed seed): a in [0, 1], l_MT = l_ts + l_opt cos(a0) [0.7, 1.3]; the static
// solver's fT makes the dynamic residual vanish at rest (1e-12: the solver stops at 1e-15 in fT,
// and |d residual / d fT| <= ~1e3 for the stiff tendons).
TEST(DeGroote2016Dynamics, ResidualVanishesAtStaticSolutionForRandomStates) {
  std::mt19937 rng(20240613);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const MuscleRow& r : kRows) {
    const HillParameters p = params(r);
    for (int k = 0; k < 10; ++k) {
      const double a = unit(rng);
      const double l_mt = r.l_ts + r.l_opt * std::cos(r.alpha0) * (0.7 + 0.6 * unit(rng));
      const std::optional<double> fT = hill::solve_static_equilibrium(p, l_mt, a, 25.0);
      ASSERT_TRUE(fT.has_value()) << r.name << " a " << a << " l_MT " << l_mt;
      EXPECT_NEAR(contraction_dynamics(p, a, *fT, 0.0, l_mt, 0.0).residual, 0.0, 1e-12)
          << r.name << " a " << a << " l_MT " << l_mt;
    }
  }
}

// v_T is the rate of l_T along fT(t) = 0.3 + 0.2 sin(5 t) + 0.1 t (dfT/dt known exactly): central
// difference of l_T(t) with step 1e-6 s. l_T ~ 0.3 m varies on the 0.2 s scale: truncation
// h^2/6 |l'''| ~ 1e-12 m/s, round-off 1e-16 * 0.3 m / 1e-6 s = 3e-11 m/s, against |v_T| of
// 1e-3 to 3e-2 m/s: rtol 1e-7.
TEST(DeGroote2016Dynamics, TendonVelocityIsRateOfTendonLength) {
  for (const MuscleRow& r : {kRows[0], kRows[2], kRows[3], kRows[12]}) {
    const HillParameters p = params(r);
    auto fT = [](double t) { return 0.3 + 0.2 * std::sin(5.0 * t) + 0.1 * t; };
    auto dfT = [](double t) { return 1.0 * std::cos(5.0 * t) + 0.1; };
    auto l_T = [&](double t) { return contraction_dynamics(p, 0.2, fT(t), 0.0, r.l_mt, 0.0).tendon_length; };
    for (double t : {0.05, 0.4, 0.9}) {
      const double v_T = contraction_dynamics(p, 0.2, fT(t), dfT(t), r.l_mt, 0.0).tendon_velocity;
      const double fd = (l_T(t + 1e-6) - l_T(t - 1e-6)) / 2e-6;
      EXPECT_NEAR(v_T, fd, 1e-7 * std::abs(fd)) << r.name << " t " << t;
    }
  }
}

// v_M is the rate of l_M along l_MT(t) = l_MT0 + 0.01 sin(3 t) and fT(t) = 0.4 + 0.3 sin(4 t)
// (v_MT and dfT/dt exact), the constant-width geometry included; central differences, step
// 1e-6 s (l_M ~ 0.05 m: round-off 5e-12 m/s against |v_M| ~ 1e-2 m/s): rtol 1e-7.
TEST(DeGroote2016Dynamics, FiberVelocityIsRateOfFiberLength) {
  for (const MuscleRow& r : {kRows[1], kRows[2], kRows[7], kRows[12]}) {
    const HillParameters p = params(r);
    auto l_mt = [&](double t) { return r.l_mt + 0.01 * std::sin(3.0 * t); };
    auto v_mt = [](double t) { return 0.03 * std::cos(3.0 * t); };
    auto fT = [](double t) { return 0.4 + 0.3 * std::sin(4.0 * t); };
    auto dfT = [](double t) { return 1.2 * std::cos(4.0 * t); };
    auto state = [&](double t) { return contraction_dynamics(p, 0.3, fT(t), dfT(t), l_mt(t), v_mt(t)); };
    for (double t : {0.1, 0.5, 1.3}) {
      const ContractionState<double> s = state(t);
      const double fd = (state(t + 1e-6).fiber_length - state(t - 1e-6).fiber_length) / 2e-6;
      EXPECT_NEAR(s.fiber_velocity, fd, 1e-7 * std::abs(fd)) << r.name << " t " << t;
      EXPECT_NEAR(s.fiber_velocity_norm, s.fiber_velocity / (10.0 * r.l_opt), 1e-15);
    }
  }
}

// Hand values at one moving state of the soleus (kT = 17.5, sT = 0.019960790):
//   fT = 0.5, dfT/dt = 2 /s: v_T = l_ts dfT / (kT (fT + 0.25 - sT))  (since exp(kT (lT~ - 0.995))
//   = 5 (fT + 0.25 - sT)) = 0.23897845 * 2 / (17.5 * 0.73003921) = 0.03741145 m/s;
//   forces: F_T = 0.5 Fmax, F_ce = Fmax (a fL fV + 0.01 vM~), F_pass = Fmax fPE (curves as De
//   Groote et al. 2016).
TEST(DeGroote2016Dynamics, MovingStateMatchesClosedForms) {
  const HillParameters p = params(kRows[2]);
  const double a = 0.6, fT = 0.5, dfT = 2.0, l_mt = 0.285, v_mt = -0.2;
  const ContractionState<double> s = contraction_dynamics(p, a, fT, dfT, l_mt, v_mt);
  const double sT = hill::tendon_shift(17.5);
  EXPECT_NEAR(s.tendon_velocity, p.tendon_slack_length * dfT / (17.5 * (fT + 0.25 - sT)), 1e-15);
  EXPECT_NEAR(s.tendon_velocity, 0.03741145, 5e-9);
  const double l_T = p.tendon_slack_length * (std::log(5.0 * (fT + 0.25 - sT)) / 17.5 + 0.995);
  const double h = p.optimal_fiber_length * std::sin(p.pennation_at_optimal);
  const double l_M = std::hypot(h, l_mt - l_T);
  EXPECT_NEAR(s.tendon_length, l_T, 1e-15);
  EXPECT_NEAR(s.fiber_length, l_M, 1e-15);
  EXPECT_NEAR(s.cos_pennation, (l_mt - l_T) / l_M, 1e-15);
  const double v_M = (v_mt - s.tendon_velocity) * (l_mt - l_T) / l_M;
  EXPECT_NEAR(s.fiber_velocity, v_M, 1e-15);
  const double vn = v_M / p.max_contraction_velocity, ln = l_M / p.optimal_fiber_length;
  const double fce = a * hill::active_force_length(ln) * hill::force_velocity(vn) + 0.01 * vn;
  const double fpe = hill::passive_force_length(ln, 0.9, 1.0);
  EXPECT_NEAR(s.active_fiber_force, p.max_isometric_force * fce, 1e-10);
  EXPECT_NEAR(s.passive_fiber_force, p.max_isometric_force * fpe, 1e-10);
  EXPECT_NEAR(s.isometric_force_norm, hill::active_force_length(ln), 1e-15);
  EXPECT_NEAR(s.tendon_force, 0.5 * p.max_isometric_force, 1e-12);
  EXPECT_NEAR(s.residual, (fce + fpe) * (l_mt - l_T) / l_M - fT, 1e-14);
  EXPECT_LT(s.fiber_velocity, 0.0);  // shortening: the path shortens and the tendon stretches
}

// Every output's derivatives in (a, fT, dfT/dt, l_MT, v_MT) by Jet<5> against central differences,
// at a shortening, a lengthening and an isometric state of three muscles. Steps 1e-6 (a),
// 1e-7 (fT), 1e-5 1/s (dfT), 1e-8 m (l_MT), 1e-6 m/s (v_MT): each output is smooth on scales
// >= 1e-2 of these inputs (truncation <= 1e-8 relative); round-off <= 1e-16 |f| / h. rtol 1e-6,
// atol 1e-9 per unit output (outputs in N use atol 1e-9 * Fmax).
TEST(DeGroote2016Dynamics, JetDerivativesMatchFiniteDifferencesForEveryInput) {
  const std::array<double, 5> h = {1e-6, 1e-7, 1e-5, 1e-8, 1e-6};
  for (const MuscleRow& r : {kRows[2], kRows[3], kRows[12]}) {
    const HillParameters p = params(r);
    for (const std::array<double, 3> state : {std::array<double, 3>{0.5, 3.0, -0.1},
                                              std::array<double, 3>{0.7, -2.0, 0.15},
                                              std::array<double, 3>{0.2, 0.0, 0.0}}) {
      const double fT = state[0];
      const std::array<double, 5> x = {0.4, fT, state[1], r.l_mt + 0.002, state[2]};
      using S = ContractionState<ceres::Jet<double, 5>>;
      using D = ContractionState<double>;
      // One output, named by its member in the Jet and the double state.
      auto pick = [&](auto jet_member, auto double_member, double scale, const char* what) {
        auto f = [&](const auto& in) {
          const auto s = contraction_dynamics(p, in[0], in[1], in[2], in[3], in[4]);
          if constexpr (std::is_same_v<std::decay_t<decltype(s)>, D>)
            return s.*double_member;
          else
            return s.*jet_member;
        };
        test::expect_gradient_matches_fd<5>(f, x, h, 1e-6, 1e-9 * scale,
                                            std::string(r.name) + " " + what);
      };
      const double F = p.max_isometric_force;
      pick(&S::residual, &D::residual, 1.0, "residual");
      pick(&S::tendon_length, &D::tendon_length, 1.0, "l_T");
      pick(&S::tendon_velocity, &D::tendon_velocity, 1.0, "v_T");
      pick(&S::fiber_length, &D::fiber_length, 1.0, "l_M");
      pick(&S::fiber_length_norm, &D::fiber_length_norm, 1.0, "lM~");
      pick(&S::fiber_velocity, &D::fiber_velocity, 1.0, "v_M");
      pick(&S::fiber_velocity_norm, &D::fiber_velocity_norm, 1.0, "vM~");
      pick(&S::cos_pennation, &D::cos_pennation, 1.0, "cos alpha");
      pick(&S::tendon_force, &D::tendon_force, F, "F_T");
      pick(&S::active_fiber_force, &D::active_fiber_force, F, "F_ce");
      pick(&S::passive_fiber_force, &D::passive_fiber_force, F, "F_pass");
      pick(&S::isometric_force_norm, &D::isometric_force_norm, 1.0, "F_iso");
    }
  }
}

}  // namespace
}  // namespace footbench
