// The structured Jacobian the solver uses (static_problem.hpp static_residuals_and_jacobian: pose
// unknowns by Jets of width 8, tendon forces analytically) against forward-mode autodiff with one
// Jet slot per unknown through the same static_residuals, at solved points of three kinds of
// case: Ker intact (activation 0, toes coupled), Welte +30 deg with activation 0.01 (every muscle
// active) and the toes held at a fixed orientation (q_mtp an unknown, toe row present). Both are
// exact derivatives of the same code; they differ only in the order of the floating-point
// operations (F_k Q_k summed after the path instead of inside it), so 1e-9 relative to the
// largest entry of the row is a rounding bound, while a missing column or chain-rule term would
// be off by O(1).
#include <gtest/gtest.h>

#include <ceres/jet.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include "equilibrium/static_solver.hpp"
#include "experiments/experiment.hpp"
#include "model/load_model.hpp"

namespace footbench {
namespace {

void compare_at_solved_points(const std::string& experiment, const std::string& case_name,
                              ToeHold hold = ToeHold::kCoupled) {
  const Model m = load_model(default_model_path());
  const Experiment e = load_experiment(experiment_path(experiment));
  StaticCase c = make_static_case(m, e, *e.find_case(case_name));
  c.toe_hold = hold;
  const StaticSolver solver(m, c);
  const StaticLayout& L = solver.layout();
  constexpr int N = 24;
  ASSERT_LE(L.size, N);
  double worst = 0;
  for (const PointResult& p : solver.sweep({10, 300, 900})) {
    ASSERT_TRUE(p.converged) << p.load << " N: " << p.status;
    using Jet = ceres::Jet<double, N>;
    std::vector<Jet> xj(L.size), rj(L.size);
    for (int k = 0; k < L.size; ++k) xj[k] = Jet(p.x[k], k);
    StaticWorkspace<Jet> wsj;
    static_residuals(m, c, L, p.load, xj.data(), rj.data(), wsj);

    std::vector<double> r(L.size), J(static_cast<std::size_t>(L.size) * L.size);
    StaticWorkspace<PoseJet> ws;
    static_residuals_and_jacobian(m, c, L, p.load, p.x.data(), r.data(), J.data(), ws);
    for (int i = 0; i < L.size; ++i) {
      EXPECT_NEAR(r[i], rj[i].a, 1e-12 * std::max(1.0, std::abs(rj[i].a))) << "row " << i;
      double row_max = 1.0;
      for (int k = 0; k < L.size; ++k) row_max = std::max(row_max, std::abs(rj[i].v[k]));
      for (int k = 0; k < L.size; ++k) {
        const double err = std::abs(J[i * L.size + k] - rj[i].v[k]) / row_max;
        worst = std::max(worst, err);
        EXPECT_LT(err, 1e-9) << experiment << "/" << case_name << " at " << p.load << " N, row "
                             << i << " col " << k << ": structured " << J[i * L.size + k]
                             << ", autodiff " << rj[i].v[k];
      }
    }
  }
  std::cout << "[ structured jacobian ] " << experiment << "/" << case_name
            << (hold == ToeHold::kFixedOrientation ? " (toes fixed)" : "") << ": " << L.size
            << " unknowns, worst relative difference " << worst << "\n";
}

TEST(StructuredJacobian, MatchesFullAutodiffKerIntact) { compare_at_solved_points("ker1987", "1_intact_natali"); }
TEST(StructuredJacobian, MatchesFullAutodiffWelteActivated) {
  compare_at_solved_points("welte2018", "baseline_toe_plus30");
}
TEST(StructuredJacobian, MatchesFullAutodiffToesFixed) {
  compare_at_solved_points("yawar2021", "toe15", ToeHold::kFixedOrientation);
}

// The solver reaches the same points with either Jacobian (SolveOptions::jacobian).
TEST(StructuredJacobian, SolverReachesTheSamePointsAsWithFullAutodiff) {
  const Model m = load_model(default_model_path());
  const Experiment e = load_experiment(experiment_path("welte2018"));
  const StaticCase c = make_static_case(m, e, *e.find_case("baseline_toe_minus30"));
  SolveOptions autodiff;
  autodiff.jacobian = JacobianMethod::kAutoDiff;
  const auto a = StaticSolver(m, c).sweep({10, 100, 300, 600});
  const auto b = StaticSolver(m, c, autodiff).sweep({10, 100, 300, 600});
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_TRUE(a[i].converged && b[i].converged) << a[i].status << " / " << b[i].status;
    // Both stop at |r| < 1e-10; through the stiffnesses (>= 1e4 N/m, >= 10 N m/rad) that fixes
    // lengths to 1e-14 m and angles to 1e-11 rad: 1e-9 on every unknown (m, rad, F~) has margin.
    for (std::size_t k = 0; k < a[i].x.size(); ++k)
      EXPECT_NEAR(a[i].x[k], b[i].x[k], 1e-9) << "load " << a[i].load << " N, unknown " << k;
  }
}

}  // namespace
}  // namespace footbench
