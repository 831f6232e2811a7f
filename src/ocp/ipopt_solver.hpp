// IPOPT (Debian 12: 3.11.9 with MUMPS) over an Nlp (ocp/nlp.hpp).
//
// IPOPT's own console output is off by default (no banner either): footbench prints one progress
// line per iteration to IpoptOptions::progress,
//   iter   objective        inf_pr    inf_du    lg(mu)  alpha_pr  elapsed_s
//      0   1.2345678e+01    1.0e+00   2.0e-01   -1.0    0.00e+00      0.01
// (an 'r' after the iteration number marks the restoration phase), and IPOPT's full log can go
// to a file (output_file). The solve ends with a SolveResult: a status text in IPOPT's words, a
// converged flag, the final or last iterate (also after a failure or a stop), the unscaled
// constraint violation at it, iteration and evaluation counts, and the time split between the
// problem's evaluations (measured around every Nlp call) and IPOPT's own work (total minus
// evaluations minus the hooks; mostly the MUMPS factorisation).
//
// Stopping early: IPOPT's max_iter and max_cpu_time (the process CPU time, which counts every
// thread of a parallel evaluation), footbench's wall-clock budget and a user stop flag (both
// checked once per iteration), and the hooks (the problem's on_iteration, IpoptOptions::
// on_iteration) returning false.
#pragma once

#include <atomic>
#include <functional>
#include <iosfwd>
#include <limits>
#include <string>
#include <vector>

#include "ocp/ipopt_option.hpp"
#include "ocp/iterate_file.hpp"
#include "ocp/nlp.hpp"

namespace footbench::ocp {

enum class HessianMode {
  kLimitedMemory,  // L-BFGS (IPOPT hessian_approximation limited-memory), as PredSim
  kExact,          // the problem's hessian_values (Nlp::has_hessian() must be true)
  // L-BFGS in the space of Nlp::nonlinear_variables() only (IPOPT's hessian_approximation_space
  // nonlinear-variables, given the problem's list): the Hessian approximation is exactly zero in
  // the rows and columns of the variables that enter linearly, where kLimitedMemory puts its
  // sigma I. The problem must know its nonlinear variables.
  kLimitedMemoryNonlinear,
};

struct IpoptOptions {
  // The options of Wächter & Biegler 2006; Falisse et al. 2019 (PredSim's), by default.
  HessianMode hessian = HessianMode::kLimitedMemory;
  std::string mu_strategy = "adaptive";
  std::string linear_solver = "mumps";
  // MUMPS's fill-reducing ordering (IPOPT mumps_pivot_order), one of mumps_orderings(). "amf"
  // (approximate minimum fill) suits small problems. On the gait problems "scotch" (nested
  // dissection by SCOTCH) about halves IPOPT's time (docs/decisions.md), so the gait studies
  // default to it (predict/gait_study.hpp). Both are deterministic, the same problem giving the
  // same iterates in every process; SCOTCH only once it orders with one thread, which the solve
  // arranges
  // (ipopt_solver.cpp). Debian's MUMPS has no METIS: "metis" and "auto" fall back to SCOTCH there,
  // but count as not reproducible, as that depends on how MUMPS was built.
  std::string ordering = "amf";
  // How IPOPT solves its linear systems when the Hessian is L-BFGS's sigma I + V V^T (IPOPT
  // limited_memory_aug_solver): "sherman-morrison" (IPOPT's default) factorises the system with
  // sigma I and adds the low-rank part by back-solves with each of V's up to 2 x 6 columns, at
  // every iteration; "extended" puts V's columns into the one factorised system as extra rows and
  // columns instead. The same steps in exact arithmetic. On the gait problems, once the L-BFGS
  // memory holds its 6 pairs, an iteration of "extended" costs IPOPT a third less on
  // sagittal_4seg and 8-11 % less in 3D (predict/gait_prediction.cpp, docs/gait.md).
  std::string limited_memory_aug_solver = "sherman-morrison";
  double tol = 1e-4;              // IPOPT tol (scaled overall optimality error)
  double constr_viol_tol = 1e-6;  // IPOPT constr_viol_tol (unscaled)
  int max_iter = 10000;
  double max_cpu_time_s = 1e6;    // IPOPT max_cpu_time [s CPU, all threads]
  // Wall-clock budget [s], checked once per iteration (status "wall-clock budget reached").
  double max_wall_time_s = std::numeric_limits<double>::infinity();
  // Set to true from any thread (or a signal handler) to stop at the next iteration.
  const std::atomic<bool>* stop = nullptr;

