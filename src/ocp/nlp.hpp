// A sparse nonlinear program, as a problem implements it for a solver (ocp/ipopt_solver.hpp) and
// the derivative checker (ocp/derivative_check.hpp):
//
//   minimise f(x)  subject to  g_lo <= g(x) <= g_hi,  x_lo <= x <= x_hi
//
// with n variables and m constraints; an equality has g_lo = g_hi, a missing bound is -inf / +inf.
// The problem gives the objective and its dense gradient, the constraints, the constraint
// Jacobian as a fixed triplet pattern (asked once) and its values, and optionally the Hessian of
// the Lagrangian (exact-Hessian mode; the solver otherwise approximates it by L-BFGS).
//
// Points and caching. Every caller announces a new point once, with new_point(x), before the
// first evaluation at it; each evaluation until the next new_point gets the same values of x
// (spans are valid only during the call). The solver calls new_point exactly when IPOPT moves to
// another x. A problem can therefore evaluate its pieces together, e.g. every collocation point on
// several threads in new_point or at the first evaluation that needs them, and answer the other
// evaluations at that x from its cache. The solver calls the problem from one thread at a time.
//
// Failures. An evaluation that cannot be done at this x (e.g. a trial point outside the domain of
// a law) throws EvaluationError: the solver tells IPOPT, which shortens its step. Any other
// exception ends the solve and is rethrown by the solver.
#pragma once

#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace footbench::ocp {

// Sparse matrix structure as 0-based (row, column) pairs. Repeated pairs are summed.
struct SparsityPattern {
  std::vector<int> rows, cols;
  std::size_t size() const { return rows.size(); }
  void add(int row, int col) {
    rows.push_back(row);
    cols.push_back(col);
  }
};

// A named contiguous range of constraint rows or of variables (for reports).
struct Block {
  std::string name;
  int first = 0;
  int count = 0;
};

// "Cannot evaluate at this x": the solver shortens its step instead of failing.
struct EvaluationError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The solver's state after an accepted iteration, passed to the problem's and the caller's hooks.
struct IterationInfo {
  int iteration = 0;          // 0 = the starting point
  double objective = 0;       // f, unscaled
  double inf_pr = 0;          // primal infeasibility, max norm of IPOPT's (scaled) problem
  double inf_du = 0;          // dual infeasibility, max norm (scaled)
  double mu = 0;              // barrier parameter
  double d_norm = 0;          // max norm of the step
  double regularization = 0;  // Hessian regularisation delta_w
  double alpha_pr = 0, alpha_du = 0;  // step sizes
  int line_search_trials = 0;
  bool restoration = false;   // in IPOPT's restoration phase
  double elapsed_s = 0;       // wall time since the solve started
  double evaluation_s = 0;    // of which spent in the problem's evaluations
  double linear_algebra_s = 0;  // and in IPOPT's linear systems (SolveResult::linear_algebra_time_s)
  // The current iterate in the problem's variables (n values); empty in the restoration phase,
  // where IPOPT 3.11 keeps it in its restoration problem. Valid only during the call.
  std::span<const double> x;
  // IPOPT's multipliers at this iterate in the problem's unscaled terms (n, n and m values), the
  // state that, with x, mu and the scaling below, lets a stopped solve be resumed (ocp/iterate_file.hpp SolverState):
  // filled only if the solve was asked to (IpoptOptions::capture_state) and outside the
  // restoration phase; empty otherwise. Valid only during the call.
  std::span<const double> z_lower, z_upper, lambda;
  // IPOPT's scaling of the objective and of the rows (m values), filled with the multipliers.
  double objective_scaling = 1;
  std::span<const double> constraint_scaling;
};

class Nlp {
 public:
  virtual ~Nlp() = default;

  virtual int num_variables() const = 0;
  virtual int num_constraints() const = 0;
  // Spans of n (variables) and m (constraints) values.
  virtual void variable_bounds(std::span<double> lower, std::span<double> upper) const = 0;
  virtual void constraint_bounds(std::span<double> lower, std::span<double> upper) const = 0;
  virtual void starting_point(std::span<double> x) const = 0;

  // The evaluations at x (see "Points and caching" above).
  virtual void new_point(std::span<const double> x) { (void)x; }
  virtual double objective(std::span<const double> x) = 0;
  virtual void objective_gradient(std::span<const double> x, std::span<double> gradient) = 0;
  virtual void constraints(std::span<const double> x, std::span<double> g) = 0;
  // The Jacobian dg/dx: its pattern (asked once) and its values in the pattern's order.
  virtual SparsityPattern jacobian_pattern() const = 0;
  virtual void jacobian_values(std::span<const double> x, std::span<double> values) = 0;

  // The Hessian of the Lagrangian, sigma * d2f/dx2 + sum_i lambda_i d2g_i/dx2, lower triangle only
  // (row >= col), if has_hessian(): pattern asked once, values in its order.
  virtual bool has_hessian() const { return false; }
  virtual SparsityPattern hessian_pattern() const { return {}; }
  virtual void hessian_values(std::span<const double> x, double objective_factor,
                              std::span<const double> multipliers, std::span<double> values) {
    (void)x, (void)objective_factor, (void)multipliers, (void)values;
    throw std::logic_error("Nlp::hessian_values: this problem has no Hessian");
  }

  // The variables that enter the objective or a constraint nonlinearly, ascending: every second
  // derivative of the Lagrangian lies in their rows and columns. Empty optional: not known (all
  // are taken as nonlinear). Used to keep L-BFGS to them (HessianMode::kLimitedMemoryNonlinear).
  virtual std::optional<std::vector<int>> nonlinear_variables() const { return std::nullopt; }

  // Called once per accepted iteration (iteration 0 included), before the convergence test;
  // return false to stop the solve (status "stopped by the problem"). A place to write the
  // iterate to disk every so many iterations (ocp/iterate_file.hpp).
  virtual bool on_iteration(const IterationInfo& info) {
    (void)info;
    return true;
  }

  // Names of the constraint rows and variables by range, for reports (default: one block each).
  virtual std::vector<Block> constraint_blocks() const {
    return {{"constraints", 0, num_constraints()}};
  }
  virtual std::vector<Block> variable_blocks() const { return {{"x", 0, num_variables()}}; }
  // The name of one variable or constraint row, for a diagnosis ("q[ankle_angle_r] at mesh
  // point 12"); by default its block and the offset in it ("x[12]").
  virtual std::string variable_name(int i) const { return block_entry_name(variable_blocks(), i); }
  virtual std::string constraint_name(int row) const {
    return block_entry_name(constraint_blocks(), row);
  }

 protected:
  static std::string block_entry_name(const std::vector<Block>& blocks, int i) {
    for (const Block& b : blocks)
      if (i >= b.first && i < b.first + b.count)
        return b.name + "[" + std::to_string(i - b.first) + "]";
    std::string name = "#";  // (not "#" + to_string: GCC 12's bogus -Wrestrict on it)
    name += std::to_string(i);
    return name;
  }
};

}  // namespace footbench::ocp
