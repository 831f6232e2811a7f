// Text of the solver's progress: one line per iteration and a summary of the solve
// (ocp/ipopt_solver.hpp prints the lines to IpoptOptions::progress; callers can reuse them).
#pragma once

#include <string>
#include <vector>

#include "ocp/ipopt_solver.hpp"

#include "ocp/nlp.hpp"

namespace footbench::ocp {


// "iter   objective        inf_pr    inf_du    lg(mu)  alpha_pr  elapsed_s"
std::string progress_header();
// "  12   1.2345678e+01    1.2e-03   4.5e-02   -2.5    1.00e+00      3.21" ('r' after the
// iteration number in the restoration phase).
std::string format_progress_line(const IterationInfo& info);
// "IPOPT: Optimal Solution Found. converged, 25 iterations, objective 12, constraint violation
// 1e-09; 1.23 s = evaluations 0.40 s + IPOPT 0.80 s + hooks 0.03 s"
std::string format_summary(const SolveResult& result);
// Named values (SolveResult::largest_dual_infeasibility, largest_constraint_violation), one line
// each: "   1.234e+01  variable qddot[ankle_angle_r] at collocation point 2 of interval 7\n".
std::string format_named_values(const std::vector<SolveResult::NamedValue>& values);
// IPOPT's termination tests (SolveResult::termination_tests), one line each, the unmet first
// marked: "  compl_inf_tol     complementarity (unscaled)         1.720e-04 >  1.000e-04  NOT met\n".
std::string format_termination_tests(const SolveResult& result);

}  // namespace footbench::ocp