  // Output. IPOPT's console output (print_level 0 = none, 5 = IPOPT's default) and its log file
  // (empty: none); footbench's progress lines go to `progress` (null: none).
  int print_level = 0;
  std::string output_file;
  int file_print_level = 5;
  std::ostream* progress = nullptr;
  // The caller's hook, after the problem's: return false to stop (status "stopped by the caller").
  std::function<bool(const IterationInfo&)> on_iteration;
  // Give the hooks IPOPT's multipliers at every accepted iteration (IterationInfo::z_lower, ...),
  // so that a hook can save a state that resume_from continues.
  bool capture_state = false;
  // Resume a stopped solve: IPOPT starts from the problem's starting point (the saved x) with
  // these multipliers and this barrier parameter (warm_start_init_point yes, mu_init = mu, the
  // warm-start pushes of x, slacks and multipliers into their bounds 1e-9 instead of 1e-3), not
  // with its default multipliers (1 for the bounds, least squares for the constraints) and
  // mu_init 0.1, which undo the progress of the stopped solve (docs/gait.md "Resuming"); and
  // with the stopped solve's scaling (nlp_scaling_method user-scaling), not the gradient-based
  // scaling at the new start, so that mu, the multipliers and the tolerances mean what they
  // meant. Only IPOPT's L-BFGS memory and its barrier strategy's history are lost.
  // Null: a cold start.
  // Sizes must match the problem (std::invalid_argument otherwise); `extra` still overrides.
  const SolverState* resume_from = nullptr;

