// Whether the loads that gait analysis computes can be trusted (footbench gait analyze), and a
// fit of the one error a measured cycle usually has: the height of the pelvis over the floor.
//
// A cycle that the model can walk satisfies, whatever its joint moments:
//   * over one cycle (periodic trajectory) the mean vertical GRF equals body weight: the mean
//     vertical acceleration of the centre of mass over a cycle is zero;
//   * the pelvis residuals (the net force and moment on the floating base that neither the ground
//     nor gravity supplies) are small against body weight: the joints cannot push on the ground;
//   * no contact sphere is pressed deeper than its diameter (its centre more than a radius below
//     the floor): a foot sunk through the floor. The smooth Hunt-Crossley law has no validity limit
//     of its own, and PredSim's models use it past Hertz's shallow range: the heel sphere of the
//     nominal model indents 7.7 mm at most in walking (D'Hondt et al. 2024), a quarter of its
//     32 mm radius, but the optimal gait1018 walk presses its 15 mm front sphere 23 mm deep;
//   * no foot carries more than 5 BW (walking: about 1.2 BW, running about 2.5-3 BW).
// Limits for the residuals start from the guideline of Hicks et al. (2015, J Biomech Eng
// 137:020905) for a dynamically consistent simulation and are widened for what splining sampled
// coordinates costs: a converged gait1018 prediction at 20 mesh intervals, analysed from its
// collocation points, keeps 8.0 % BW of RMS residual force and 6.1 % BW m of moment (the measured
// cycle of docs/gait-analyze.md, its height fitted: 37 % and 27 %). RMS pelvis residual force at
// most 15 % BW, RMS pelvis residual moment at most 10 % BW times 1 m. A check that fails is a
// shortfall (exit status 3): the loads are written and marked.
#pragma once

#include <string>
#include <vector>

#include "gait/analysis.hpp"
#include "gait/trajectory.hpp"
#include "io/shortfall.hpp"
#include "model/model.hpp"

namespace footbench {

struct LoadCheckLimits {
  double mean_vertical_grf_tolerance_bw = 0.05;  // |mean F_y / BW - 1|
  double residual_force_rms_bw = 0.15;
  double residual_moment_rms_bw_m = 0.10;        // per (BW x 1 m)
  double indentation_over_radius = 2.0;
  double peak_foot_force_bw = 5.0;
};

struct LoadCheck {
  std::string name;   // e.g. "mean_vertical_grf"
  double value = 0;   // in `unit`
  double limit = 0;
  std::string unit;   // "BW", "BW m", "1"
  std::string rule;   // what must hold, in words
  bool applies = true;  // false: not meaningful for this trajectory (e.g. not periodic)
  bool passed = true;
};

std::vector<LoadCheck> check_gait_loads(const Model& model, const CoordinateTrajectory& trajectory,
                                        const GaitAnalysis& analysis, const LoadCheckLimits& limits = {});

// One shortfall per failed check ("load check NAME: VALUE UNIT against LIMIT: RULE").
Shortfalls load_check_shortfalls(const std::vector<LoadCheck>& checks);

// The vertical translation of the floating base (the ground joint's coordinate along the
// ground's y axis; "pelvis_ty" in the OpenSim models); InputError naming the model otherwise.
int vertical_base_coordinate(const Model& model);

// The vertical offset [m] that, added to the floating base's height at every sample, makes the
// cycle-mean vertical GRF equal body weight (bisection to 1e-6 m within +-0.5 m of the file's
// height). InputError if no offset in that range does (e.g. no foot reaches the floor).
double fit_ground_offset(const Model& model, const CoordinateTrajectory& trajectory);

// Adds `offset_m` to the floating base's height (speeds and accelerations do not change).
void apply_ground_offset(const Model& model, CoordinateTrajectory& trajectory, double offset_m);

}  // namespace footbench
