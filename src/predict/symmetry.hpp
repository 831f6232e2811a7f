// Left-right symmetry of a half gait cycle (Falisse et al. 2019, half-cycle symmetry): how each
// coordinate, muscle and actuator at the end of the half cycle relates to the start.
//   swap      a limb coordinate (name ending _r / _l with a partner): q_l(N) = q_r(0), q_r(N) = q_l(0)
//   same      q(N) = q(0): the coordinate moves the body symmetrically about the sagittal plane
//   opposite  q(N) = -q(0): setting it to +x gives the mirror image of setting it to -x
//   forward   the walking direction's translation: qdot(N) = qdot(0), position free
// "same" and "opposite" are found from the geometry as PredSim does (PS
// PreProcessing/identify_kinematic_chains.m): each non-limb coordinate alone is set to +0.3 and
// -0.3 and the body origins are compared with their mirror images (z -> -z, _r <-> _l bodies).
// Muscles and actuators pair by the _r / _l suffix (ercspn, intobl, extobl too); a muscle without a
// partner is its own.
#pragma once

#include <string>
#include <vector>

#include "model/model.hpp"

namespace footbench {

enum class Symmetry { kSwap, kSame, kOpposite, kForward };
const char* to_string(Symmetry s);

struct GaitSymmetry {
  std::vector<Symmetry> kind;      // per coordinate
  std::vector<int> partner;        // per coordinate: the mirror coordinate (itself unless swap)
  std::vector<int> muscle_partner;    // per muscle
  std::vector<int> actuator_partner;  // per actuator
};

// Throws std::invalid_argument naming the coordinate if one is neither same nor opposite.
GaitSymmetry classify_symmetry(const Model& model, const std::string& forward_coordinate = "pelvis_tx");

// The name with _r and _l exchanged at its end ("" if it has neither).
std::string mirror_name(const std::string& name);

}  // namespace footbench
