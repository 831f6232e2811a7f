// Coordinate passive moments (laws/coordinate_limit_torque.hpp) against Falisse et al. 2019,
// coordinate limit torques.
#include "laws/coordinate_limit_torque.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "laws/registry.hpp"
#include "law_test_util.hpp"

namespace footbench {
namespace {

using test::expect_derivative_matches_fd;

// Falisse et al. 2019, coordinate limit torques coefficient rows (K1, K2, K3, K4, theta1, theta2).
const std::map<std::string, std::map<std::string, double>> kJoints = {
    {"ankle", {{"K1", -2.03}, {"K2", 38.11}, {"K3", 0.18}, {"K4", -12.12}, {"theta1", -0.74}, {"theta2", 0.52}}},
    {"subtalar", {{"K1", -60.21}, {"K2", 16.32}, {"K3", 60.21}, {"K4", -16.32}, {"theta1", -0.65}, {"theta2", 0.65}}},
    {"mtj", {{"K1", -50}, {"K2", 15}, {"K3", 60}, {"K4", -30}, {"theta1", -0.4}, {"theta2", 0.5}}},
    {"mtp", {{"K1", -0.9}, {"K2", 14.87}, {"K3", 0.18}, {"K4", -70.08}, {"theta1", 0}, {"theta2", 1.13446401379631}}},
};

CoordinateMomentLaw limit_torque(const std::string& joint) {
  return make_coordinate_moment_law("CoordinateLimitTorque", kJoints.at(joint), "t",
                                    "coordinate_moments[" + joint + "]");
}

double deg(double d) { return d * std::numbers::pi / 180.0; }

// Falisse et al. 2019, coordinate limit torques reference table; tolerance half a unit of each
// printed last digit (e.g. "4.597e5" -> 50 N m, "2.3e-5" -> 5e-7 N m, "0" -> 0.5 N m for the
// exactly cancelling subtalar at 0).
TEST(CoordinateLimitTorque, MomentsMatchSpecTableAnkleSubtalarMtjMtp) {
  struct Row {
    double q_deg;
    const char* m[4];  // ankle, subtalar, mtj, mtp
  };
  const Row rows[] = {
      {-40, {"0.1084", "132.1", "4.597e5", "3.2e20"}},
      {-30, {"0.01307", "7.652", "2446", "1.6e15"}},
      {-20, {"0.001576", "0.4433", "13.02", "7.6e9"}},
      {-10, {"0.00019", "0.0256", "0.06726", "3.692e4"}},
      {0, {"2.3e-5", "0", "-0.02729", "0.18"}},
      {10, {"-1.1e-6", "-0.0256", "-0.3791", "3.1e-7"}},
      {20, {"-0.003008", "-0.4433", "-5.197", "-7.6e-6"}},
      {30, {"-2.328", "-7.652", "-71.24", "-1.0e-4"}},
      {40, {"-1802", "-132.1", "-976.5", "-1.37e-3"}},
  };
  const char* joints[4] = {"ankle", "subtalar", "mtj", "mtp"};
  for (int j = 0; j < 4; ++j) {
    const CoordinateMomentLaw l = limit_torque(joints[j]);
    for (const Row& r : rows)
      EXPECT_MATCHES_PRINTED(coordinate_moment(l, deg(r.q_deg)), r.m[j],
                             std::string(joints[j]) + " at " + std::to_string(r.q_deg) + " deg");
  }
}

// The subtalar coefficients are antisymmetric: tau(-q) = -tau(q) exactly, tau(0) = 0.
TEST(CoordinateLimitTorque, SubtalarMomentIsOddInAngle) {
  const CoordinateMomentLaw l = limit_torque("subtalar");
  for (double q : {0.1, 0.3, 0.6}) EXPECT_NEAR(coordinate_moment(l, -q), -coordinate_moment(l, q), 1e-12 * std::abs(coordinate_moment(l, q)));
  EXPECT_EQ(coordinate_moment(l, 0.0), 0.0);
}

// Default parameters are the ankle row.
TEST(CoordinateLimitTorque, DefaultsAreTheAnkleCoefficients) {
  const CoordinateMomentLaw d = make_coordinate_moment_law("CoordinateLimitTorque", {}, "t", "k");
  EXPECT_EQ(coordinate_moment(d, 0.3), coordinate_moment(limit_torque("ankle"), 0.3));
}

// PredSim MTP spring tau = -k (q - q0), k = 1 N m/rad.
TEST(LinearRotationalSpring, MomentIsMinusStiffnessTimesDeflection) {
  const CoordinateMomentLaw s = make_coordinate_moment_law(
      "LinearRotationalSpring", {{"stiffness", 2.5}, {"rest_angle", 0.1}}, "t", "k");
  EXPECT_DOUBLE_EQ(coordinate_moment(s, 0.5), -2.5 * 0.4);
  EXPECT_DOUBLE_EQ(coordinate_moment(s, 0.1), 0.0);
  const CoordinateMomentLaw d = make_coordinate_moment_law("LinearRotationalSpring", {}, "t", "k");
  EXPECT_DOUBLE_EQ(coordinate_moment(d, -0.2), 0.2);
}

// PredSim damping tau = -d qdot, d = 0.1 N m s/rad by default; independent of q, 0 in statics.
TEST(LinearRotationalDamper, MomentIsMinusDampingTimesSpeed) {
  const CoordinateMomentLaw d =
      make_coordinate_moment_law("LinearRotationalDamper", {{"damping", 2.0}}, "t", "k");
  EXPECT_DOUBLE_EQ(coordinate_moment(d, 0.3, 1.5), -3.0);
  EXPECT_DOUBLE_EQ(coordinate_moment(d, -0.7, 1.5), -3.0);
  EXPECT_DOUBLE_EQ(coordinate_moment(d, 0.3, -0.25), 0.5);
  EXPECT_EQ(coordinate_moment(d, 0.3), 0.0);  // statics: qdot = 0
  const CoordinateMomentLaw p = make_coordinate_moment_law("LinearRotationalDamper", {}, "t", "k");
  EXPECT_DOUBLE_EQ(coordinate_moment(p, 0.0, 1.0), -0.1);
  try {
    make_coordinate_moment_law("LinearRotationalDamper", {{"damping", -1.0}}, "m.toml", "k");
    ADD_FAILURE() << "a negative damping was accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "m.toml: k.parameters.damping = -1: must be >= 0");
  }
}

// d tau/dq by Jet vs central differences over [-40, 40] deg, step 1e-7 rad. Each term is an
// exponential with rate |K| <= 70 1/rad (mtp K4): truncation (K h)^2/6 <= 1e-11 relative;
// round-off 1e-16 |tau| / h is <= 1e-9 |tau| per rad, i.e. <= 1e-7 relative since every term
// has |tau'| >= 12 |tau_term| (except where terms cancel, e.g. tiny mid-range moments, covered
// by atol 1e-12 N m/rad). rtol 1e-6.
TEST(CoordinateLimitTorque, JetDerivativesMatchFiniteDifferences) {
  for (const auto& [joint, params] : kJoints) {
    const CoordinateMomentLaw l = limit_torque(joint);
    auto f = [&](auto q) { return coordinate_moment(l, q); };
    for (double qd = -40; qd <= 40; qd += 10)
      expect_derivative_matches_fd(f, deg(qd), 1e-7, 1e-6, 1e-12, joint + " " + std::to_string(qd));
  }
  const CoordinateMomentLaw s = make_coordinate_moment_law("LinearRotationalSpring", {}, "t", "k");
  expect_derivative_matches_fd([&](auto q) { return coordinate_moment(s, q); }, 0.3, 1e-6, 1e-9, 0.0,
                               "spring");
}

}  // namespace
}  // namespace footbench
