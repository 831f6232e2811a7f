// Quadratic ligament: F = k A (lambda - 1)^2 for lambda = l / l_s > 1, else 0   [N];
// k [Pa] (the stress at 100 % strain), A = the element's cross-section [m^2], no area change.
// Default k = 1e8 Pa: illustrative, not from a paper.
//
// The worked example of a user law (docs/validate-and-fit.md, docs/laws.md "Adding a law"),
// registered like any other law so that the example is exactly what a user does; it is not part
// of the paper's model and no model file uses it. tests/fit/example_law_test.cpp checks it.
// Jet: the comparison only picks the branch; F and dF/dl are continuous at lambda = 1 (both 0).
#pragma once

#include "laws/law_common.hpp"

namespace footbench {

struct LigamentQuadratic {
  static constexpr const char* kName = "LigamentQuadratic";
  static constexpr const char* kSummary = "quadratic ligament (worked example of a user law)";
  static constexpr ParamSpec kParams[] = {{"k", 1.0e8, "Pa", 1e12, 0.0}};  // name, default, unit, magnitude, min

  double k;

  explicit LigamentQuadratic(const ParamValues& p) : k(p[0]) {}

  // Tension [N] at length [m], slack length [m], cross-section [m^2].
  template <typename T>
  T force(const T& length, double slack_length, double area) const {
    const T e = length / T(slack_length) - T(1.0);
    return e > T(0.0) ? T(k * area) * e * e : T(0.0);
  }
};

}  // namespace footbench
