// No path force: F = 0 for every length (the plantar fascia "released", 3dpredictsim
// FootModel/f_getPlantarFasciaStiffnessModelCasADiFunction.m 'none' @95f175f9; docs/laws.md).
// No parameters; slack length and area are not used.
#pragma once

#include <array>

#include "laws/law_common.hpp"

namespace footbench {

struct PathForceNone {
  static constexpr const char* kName = "PathForceNone";
  static constexpr const char* kSummary = "no force (released element)";
  static constexpr std::array<ParamSpec, 0> kParams{};

  explicit PathForceNone(const ParamValues& /*p*/) {}

  template <typename T>
  T force(const T& /*length*/, double /*slack_length*/, double /*area*/) const {
    return T(0.0);
  }
};

}  // namespace footbench
