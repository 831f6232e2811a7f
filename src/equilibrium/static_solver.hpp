// Ceres solve of the static equilibrium (static_problem.hpp): Levenberg-Marquardt on the square
// residual system with the paper's bounds (D'Hondt et al. 2024 static tests), autodiff through the
// templated laws, warm-started along increasing loads, with automatic load sub-stepping when a step
// fails.
// Every point is checked after the solve: converged means Ceres stopped normally AND every
// residual is below its tolerance; anything else is reported as failed, with the reason.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "equilibrium/static_problem.hpp"

namespace footbench {

// How the solver gets dr/dx: the structured Jacobian (pose unknowns by Jets of width 8, tendon
// forces analytically; static_problem.hpp), or forward-mode autodiff with one Jet slot per
// unknown (padded to 24), the plain Ceres way. Same derivatives to rounding; the first is ~10x
// cheaper.
enum class JacobianMethod { kStructured, kAutoDiff };

// Every solve is bounded (no input can make a sweep hang): LM iterations per solve, line-search
// steps per LM step, sub-steps and LM iterations per load point, wall time per point and per
// sweep, and consecutive failed points. A point that hits a bound fails with that bound as its
// reason; the points of a sweep after its budget is used up, or after max_consecutive_failures
// failed points in a row, fail as "not attempted" with the reason. The nominal experiments need
// at most 8 iterations and no sub-step per point (`run all`, 379 points): the bounds are far above.
struct SolveOptions {
  int max_iterations = 200;        // LM iterations of one solve
  double force_tolerance = 1e-6;   // N, on force rows (vertical balance, Hill x Fmax)
  double moment_tolerance = 1e-6;  // N m, on generalized-moment rows
  double offset_tolerance = 1e-9;  // m, on the horizontal conditions (1e-9 rad for tilt/list)
  int max_substep_depth = 6;       // load bisections before a point is declared failed
  int max_substeps = 64;           // intermediate loads solved for one point, in all
  int max_point_iterations = 2000;  // LM iterations for one point, sub-steps included
  int max_line_search_steps = 20;  // Armijo steps of Ceres' projection onto the bounds, per LM step
  double point_time_budget_s = 20;   // wall time for one point, sub-steps included
  double sweep_time_budget_s = 120;  // wall time for one sweep (one case)
  int max_consecutive_failures = 5;  // failed points in a row before the rest are not attempted
  // Sweep start of each load: the secant through the last two converged points, extrapolated to
  // the new load (clamped into the bounds); false: the last converged point as it is. A failed
  // extrapolated start is retried from the last point before any bisection.
  bool extrapolate = true;
  // LM stops as soon as |r| (2-norm over every row, in N, N m and the scaled offsets) is below
  // this: 1e4 below the acceptance tolerances above, where further iterations only polish
  // rounding (lengths move < 1e-14 m through the foot's stiffnesses >= 1e4 N/m). 0: off (LM runs
  // to its own tolerances).
  double stop_residual_norm = 1e-10;
  // LM's first trust region (Ceres default 1e4). The problem is stiff (|r| falls only ~300x per
  // step with the default damping), so it starts as Gauss-Newton; LM still shrinks the region
  // after a poor step. Measured on `run all`: median 8 -> 4 iterations per point.
  double initial_trust_region_radius = 1e12;
  JacobianMethod jacobian = JacobianMethod::kStructured;
};

struct PointResult {
  double load = 0;          // N
  bool converged = false;
  std::string status;       // "converged" or why not
  int iterations = 0;       // LM iterations, summed over sub-steps
  int substeps = 0;         // extra intermediate loads solved to reach this one
  double residual_max_N = 0;   // largest force residual
  double residual_max_Nm = 0;  // largest moment residual
  double offset_max_m = 0;     // largest horizontal-condition residual
  double solve_time_ms = 0;  // wall time (sub-steps included)
  double solve_cpu_ms = 0;   // CPU time of the solving thread (robust to a loaded machine)
  std::vector<double> x;    // unknowns (StaticLayout order)
};

class StaticSolver {
 public:
  // The model must outlive the solver. `ligament_table` may be null (individual bundles).
  StaticSolver(const Model& model, StaticCase c, SolveOptions options = {});
  ~StaticSolver();

  const StaticLayout& layout() const { return layout_; }
  const StaticCase& static_case() const { return case_; }
  const Model& model() const { return model_; }

  // The paper's initial guess: q = 0, ty = its default (0.49 m), tendon forces from the static Hill
  // equilibrium at that pose, T_toe = 0.
  std::vector<double> initial_guess() const;

  // One load from a starting point (no sub-stepping), at most `max_iterations` LM iterations
  // (default: options.max_iterations) and `max_seconds` of wall time (default: no limit).
  PointResult solve(double load, const std::vector<double>& x0, int max_iterations = 0,
                    double max_seconds = 0) const;

  // Loads in the given order, each warm-started from the last converged point, bisecting the load
  // step when a solve fails. Failed points are kept (converged = false) with their reason; the
  // bounds of SolveOptions hold.
  std::vector<PointResult> sweep(const std::vector<double>& loads) const;

  // Residuals in double at x (for checks and reports).
  std::vector<double> residuals(double load, const std::vector<double>& x) const;

  // Bounds of the unknowns (StaticLayout order): the static_test bounds (D'Hondt et al. 2024 static
  // tests), else the coordinate range; tendon forces [the tendon law's lower end (or 0), 5]; T_toe
  // free.
  const std::vector<double>& lower_bounds() const { return lower_; }
  const std::vector<double>& upper_bounds() const { return upper_; }

 private:
  PointResult check(double load, std::vector<double> x, const std::string& ceres_status,
                    bool ceres_usable, int iterations) const;

  const Model& model_;
  StaticCase case_;
  SolveOptions options_;
  std::unique_ptr<MonotoneCubicTable> ligament_table_;
  StaticLayout layout_;
  std::vector<double> lower_, upper_;
};

// The lumped midtarsal ligament moment M(q_mtj) = sum_j r_j F_j of the present bundles, sampled on
// `points` equispaced angles over [q_min, q_max] (the paper: 500 over +-30 deg) and interpolated
// monotonically, extrapolated linearly (D'Hondt et al. 2024, lumped midtarsal moment).
MonotoneCubicTable make_midtarsal_ligament_table(const Model& m, const StaticCase& c,
                                                 double q_min = -0.5235987755982988,
                                                 double q_max = 0.5235987755982988,
                                                 int points = 500);

}  // namespace footbench
