// Smooth Hunt-Crossley sphere-plane contact (laws/contact_smooth_hunt_crossley.hpp) against spec
// Hunt & Crossley 1975; Serrancolí et al. 2019, closed-form cases, and Jet derivatives.
#include "laws/contact_smooth_hunt_crossley.hpp"

#include <gtest/gtest.h>

#include "laws/registry.hpp"
#include "law_test_util.hpp"

namespace footbench {
namespace {

using test::expect_derivative_matches_fd;

SmoothHuntCrossleyContact default_contact() {
  return std::get<SmoothHuntCrossleyContact>(make_contact_law("SmoothHuntCrossleyContact", {}, "t", "c"));
}

// Hunt & Crossley 1975; Serrancolí et al. 2019 (E = 1e7 N/m^2, v = 0), including negative
// indentation (smoothing force without contact). Tolerance: half a unit of the printed 2nd decimal
// (0.005 N).
TEST(SmoothHuntCrossleyContact, StaticForceMatchesSpecTableForAllSphereRadii) {
  const SmoothHuntCrossleyContact law = default_contact();
  const double radii[4] = {0.032, 0.023, 0.021, 0.016};
  struct Row {
    double d;
    const char* f[4];
  };
  const Row rows[] = {
      {-0.010, {"2.24", "1.90", "1.81", "1.58"}},
      {-0.005, {"18.20", "15.43", "14.74", "12.87"}},
      {-0.002, {"44.68", "37.88", "36.19", "31.59"}},
      {0.0, {"74.98", "63.57", "60.74", "53.02"}},
      {0.001, {"104.00", "88.17", "84.25", "73.54"}},
      {0.002, {"148.33", "125.75", "120.16", "104.88"}},
      {0.005, {"365.53", "309.89", "296.11", "258.47"}},
      {0.010, {"903.52", "766.00", "731.94", "638.89"}},
  };
  for (const Row& r : rows)
    for (int i = 0; i < 4; ++i)
      EXPECT_MATCHES_PRINTED(law.normal_force(r.d, 0.0, radii[i]), r.f[i],
                             "delta " + std::to_string(r.d) + " R " + std::to_string(radii[i]));
}

// At rest the dissipation factor (1 + 1.5 c v)(1/2 + 1/2 tanh(bv 2/(3c))) is 1 to 1e-14 (Hunt &
// Crossley 1975; Serrancolí et al. 2019).
TEST(SmoothHuntCrossleyContact, AtRestNormalForceEqualsHertzForce) {
  const SmoothHuntCrossleyContact law = default_contact();
  for (double d : {-0.005, 0.0, 0.003}) {
    const double fh = law.hertz_force(d, 0.032);
    EXPECT_NEAR(law.normal_force(d, 0.0, 0.032) / fh, 1.0, 1e-14) << d;
  }
}

// Closed form: f_H = 0.4714045 E sqrt(R) (d^2 + cf)^(3/4) (1/2 + 1/2 tanh(bd d)) (Hunt & Crossley
// 1975; Serrancolí et al. 2019, since 4/3 k sqrt(R k) with k = E^(2/3)/2 is (sqrt(2)/3) E sqrt(R)).
TEST(SmoothHuntCrossleyContact, HertzForceEqualsClosedForm) {
  const SmoothHuntCrossleyContact law = default_contact();
  for (double d : {-0.004, 0.0, 0.002, 0.008}) {
    const double expected = std::sqrt(2.0) / 3.0 * 1e7 * std::sqrt(0.023) *
                            std::pow(d * d + 1e-5, 0.75) * 0.5 * (1.0 + std::tanh(300.0 * d));
    EXPECT_NEAR(law.hertz_force(d, 0.023), expected, 1e-12 * expected) << d;
  }
}

// Separating at v_n = -2/(3c) = -1/3 m/s: (1 + 1.5 c v_n) = 0, so the force vanishes.
TEST(SmoothHuntCrossleyContact, SeparatingAtCriticalSpeedGivesZeroForce) {
  const SmoothHuntCrossleyContact law = default_contact();
  EXPECT_NEAR(law.normal_force(0.005, -1.0 / 3.0, 0.032), 0.0, 1e-12);
}

// Approaching at v_n = 0.1 m/s: factor (1 + 1.5*2*0.1) = 1.3 times a step of 1/2 (1 + tanh(50 *
// (0.1 + 1/3))) = 1 - 1.7e-19; so 1.3 times the Hertz force to 1e-14.
TEST(SmoothHuntCrossleyContact, ApproachingIncreasesForceByDissipationFactor) {
  const SmoothHuntCrossleyContact law = default_contact();
  EXPECT_NEAR(law.normal_force(0.004, 0.1, 0.032) / law.hertz_force(0.004, 0.032), 1.3, 1e-14);
}

// d f_HC / d delta: step 1e-8 m (forces ~100 N vary on the 1/bd = 3 mm scale: truncation ~1e-16
// relative, round-off ~1e-16 * 1000 N / 1e-8 m = 1e-5 N/m against slopes >= 1e3 N/m); rtol 1e-6.
TEST(SmoothHuntCrossleyContact, JetDerivativesMatchFiniteDifferences) {
  const SmoothHuntCrossleyContact law = default_contact();
  for (double d : {-0.010, -0.002, -1e-9, 0.0, 1e-9, 0.001, 0.010}) {
    auto f = [&](auto x) { return law.normal_force(x, decltype(x)(0.0), 0.032); };
    expect_derivative_matches_fd(f, d, 1e-8, 1e-6, 0.0, "dF/d(delta)");
  }
  // d f_HC / d v_n: step 1e-7 m/s (velocity step scale 1/bv = 0.02 m/s).
  for (double v : {-0.4, -1.0 / 3.0, -0.2, 0.0, 0.1}) {
    auto f = [&](auto x) { return law.normal_force(decltype(x)(0.003), x, 0.032); };
    expect_derivative_matches_fd(f, v, 1e-7, 1e-6, 1e-9, "dF/dv_n");
  }
}

SmoothHuntCrossleyContact contact_with(const std::map<std::string, double>& p,
                                       const std::string& saturation) {
  return std::get<SmoothHuntCrossleyContact>(
      make_contact_law("SmoothHuntCrossleyContact", p, {{"friction_saturation", saturation}}, "t", "c"));
}

// |v_t|^2 that gives the slip speed v_s exactly: v_s = sqrt(|v_t|^2 + cf), cf = 1e-5.
double tangential_speed_sq(double v_slip) { return v_slip * v_slip - 1e-5; }

// Simbody's smooth sphere contact, Sherman et al. 2011; docs/laws.md, f_HC = 100 N, mu_s = mu_d =
// 0.8, mu_v = 0.5 s/m, v_t0 = 0.2 m/s:
//   simbody_source  f_f = 100 [min(v_s/0.2, 1) 0.8 + 0.5 v_s]
//     v_s = 0.05: 100 (0.25*0.8 + 0.025) = 22.5 N;  0.2: 100 (0.8 + 0.1) = 90 N;
//     v_s = 0.5:  100 (0.8 + 0.25) = 105 N
//   as_compiled     f_f = 100 (0.8/0.2 + 0.5) v_s = 450 v_s: 22.5 N, 90 N, 225 N.
// Tolerance 1e-12 N: the only error is rounding in sqrt(v_s^2 - cf + cf) (~1e-17 m/s).
TEST(SmoothHuntCrossleyContact, FrictionMatchesHandValuesForBothSaturations) {
  const SmoothHuntCrossleyContact source = contact_with({}, "simbody_source");
  const SmoothHuntCrossleyContact compiled = contact_with({}, "as_compiled");
  EXPECT_EQ(source.friction_saturation, FrictionSaturation::kSimbodySource);
  EXPECT_EQ(compiled.friction_saturation, FrictionSaturation::kAsCompiled);
  EXPECT_EQ(default_contact().friction_saturation, FrictionSaturation::kSimbodySource);
  const double v[3] = {0.05, 0.2, 0.5}, f_source[3] = {22.5, 90.0, 105.0},
               f_compiled[3] = {22.5, 90.0, 225.0};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(source.friction_force(100.0, tangential_speed_sq(v[i])), f_source[i], 1e-12) << v[i];
    EXPECT_NEAR(compiled.friction_force(100.0, tangential_speed_sq(v[i])), f_compiled[i], 1e-12) << v[i];
  }
  // Far above: v_slip = sqrt(1 + 1e-5), saturated: f_f = f_HC (0.8 + 0.5 v_slip).
  EXPECT_NEAR(source.friction_force(100.0, 1.0), 100.0 * (0.8 + 0.5 * std::sqrt(1.0 + 1e-5)), 1e-12);
}

// With a Stribeck term (mu_s = 1.0, mu_d = 0.8): f_f = f_HC [s (0.8 + 0.4/(1 + v_r^2)) + 0.5 v_s].
//   v_s = 0.05, v_r = 0.25 (both variants): 0.25 (0.8 + 0.4/1.0625) + 0.025 = 0.3191176470588 f_HC
//   v_s = 0.5, v_r = 2.5: source 1 (0.8 + 0.4/7.25) + 0.25 = 1.1051724137931 f_HC,
//                         as_compiled 2.5 (0.8 + 0.4/7.25) + 0.25 = 2.3879310344828 f_HC.
TEST(SmoothHuntCrossleyContact, StribeckFrictionMatchesHandValues) {
  const std::map<std::string, double> p = {{"static_friction", 1.0}};
  const SmoothHuntCrossleyContact source = contact_with(p, "simbody_source");
  const SmoothHuntCrossleyContact compiled = contact_with(p, "as_compiled");
  EXPECT_NEAR(source.friction_force(100.0, tangential_speed_sq(0.05)), 31.91176470588235, 1e-11);
  EXPECT_NEAR(compiled.friction_force(100.0, tangential_speed_sq(0.05)), 31.91176470588235, 1e-11);
  EXPECT_NEAR(source.friction_force(100.0, tangential_speed_sq(0.5)), 110.5172413793103, 1e-10);
  EXPECT_NEAR(compiled.friction_force(100.0, tangential_speed_sq(0.5)), 238.7931034482759, 1e-10);
}

// Jet derivatives of the friction in |v_t|^2 and f_HC against central differences, both variants,
// sticking (v_s < v_t0) and sliding, and 1e-6 m^2/s^2 either side of the v_r = 1 kink of the
// source variant (|v_t|^2 = 0.04 - cf). Step 1e-9 m^2/s^2: the stencil stays on one side, and the
// law is smooth on the 1e-2 scale there (truncation ~1e-14 relative, round-off 1e-16*100/1e-9 =
// 1e-5 N against slopes >= 100 N s^2/m^2); rtol 1e-6.
TEST(SmoothHuntCrossleyContact, FrictionJetDerivativesMatchFiniteDifferencesBothSidesOfTransition) {
  for (const char* saturation : {"simbody_source", "as_compiled"}) {
    const SmoothHuntCrossleyContact law = contact_with({{"static_friction", 1.0}}, saturation);
    for (double s : {0.0, 0.01, 0.04 - 1e-5 - 1e-6, 0.04 - 1e-5 + 1e-6, 0.2, 1.0}) {
      auto by_speed = [&](auto x) { return law.friction_force(decltype(x)(100.0), x); };
      expect_derivative_matches_fd(by_speed, s, 1e-9, 1e-6, 0.0,
                                   std::string(saturation) + " df_f/d|v_t|^2");
      auto by_normal = [&](auto f) { return law.friction_force(f, decltype(f)(s)); };
      expect_derivative_matches_fd(by_normal, 100.0, 1e-4, 1e-9, 0.0,
                                   std::string(saturation) + " df_f/df_HC");
    }
  }
}

// The source variant's derivative jumps at v_r = 1 (mu_s = mu_d): d f_f / d v_s is
// f_HC (mu_d/v_t0 + mu_v) = 450 N s/m just below and f_HC mu_v = 50 N s/m just above, i.e.
// d f_f / d|v_t|^2 = (d f_f / d v_s) / (2 v_s) = 1125 and 125 N s^2/m^2 at v_s = 0.2 m/s.
// The value is continuous (90 N on both sides). as_compiled keeps 1125 above.
TEST(SmoothHuntCrossleyContact, SourceSaturationKinksAtTransitionVelocity) {
  const SmoothHuntCrossleyContact source = contact_with({}, "simbody_source");
  const SmoothHuntCrossleyContact compiled = contact_with({}, "as_compiled");
  const double below = tangential_speed_sq(0.2 * (1.0 - 1e-12));
  const double above = tangential_speed_sq(0.2 * (1.0 + 1e-12));
  using test::jet_derivative;
  auto f_source = [&](auto x) { return source.friction_force(decltype(x)(100.0), x); };
  auto f_compiled = [&](auto x) { return compiled.friction_force(decltype(x)(100.0), x); };
  EXPECT_NEAR(jet_derivative(f_source, below), 1125.0, 1e-6);
  EXPECT_NEAR(jet_derivative(f_source, above), 125.0, 1e-6);
  EXPECT_NEAR(jet_derivative(f_compiled, above), 1125.0, 1e-6);
  EXPECT_NEAR(f_source(below), f_source(above), 1e-9);
}

// The smooth saturation s = v_r + (1 - v_r) S(20 (v_r - 1)), f_HC = 100 N, mu_s = mu_d = 0.8,
// mu_v = 0.5 s/m, v_t0 = 0.2 m/s (hand values, S(z) = (1 + tanh z) / 2):
//   v_s = 0.05: s = 0.25 + 0.75 S(-15) = 0.25 + 7.02e-14: 22.500000000005613 N;
//   v_s = 0.2:  s = 1 exactly: 90 N;  v_s = 0.21: s = 1.05 - 0.05 S(1) = 1.0059601461: 90.97681168808846 N;
//   v_s = 0.5:  s = 2.5 - 1.5 S(30) = 1 to 1e-26: 105 N.
// Its slope at v_r = 1 is continuous: ds/dv_r = 1/2 there, d f_f / d v_s = 100 (0.8 0.5 / 0.2 +
// 0.5) = 250 N s/m, d f_f / d|v_t|^2 = 250 / (2 0.2) = 625 N s^2/m^2, the same 1e-12 either side
// (where the source variant jumps from 1125 to 125).
TEST(SmoothHuntCrossleyContact, SmoothSaturationMatchesHandValuesAndHasNoKink) {
  const SmoothHuntCrossleyContact smooth = contact_with({}, "smooth");
  EXPECT_EQ(smooth.friction_saturation, FrictionSaturation::kSmooth);
  const double v[4] = {0.05, 0.2, 0.21, 0.5}, f[4] = {22.500000000005613, 90.0, 90.97681168808846, 105.0};
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(smooth.friction_force(100.0, tangential_speed_sq(v[i])), f[i], 1e-11) << v[i];
  using test::jet_derivative;
  auto f_smooth = [&](auto x) { return smooth.friction_force(decltype(x)(100.0), x); };
  EXPECT_NEAR(jet_derivative(f_smooth, tangential_speed_sq(0.2 * (1.0 - 1e-12))), 625.0, 1e-6);
  EXPECT_NEAR(jet_derivative(f_smooth, tangential_speed_sq(0.2 * (1.0 + 1e-12))), 625.0, 1e-6);
  for (double sq : {0.01, 0.04 - 1e-5, 0.2})
    expect_derivative_matches_fd(f_smooth, sq, 1e-9, 1e-6, 0.0, "smooth df_f/d|v_t|^2");
}

// An unknown saturation name is rejected with the exact message.
TEST(SmoothHuntCrossleyContact, UnknownFrictionSaturationIsRejected) {
  try {
    make_contact_law("SmoothHuntCrossleyContact", {}, {{"friction_saturation", "smoothed"}},
                     "models/m.toml", "contact_spheres[heel_r]");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "models/m.toml: contact_spheres[heel_r].parameters.friction_saturation = "
                 "\"smoothed\": must be \"simbody_source\", \"as_compiled\" or \"smooth\"");
  }
}

