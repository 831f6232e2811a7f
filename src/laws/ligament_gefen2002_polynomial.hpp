// Ligament, Gefen (2002) raw stress-stretch polynomial (the data curve the exponential fit replaced),
// as in 3dpredictsim FootModel/fitPlantarLigamentMoment.m, local function getLigamentGefen2002
// (Gefen 2002):
//   lambda = l / l_s
//   sigma  = b1 lambda^5 + b2 lambda^4 + b3 lambda^3 + b4 lambda^2 + b5 lambda + b6   [Pa], lambda >= 1
//   sigma  = 0                                                                        lambda <  1
//   F      = sigma * A      [N], A the cross-section [m^2]; no area change with stretch.
// Defaults (MPa in the source, Pa here): b1 = -412640.5, b2 = 2235967.7, b3 = -4841544.8,
// b4 = 5236972.7, b5 = -2829945.7, b6 = 611190.6 MPa. sigma(1) = 0 to the printed digits.
// The raw polynomial peaks at lambda ~ 1.208 (28.3 MPa) and turns NEGATIVE above lambda ~ 1.262;
// it is kept raw on purpose (a reference curve, not a model to solve with).
// Numerics: coefficients ~5e12 Pa with alternating signs. They are re-expanded about lambda = 1
// at construction (ad::shift_to_one) and evaluated by Horner's rule in lambda - 1, so the
// cancellation (~1e-3 Pa) sits in the constant term once and the curve is smooth near slack. Piecewise at lambda = 1: the value is continuous (0),
// the slope jumps from 0 to sigma'(1) = 33.6 MPa; a Jet differentiates the active branch.
#pragma once

#include "laws/law_common.hpp"

namespace footbench {

struct LigamentGefen2002Polynomial {
  static constexpr const char* kName = "LigamentGefen2002Polynomial";
  static constexpr const char* kSummary =
      "Gefen 2002 raw ligament stress polynomial, 0 below slack (3dpredictsim)";
  static constexpr ParamSpec kParams[] = {
      {"b1", -412640.5e6, "Pa", 1e14}, {"b2", 2235967.7e6, "Pa", 1e14},  {"b3", -4841544.8e6, "Pa", 1e14},
      {"b4", 5236972.7e6, "Pa", 1e14}, {"b5", -2829945.7e6, "Pa", 1e14}, {"b6", 611190.6e6, "Pa", 1e14},
  };

  double b[6];        // b1..b6, coefficients of lambda^5..lambda^0 [Pa]
  double shifted[6];  // the same polynomial in (lambda - 1), highest power first [Pa]

  explicit LigamentGefen2002Polynomial(const ParamValues& p) : b{p[0], p[1], p[2], p[3], p[4], p[5]} {
    ad::shift_to_one(b, shifted);
  }

  // Engineering (= Cauchy, no area change) stress [Pa] at stretch lambda.
  template <typename T>
  T stress(const T& lambda) const {
    if (lambda < T(1.0)) return T(0.0);
    return ad::horner(shifted, lambda - T(1.0));
  }

  // Tension [N] at length [m], slack length [m], cross-section [m^2].
  template <typename T>
  T force(const T& length, double slack_length, double area) const {
    return stress(length / T(slack_length)) * T(area);
  }
};

}  // namespace footbench
