// Plantar fascia, linear elastic, as in 3dpredictsim
// FootModel/f_getPlantarFasciaStiffnessModelCasADiFunction.m 'linear' @95f175f9
// (docs/laws.md):
//   dl = l - l_s,  k = E A0 / l_s
//   F  = k dl * 1/2 (tanh(g dl - o) + 1)                                      [N]
// Defaults E = 350 MPa, g = 5000 1/m, o = 1.2 [3dpredictsim]. A0 is the `area` argument [m^2];
// no area change with stretch.
#pragma once

#include "laws/law_common.hpp"

namespace footbench {

struct PlantarFasciaLinear {
  static constexpr const char* kName = "PlantarFasciaLinear";
  static constexpr const char* kSummary = "linear elastic fascia F = E A0/l_s dl (3dpredictsim)";
  static constexpr ParamSpec kParams[] = {
      {"youngs_modulus", 350.0e6, "Pa", 1e11, 0.0},
      {"step_gain", 5000.0, "1/m", 1e7, 0.0, HUGE_VAL, true},
      {"step_offset", 1.2, "1", 10.0},
  };

  double youngs_modulus, step_gain, step_offset;

  explicit PlantarFasciaLinear(const ParamValues& p)
      : youngs_modulus(p[0]), step_gain(p[1]), step_offset(p[2]) {}

  // Tension [N] at length [m], slack length [m], cross-section A0 [m^2].
  template <typename T>
  T force(const T& length, double slack_length, double area) const {
    const T dl = length - T(slack_length);
    return T(youngs_modulus * area / slack_length) * dl *
           ad::smooth_step(T(step_gain) * dl - T(step_offset));
  }
};

}  // namespace footbench
