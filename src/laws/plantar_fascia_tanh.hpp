// Plantar fascia, linear with a tanh toe-in region, as in 3dpredictsim
// FootModel/f_getPlantarFasciaStiffnessModelCasADiFunction.m 'tanh' @95f175f9
// (docs/laws.md):
//   dl = l - l_s,  k = E A0 / l_s,  dl0 = f0 l_s
//   F  = k (dl - dl0 tanh(dl / dl0)) * 1/2 (tanh(g dl - o) + 1)               [N]
// Defaults E = 350 MPa (the source's default E, shared with 'linear'), f0 = 0.01 (dl0 = l_s/100),
// g = 1e4 1/m, o = 0 [3dpredictsim]. A0 is the `area` argument [m^2]; no area change.
// Far above dl0 the force approaches k (dl - dl0); near slack it grows as k dl^3 / (3 dl0^2).
#pragma once

#include "laws/law_common.hpp"

namespace footbench {

struct PlantarFasciaTanh {
  static constexpr const char* kName = "PlantarFasciaTanh";
  static constexpr const char* kSummary = "linear fascia with tanh toe-in (3dpredictsim)";
  static constexpr ParamSpec kParams[] = {
      {"youngs_modulus", 350.0e6, "Pa", 1e11, 0.0},
      {"toe_in_fraction", 0.01, "1", 1.0, 0.0, HUGE_VAL, true},
      {"step_gain", 1.0e4, "1/m", 1e7, 0.0, HUGE_VAL, true},
      {"step_offset", 0.0, "1", 10.0},
  };

  double youngs_modulus, toe_in_fraction, step_gain, step_offset;

  explicit PlantarFasciaTanh(const ParamValues& p)
      : youngs_modulus(p[0]), toe_in_fraction(p[1]), step_gain(p[2]), step_offset(p[3]) {}

  // Tension [N] at length [m], slack length [m], cross-section A0 [m^2].
  template <typename T>
  T force(const T& length, double slack_length, double area) const {
    using ad::tanh;
    const T dl = length - T(slack_length);
    const double dl0 = toe_in_fraction * slack_length;
    return T(youngs_modulus * area / slack_length) * (dl - T(dl0) * tanh(dl / T(dl0))) *
           ad::smooth_step(T(step_gain) * dl - T(step_offset));
  }
};

}  // namespace footbench
