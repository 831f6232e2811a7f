// Activation dynamics (laws/activation_degroote2016.hpp) against hand values and Raasch's ODE
// (De Groote et al. 2016, activation dynamics; docs/decisions.md).
#include "laws/activation_degroote2016.hpp"

#include <gtest/gtest.h>

#include <random>

#include "law_test_util.hpp"

namespace footbench {
namespace {

using namespace activation;

constexpr double kAct = kActivationTime, kDeact = kDeactivationTime;  // 0.015 s, 0.060 s

// Bounds: 1/0.060 = 16.667 1/s, 1/0.015 = 66.667 1/s (De Groote et al. 2016, activation dynamics:
// [-16.667, 66.667]).
TEST(ActivationDeGroote2016, RateBoundsMatchSpec) {
  EXPECT_NEAR(min_activation_rate(kDeact), -16.666666666666668, 1e-12);
  EXPECT_NEAR(max_activation_rate(kAct), 66.66666666666667, 1e-12);
  EXPECT_NEAR(activation_constraint_bound(kAct), 66.66666666666667, 1e-12);
}

// a = 0.5: the deactivation constraint v_A + 0.5/0.06 = v_A + 8.3333 is 0 at v_A = -8.3333 (the
// rate at zero excitation) and 1.6667 at v_A = -6.6667; the activation constraint
// v_A + 0.5/0.015 = v_A + 33.333 reaches its bound 66.667 at v_A = 33.333 (= (1 - a)/tau_act).
TEST(ActivationDeGroote2016, InequalitiesMatchHandValues) {
  EXPECT_NEAR(deactivation_constraint(kDeact, -0.5 / 0.06, 0.5), 0.0, 1e-14);
  EXPECT_NEAR(deactivation_constraint(kDeact, -20.0 / 3.0, 0.5), 5.0 / 3.0, 1e-13);
  EXPECT_NEAR(activation_constraint(kAct, 0.5 / 0.015, 0.5), activation_constraint_bound(kAct), 1e-12);
  EXPECT_NEAR(activation_constraint(kAct, 10.0, 0.5), 10.0 + 33.333333333333336, 1e-12);
  // a = 0.05 (the lower activation bound) and v_A = 0: both satisfied.
  EXPECT_GE(deactivation_constraint(kDeact, 0.0, 0.05), 0.0);
  EXPECT_LE(activation_constraint(kAct, 0.0, 0.05), activation_constraint_bound(kAct));
}

// Raasch with c1 = 1/0.015 - 1/0.06 = 50, c2 = 1/0.06 = 16.6667:
//   a = 0.5, v_A = 10: b = c2 + c1 a = 41.6667, b^2 + 4 c1 v_A = 1736.111 + 2000 = 3736.111,
//     sqrt = 61.123736, e = (25 - 16.666667 + 61.123736) / 100 = 0.69457069
//   a = 0.2, v_A = 30: b = 26.6667, b^2 + 6000 = 6711.111, sqrt = 81.921372,
//     e = (10 - 16.666667 + 81.921372) / 100 = 0.75254705
//   v_A <= 0 (PS's linear branch): a = 0.5, v_A = -5: e = 0.06 (-5) + 0.5 = 0.2; v_A = 0: e = a.
TEST(ActivationDeGroote2016, ExcitationMatchesHandValues) {
  EXPECT_NEAR(raasch_excitation(kAct, kDeact, 10.0, 0.5), 0.69457069, 5e-9);
  EXPECT_NEAR(raasch_excitation(kAct, kDeact, 30.0, 0.2), 0.75254705, 5e-9);
  EXPECT_NEAR(raasch_excitation(kAct, kDeact, -5.0, 0.5), 0.2, 1e-15);
  EXPECT_EQ(raasch_excitation(kAct, kDeact, 0.0, 0.37), 0.37);
  // The bounds of v_A map to e = 0 (zero excitation) and e = 1 (full excitation).
  EXPECT_NEAR(raasch_excitation(kAct, kDeact, -0.3 / 0.06, 0.3), 0.0, 1e-15);
  EXPECT_NEAR(raasch_excitation(kAct, kDeact, 0.7 / 0.015, 0.3), 1.0, 1e-14);
}

// For v_A > 0 the excitation reproduces v_A through Raasch's ODE, at random (a, v_A) with
// a in [0.05, 1) and v_A in (0, (1 - a)/tau_act] (fixed seed); to 1e-12 relative. The excitation
// stays in [a, 1]. For v_A < 0 the linear branch is not Raasch's inverse: the ODE then gives
// (e - a)(c1 e + c2) = tau_deact v_A (c1 e + c2), which is v_A only where c1 e + c2 = 1/tau_deact,
// i.e. e = 0 (checked at the deactivation bound).
TEST(ActivationDeGroote2016, ExcitationReproducesActivationRateThroughRaaschOde) {
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    const double a = 0.05 + 0.95 * unit(rng);
    const double v_a = (1.0 - a) / kAct * (1e-6 + (1.0 - 1e-6) * unit(rng));
    const double e = raasch_excitation(kAct, kDeact, v_a, a);
    EXPECT_NEAR(raasch_activation_rate(kAct, kDeact, e, a), v_a, 1e-12 * std::abs(v_a)) << a << " " << v_a;
    EXPECT_GE(e, a);
    EXPECT_LE(e, 1.0 + 1e-14);
  }
  const double a = 0.4, v_a = -a / kDeact;
  EXPECT_NEAR(raasch_activation_rate(kAct, kDeact, raasch_excitation(kAct, kDeact, v_a, a), a), v_a, 1e-12);
}

// The excitation's slope in v_A is tau_deact = 0.06 s below 0 and 1/(c2 + c1 a) above: for
// a = 0.5, 1/41.6667 = 0.024 s at v_A -> 0+. Jet derivatives vs central differences on both
// branches (step 1e-6 1/s; e is smooth on the 1 1/s scale): rtol 1e-7.
TEST(ActivationDeGroote2016, ExcitationJetDerivativesMatchFiniteDifferences) {
  for (double v : {-10.0, -1e-3, 1e-3, 10.0, 40.0}) {
    auto by_rate = [](auto x) { return raasch_excitation(kAct, kDeact, x, decltype(x)(0.5)); };
    test::expect_derivative_matches_fd(by_rate, v, 1e-6, 1e-7, 1e-12, "de/dv_A");
    auto by_act = [v](auto x) { return raasch_excitation(kAct, kDeact, decltype(x)(v), x); };
    test::expect_derivative_matches_fd(by_act, 0.5, 1e-6, 1e-7, 1e-12, "de/da");
  }
  auto by_rate = [](auto x) { return raasch_excitation(kAct, kDeact, x, decltype(x)(0.5)); };
  EXPECT_NEAR(test::jet_derivative(by_rate, -1e-12), 0.06, 1e-12);
  EXPECT_NEAR(test::jet_derivative(by_rate, 1e-12), 1.0 / (1.0 / 0.06 + 25.0), 1e-10);
}

// Equal time constants (c1 = 0): the linear model e = a + tau v_A on both sides.
TEST(ActivationDeGroote2016, EqualTimeConstantsGiveLinearExcitation) {
  EXPECT_NEAR(raasch_excitation(0.04, 0.04, 5.0, 0.3), 0.5, 1e-15);
  EXPECT_NEAR(raasch_excitation(0.04, 0.04, -5.0, 0.3), 0.1, 1e-15);
  EXPECT_NEAR(raasch_activation_rate(0.04, 0.04, 0.5, 0.3), 5.0, 1e-13);
}

}  // namespace
}  // namespace footbench
