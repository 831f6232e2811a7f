// Bhargava et al. (2004) metabolic rate as PredSim smooths it (laws/metabolics_bhargava2004.hpp)
// against hand computations, an unsmoothed Bhargava model written here, the heat floor, and Jet
// derivatives (Bhargava et al. 2004).
#include "laws/metabolics_bhargava2004.hpp"

#include <gtest/gtest.h>

#include <array>
#include <random>

#include "law_test_util.hpp"

namespace footbench {
namespace {

// One muscle: F_max = 4000 N, m = 0.5 kg, slow-twitch ratio 0.6, strength 1; v_max = 0.5 m/s.
Bhargava2004Muscle test_muscle() { return {4000.0, 0.5, 0.6, 1.0}; }

// Hand computation, a = e = 0.5, lM~ = 1, F_iso = 1, F_pass = 100 N, b = 100:
//   sin(pi/4) = cos(pi/4) = 0.70710678; u_st = 0.6 * 0.70710678 = 0.42426407,
//   u_ft = 0.4 * (1 - 0.70710678) = 0.11715729
//   Adot = 0.5 (40 * 0.42426407 + 133 * 0.11715729) = 0.5 (16.970563 + 15.581919) = 16.276241 W
//   Mdot = 0.5 * 1 * (74 * 0.42426407 + 111 * 0.11715729) = 0.5 (31.395541 + 13.004459) = 22.2 W
//   F_isoN = 0.5 * 1 * 4000 = 2000 N
// (1) v_M = 0, F_ce = 2000 N: Sdot = -alpha * 0 = 0, Wdot = 0; E0 = 38.476241 > 0 (no correction,
//     S+(-E0) = 0 in double); q = 76.95 W/kg > 1 (no floor): Edot = 38.476241 W.
// (2) v_M = -0.25 m/s (-0.5 v_max), F_ce = 500 N (~ a F_max fV(-0.5) = 2000 * 0.243):
//     S+(v_M) = 1/2 (1 + tanh(-25)) = 1.9e-22 (negligible), F_fib = 600 N,
//     alpha = 0.16 * 2000 + 0.18 * 600 = 428 N, Sdot = -428 * (-0.25) = 107 W,
//     Wdot = -500 * (-0.25) = 125 W; E0 = 270.476241 W; Edot = 145.476241 + 125 = 270.476241 W.
// (3) v_M = +0.1 m/s (+0.2 v_max), F_ce = 2700 N (~ 2000 * fV(0.2) = 2000 * 1.346):
//     S+(0.1) = 1/2 (1 + tanh(10)) = 1 - 2.0611536e-9, F_fib = 2800 N,
//     alpha = 2.0611536e-9 (320 + 504) + (1 - 2.0611536e-9) 0.157 * 2800 = 439.6 + 7.923e-7 N,
//     Sdot = -43.960000079 W, Wdot = -2700 * 0.1 * 2.0611536e-9 = -5.565115e-7 W;
//     E0 = 38.476241 - 43.960000079 - 5.6e-7 = -5.483760 W < 0: S+(-E0) = 1, Sdot <- Sdot - E0
//     = -38.476240438 W, so Adot + Mdot + Sdot = -Wdot = 5.565e-7 W, q = 1.1e-6 W/kg < 1:
//     floored to 1 W/kg, H = 0.5 W; Edot = 0.5 - 5.565115e-7 = 0.4999994434885 W.
TEST(Bhargava2004Metabolics, RatesMatchHandComputation) {
  const Bhargava2004Muscle m = test_muscle();
  const double tol = 1e-6;  // W: the hand values are printed to 1e-6 W or better
  const MetabolicRates<double> r1 =
      bhargava2004_metabolic_rate(m, 100.0, 0.5, 0.5, 1.0, 0.0, 2000.0, 100.0, 1.0);
  EXPECT_NEAR(r1.activation_heat, 16.276241, tol);
  EXPECT_NEAR(r1.maintenance_heat, 22.2, tol);
  EXPECT_EQ(r1.shortening_heat, 0.0);
  EXPECT_EQ(r1.work_rate, 0.0);
  EXPECT_NEAR(r1.total, 38.476241, tol);

  const MetabolicRates<double> r2 =
      bhargava2004_metabolic_rate(m, 100.0, 0.5, 0.5, 1.0, -0.25, 500.0, 100.0, 1.0);
  EXPECT_NEAR(r2.activation_heat, 16.276241, tol);
  EXPECT_NEAR(r2.maintenance_heat, 22.2, tol);
  EXPECT_NEAR(r2.shortening_heat, 107.0, 1e-12);
  EXPECT_NEAR(r2.work_rate, 125.0, 1e-12);
  EXPECT_NEAR(r2.total, 270.476241, tol);

  const MetabolicRates<double> r3 =
      bhargava2004_metabolic_rate(m, 100.0, 0.5, 0.5, 1.0, 0.1, 2700.0, 100.0, 1.0);
  EXPECT_NEAR(r3.work_rate, -5.565115e-7, 1e-12);
  EXPECT_NEAR(r3.shortening_heat, -38.476240438, 1e-8);
  EXPECT_NEAR(r3.total, 0.4999994434885, 1e-12);
}

// Strength s scales the mass (m <- s m) and the isometric force (F_isoN = a F_iso F_max s):
// at v_M = 0 Adot and Mdot double with s = 2; shortening heat uses 0.16 * 4000 instead of 2000.
TEST(Bhargava2004Metabolics, StrengthScalesMassAndIsometricForce) {
  Bhargava2004Muscle m = test_muscle();
  m.strength = 2.0;
  const MetabolicRates<double> r = bhargava2004_metabolic_rate(m, 100.0, 0.5, 0.5, 1.0, -0.25, 500.0, 100.0, 1.0);
  EXPECT_NEAR(r.activation_heat, 2.0 * 16.276241, 2e-6);
  EXPECT_NEAR(r.shortening_heat, (0.16 * 4000.0 + 0.18 * 600.0) * 0.25, 1e-12);
}

// The unsmoothed Bhargava model as OpenSim's Bhargava2004MuscleMetabolicsProbe with PS's choices
// (length factor lM~, force-dependent shortening coefficient), written with branches.
MetabolicRates<double> unsmoothed(const Bhargava2004Muscle& mu, double e, double a, double l, double v,
                                  double f_ce, double f_pass, double f_iso) {
  const double pi = 3.14159265358979323846;
  const double m = mu.mass * mu.strength, r = mu.slow_twitch_ratio;
  const double u_st = r * std::sin(pi * e / 2), u_ft = (1 - r) * (1 - std::cos(pi * e / 2));
  MetabolicRates<double> o;
  o.activation_heat = m * (40 * u_st + 133 * u_ft);
  o.maintenance_heat = m * l * (74 * u_st + 111 * u_ft);
  const double f_fib = f_ce + f_pass, f_isoN = a * f_iso * mu.max_isometric_force * mu.strength;
  const double alpha = v <= 0 ? 0.16 * f_isoN + 0.18 * f_fib : 0.157 * f_fib;
  o.shortening_heat = -alpha * v;
  o.work_rate = v < 0 ? -f_ce * v : 0.0;
  const double e0 = o.activation_heat + o.maintenance_heat + o.shortening_heat + o.work_rate;
  if (e0 < 0) o.shortening_heat -= e0;
  const double heat = o.activation_heat + o.maintenance_heat + o.shortening_heat;
  o.total = std::max(heat, m * 1.0) + o.work_rate;
  return o;
}

struct State {
  double e, a, l, v, f_ce, f_pass, f_iso;
};

// Random states (fixed seed): a = e in [0.05, 1], lM~ in [0.5, 1.6], v_M in [-0.5, 0.5] m/s,
// F_ce in [0, 4000] N, F_pass in [0, 1500] N, F_iso in [0.05, 1].
std::vector<State> random_states(int n) {
  std::mt19937 rng(2004);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<State> out;
  for (int i = 0; i < n; ++i) {
    const double a = 0.05 + 0.95 * u(rng);
    out.push_back({a, a, 0.5 + 1.1 * u(rng), -0.5 + u(rng), 4000 * u(rng), 1500 * u(rng), 0.05 + 0.95 * u(rng)});
  }
  return out;
}

// b -> large: with b = 1e4 every smooth step is saturated to double precision once its argument
// is >= 0.01 (tanh(100) = 1 in double), so away from the switches (|v_M| >= 0.01 m/s,
// |E0| >= 0.01 W, |q - 1| >= 0.01 W/kg) the smoothed rates equal the unsmoothed ones to rounding
// (1e-12 relative of the largest term). The switches are skipped, since they are where the two
// differ by design; at least 100 of the 500 states remain.
TEST(Bhargava2004Metabolics, LargeSmoothingApproachesUnsmoothedModel) {
  const Bhargava2004Muscle m = test_muscle();
  int compared = 0;
  for (const State& s : random_states(500)) {
    const MetabolicRates<double> ref = unsmoothed(m, s.e, s.a, s.l, s.v, s.f_ce, s.f_pass, s.f_iso);
    const MetabolicRates<double> sm =
        bhargava2004_metabolic_rate(m, 1e4, s.e, s.a, s.l, s.v, s.f_ce, s.f_pass, s.f_iso);
    // Unsmoothed E0 and heat q before the floor, to skip the switches.
    const double alpha = s.v <= 0 ? 0.16 * s.a * s.f_iso * 4000 + 0.18 * (s.f_ce + s.f_pass)
                                  : 0.157 * (s.f_ce + s.f_pass);
    const double sdot = -alpha * s.v;
    const double E0 = ref.activation_heat + ref.maintenance_heat + sdot + ref.work_rate;
    const double q = (ref.activation_heat + ref.maintenance_heat + (E0 < 0 ? sdot - E0 : sdot)) / 0.5;
    if (std::abs(s.v) < 0.01 || std::abs(E0) < 0.01 || std::abs(q - 1.0) < 0.01) continue;
    ++compared;
    const double scale = 1e-12 * (std::abs(ref.total) + std::abs(sdot) + 100.0);
    EXPECT_NEAR(sm.activation_heat, ref.activation_heat, scale);
    EXPECT_NEAR(sm.maintenance_heat, ref.maintenance_heat, scale);
    EXPECT_NEAR(sm.shortening_heat, ref.shortening_heat, scale) << s.v << " " << E0;
    EXPECT_NEAR(sm.work_rate, ref.work_rate, scale);
    EXPECT_NEAR(sm.total, ref.total, scale) << s.v << " " << E0 << " " << q;
  }
  EXPECT_GE(compared, 100);
}

// Heat floor: H = Edot - Wdot >= m (1 - 0.1393/b) W/kg for every state (0.13923 = the maximum of
// y (1 - tanh y)/2, the most the smoothed floor can undershoot, in units of 1/b); and the total
// Edot >= m (1 - 0.1393/b) where no negative work is possible (v_M <= 0, F_ce >= 0).
TEST(Bhargava2004Metabolics, TotalNeverBelowHeatFloor) {
  const Bhargava2004Muscle m = test_muscle();
  for (double b : {10.0, 100.0}) {
    const double floor = m.mass * (1.0 - 0.1393 / b);
    for (State s : random_states(300)) {
      const MetabolicRates<double> r =
          bhargava2004_metabolic_rate(m, b, s.e, s.a, s.l, s.v, s.f_ce, s.f_pass, s.f_iso);
      EXPECT_GE(r.total - r.work_rate, floor) << "b " << b << " v " << s.v;
      s.v = -std::abs(s.v);
      const MetabolicRates<double> shortening =
          bhargava2004_metabolic_rate(m, b, s.e, s.a, s.l, s.v, s.f_ce, s.f_pass, s.f_iso);
      EXPECT_GE(shortening.total, floor) << "b " << b << " v " << s.v;
    }
    // Lengthening near rest at low activation puts the heat right at the floor: q = 1 exactly up
    // to the smoothing.
    const MetabolicRates<double> low = bhargava2004_metabolic_rate(m, b, 0.05, 0.05, 1.0, 0.3, 100.0, 0.0, 1.0);
    EXPECT_GE(low.total - low.work_rate, floor);
    EXPECT_LE(low.total - low.work_rate, m.mass * 1.0 + 1e-9);
  }
}

// Derivatives in (e, a, lM~, v_M, F_ce, F_pass, F_iso) by Jet<7> vs central differences, b = 100,
// at the three hand states and a near-floor lengthening state. Steps 1e-7 (e, a, lM~, F_iso),
// 1e-8 m/s (v_M: smooth steps on the 1/b = 0.01 m/s scale, truncation (1e-6)^2), 1e-5 N (forces;
// the totals' smooth steps act on the 1/b = 0.01 W scale, and 1e-5 N moves them by <= 5e-6 W).
// Round-off <= 1e-16 * 300 W / 1e-8 = 3e-6 W per unit input: rtol 1e-6 with atol 1e-5.
TEST(Bhargava2004Metabolics, JetDerivativesMatchFiniteDifferences) {
  const Bhargava2004Muscle m = test_muscle();
  const std::array<double, 7> h = {1e-7, 1e-7, 1e-7, 1e-8, 1e-5, 1e-5, 1e-7};
  const std::array<std::array<double, 7>, 4> states = {{
      {0.5, 0.5, 1.0, 0.0, 2000.0, 100.0, 1.0},
      {0.5, 0.5, 1.0, -0.25, 500.0, 100.0, 1.0},
      {0.5, 0.5, 1.0, 0.1, 2700.0, 100.0, 1.0},
      {0.3, 0.3, 1.1, 0.004, 900.0, 200.0, 0.8},
  }};
  for (const auto& x : states) {
    auto rates = [&](const auto& in) {
      return bhargava2004_metabolic_rate(m, 100.0, in[0], in[1], in[2], in[3], in[4], in[5], in[6]);
    };
    const std::string at = "v_M " + std::to_string(x[3]);
    test::expect_gradient_matches_fd<7>([&](const auto& in) { return rates(in).total; }, x, h, 1e-6, 1e-5, "Edot " + at);
    test::expect_gradient_matches_fd<7>([&](const auto& in) { return rates(in).shortening_heat; }, x, h, 1e-6, 1e-5, "Sdot " + at);
    test::expect_gradient_matches_fd<7>([&](const auto& in) { return rates(in).work_rate; }, x, h, 1e-6, 1e-5, "Wdot " + at);
    test::expect_gradient_matches_fd<7>([&](const auto& in) { return rates(in).activation_heat; }, x, h, 1e-6, 1e-5, "Adot " + at);
    test::expect_gradient_matches_fd<7>([&](const auto& in) { return rates(in).maintenance_heat; }, x, h, 1e-6, 1e-5, "Mdot " + at);
  }
}

// Basal 1.2 W/kg (Bhargava et al. 2004): 75 kg -> 90 W.
TEST(Bhargava2004Metabolics, BasalRateIsProportionalToBodyMass) {
  EXPECT_NEAR(basal_metabolic_rate(75.0), 90.0, 1e-12);
}

}  // namespace
}  // namespace footbench
