// Ligament law of the 3dpredictsim midtarsal lookup tables (3dpredictsim
// FootModel/fitPlantarLigamentMoment.m @a94adb19; D'Hondt et al. 2024, lumped midtarsal moment):
// the Gefen (2002) exponential fit between lambda = 1 and lambda_lin, continued linearly above.
//   lambda = l / l_s
//   sigma  = 0                                              lambda < 1
//          = c1 (exp(c2 (lambda - c3)) - 1)                 1 <= lambda <= lambda_lin
//          = sigma_lin + sigma'_lin (lambda - lambda_lin)   lambda > lambda_lin            [Pa]
//   sigma_lin = c1 (exp(c2 (lambda_lin - c3)) - 1),  sigma'_lin = c1 c2 exp(c2 (lambda_lin - c3))
//   F      = sigma * A     [N], A the cross-section [m^2]; no area change with stretch.
// Defaults c1 = 7.9884 MPa, c2 = 8.2061, c3 = 1.0018 (PredSim ligamentGefen2002.m), lambda_lin = 1.2
// (3dpredictsim); then sigma_lin = 32.639 MPa, sigma'_lin = 333.39 MPa (computed here from the
// parameters, not stored).
// As in the source there is no clamp: on 1 <= lambda < c3 the stress is slightly negative, so the
// force JUMPS at lambda = 1 from 0 to c1 (exp(c2 (1 - c3)) - 1) A = -0.117 MPa * A (-6.5 N for
// 55 mm^2). The 3dpredictsim tables sampled this law and hid the jump in a spline; a solver using
// this law directly sees it. The law is C1 at lambda_lin. A Jet differentiates the active branch.
#pragma once

#include "laws/gefen2002_exponential_fit.hpp"
#include "laws/law_common.hpp"

namespace footbench {

struct LigamentGefen2002ExponentialLinear {
  static constexpr const char* kName = "LigamentGefen2002ExponentialLinear";
  static constexpr const char* kSummary =
      "Gefen 2002 exponential fit, 0 below slack, linear above lambda_lin (3dpredictsim tables)";
  static constexpr ParamSpec kParams[] = {
      {"c1", 7.9884e6, "Pa", 1e10, 0.0},
      {"c2", 8.2061, "1", 1e3, 0.0, HUGE_VAL, true},
      {"c3", 1.0018, "1", 1e3, 0.0, HUGE_VAL, true},
      {"lambda_lin", 1.2, "1", 10.0, 1.0, HUGE_VAL, true},
  };

  double c1, c2, c3, lambda_lin;
  double sigma_lin;        // stress at lambda_lin [Pa]
  double sigma_lin_slope;  // d sigma / d lambda at lambda_lin [Pa]

  explicit LigamentGefen2002ExponentialLinear(const ParamValues& p)
      : c1(p[0]), c2(p[1]), c3(p[2]), lambda_lin(p[3]),
        sigma_lin(gefen2002_exponential_stress(lambda_lin, c1, c2, c3)),
        sigma_lin_slope(gefen2002_exponential_stress_slope(lambda_lin, c1, c2, c3)) {}

  // Stress [Pa] at stretch lambda.
  template <typename T>
  T stress(const T& lambda) const {
    if (lambda < T(1.0)) return T(0.0);
    if (lambda > T(lambda_lin)) return T(sigma_lin) + T(sigma_lin_slope) * (lambda - T(lambda_lin));
    return gefen2002_exponential_stress(lambda, c1, c2, c3);
  }

  // Tension [N] at length [m], slack length [m], cross-section [m^2].
  template <typename T>
  T force(const T& length, double slack_length, double area) const {
    return stress(length / T(slack_length)) * T(area);
  }
};

}  // namespace footbench
