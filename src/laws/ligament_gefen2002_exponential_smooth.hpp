// Ligament, exponential fit of the Gefen (2002) data with PredSim's smooth switch at slack, the
// form PredSim evaluates for symbolic (CasADi) input (Gefen 2002; PS
// ModelComponents/ligamentGefen2002.m and VariousFunctions/smoothIf.m @a50fb31):
//   lambda = l / l_s
//   sigma  = c1 (exp(c2 (lambda - c3)) - 1)                               [Pa]
//   F      = sigma A S(sigma),  S(sigma) = 1/2 (tanh(pi (2 sigma / w - 1)) + 1)   [N]
// S is smoothIf(sigma; t1 = w, t0 = 0): 0.00186 at sigma = 0, 1/2 at w/2, 0.99814 at w. Defaults
// c1..c3 as LigamentGefen2002Exponential, w = 0.1 MPa. Unlike that law's clamp max(sigma A, 0),
// whose slope jumps from 0 to c1 c2 A / l_s at lambda = c3, F is smooth (C-infinity): what a
// gradient-based optimal control solver needs (docs/laws.md). Below c3 F is a tiny negative pull,
// sigma A S with S < 0.002 (at lambda = 1, sigma = -0.117 MPa: S = 8e-10).
#pragma once

#include <numbers>

#include "laws/gefen2002_exponential_fit.hpp"
#include "laws/law_common.hpp"

namespace footbench {

struct LigamentGefen2002ExponentialSmooth {
  static constexpr const char* kName = "LigamentGefen2002ExponentialSmooth";
  static constexpr const char* kSummary =
      "Gefen 2002 exponential ligament fit, smooth switch at slack (PredSim, symbolic input)";
  static constexpr ParamSpec kParams[] = {
      {"c1", 7.9884e6, "Pa", 1e10, 0.0},
      {"c2", 8.2061, "1", 1e3, 0.0, HUGE_VAL, true},
      {"c3", 1.0018, "1", 1e3, 0.0, HUGE_VAL, true},
      {"switch_width", 0.1e6, "Pa", 1e10, 0.0, HUGE_VAL, true},
  };

  double c1, c2, c3, switch_width;

  explicit LigamentGefen2002ExponentialSmooth(const ParamValues& p)
      : c1(p[0]), c2(p[1]), c3(p[2]), switch_width(p[3]) {}

  // Stress [Pa] at stretch lambda (negative below c3).
  template <typename T>
  T stress(const T& lambda) const {
    return gefen2002_exponential_stress(lambda, c1, c2, c3);
  }

  // The switch S(sigma) in [0, 1].
  template <typename T>
  T switch_factor(const T& sigma) const {
    return ad::smooth_step(T(std::numbers::pi) * (T(2.0) * sigma / T(switch_width) - T(1.0)));
  }

  // Tension [N] at length [m], slack length [m], cross-section [m^2].
  template <typename T>
  T force(const T& length, double slack_length, double area) const {
    const T sigma = stress(length / T(slack_length));
    return sigma * T(area) * switch_factor(sigma);
  }
};

}  // namespace footbench
