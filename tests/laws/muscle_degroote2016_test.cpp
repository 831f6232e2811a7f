// De Groote 2016 Hill muscle (laws/muscle_degroote2016.hpp) against D'Hondt et al. 2024 model,
// De Groote et al. 2016; De Groote et al. 2016, static solution.
#include "laws/muscle_degroote2016.hpp"

#include <gtest/gtest.h>

#include "law_test_util.hpp"
#include "muscle_degroote2016_reference.hpp"

namespace footbench {
namespace {

using test::expect_derivative_matches_fd;
using test::kRows;
using test::MuscleRow;
using test::params;

// De Groote et al. 2016 curve values, printed to 8 (fL, fV) or 5-6 (fPE) significant digits.
TEST(DeGroote2016Muscle, CurveValuesMatchSpec) {
  EXPECT_MATCHES_PRINTED(hill::active_force_length(1.0), "0.99943346", "f_L(1)");
  EXPECT_MATCHES_PRINTED(hill::force_velocity(0.0), "1.00211922", "f_V(0)");
  EXPECT_MATCHES_PRINTED(hill::passive_force_length(0.9, 0.9, 1.0), "0.018567", "f_PE(0.9)");
  EXPECT_MATCHES_PRINTED(hill::passive_force_length(1.0, 0.9, 1.0), "0.036249", "f_PE(1.0)");
  // Limit at short length: (-1 - p1) / p2 = -9.0e-5 (De Groote et al. 2016).
  EXPECT_MATCHES_PRINTED(hill::passive_force_length(-10.0, 0.9, 1.0), "-9.0e-5", "f_PE(-inf)");
}

// D'Hondt et al. 2024 model: s_T = 0.019960790 for kT = 17.5, 0 for kT = 35.
TEST(DeGroote2016Muscle, TendonShiftMatchesSpec) {
  EXPECT_MATCHES_PRINTED(hill::tendon_shift(17.5), "0.019960790", "s_T(17.5)");
  EXPECT_EQ(hill::tendon_shift(35.0), 0.0);
}

// Zero tendon force at lT~ = 0.995 + ln(5 (0.25 - s_T)) / kT: 1.0013755 (kT 35; spec 1.001376)
// and 1.0029961 (kT 17.5). The reference table prints 1.002998 for kT 17.5, 1.9e-6 away from the closed
// form, more than its rounding (5e-7): we test the closed form (docs/laws.md notes the digit).
TEST(DeGroote2016Muscle, TendonCarriesNoForceAtItsZeroLength) {
  EXPECT_MATCHES_PRINTED(hill::tendon_length_norm(0.0, 35.0, 0.0), "1.001376", "kT 35");
  const double sT = hill::tendon_shift(17.5);
  EXPECT_MATCHES_PRINTED(hill::tendon_length_norm(0.0, 17.5, sT), "1.0029961", "kT 17.5");
  EXPECT_NEAR(hill::tendon_force_norm(1.0029961373840082, 17.5, sT), 0.0, 1e-12);
  // Round trip force -> length -> force.
  for (double f : {0.01, 0.3, 1.0})
    EXPECT_NEAR(hill::tendon_force_norm(hill::tendon_length_norm(f, 17.5, sT), 17.5, sT), f, 1e-14);
}

double tendon_force(const HillParameters& p, double l_mt, double a) {
  const std::optional<double> f = hill::solve_static_equilibrium(p, l_mt, a);
  EXPECT_TRUE(f.has_value());
  return f.value_or(NAN) * p.max_isometric_force;
}

// De Groote et al. 2016, static solution: F_T from the static Hill solution
// (test::expect_reference_tendon_forces gives the tolerance), and lM~ at a = 0.01 within
// |dlM~/dl_MT| * 5e-6 m + 0.0005 (l_MT has 5 decimals).
TEST(DeGroote2016Muscle, StaticTendonForceMatchesSpecAtReferencePose) {
  test::expect_reference_tendon_forces([](const HillParameters& p, double l_mt, double a) {
    return tendon_force(p, l_mt, a) / p.max_isometric_force;
  });
  for (const MuscleRow& r : kRows) {
    const HillParameters p = params(r);
    auto lm = [&](double l_mt) {
      const double fT = tendon_force(p, l_mt, 0.01) / p.max_isometric_force;
      return hill::fiber_state(p, l_mt, fT).length_norm;
    };
    const double dldl = (lm(r.l_mt + 1e-6) - lm(r.l_mt - 1e-6)) / 2e-6;
    EXPECT_NEAR(lm(r.l_mt), test::printed_value(r.lm_a1), std::abs(dldl) * 5e-6 + 0.0005)
        << r.name << " lM~ at a = 0.01";
  }
}

// The solution satisfies the residual, and the tendon then has the length the fibre leaves.
TEST(DeGroote2016Muscle, SolvedStateSatisfiesEquilibrium) {
  const HillParameters p = params(kRows[2]);  // soleus
  const double fT = hill::solve_static_equilibrium(p, 0.27855, 0.01).value();
  EXPECT_NEAR(hill::static_equilibrium_residual(p, 0.27855, fT, 0.01), 0.0, 1e-13);
  // More activation, more force at the same length.
  EXPECT_GT(hill::solve_static_equilibrium(p, 0.27855, 0.05).value(), fT);
}

// Derivatives of the residual by Jet vs central differences, in l_MT (step 1e-9 m) and fT (step
// 1e-8): the residual is smooth on length scales of ~1e-3 m and ~1e-2 in fT, so truncation
// <= 1e-11 relative; round-off 1e-16 / 1e-9 = 1e-7 per m against slopes >= 1 per m. rtol 1e-6.
TEST(DeGroote2016Muscle, JetDerivativesOfResidualMatchFiniteDifferences) {
  for (const MuscleRow& r : {kRows[2], kRows[3], kRows[12]}) {
    const HillParameters p = params(r);
    const double fT = hill::solve_static_equilibrium(p, r.l_mt, 0.01).value();
    for (double dl : {-0.005, 0.0, 0.005}) {
      auto by_length = [&](auto l) {
        using T = decltype(l);
        return hill::static_equilibrium_residual(p, l, T(fT), 0.01);
      };
      expect_derivative_matches_fd(by_length, r.l_mt + dl, 1e-9, 1e-6, 1e-9, std::string(r.name) + " d/dl_MT");
      auto by_force = [&](auto f) {
        using T = decltype(f);
        return hill::static_equilibrium_residual(p, T(r.l_mt + dl), f, 0.01);
      };
      expect_derivative_matches_fd(by_force, fT, 1e-8, 1e-6, 1e-9, std::string(r.name) + " d/dfT");
    }
  }
  // The curves themselves.
  for (double l : {0.4, 0.9, 1.0, 1.3})
    expect_derivative_matches_fd([](auto x) { return hill::active_force_length(x); }, l, 1e-7, 1e-6, 1e-12, "f_L");
  for (double l : {0.8, 0.9, 1.2})
    expect_derivative_matches_fd([](auto x) { return hill::passive_force_length(x, 0.9, 1.0); }, l, 1e-7, 1e-6, 1e-12, "f_PE");
  for (double v : {-0.5, 0.0, 0.5})
    expect_derivative_matches_fd([](auto x) { return hill::force_velocity(x); }, v, 1e-7, 1e-6, 1e-12, "f_V");
}

}  // namespace
}  // namespace footbench
