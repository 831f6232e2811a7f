// What one static test holds fixed: the tissue condition, toe angle, activation and the choices on
// the open questions of the paper's set-up (docs/decisions.md). Built from an experiment case
// (experiments/*.toml) and the model. Units: rad, N, activation 0..1.
#pragma once

#include <string>
#include <vector>

#include "model/model.hpp"

namespace footbench {

// How the toes are held (D'Hondt et al. 2024 static tests; docs/decisions.md).
enum class ToeHold {
  kCoupled,           // paper: q_mtp = theta_toe - c * q_mtj, c = static_test.mtp_coupling
  kFixedOrientation,  // exact: the toes segment pitched at theta_toe relative to the ground
};

// The two horizontal conditions that replace the paper's objective (D'Hondt et al. 2024 static
// tests).
enum class HorizontalCondition {
  kPaper,          // ankle centre below the knee if activation = 0, midtarsal centre if > 0
  kAnkleBelowKnee,
  kMidtarsalBelowKnee,
  kTibiaVertical,  // tilt = list = 0
};

// Lower bound of the normalised tendon forces (docs/decisions.md).
enum class TendonForceBound {
  kHillDomain,  // default: fT > sT - 0.25 (the tendon law's domain), so Hill holds exactly
  kZero,        // paper: fT >= 0 (can leave a slack muscle's Hill equation unsatisfied)
};

struct StaticCase {
  double toe_angle = 0;    // rad, theta_toe
  double activation = 0;   // the same for every present muscle
  ToeHold toe_hold = ToeHold::kCoupled;
  HorizontalCondition horizontal = HorizontalCondition::kPaper;
  TendonForceBound tendon_bound = TendonForceBound::kHillDomain;
  std::vector<bool> muscle_present;    // per Model::muscles
  std::vector<bool> ligament_present;  // per Model::ligaments
  bool fascia_present = true;          // false: no plantar fascia force at all

  // All structures present.
  static StaticCase all_present(const Model& m) {
    StaticCase c;
    c.muscle_present.assign(m.muscles.size(), true);
    c.ligament_present.assign(m.ligaments.size(), true);
    c.fascia_present = m.plantar_fascia() != nullptr;
    return c;
  }
};

const char* to_string(ToeHold);
const char* to_string(HorizontalCondition);
const char* to_string(TendonForceBound);

}  // namespace footbench
