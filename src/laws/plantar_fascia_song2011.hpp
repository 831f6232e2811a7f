// Plantar fascia, quadratic force-elongation law after Song et al. (2011), as in 3dpredictsim
// FootModel/f_getPlantarFasciaStiffnessModelCasADiFunction.m 'Song2011' @95f175f9
// (Song et al. 2011):
//   dl = l - l_s
//   F  = k dl^2 * 1/2 (tanh(g dl - o) + 1)                                    [N]
// Defaults k = 5e6 N/m^2, g = 1e4 1/m, o = 1 [3dpredictsim].
// IGNORES the `area` argument: the law gives a force directly (scale k to model another fascia).
// Below slack dl^2 > 0 but the step is < 2e-9 for dl < -1 mm, so the force is negligible there.
#pragma once

#include "laws/law_common.hpp"

namespace footbench {

struct PlantarFasciaSong2011 {
  static constexpr const char* kName = "PlantarFasciaSong2011";
  static constexpr const char* kSummary = "Song 2011 quadratic fascia force (3dpredictsim); ignores area";
  static constexpr ParamSpec kParams[] = {
      {"stiffness", 5.0e6, "N/m^2", 1e10, 0.0},
      {"step_gain", 1.0e4, "1/m", 1e7, 0.0, HUGE_VAL, true},
      {"step_offset", 1.0, "1", 10.0},
  };

  double stiffness, step_gain, step_offset;

  explicit PlantarFasciaSong2011(const ParamValues& p)
      : stiffness(p[0]), step_gain(p[1]), step_offset(p[2]) {}

  // Tension [N] at length [m] and slack length [m]; `area` is not used.
  template <typename T>
  T force(const T& length, double slack_length, double /*area*/) const {
    const T dl = length - T(slack_length);
    return T(stiffness) * dl * dl * ad::smooth_step(T(step_gain) * dl - T(step_offset));
  }
};

}  // namespace footbench
