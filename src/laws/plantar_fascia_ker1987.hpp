// Plantar fascia force polynomial from Ker et al. (1987) data, as in 3dpredictsim
// FootModel/f_getPlantarFasciaStiffnessModelCasADiFunction.m 'Ker1987' @95f175f9
// (Ker et al. 1987; the source cites ligament_torques_Ker87.m):
//   lambda = l / l_s
//   F = (k0 + k1 lambda + k2 lambda^2 + ... + k6 lambda^6) * 1/2 (tanh(g (l - l_s) - o) + 1)  [N]
// Defaults k0..k6 = 1190429209.9, -6723339025.14, 15825461895.6, -19872782816.5, 14042641491.4,
// -5294662348.84, 832251593.622 N; g = 1e4 1/m, o = 1 [3dpredictsim].
// IGNORES the `area` argument: the polynomial gives a force directly.
// Numerics: terms up to 2e10 N cancel to ~10 N. The coefficients are re-expanded about lambda = 1
// at construction (ad::shift_to_one) and evaluated by Horner's rule in lambda - 1, so the
// cancellation (~1e-5 N) sits in the constant term once.
// With the printed coefficients the polynomial is 0.042 N at lambda = 1 (times the step, 0.005 N).
#pragma once

#include "laws/law_common.hpp"

namespace footbench {

struct PlantarFasciaKer1987 {
  static constexpr const char* kName = "PlantarFasciaKer1987";
  static constexpr const char* kSummary = "Ker 1987 fascia force polynomial in lambda (3dpredictsim); ignores area";
  static constexpr ParamSpec kParams[] = {
      {"k0", 1190429209.9, "N", 1e12},   {"k1", -6723339025.14, "N", 1e12}, {"k2", 15825461895.6, "N", 1e12},
      {"k3", -19872782816.5, "N", 1e12}, {"k4", 14042641491.4, "N", 1e12},  {"k5", -5294662348.84, "N", 1e12},
      {"k6", 832251593.622, "N", 1e12},
      {"step_gain", 1.0e4, "1/m", 1e7, 0.0, HUGE_VAL, true},
      {"step_offset", 1.0, "1", 10.0},
  };

  double c[7];        // highest power first: k6 ... k0 [N]
  double shifted[7];  // the same polynomial in (lambda - 1), highest power first [N]
  double step_gain, step_offset;

  explicit PlantarFasciaKer1987(const ParamValues& p)
      : c{p[6], p[5], p[4], p[3], p[2], p[1], p[0]}, step_gain(p[7]), step_offset(p[8]) {
    ad::shift_to_one(c, shifted);
  }

  // The polynomial force [N] at stretch lambda, before the step.
  template <typename T>
  T polynomial(const T& lambda) const {
    return ad::horner(shifted, lambda - T(1.0));
  }

  // Tension [N] at length [m] and slack length [m]; `area` is not used.
  template <typename T>
  T force(const T& length, double slack_length, double /*area*/) const {
    return polynomial(length / T(slack_length)) *
           ad::smooth_step(T(step_gain) * (length - T(slack_length)) - T(step_offset));
  }
};

}  // namespace footbench
