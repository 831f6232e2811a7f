// Ligament laws after Gefen 2002 (laws/ligament_gefen2002_*.hpp) against Gefen 2002
// and D'Hondt et al. 2024, lumped midtarsal moment, and Jet derivatives in every branch.
#include <gtest/gtest.h>

#include <cmath>

#include "laws/registry.hpp"
#include "law_test_util.hpp"

namespace footbench {
namespace {

using test::expect_derivative_matches_fd;

template <typename L>
L make(const std::map<std::string, double>& p = {}) {
  return std::get<L>(make_path_force_law(L::kName, p, "t", "ligaments[LP1]"));
}

// Gefen 2002 sigma table [MPa], printed to 3 decimals (tolerance 0.0005 MPa = 500 Pa); the
// polynomial at 1.30 is printed "-86.8" (0.05 MPa) and at 1.0 "0". One entry differs from the
// spec: the polynomial at 1.02 is 1.201490 MPa (independent evaluation), which rounds to 1.201;
// the reference table prints 1.202 (rounded twice, via 1.2015). We test 1.201.
TEST(LigamentGefen2002, StressMatchesSpecTableExpFitAndPolynomial) {
  const auto ex = make<LigamentGefen2002Exponential>();
  const auto poly = make<LigamentGefen2002Polynomial>();
  struct Row {
    double lambda;
    const char* exp_fit;
    const char* polynomial;
  };
  const Row rows[] = {{1.0, "-0.117", "0"},     {1.01, "0.556", "0.488"},  {1.02, "1.287", "1.201"},
                      {1.05, "3.876", "3.970"}, {1.10, "9.894", "9.826"},  {1.15, "18.966", "19.040"},
                      {1.20, "32.639", "28.047"}, {1.30, "84.312", "-86.8"}};
  for (const Row& r : rows) {
    EXPECT_MATCHES_PRINTED(ex.stress(r.lambda) * 1e-6, r.exp_fit, "exp fit " + std::to_string(r.lambda));
    EXPECT_MATCHES_PRINTED(poly.stress(r.lambda) * 1e-6, r.polynomial,
                           "polynomial " + std::to_string(r.lambda));
  }
}

// The raw polynomial: 0 below slack, ~0 at slack (coefficients ~5e12 Pa cancel; Horner error
// ~1e-3 Pa), peak ~28.3 MPa near lambda 1.208, negative above ~1.262 (Gefen 2002).
TEST(LigamentGefen2002, PolynomialIsZeroAtSlackAndTurnsNegativeAbovePeak) {
  const auto poly = make<LigamentGefen2002Polynomial>();
  EXPECT_EQ(poly.stress(0.99), 0.0);
  EXPECT_NEAR(poly.stress(1.0), 0.0, 1.0);  // Pa
  EXPECT_NEAR(poly.force(0.05, 0.05, 55e-6), 0.0, 1e-4);  // N
  EXPECT_GT(poly.stress(1.207), poly.stress(1.20));
  EXPECT_GT(poly.stress(1.208), poly.stress(1.22));
  EXPECT_NEAR(poly.stress(1.208) * 1e-6, 28.3, 0.05);
  EXPECT_GT(poly.stress(1.261), 0.0);
  EXPECT_LT(poly.stress(1.263), 0.0);
}

// PredSim clamp: F = max(sigma A, 0) = 0 below lambda = c3 = 1.0018, continuous there.
TEST(LigamentGefen2002, ExponentialForceIsClampedBelowC3) {
  const auto ex = make<LigamentGefen2002Exponential>();
  const double ls = 0.08, area = 55e-6;
  EXPECT_EQ(ex.force(ls * 0.95, ls, area), 0.0);
  EXPECT_EQ(ex.force(ls * 1.001, ls, area), 0.0);  // sigma < 0 there
  EXPECT_NEAR(ex.force(ls * 1.0018, ls, area), 0.0, 1e-9);
  EXPECT_NEAR(ex.force(ls * 1.05, ls, area), ex.stress(1.05) * area, 1e-12);
  // 1.05: 3.876 MPa * 55 mm^2 = 213.18 N; the stress is printed to 0.0005 MPa -> +-0.0275 N.
  EXPECT_NEAR(ex.force(ls * 1.05, ls, area), 213.18, 0.0005e6 * area);
}

// 3dpredictsim table law: 0 below lambda = 1, exp fit on [1, 1.2], linear above with sigma(1.2) =
// 32.639 MPa and slope 333.39 MPa (D'Hondt et al. 2024, lumped midtarsal moment, printed digits),
// computed from c1..c3.
TEST(LigamentGefen2002, ExponentialLinearContinuesWithSlopeAtSwitch) {
  const auto el = make<LigamentGefen2002ExponentialLinear>();
  EXPECT_MATCHES_PRINTED(el.sigma_lin * 1e-6, "32.639", "sigma(1.2)");
  EXPECT_MATCHES_PRINTED(el.sigma_lin_slope * 1e-6, "333.39", "sigma'(1.2)");
  EXPECT_EQ(el.stress(0.999), 0.0);
  EXPECT_MATCHES_PRINTED(el.stress(1.0) * 1e-6, "-0.117", "jump at lambda = 1");
  EXPECT_NEAR(el.stress(1.1), make<LigamentGefen2002Exponential>().stress(1.1), 1e-9);
  EXPECT_NEAR(el.stress(1.3), el.sigma_lin + 0.1 * el.sigma_lin_slope, 1e-6);
  // C0 and C1 at the switch.
  auto sigma = [&](auto l) { return el.stress(l); };
  // C0: across +-1e-9 the stress changes by 2e-9 * slope (to O(eps^2 sigma'') and rounding of
  // the 3e7 Pa values, << 1e-6 Pa).
  EXPECT_NEAR(el.stress(1.2 + 1e-9) - el.stress(1.2 - 1e-9), 2e-9 * el.sigma_lin_slope, 1e-6);
  EXPECT_NEAR(test::jet_derivative(sigma, 1.2 - 1e-9), test::jet_derivative(sigma, 1.2 + 1e-9),
              1e-6 * el.sigma_lin_slope);
  // The switch follows the parameters: lambda_lin = 1.1 -> sigma_lin = exp fit at 1.1 (9.894 MPa).
  const auto el11 = make<LigamentGefen2002ExponentialLinear>({{"lambda_lin", 1.1}});
  EXPECT_MATCHES_PRINTED(el11.sigma_lin * 1e-6, "9.894", "sigma(1.1)");
  EXPECT_NEAR(el11.stress(1.15), el11.sigma_lin + 0.05 * el11.sigma_lin_slope, 1e-6);
}

// Below 1.2 the two model laws agree where sigma > 0 (D'Hondt et al. 2024, lumped midtarsal moment:
// within 0.1 N m for |q| <= 15 deg).
TEST(LigamentGefen2002, TableLawEqualsPredSimLawBetweenC3And1p2) {
  const auto ex = make<LigamentGefen2002Exponential>();
  const auto el = make<LigamentGefen2002ExponentialLinear>();
  for (double lambda : {1.002, 1.05, 1.15, 1.2}) EXPECT_EQ(ex.force(lambda, 1.0, 1e-5), el.force(lambda, 1.0, 1e-5));
  EXPECT_GT(ex.force(1.3, 1.0, 1e-5), el.force(1.3, 1.0, 1e-5));  // exponential outgrows linear
}

// dF/dl by Jet vs central differences in every branch and at +-1e-6 in lambda from each
// transition (lambda = 1, c3 = 1.0018, lambda_lin = 1.2); l_s = 0.08 m, step 1e-10 m (the
// stencil is 800x smaller than the 8e-8 m offset from the kink; truncation (c2 h / l_s)^2 ~ 1e-16
// relative; round-off 1e-16 * 500 N / 1e-10 m = 5e-4 N/m against slopes >= 2e4 N/m above slack).
// rtol 1e-5, atol 1e-3 N/m.
TEST(LigamentGefen2002, JetDerivativesMatchFiniteDifferencesInEveryBranch) {
  const double ls = 0.08, area = 55e-6;
  const double lambdas[] = {0.9, 1.0 - 1e-6, 1.0 + 1e-6, 1.0018 - 1e-6, 1.0018 + 1e-6, 1.05,
                            1.2 - 1e-6, 1.2 + 1e-6, 1.3};
  for (const char* name : {"LigamentGefen2002Polynomial", "LigamentGefen2002Exponential",
                           "LigamentGefen2002ExponentialLinear", "LigamentGefen2002ExponentialSmooth"}) {
    const PathForceLaw l = make_path_force_law(name, {}, "t", "k");
    auto f = [&](auto length) { return path_force(l, length, ls, area); };
    for (double lambda : lambdas)
      expect_derivative_matches_fd(f, ls * lambda, 1e-10, 1e-5, 1e-3,
                                   std::string(name) + " lambda " + std::to_string(lambda));
  }
}

// PredSim's smooth switch (smoothIf over w = 0.1 MPa, Gefen 2002), by hand:
// S(0) = 1/2 (1 - tanh(pi)) = 1/2 (1 - 0.99627208) = 0.00186396, S(w/2) = 1/2, S(w) = 0.99813604; far
// above slack the force is the clamped law's to rounding; F and dF/dl are continuous through
// lambda = c3, where the clamped law's slope jumps from 0 to c1 c2 A / l_s.
TEST(LigamentGefen2002, SmoothSwitchMatchesPredSimAndHasNoKink) {
  const auto sm = make<LigamentGefen2002ExponentialSmooth>();
  const auto ex = make<LigamentGefen2002Exponential>();
  const double w = 0.1e6, ls = 0.08, area = 55e-6;
  EXPECT_NEAR(sm.switch_factor(0.0), 0.00186396, 5e-9);
  EXPECT_NEAR(sm.switch_factor(w / 2), 0.5, 1e-15);
  EXPECT_NEAR(sm.switch_factor(w), 0.99813604, 5e-9);
  // sigma = w/2 at lambda = c3 + ln(1 + w / (2 c1)) / c2: F = w/2 A 1/2.
  const double lambda_half = 1.0018 + std::log(1.0 + w / (2 * 7.9884e6)) / 8.2061;
  EXPECT_NEAR(sm.force(ls * lambda_half, ls, area), 0.25 * w * area, 1e-9);
  EXPECT_EQ(sm.force(ls * 1.0018, ls, area), 0.0);  // sigma = 0 there
  for (double lambda : {1.05, 1.1, 1.2})  // S = 1 to 1e-60
    EXPECT_NEAR(sm.force(ls * lambda, ls, area), ex.force(ls * lambda, ls, area), 1e-12 * ex.force(ls * lambda, ls, area));
  // lambda = 1: sigma = -0.117 MPa, S = 1/2 (1 + tanh(-10.49)) = 7.6e-10: F = -4.9e-9 N.
  EXPECT_NEAR(sm.force(ls * 1.0, ls, area), -4.87e-9, 0.01e-9);
  auto f_smooth = [&](auto length) { return sm.force(length, ls, area); };
  auto f_clamp = [&](auto length) { return ex.force(length, ls, area); };
  const double below = ls * (1.0018 - 1e-6), above = ls * (1.0018 + 1e-6);
  const double slope_jump = 7.9884e6 * 8.2061 * area / ls;  // 4.5e4 N/m
  EXPECT_NEAR(test::jet_derivative(f_clamp, above) - test::jet_derivative(f_clamp, below), slope_jump, 0.01 * slope_jump);
  EXPECT_LT(std::abs(test::jet_derivative(f_smooth, above) - test::jet_derivative(f_smooth, below)), 1e-3 * slope_jump);
}

}  // namespace
}  // namespace footbench
