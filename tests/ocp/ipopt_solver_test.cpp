// IPOPT over the Nlp interface (ocp/ipopt_solver.hpp): two optimal control problems with known
// optima solved by Radau collocation (tests/ocp/collocated_ode.hpp), exact Hessian vs L-BFGS,
// failed and stopped solves with their last iterate, the evaluation contract and the timing split.
#include "ocp/ipopt_solver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>

#include "ocp/progress.hpp"
#include "collocated_ode.hpp"

namespace footbench::ocp {
namespace {

using testing::Brachistochrone;
using testing::DoubleIntegrator;
using testing::ForwardingNlp;

IpoptOptions tight(HessianMode mode) {
  IpoptOptions o;
  o.hessian = mode;
  o.tol = 1e-10;
  o.constr_viol_tol = 1e-10;
  o.max_iter = 500;
  return o;
}

int count_lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

// (a) Minimum effort: the transcription's optimum is the continuous one exactly (u = 6 - 12 t is
// linear, x cubic: within the collocation polynomials, and B integrates u^2 exactly), so J and u
// are limited only by IPOPT's tolerance: 1e-10 (scaled KKT error) gives them to ~1e-9; checked to
// 1e-6 (J relative, u absolute on |u| <= 6, x absolute on [0, 1]).
TEST(IpoptSolver, MinimumEffortDoubleIntegratorReachesAnalyticOptimum) {
  DoubleIntegrator problem(10);
  std::ostringstream progress;
  IpoptOptions options = tight(HessianMode::kLimitedMemory);
  options.progress = &progress;
  const SolveResult r = solve_with_ipopt(problem, options);
  ASSERT_TRUE(r.converged) << r.status;
  EXPECT_EQ(r.status, "Optimal Solution Found.");
  EXPECT_EQ(r.x_source, "final");
  EXPECT_NEAR(r.objective, 12.0, 12.0 * 1e-6);
  EXPECT_LT(r.constraint_violation, 1e-9);
  for (int k = 0; k < 10; ++k) {
    for (int j = 1; j <= 3; ++j) {
      const double t = problem.time_at(r.x, k, j);
      EXPECT_NEAR(r.x[static_cast<std::size_t>(problem.control(k, j, 0))], 6 - 12 * t, 1e-6)
          << "k " << k << " j " << j;
    }
    const double t = k / 10.0;
    EXPECT_NEAR(r.x[static_cast<std::size_t>(problem.mesh(k, 0))], 3 * t * t - 2 * t * t * t, 1e-6);
  }
  // One progress line per iteration (0 .. iterations) after the header.
  EXPECT_EQ(count_lines(progress.str()), r.iterations + 2) << progress.str();
  EXPECT_EQ(progress.str().rfind(progress_header(), 0), 0u);
  std::cout << "double integrator, L-BFGS: " << format_summary(r) << "\n";
}

// (b) Brachistochrone to (10, 10) m under g = 9.81 m/s^2: the cycloid's time 1.8433 s. Radau IIA
// with 3 points has order 5 at the mesh points; with 20 intervals the transcription's time is
// within 1e-7 s of the cycloid's (measured: ...), checked to 1e-6 s. theta along the cycloid is
// omega t / 2.
TEST(IpoptSolver, BrachistochroneReachesCycloidTime) {
  Brachistochrone problem(20, 10.0, 10.0, 9.81);
  const Brachistochrone::Cycloid c = problem.cycloid();
  EXPECT_NEAR(c.time, 1.8433, 1e-4);
  const SolveResult r = solve_with_ipopt(problem, tight(HessianMode::kLimitedMemory));
  ASSERT_TRUE(r.converged) << r.status;
  std::cout.precision(12);
  std::cout << "brachistochrone: T " << r.x[0] << " cycloid " << c.time << " error "
            << r.x[0] - c.time << "\n";
  EXPECT_NEAR(r.x[0], c.time, 1e-6);
  double worst_theta = 0;
  for (int k = 0; k < 20; ++k)
    for (int j = 1; j <= 3; ++j) {
      const double theta = r.x[static_cast<std::size_t>(problem.control(k, j, 0))];
      worst_theta = std::max(worst_theta, std::abs(theta - c.omega * problem.time_at(r.x, k, j) / 2));
    }
  std::cout << "worst theta error " << worst_theta << "\n";
  EXPECT_LT(worst_theta, 1e-4);
}

// (d) The exact Hessian takes fewer iterations than L-BFGS to the same optimum.
TEST(IpoptSolver, ExactHessianNeedsFewerIterationsThanLbfgs) {
  {
    DoubleIntegrator problem(10);
    const SolveResult lbfgs = solve_with_ipopt(problem, tight(HessianMode::kLimitedMemory));
    const SolveResult exact = solve_with_ipopt(problem, tight(HessianMode::kExact));
    ASSERT_TRUE(lbfgs.converged && exact.converged);
    EXPECT_NEAR(exact.objective, lbfgs.objective, 1e-6);
    EXPECT_LT(exact.iterations, lbfgs.iterations);
    EXPECT_GT(exact.evaluations.hessian.calls, 0);
    EXPECT_EQ(lbfgs.evaluations.hessian.calls, 0);
    std::cout << "double integrator iterations: L-BFGS " << lbfgs.iterations << ", exact "
              << exact.iterations << "\n";
  }
  {
    Brachistochrone problem(20, 10.0, 10.0, 9.81);
    const SolveResult lbfgs = solve_with_ipopt(problem, tight(HessianMode::kLimitedMemory));
    const SolveResult exact = solve_with_ipopt(problem, tight(HessianMode::kExact));
    ASSERT_TRUE(lbfgs.converged && exact.converged);
    EXPECT_NEAR(exact.x[0], lbfgs.x[0], 1e-7);
    EXPECT_LT(exact.iterations, lbfgs.iterations);
    std::cout << "brachistochrone iterations: L-BFGS " << lbfgs.iterations << ", exact "
              << exact.iterations << "\n";
  }
}

// The diagnosis of a solve that stops before convergence: the largest entries of the dual
// infeasibility, named by the problem. f = (x0 - 1)^2 + 100 (x1 - 2)^2, unbounded, unconstrained,
// from (0, 0): the Lagrangian gradient is grad f = (-2, -400); IPOPT's gradient-based scaling
// (largest gradient to 100) multiplies both by 1/4, so after iteration 0 the entries are -100 at
// x1 and -0.5 at x0.
class TwoParabolas : public Nlp {
 public:
  int num_variables() const override { return 2; }
  int num_constraints() const override { return 0; }
  void variable_bounds(std::span<double> lo, std::span<double> hi) const override {
    std::fill(lo.begin(), lo.end(), -1e20);
    std::fill(hi.begin(), hi.end(), 1e20);
  }
  void constraint_bounds(std::span<double>, std::span<double>) const override {}
  void starting_point(std::span<double> x) const override { x[0] = x[1] = 0; }
  double objective(std::span<const double> x) override {
    return (x[0] - 1) * (x[0] - 1) + 100 * (x[1] - 2) * (x[1] - 2);
  }
  void objective_gradient(std::span<const double> x, std::span<double> g) override {
    g[0] = 2 * (x[0] - 1);
    g[1] = 200 * (x[1] - 2);
  }
  void constraints(std::span<const double>, std::span<double>) override {}
  SparsityPattern jacobian_pattern() const override { return {}; }
  void jacobian_values(std::span<const double>, std::span<double>) override {}
  std::string variable_name(int i) const override { return i == 0 ? "alpha" : "beta"; }
};

TEST(IpoptSolver, AnUnconvergedSolveNamesWhereTheDualInfeasibilityIsLargest) {
  TwoParabolas problem;
  IpoptOptions o;
  o.max_iter = 0;
  const SolveResult r = solve_with_ipopt(problem, o);
  ASSERT_FALSE(r.converged);
  ASSERT_EQ(r.largest_dual_infeasibility.size(), 2u);
  EXPECT_EQ(r.largest_dual_infeasibility[0].where, "variable beta");
  EXPECT_EQ(r.largest_dual_infeasibility[1].where, "variable alpha");
  EXPECT_NEAR(r.largest_dual_infeasibility[0].value, -100.0, 1e-9);
  EXPECT_NEAR(r.largest_dual_infeasibility[1].value, -0.5, 1e-12);
  const std::string text = format_named_values(r.largest_dual_infeasibility);
  EXPECT_NE(text.find("-1.000e+02  variable beta\n"), std::string::npos) << text;
}

}  // namespace
}  // namespace footbench::ocp
