// Cross-check of the Ceres static solve with the paper's own formulation (D'Hondt et al. 2024
// static tests, D'Hondt et al. 2024 static tests): instead of the square root-find of
// static_solver.hpp, minimise the horizontal offset of the ankle centre (activation 0) or the
// midtarsal centre (activation > 0) from the knee,
//   f(x) = (x_c - x_knee)^2 + (z_c - z_knee)^2                      [reported in m^2]
// subject to every other residual row of static_problem.hpp as an equality constraint
// (generalized-force balances, vertical tibia balance, Hill equilibria, toe orientation), with the
// same bounds as the Ceres solve (D'Hondt et al. 2024 static tests: the static_test bounds, F~_T in
// [lower, 5], T_toe free). Solved with NLopt's SLSQP (Kraft 1988; NLopt algorithm LD_SLSQP) with
// exact gradients from ceres::Jet forward-mode autodiff of static_residuals.
//
// Scaling seen by SLSQP (results are always returned unscaled):
//   unknowns: q / max|bound| (the paper's scaling, D'Hondt et al. 2024 static tests), F~_T as is,
//   T_toe / 10 N m; objective: in mm^2; constraints: vertical balance / 100 N, moments / 1 N m,
//   Hill / Fmax (i.e. the normalised Hill residual), toe orientation in rad.
// With the paper's horizontal condition the optimum has f = 0 (two targets, two free unknowns,
// tilt and list), so the solution is the same point as the Ceres root when that is unique.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "equilibrium/static_solver.hpp"

namespace footbench {

struct CrossCheckOptions {
  double xtol_rel = 1e-12;              // NLopt relative step tolerance on the scaled unknowns
  double ftol_abs = 1e-18;              // NLopt objective change tolerance [mm^2]
  double constraint_tolerance = 1e-10;  // per scaled equality constraint
  int max_evaluations = 5000;
};

struct CrossCheckResult {
  double load = 0;                  // N
  bool success = false;             // NLopt returned a success code
  std::string status;               // NLopt result name, or the exception message
  int evaluations = 0;              // objective evaluations
  double objective_m2 = 0;          // final horizontal offset squared [m^2]
  double residual_max_N = 0;        // largest force-row residual at the end [N]
  double residual_max_Nm = 0;       // largest moment-row residual at the end [N m]
  double toe_residual_rad = 0;      // toe-orientation row (fixed_orientation only) [rad]
  double time_ms = 0;
  std::vector<double> x;            // unknowns, StaticLayout order, unscaled
};

class NloptCrossCheck {
 public:
  // `solver` supplies the model, the case, the layout (with its ligament table) and must outlive
  // this object.
  explicit NloptCrossCheck(const StaticSolver& solver, CrossCheckOptions options = {});

  // SLSQP from x0 (clamped into the bounds) at one load.
  CrossCheckResult solve(double load, const std::vector<double>& x0) const;

  // Bounds of the unknowns (the same as the Ceres solve): {lower, upper}.
  const std::vector<double>& lower_bounds() const { return lower_; }
  const std::vector<double>& upper_bounds() const { return upper_; }

  // A deterministic perturbation of a solution: tibia_ty + dy, angles +-da alternating in sign,
  // tendon forces x (1 + df), T_toe + dt; clamped into the bounds.
  std::vector<double> perturbed(const std::vector<double>& x, double dy = 1e-3, double da = 0.01,
                                double df = 0.05, double dt = 0.5) const;

 private:
  const StaticSolver& solver_;
  CrossCheckOptions options_;
  std::vector<double> lower_, upper_, scale_;  // per unknown
  std::vector<int> constraint_rows_;           // residual rows used as equality constraints
  std::vector<double> constraint_scale_;       // per constraint row: divide by this
};

}  // namespace footbench
