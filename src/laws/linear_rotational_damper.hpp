// Linear rotational damper on one coordinate:
//   tau(q, qdot) = -d qdot            [N m], qdot [rad/s], d [N m s/rad]
// (PredSim createCasadi_PassiveMoments.m: damping 0.1 N m s/rad on every coordinate that is not
// part of the floating base; the 3-segment model's MTP 2 N m s/rad; Falisse et al. 2019, passive
// joint moments). The default is PredSim's 0.1. In statics (qdot = 0) the moment is exactly 0.
#pragma once

#include "laws/law_common.hpp"

namespace footbench {

struct LinearRotationalDamper {
  static constexpr const char* kName = "LinearRotationalDamper";
  static constexpr const char* kSummary = "linear rotational damper tau = -d qdot";
  static constexpr ParamSpec kParams[] = {
      {"damping", 0.1, "N m s/rad", 1e4, 0.0},
  };

  double damping;

  explicit LinearRotationalDamper(const ParamValues& p) : damping(p[0]) {}

  template <typename T>
  T moment(const T& /*q*/, const T& qdot) const {
    return -T(damping) * qdot;
  }
};

}  // namespace footbench
