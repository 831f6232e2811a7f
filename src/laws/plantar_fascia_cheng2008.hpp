// Plantar fascia, second-order (5-parameter) Mooney-Rivlin law of Cheng et al. (2008), Foot Ankle
// Int 29:845, as in 3dpredictsim FootModel/f_getPlantarFasciaStiffnessModelCasADiFunction.m
// 'Cheng2008' @95f175f9 (Cheng et al. 2008). Incompressible uniaxial tension:
//   lambda = l / l_s,  I1 = lambda^2 + 2/lambda,  I2 = 2 lambda + lambda^-2
//   W  = c10 (I1-3) + c01 (I2-3) + c11 (I1-3)(I2-3) + c20 (I1-3)^2 + c02 (I2-3)^2          [Pa]
//   engineering stress  s = dW/dlambda (= l_s dW/dl)                                         [Pa]
//     = c10 I1' + c01 I2' + c11 (I1' (I2-3) + (I1-3) I2') + 2 c20 (I1-3) I1' + 2 c02 (I2-3) I2',
//       I1' = 2 lambda - 2/lambda^2,  I2' = 2 - 2/lambda^3      (analytic, no autodiff inside)
//   F  = s A0 * 1/2 (tanh(g (l - l_s) - o) + 1)                                              [N]
// Defaults (MPa in the source, Pa here): c10 = -222.1, c01 = 290.97, c20 = -1.1257, c11 = 4.7267,
// c02 = 79.602 MPa; g = 5000 1/m, o = 1. A0 is the `area` argument [m^2] (engineering stress,
// so no area change). Small-strain modulus 6 (c10 + c01) = 413 MPa.
#pragma once

#include "laws/law_common.hpp"

namespace footbench {

struct PlantarFasciaCheng2008 {
  static constexpr const char* kName = "PlantarFasciaCheng2008";
  static constexpr const char* kSummary = "Cheng 2008 Mooney-Rivlin fascia, engineering stress (3dpredictsim)";
  static constexpr ParamSpec kParams[] = {
      {"c10", -222.1e6, "Pa", 1e11},   {"c01", 290.97e6, "Pa", 1e11}, {"c20", -1.1257e6, "Pa", 1e11},
      {"c11", 4.7267e6, "Pa", 1e11},   {"c02", 79.602e6, "Pa", 1e11},
      {"step_gain", 5000.0, "1/m", 1e7, 0.0, HUGE_VAL, true},
      {"step_offset", 1.0, "1", 10.0},
  };

  double c10, c01, c20, c11, c02, step_gain, step_offset;

  explicit PlantarFasciaCheng2008(const ParamValues& p)
      : c10(p[0]), c01(p[1]), c20(p[2]), c11(p[3]), c02(p[4]), step_gain(p[5]), step_offset(p[6]) {}

  // Strain energy density W [Pa] at stretch lambda (> 0).
  template <typename T>
  T energy(const T& lambda) const {
    const T j1 = lambda * lambda + T(2.0) / lambda - T(3.0);
    const T j2 = T(2.0) * lambda + T(1.0) / (lambda * lambda) - T(3.0);
    return T(c10) * j1 + T(c01) * j2 + T(c11) * j1 * j2 + T(c20) * j1 * j1 + T(c02) * j2 * j2;
  }

  // Engineering stress dW/dlambda [Pa] at stretch lambda (> 0).
  template <typename T>
  T stress(const T& lambda) const {
    const T inv = T(1.0) / lambda;
    const T j1 = lambda * lambda + T(2.0) * inv - T(3.0);
    const T j2 = T(2.0) * lambda + inv * inv - T(3.0);
    const T dj1 = T(2.0) * lambda - T(2.0) * inv * inv;
    const T dj2 = T(2.0) - T(2.0) * inv * inv * inv;
    return T(c10) * dj1 + T(c01) * dj2 + T(c11) * (dj1 * j2 + j1 * dj2) +
           T(2.0 * c20) * j1 * dj1 + T(2.0 * c02) * j2 * dj2;
  }

  // Tension [N] at length [m], slack length [m], cross-section A0 [m^2].
  template <typename T>
  T force(const T& length, double slack_length, double area) const {
    return stress(length / T(slack_length)) * T(area) *
           ad::smooth_step(T(step_gain) * (length - T(slack_length)) - T(step_offset));
  }
};

}  // namespace footbench
