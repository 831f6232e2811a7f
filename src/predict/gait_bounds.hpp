// Bounds and scale factors of the coordinates in the gait optimal control problem, by PredSim's
// rules (Falisse et al. 2019, bounds and scaling; docs/gait.md; PS OCP/getBounds.m,
// OCP/scaleBounds.m, OCP/getScaleFactor.m):
//   1. q, qdot, qddot bounds from the default-bounds file (experiments/gait/
//      predsim_coordinate_bounds.toml, transcribed from PredSim) where it has the coordinate;
//      otherwise the model's range for q and +-qdot_range_factor (10) and +-qddot_range_factor
//      (155) times the range's width for qdot and qddot;
//   2. the settings' overrides (the D'Hondt models: pelvis_tilt lower bound -2.9302 deg, pelvis_ty
//      [0.55, 1.1] m);
//   3. the pelvis height rule, last: pelvis_ty within [0.5, 1.2] x pelvis_height_guess;
//   4. half cycle: the upper bound of the forward coordinate halved (and the final time's, done
//      by the problem);
//   5. scale = max(|lower|, |upper|) for q, qdot and qddot.
// Locked coordinates keep their default as both bounds (they are not NLP variables).
// pelvis_height_rule(): PredSim's guess of the pelvis height when the settings give none (PS
// PreProcessing/get_IG_pelvis_y.m): pelvis origin height minus calcn_r origin height plus 0.025 m
// at the default pose.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "model/model.hpp"

namespace footbench {

struct CoordinateBoundRules {
  std::filesystem::path default_bounds_file;  // footbench-coordinate-bounds-1 (may be empty)
  std::optional<double> pelvis_tilt_lower;    // rad
  std::optional<std::pair<double, double>> pelvis_ty;  // m, overridden by the height rule
  double pelvis_height_guess = 0;             // m (IG_pelvis_y); <= 0: pelvis_height_rule()
  std::pair<double, double> pelvis_height_factors{0.5, 1.2};
  bool half_cycle = true;
  double qdot_range_factor = 10, qddot_range_factor = 155;
  std::string forward_coordinate = "pelvis_tx", vertical_coordinate = "pelvis_ty",
              tilt_coordinate = "pelvis_tilt";
};

struct OcpCoordinateBounds {
  double q_lo = 0, q_hi = 0, qdot_lo = 0, qdot_hi = 0, qddot_lo = 0, qddot_hi = 0;
  double q_scale = 1, qdot_scale = 1, qddot_scale = 1;
  // Which rule set the q bounds (as the q_bounds_source column of the tables in
  // reference_data/gait/predsim).
  std::string source;
};

double pelvis_height_rule(const Model& model);

// One entry per model coordinate. Errors (InputError) name the bounds file and entry.
std::vector<OcpCoordinateBounds> coordinate_bounds(const Model& model, const CoordinateBoundRules& rules);

}  // namespace footbench
