// Plantar fascia, Natali et al. (2010) hyperelastic fit, as used by D'Hondt et al. (2024).
//   lambda = l / l_s,  A = A0 * lambda^(-2 nu)                        (Poisson ratio nu)
//   sigma  = mu (lambda^2 - 1/lambda) + k/(2 alpha) (exp(alpha (lambda^2 - 1)) - 1) lambda^2   [Pa]
//   F      = sigma * A * 1/2 (tanh(g (l - l_s) - o) + 1)                                     [N]
// Defaults: mu = 14.449 MPa, k = 254.02 MPa, alpha = 10.397, nu = 0.4, g = 4000 1/m, o = 1.1
// [PredSim ModelComponents/plantarFasciaNatali2010.m @a50fb31; Natali et al. 2010].
#pragma once

#include "laws/law_common.hpp"

namespace footbench {

struct PlantarFasciaNatali2010 {
  static constexpr const char* kName = "PlantarFasciaNatali2010";
  static constexpr const char* kSummary = "Natali 2010 hyperelastic plantar fascia (PredSim)";
  static constexpr ParamSpec kParams[] = {
      {"mu", 14.449e6, "Pa", 1e10, 0.0},
      {"k", 254.02e6, "Pa", 1e11, 0.0},
      {"alpha", 10.397, "1", 1e3, 0.0, HUGE_VAL, true},
      {"poisson_ratio", 0.4, "1", 0.5, 0.0, 0.5},
      {"step_gain", 4000.0, "1/m", 1e7, 0.0, HUGE_VAL, true},
      {"step_offset", 1.1, "1", 10.0},
  };

  double mu, k, alpha, poisson_ratio, step_gain, step_offset;

  explicit PlantarFasciaNatali2010(const ParamValues& p)
      : mu(p[0]), k(p[1]), alpha(p[2]), poisson_ratio(p[3]), step_gain(p[4]), step_offset(p[5]) {}

  // Cauchy stress [Pa] at stretch lambda.
  template <typename T>
  T stress(const T& lambda) const {
    using ad::exp;
    const T l2 = lambda * lambda;
    return T(mu) * (l2 - T(1.0) / lambda) +
           T(k / (2.0 * alpha)) * (exp(T(alpha) * (l2 - T(1.0))) - T(1.0)) * l2;
  }

  // Tension [N] at length [m], slack length [m], unstretched cross-section [m^2].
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
