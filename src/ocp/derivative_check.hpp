// Derivatives of any Nlp (ocp/nlp.hpp) against central finite differences at a point, reported
// per constraint block: the worst error of the Jacobian, the objective gradient and, if the
// problem has one, the Hessian of the Lagrangian.
//
// For each checked variable j, with step h_j = relative_step * max(1, |x_j|), the problem is
// evaluated at x + h_j e_j and x - h_j e_j (one-sided, from x, where a bound is nearer than h_j;
// a variable whose bounds are closer than 2 h_j is skipped):
//   Jacobian column j     (g(x + h e_j) - g(x - h e_j)) / 2h   vs  jacobian_values at x
//   gradient entry j      (f(x + h e_j) - f(x - h e_j)) / 2h   vs  objective_gradient at x
//   Hessian column j      of  grad f (the objective part, sigma = 1, lambda = 0) and of
//                         J_b^T lambda_b for each constraint block b (sigma = 0, lambda random
//                         in [-1, 1] on the block's rows, 0 elsewhere), differenced likewise
//                         from the analytic gradient and Jacobian, vs hessian_values at x (the
//                         lower triangle mirrored).
// The error of an entry is |analytic - fd| / max(|analytic|, |fd|, floor): relative for large
// entries, absolute below `floor`. Finite differences outside the pattern count as entries with
// analytic value 0, so a missing pattern entry shows up (as outside_pattern when above the
// tolerance).
//
// Cost: 2 evaluations (new_point, objective, constraints; gradient and Jacobian too when the
// Hessian is checked) per checked variable. For a large problem, check a sample of the variables
// (columns or columns_per_block).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "ocp/nlp.hpp"

namespace footbench::ocp {

struct DerivativeCheckOptions {
  double relative_step = 1e-6;
  double floor = 1.0;        // see above
  double tolerance = 1e-6;   // an entry with a larger error counts as a failure
  // Variables to difference: these columns, else columns_per_block spread evenly over each
  // variable block (0: every variable).
  std::vector<int> columns;
  int columns_per_block = 0;
  bool check_hessian = true;  // if the problem has one
  std::uint32_t seed = 1;     // of the random multipliers of the Hessian check
};

struct BlockCheck {
  std::string name;         // a constraint block, "objective gradient", "Hessian: <block>"
  int entries = 0;          // entries compared
  int failures = 0;         // of which above the tolerance
  int outside_pattern = 0;  // of which outside the pattern (analytic 0)
  double worst_error = 0;
  int worst_row = -1, worst_col = -1;  // global row (constraint, or variable for the Hessian) and
                                       // variable index of the worst entry
  std::string worst_row_name, worst_col_name;  // "block[index]"
  double worst_analytic = 0, worst_fd = 0;
};

struct DerivativeCheck {
  std::vector<BlockCheck> blocks;  // constraint blocks, objective gradient, Hessian blocks
  int columns_checked = 0;
  int columns_skipped = 0;  // bounds closer than 2 h
  double worst_error() const;
  int failures() const;
};

// Leaves the problem at x (new_point(x) last). Throws std::invalid_argument for a point or a
// column out of range.
DerivativeCheck check_derivatives(Nlp& nlp, std::span<const double> x,
                                  const DerivativeCheckOptions& options = {});

// One line per block: entries, failures, worst error, where, analytic vs finite difference.
std::string format_derivative_check(const DerivativeCheck& check);

}  // namespace footbench::ocp