  // Any other IPOPT option by name (applied last, so it overrides the fields above).
  IpoptOptionList extra;
};

// The orderings `IpoptOptions::ordering` takes, in IPOPT's mumps_pivot_order numbering (0 amd,
// 2 amf, 3 scotch, 4 pord, 5 metis, 6 qamd, 7 auto) and the deterministic ones.
const std::vector<std::string>& mumps_orderings();     // amd, amf, scotch, pord, metis, qamd, auto
// amd, amf, pord, qamd, and scotch unless SCOTCH_PTHREAD_NUMBER is set to more than one thread.
bool mumps_ordering_is_deterministic(const std::string& ordering);

// OpenBLAS's thread count (0: the BLAS is not OpenBLAS). The solves set it to 1 unless
// OPENBLAS_NUM_THREADS is set (ipopt_solver.cpp: spinning idle threads, rounding by core count).
int blas_threads();

// Whether the solves have told glibc's malloc to keep freed memory in the heap for reuse instead of
// returning it to the system (ipopt_solver.cpp: MUMPS's workspace, faulted in afresh at every
// factorisation otherwise). False before the first solve, off glibc, or if the user tunes malloc.
bool heap_keeps_freed_memory();

// Calls to one kind of Nlp evaluation and the wall time spent in them.
struct EvaluationCount {
  int calls = 0;
  double seconds = 0;
};

struct EvaluationStatistics {
  EvaluationCount new_point, objective, gradient, constraints, jacobian, hessian;
  double seconds() const {
    return new_point.seconds + objective.seconds + gradient.seconds + constraints.seconds +
           jacobian.seconds + hessian.seconds;
  }
};

struct SolveResult {
  bool converged = false;   // IPOPT's convergence test passed (optimal or acceptable level)
  // Ended by a limit (IPOPT's iteration or CPU-time limit, footbench's wall-clock budget) or a
  // signal, not by an IPOPT failure: the last iterate is a point to resume from.
  bool stopped = false;
  int ipopt_status = 0;     // Ipopt::ApplicationReturnStatus
  std::string status;       // IPOPT's words ("Optimal Solution Found.") or why footbench stopped
  // The final iterate (IPOPT's finalize_solution), else the last accepted one, else the start.
  std::vector<double> x;
  std::string x_source;     // "final", "last iteration" or "starting point"
  // Multipliers of the constraints and of the lower and upper variable bounds (final iterate only;
  // empty otherwise).
  std::vector<double> lambda, z_lower, z_upper;
  // With IpoptOptions::capture_state and a returned x that is the last accepted iteration's (the
  // final x is it moved into the original bounds by at most IPOPT's bound relaxation, 1e-8):
  // IPOPT's state there (multipliers, barrier parameter, scaling), as a stopped solve's
  // .last_iterate holds it, so that a solution file can start a related solve with its
  // multipliers (ocp/iterate_file.hpp). has_final_state false otherwise.
  bool has_final_state = false;
  SolverState final_state;
  // Where the dual infeasibility (IPOPT's inf_du) was largest at the last accepted iteration,
  // largest first: a variable's Lagrangian gradient or an inequality row's slack term, named by
  // Nlp::variable_name / constraint_name, in IPOPT's scaled problem (the diagnosis of a solve
  // that stalls with inf_du above its tolerance).
  struct NamedValue {
    std::string where;
    double value = 0;
  };
  std::vector<NamedValue> largest_dual_infeasibility;
  // The largest violations of the returned iterate (unscaled distance outside the row's or the
  // variable's bounds, signed: below the lower bound negative), largest first.
  std::vector<NamedValue> largest_constraint_violation;
  // IPOPT's four termination tests at the returned iterate (its SolveStatistics): the scaled
  // overall NLP error against `tol`, and the unscaled dual infeasibility, constraint violation and
  // complementarity against `dual_inf_tol`, `constr_viol_tol` and `compl_inf_tol`. IPOPT stops
  // as converged only when all four are met, so a solve that does not stop although its printed
  // (scaled) inf_pr and inf_du are below tolerance is held by one of the unscaled tests. The
  // unscaled dual infeasibility and complementarity are the scaled ones over objective_scaling.
  // Empty if IPOPT returned no statistics.
  struct TerminationTest {
    std::string option;   // "tol", "dual_inf_tol", "constr_viol_tol", "compl_inf_tol"
    std::string measure;  // "overall NLP error (scaled)", "dual infeasibility (unscaled)", ...
    double value = 0, tolerance = 0;
    bool met = false;     // value <= tolerance
  };
  std::vector<TerminationTest> termination_tests;
  // IPOPT's factor on the objective (its gradient-based scaling: 100 over the largest gradient
  // entry at the start, if that is above 100; or the resumed solve's saved one); 1 if unknown.
  double objective_scaling = 1;
  std::string ordering;              // MUMPS ordering used (IpoptOptions::ordering)
  // With an L-BFGS Hessian: IPOPT's limited_memory_aug_solver as run (IpoptOptions's, or its
  // `extra`'s if it sets it); empty with an exact Hessian.
  std::string limited_memory_aug_solver;
  double objective = 0;              // f(x)
  double constraint_violation = 0;   // max over rows and bounds of the distance outside, unscaled
  int iterations = 0;
  HessianMode hessian = HessianMode::kLimitedMemory;
  double solve_time_s = 0;       // wall time of the solve
  double evaluation_time_s = 0;  // in the problem's evaluations
  double callback_time_s = 0;    // in the hooks and the progress output
  double ipopt_time_s = 0;       // the rest: IPOPT's own work (linear algebra, line search, ...)
  // Of ipopt_time_s, the primal-dual linear systems: MUMPS's analysis, factorisations and
  // back-solves (IPOPT's PDSystemSolverTotal timer; a restoration phase's up to its last iteration).
  double linear_algebra_time_s = 0;
  EvaluationStatistics evaluations;
};

// The IPOPT options that footbench sets from settings of its own (tol, max_iter,
// hessian_approximation, mumps_pivot_order) or fixes (linear_solver mumps, sb): a study's or the
// command line's further options must not name them.
const std::vector<std::string>& ipopt_options_set_by_fields();

// Whether IPOPT takes an option (its name, type and range): empty if it does, else why not.
std::string ipopt_option_problem(const std::string& name, const IpoptOptionValue& value);

// IPOPT's text for a return status (its ApplicationReturnStatus codes).
std::string ipopt_status_text(int ipopt_status);

// The IPOPT version the program was built against ("3.11.9").
std::string ipopt_version();

// Solve from nlp.starting_point(). Throws std::invalid_argument for an option IPOPT rejects or
// exact-Hessian mode on a problem without one; rethrows an exception of the problem's.
SolveResult solve_with_ipopt(Nlp& nlp, const IpoptOptions& options);

}  // namespace footbench::ocp
