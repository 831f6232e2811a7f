// Arch-restricting insole as an extra moment on the midtarsal coordinate (D'Hondt et al. 2024,
// the "insole" gait condition; D'Hondt et al. 2024 and its "Insole law" paragraph,
// docs/decisions.md). Both laws switch on smoothly as the arch flattens (q_mtj > 0, the midtarsal
// dorsiflexion that lowers the arch):
//   S(q) = 1/2 [tanh(pi (400 q - 1)) + 1]                  (about 0 for q < 0, 1/2 at q = 2.5 mrad)
//   MidtarsalInsoleStep:    tau(q) = -M S(q)               [N m]; M = 50 N m
//   MidtarsalInsoleSpring:  tau(q) = -k q S(q)             [N m]; k = 50 N m/rad
// The step is what the paper's code adds (3D code insole_Stearne = 'FAI50'; 'FAI30', 'FAI80',
// 'FAI' use 30, 80 and 100 N m), the spring what the paper's text describes ("a spring ... that
// only engages when midtarsal joint angles are positive", 50 N m/rad). The step reproduces the
// paper's results and is the study's default (docs/decisions.md).
#pragma once

#include <cmath>
#include <numbers>

#include "laws/law_common.hpp"

namespace footbench {

namespace insole_detail {
template <typename T>
T engagement(const T& q) {
  using std::tanh;
  return T(0.5) * (tanh(T(std::numbers::pi) * (T(400.0) * q - T(1.0))) + T(1.0));
}
}  // namespace insole_detail

struct MidtarsalInsoleStep {
  static constexpr const char* kName = "MidtarsalInsoleStep";
  static constexpr const char* kSummary =
      "arch-restricting insole, smoothed step moment tau = -M S(q) (the paper's code)";
  static constexpr ParamSpec kParams[] = {
      {"amplitude", 50.0, "N m", 1e4, 0.0},
  };

  double amplitude;

  explicit MidtarsalInsoleStep(const ParamValues& p) : amplitude(p[0]) {}

  template <typename T>
  T moment(const T& q) const {
    return -T(amplitude) * insole_detail::engagement(q);
  }
};

struct MidtarsalInsoleSpring {
  static constexpr const char* kName = "MidtarsalInsoleSpring";
  static constexpr const char* kSummary =
      "arch-restricting insole, one-sided spring tau = -k q S(q) (the paper's text)";
  static constexpr ParamSpec kParams[] = {
      {"stiffness", 50.0, "N m/rad", 1e5, 0.0},
  };

  double stiffness;

  explicit MidtarsalInsoleSpring(const ParamValues& p) : stiffness(p[0]) {}

  template <typename T>
  T moment(const T& q) const {
    return -T(stiffness) * q * insole_detail::engagement(q);
  }
};

}  // namespace footbench
