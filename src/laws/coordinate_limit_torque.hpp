// Coordinate limit torque ("nonlinear stiffness representing the net effect of ligaments"),
// as in 3dpredictsim CreateCasadiFunctions.m @0dadf1f3 and PredSim createCasadi_PassiveMoments.m:
//   tau(q) = K1 exp(K2 (q - theta2)) + K3 exp(K4 (q - theta1))        [N m], q [rad]
// Note theta2 goes with K1/K2 and theta1 with K3/K4 (deliberate in the source; Falisse et al. 2019,
// coordinate limit torques).
// Defaults are the ankle values of Falisse et al. 2019, coordinate limit torques (K = [-2.03,
// 38.11, 0.18, -12.12], theta = [-0.74, 0.52]).
#pragma once

#include "laws/law_common.hpp"

namespace footbench {

struct CoordinateLimitTorque {
  static constexpr const char* kName = "CoordinateLimitTorque";
  static constexpr const char* kSummary = "two-exponential coordinate limit torque (3dpredictsim)";
  static constexpr ParamSpec kParams[] = {
      {"K1", -2.03, "N m", 1e4},  {"K2", 38.11, "1/rad", 1e3},  {"K3", 0.18, "N m", 1e4},
      {"K4", -12.12, "1/rad", 1e3}, {"theta1", -0.74, "rad", kTwoTurns}, {"theta2", 0.52, "rad", kTwoTurns},
  };

  double K1, K2, K3, K4, theta1, theta2;

  explicit CoordinateLimitTorque(const ParamValues& p)
      : K1(p[0]), K2(p[1]), K3(p[2]), K4(p[3]), theta1(p[4]), theta2(p[5]) {}

  template <typename T>
  T moment(const T& q) const {
    using ad::exp;
    return T(K1) * exp(T(K2) * (q - T(theta2))) + T(K3) * exp(T(K4) * (q - T(theta1)));
  }
};

// Linear rotational spring tau = -k (q - q0) [N m] (PredSim stiffness_coefficient; MTP k = 1).
struct LinearRotationalSpring {
  static constexpr const char* kName = "LinearRotationalSpring";
  static constexpr const char* kSummary = "linear rotational spring tau = -k (q - q0)";
  static constexpr ParamSpec kParams[] = {
      {"stiffness", 1.0, "N m/rad", 1e5, 0.0},
      {"rest_angle", 0.0, "rad", kTwoTurns},
  };

  double stiffness, rest_angle;

  explicit LinearRotationalSpring(const ParamValues& p) : stiffness(p[0]), rest_angle(p[1]) {}

  template <typename T>
  T moment(const T& q) const {
    return -T(stiffness) * (q - T(rest_angle));
  }
};

}  // namespace footbench
