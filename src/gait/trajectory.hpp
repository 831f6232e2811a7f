// A measured or simulated walking trajectory as coordinate values over time, matched to a model
// and differentiated to speeds and accelerations (footbench gait analyze; part 2's data-informed
// guess).
//
// Reading (read_coordinate_trajectory): an OpenSim .mot/.sto (io/storage.hpp, strict). Columns are
// matched to the model's coordinates by name; with inDegrees=yes the rotational coordinates are
// converted to rad, translations stay in m (as OpenSim writes them). A model coordinate without a
// column is an InputError naming it, unless it is locked (held at its default) or the caller asks
// for missing coordinates to be held at their defaults (listed in `held_at_default`). Other
// columns (e.g. `<muscle>/activation`) are listed by name in `unused_columns`.
//
// Differentiation (differentiate): each coordinate is low-passed (2nd-order Butterworth forward
// and backward, default 6 Hz as the data-informed guess of Falisse et al. 2019; 0 = none) and
// interpolated by a cubic spline whose first and second derivatives at the sample times are qdot
// and qddot.
//   * A trajectory that repeats (one cycle) is treated as periodic: its period is taken as
//     T = n dt (the cycle's end one step after the last sample, dt the mean step); each coordinate
//     is split into a ramp e t / T and a periodic part, e the mismatch between the value
//     extrapolated one step past the last sample and the first value (for pelvis_tx the distance
//     walked in a cycle, for the angles the small closure error of measured data); the periodic
//     part is filtered with periodic extension and interpolated by a periodic spline; qdot gets
//     e / T back. The samples are then reproduced exactly (before filtering) and the derivatives
//     are continuous across the cycle's end.
//   * "Repeats": for every coordinate, the closure jump min(|q_last - q_first|,
//     |2 q_last - q_{last-1} - q_first|) is at most 5 times that coordinate's largest step between
//     samples, or the coordinate is the forward translation (whose jump is the distance walked).
//     Otherwise (or with periodic = kNo) the ends are reflected (filtfilt) and the spline has
//     not-a-knot ends.
// Units: s, rad, m (and per s, per s^2).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "model/model.hpp"

namespace footbench {

enum class Periodicity { kAuto, kYes, kNo };

struct TrajectoryOptions {
  bool hold_missing_at_default = false;  // false: a missing unlocked coordinate is an error
  double filter_cutoff_hz = 6.0;          // 0: no filter (ignored when filter_auto, and for a
                                          // prediction's cycle at uneven collocation points)
  // Each coordinate's cutoff chosen from its data by Winter's residual analysis
  // (signal/residual_analysis.hpp); a coordinate without noise to find, a trajectory whose
  // samples are not evenly spaced (e.g. collocation points), and a solution of footbench gait
  // predict (smooth by construction: a filter would only bias it) are not filtered.
  bool filter_auto = false;
  Periodicity periodic = Periodicity::kAuto;
  // Excluded from the repeat test: the horizontal translations of the floating base, which a
  // cycle need not repeat (walking moves on; a measured cycle drifts sideways, 14 mm in
  // IK_Guess_Full_GC.mot). Their change over the cycle is taken out as a ramp like any drift.
  std::string forward_coordinate = "pelvis_tx";
  std::string lateral_coordinate = "pelvis_tz";
};

struct CoordinateTrajectory {
  std::string file;
  Eigen::VectorXd time;  // s, n samples
  Eigen::MatrixXd q, qdot, qddot;  // n x n_coordinates, SI (rad, m)
  bool periodic = false;
  double period_s = 0;   // when periodic
  Eigen::Index cycle_samples = 0;  // when periodic: the samples of one cycle (n, or n - 1 when
                                   // the last sample repeats the first)
  std::vector<std::string> unused_columns;
  std::vector<std::string> held_at_default;  // model coordinates not in the file
  std::string method;    // how it was differentiated, for the report
  std::vector<double> filter_cutoff_hz;  // per coordinate, Hz (0: not filtered)
  double sample_rate_hz = 0;             // 1 / mean step
  bool evenly_sampled = true;            // every step within 1 % of the mean
  bool from_prediction = false;          // written by footbench gait predict (its header says so)
};

// Plausible sampling of a trajectory (InputError naming the file otherwise): duration 0.1 to 600 s,
// mean step 0.1 ms to 0.1 s, no step over 5 times the median step (a gap).
inline constexpr double kMinTrajectoryDuration_s = 0.1, kMaxTrajectoryDuration_s = 600;
inline constexpr double kMinTrajectoryStep_s = 1e-4, kMaxTrajectoryStep_s = 0.1;
// A rotational value beyond the model's range [min, max] by more than
// max(kRangeMargin_rad, half the range's span) is refused (wrong units, another model); a
// translation beyond kMaxTranslation_m in magnitude too.
inline constexpr double kRangeMargin_rad = 0.5236;  // 30 deg
inline constexpr double kMaxTranslation_m = 1e4;

// The share of time each sample stands for, summing to 1 (for means over a trajectory whose
// samples need not be evenly spaced): periodic: half the steps to its neighbours across the
// cycle's seam, a repeated last sample 0; else the trapezoid rule's weights.
Eigen::VectorXd sample_weights(const CoordinateTrajectory& trajectory);

// Reads the file and fills time and q (qdot, qddot empty until differentiate()). Refused
// (InputError naming the file, column, value and rule): sampling outside the limits above; a
// rotational value far outside the model's range (naming the range and the inDegrees flag); a file
// marked inDegrees=yes whose rotations all lie within +-pi (a walk in radians); a file holding
// more than one cycle (its motion repeats within the file) unless options.periodic is kNo.
CoordinateTrajectory read_coordinate_trajectory(const std::filesystem::path& file, const Model& model,
                                                const TrajectoryOptions& options);

// Fills qdot and qddot (and periodic, period_s, method) as described above.
void differentiate(CoordinateTrajectory& trajectory, const Model& model,
                   const TrajectoryOptions& options);

}  // namespace footbench
