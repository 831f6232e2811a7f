// Ligament, exponential fit of the Gefen (2002) data, as used by the model (PredSim
// ModelComponents/ligamentGefen2002.m @a50fb31; Gefen 2002):
//   lambda = l / l_s
//   sigma  = c1 (exp(c2 (lambda - c3)) - 1)                               [Pa]
//   F      = max(sigma * A, 0)                                            [N]
// A is the cross-section [m^2]; no area change with stretch. Defaults c1 = 7.9884 MPa,
// c2 = 8.2061, c3 = 1.0018 (fitnlm on lambda in [1, 1.15], 3dpredictsim fit script).
// sigma itself is negative below lambda = c3 (-0.117 MPa at lambda = 1); the force is clamped at 0,
// as PredSim does for numeric input (single-coordinate ligaments).
// Jet handling: the clamp is an active-branch max (comparison on the scalar part only), so the
// force is continuous, and its derivative is the active branch's: 0 for F <= 0, c1 c2 A/l_s
// exp(c2 (lambda - c3)) above; at lambda = c3 the slope jumps from 0 to c1 c2 A / l_s. PredSim's
// symbolic variant (smoothIf over 0.1 MPa) is not reproduced.
#pragma once

#include "laws/gefen2002_exponential_fit.hpp"
#include "laws/law_common.hpp"

namespace footbench {

struct LigamentGefen2002Exponential {
  static constexpr const char* kName = "LigamentGefen2002Exponential";
  static constexpr const char* kSummary =
      "Gefen 2002 exponential ligament fit, force clamped >= 0 (PredSim)";
  static constexpr ParamSpec kParams[] = {
      {"c1", 7.9884e6, "Pa", 1e10, 0.0},
      {"c2", 8.2061, "1", 1e3, 0.0, HUGE_VAL, true},
      {"c3", 1.0018, "1", 1e3, 0.0, HUGE_VAL, true},
  };

  double c1, c2, c3;

  explicit LigamentGefen2002Exponential(const ParamValues& p) : c1(p[0]), c2(p[1]), c3(p[2]) {}

  // Unclamped stress [Pa] at stretch lambda (negative below c3).
  template <typename T>
  T stress(const T& lambda) const {
    return gefen2002_exponential_stress(lambda, c1, c2, c3);
  }

  // Tension [N], clamped at >= 0, at length [m], slack length [m], cross-section [m^2].
  template <typename T>
  T force(const T& length, double slack_length, double area) const {
    return ad::max0(stress(length / T(slack_length)) * T(area));
  }
};

}  // namespace footbench
