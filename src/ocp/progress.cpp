#include "ocp/progress.hpp"

#include <cmath>
#include <cstdio>

#include "ocp/ipopt_solver.hpp"

namespace footbench::ocp {

std::string progress_header() {
  return "iter   objective        inf_pr    inf_du    lg(mu)  alpha_pr  elapsed_s";
}

std::string format_progress_line(const IterationInfo& info) {
  char line[128];
  const double lg_mu = info.mu > 0 ? std::log10(info.mu) : -99.0;
  std::snprintf(line, sizeof line, "%4d%c  %15.8e  %8.1e  %8.1e  %5.1f  %9.2e  %9.2f", info.iteration,
                info.restoration ? 'r' : ' ', info.objective, info.inf_pr, info.inf_du, lg_mu,
                info.alpha_pr, info.elapsed_s);
  return line;
}

std::string format_summary(const SolveResult& r) {
  char line[384];
  std::snprintf(line, sizeof line,
                "IPOPT: %s %s, %d iterations, objective %.10g, constraint violation %.3g; "
                "%.3f s = evaluations %.3f s + IPOPT %.3f s (linear systems %.3f s) + hooks %.3f s",
                r.status.c_str(), r.converged ? "converged" : "NOT converged", r.iterations,
                r.objective, r.constraint_violation, r.solve_time_s, r.evaluation_time_s,
                r.ipopt_time_s, r.linear_algebra_time_s, r.callback_time_s);
  return line;
}

std::string format_named_values(const std::vector<SolveResult::NamedValue>& entries) {
  std::string text;
  for (const SolveResult::NamedValue& e : entries) {
    char value[32];
    std::snprintf(value, sizeof value, "%10.3e  ", e.value);
    text += "  " + std::string(value) + e.where + "\n";
  }
  return text;
}

std::string format_termination_tests(const SolveResult& r) {
  std::string text;
  for (const bool met : {false, true})
    for (const SolveResult::TerminationTest& t : r.termination_tests) {
      if (t.met != met) continue;
      char line[160];
      std::snprintf(line, sizeof line, "  %-16s  %-32s  %10.3e %s %9.3e  %s\n", t.option.c_str(),
                    t.measure.c_str(), t.value, t.met ? "<=" : "> ", t.tolerance, t.met ? "met" : "NOT met");
      text += line;
    }
  return text;
}

}  // namespace footbench::ocp
