// Plantar fascia, Gefen (2002) fascia stress polynomial ("compliant" fascia of D'Hondt et al.
// 2024), as in PredSim ModelComponents/plantarFasciaGefen2002.m @a50fb31 = 3dpredictsim
// FootModel/f_getPlantarFasciaStiffnessModelCasADiFunction.m 'Gefen2002' @95f175f9
// (Gefen 2002):
//   lambda = l / l_s,  A = A0 * lambda^(-2 nu)                                (Poisson ratio nu)
//   sigma  = a1 lambda^5 + a2 lambda^4 + a3 lambda^3 + a4 lambda^2 + a5 lambda + a6 - s0    [Pa]
//   F      = sigma * A * 1/2 (tanh(g (l - l_s) - o) + 1)                                    [N]
// Defaults (MPa in the source, Pa here): a1 = -488737.9, a2 = 2648898.5, a3 = -5736967.6,
// a4 = 6206986.7, a5 = -3354935.1, a6 = 724755.5 MPa; s0 = 0.100 MPa (the source's correction
// that makes sigma(1) ~ 0); nu = 0.4; g = 3000 1/m; o = 1. A0 is the `area` argument [m^2].
// Numerics: coefficients ~6e12 Pa with alternating signs. They are re-expanded about lambda = 1
// at construction (ad::shift_to_one) and evaluated by Horner's rule in lambda - 1: the
// cancellation (~1e-3 Pa) sits in the constant term once, the curve is smooth near slack, and
// F(l_s) ~ 1e-8 N for 70 mm^2.
// Like the source, the polynomial is used raw at every stretch (no clamp below slack: the tanh
// step makes it negligible there).
#pragma once

#include "laws/law_common.hpp"

namespace footbench {

struct PlantarFasciaGefen2002 {
  static constexpr const char* kName = "PlantarFasciaGefen2002";
  static constexpr const char* kSummary = "Gefen 2002 fascia stress polynomial (PredSim, 3dpredictsim)";
  static constexpr ParamSpec kParams[] = {
      {"a1", -488737.9e6, "Pa", 1e14},
      {"a2", 2648898.5e6, "Pa", 1e14},
      {"a3", -5736967.6e6, "Pa", 1e14},
      {"a4", 6206986.7e6, "Pa", 1e14},
      {"a5", -3354935.1e6, "Pa", 1e14},
      {"a6", 724755.5e6, "Pa", 1e14},
      {"stress_offset", 0.1e6, "Pa", 1e9},
      {"poisson_ratio", 0.4, "1", 0.5, 0.0, 0.5},
      {"step_gain", 3000.0, "1/m", 1e7, 0.0, HUGE_VAL, true},
      {"step_offset", 1.0, "1", 10.0},
  };

  double a[6];        // a1..a6, coefficients of lambda^5..lambda^0 [Pa]
  double shifted[6];  // the same polynomial in (lambda - 1), highest power first [Pa]
  double stress_offset, poisson_ratio, step_gain, step_offset;

  explicit PlantarFasciaGefen2002(const ParamValues& p)
      : a{p[0], p[1], p[2], p[3], p[4], p[5]}, stress_offset(p[6]), poisson_ratio(p[7]),
        step_gain(p[8]), step_offset(p[9]) {
    ad::shift_to_one(a, shifted);
  }

  // Cauchy stress [Pa] at stretch lambda.
  template <typename T>
  T stress(const T& lambda) const {
    return ad::horner(shifted, lambda - T(1.0)) - T(stress_offset);
  }

  // Tension [N] at length [m], slack length [m], unstretched cross-section A0 [m^2].
  template <typename T>
  T force(const T& length, double slack_length, double area) const {
    using std::pow;
    const T lambda = length / T(slack_length);
    const T current_area = T(area) * pow(lambda, -2.0 * poisson_ratio);
    return stress(lambda) * current_area *
           ad::smooth_step(T(step_gain) * (length - T(slack_length)) - T(step_offset));
  }
};

}  // namespace footbench
