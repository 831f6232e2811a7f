// The exponential fit of the Gefen (2002) ligament stress-stretch data that PredSim's foot model
// uses (PS ModelComponents/ligamentGefen2002.m @a50fb31; Gefen 2002):
//   sigma(lambda) = c1 (exp(c2 (lambda - c3)) - 1)                        [Pa]
// lambda = l / l_s (stretch). Negative below lambda = c3. Written once here; the ligament laws
// built on it (LigamentGefen2002Exponential, ...Smooth, ...Linear) differ only in what they do
// below slack and at large stretch.
#pragma once

#include "laws/law_common.hpp"

namespace footbench {

template <typename T>
T gefen2002_exponential_stress(const T& lambda, double c1, double c2, double c3) {
  using ad::exp;
  return T(c1) * (exp(T(c2) * (lambda - T(c3))) - T(1.0));
}

// d sigma / d lambda [Pa] at lambda (plain double: for constants built from the fit).
inline double gefen2002_exponential_stress_slope(double lambda, double c1, double c2, double c3) {
  return c1 * c2 * std::exp(c2 * (lambda - c3));
}

}  // namespace footbench