// A point mass m = 1 kg on a sphere (R = 32 mm) meets the floor at 1 m/s without gravity; RK4
// (dt = 5e-6 s; omega dt <= 2e-3 in contact) until it is back at its start height d0 = -50 mm (where f_H ~ 1e-9 N). The
// Hertz force alone is conservative: exit speed = entry speed to the integration error (checked
// to 1e-9 m/s). With Hunt-Crossley dissipation the exit speed is lower (energy lost, never
// gained) and still positive (it bounces).
double exit_speed(const SmoothHuntCrossleyContact& law, bool dissipative) {
  const double m = 1.0, R = 0.032, d0 = -0.05, dt = 5e-6;
  double d = d0, v = 1.0;  // v = d(d)/dt = v_n, into the floor
  auto acc = [&](double dd, double vv) {
    const double f = dissipative ? law.normal_force(dd, vv, R) : law.hertz_force(dd, R);
    return -f / m;
  };
  for (int i = 0; i < 1000000 && !(d < d0 && v < 0.0); ++i) {
    const double k1d = v, k1v = acc(d, v);
    const double k2d = v + 0.5 * dt * k1v, k2v = acc(d + 0.5 * dt * k1d, v + 0.5 * dt * k1v);
    const double k3d = v + 0.5 * dt * k2v, k3v = acc(d + 0.5 * dt * k2d, v + 0.5 * dt * k2v);
    const double k4d = v + dt * k3v, k4v = acc(d + dt * k3d, v + dt * k3v);
    d += dt / 6.0 * (k1d + 2.0 * k2d + 2.0 * k3d + k4d);
    v += dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
  }
  EXPECT_LT(d, d0) << "did not come back";
  return -v;
}

TEST(SmoothHuntCrossleyContact, BounceDissipatesEnergyAndHertzAloneConservesIt) {
  const SmoothHuntCrossleyContact law = default_contact();
  const double elastic = exit_speed(law, false);
  const double damped = exit_speed(law, true);
  EXPECT_NEAR(elastic, 1.0, 1e-9);
  EXPECT_LT(damped, 0.99);
  EXPECT_GT(damped, 0.0);
}

// The law divides by the dissipation: 0 is rejected at load with the exact message.
TEST(SmoothHuntCrossleyContact, ZeroDissipationIsRejected) {
  try {
    make_contact_law("SmoothHuntCrossleyContact", {{"dissipation", 0.0}}, "models/m.toml",
                     "contact_spheres[heel_r]");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "models/m.toml: contact_spheres[heel_r].parameters.dissipation = 0: must be > 0");
  }
}

}  // namespace
}  // namespace footbench
