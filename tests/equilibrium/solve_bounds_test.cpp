// Every solve is bounded (SolveOptions, equilibrium/static_solver.hpp): a point that hits a bound
// fails with that bound as its reason, and the points after the sweep's budget, or after a run of
// failures, fail as "not attempted". Loads of 1e6 N and more cannot be carried (the tibia sits on
// its lower height bound, D'Hondt et al. 2024 static tests), so every such point fails.
#include <gtest/gtest.h>

#include "equilibrium/static_solver.hpp"
#include "experiments/experiment.hpp"
#include "model/load_model.hpp"

namespace footbench {
namespace {

struct Ker {
  Model model = load_model(default_model_path());
  Experiment ker = load_experiment(experiment_path("ker1987"));
  StaticCase intact() const { return make_static_case(model, ker, *ker.find_case("1_intact_natali")); }
};

const Ker& ker() {
  static const Ker k;
  return k;
}

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

TEST(SolveBounds, APointStopsAtItsIterationBudget) {
  SolveOptions o;
  o.max_point_iterations = 30;
  const StaticSolver solver(ker().model, ker().intact(), o);
  const auto points = solver.sweep({300, 1e6});
  ASSERT_TRUE(points[0].converged) << points[0].status;
  EXPECT_FALSE(points[1].converged);
  EXPECT_TRUE(starts_with(points[1].status, "gave up after ")) << points[1].status;
  EXPECT_NE(points[1].status.find("LM iterations (the point's budget)"), std::string::npos) << points[1].status;
  // The budget counts every solve of the point, sub-steps included; one solve may end its
  // iteration (Ceres counts the starting point as iteration 0).
  EXPECT_LE(points[1].iterations, o.max_point_iterations + 1 + o.max_iterations);
}

TEST(SolveBounds, APointStopsAtItsSubstepBudget) {
  SolveOptions o;
  o.max_substeps = 3;
  o.max_substep_depth = 100;
  const StaticSolver solver(ker().model, ker().intact(), o);
  const auto points = solver.sweep({300, 1e6});
  EXPECT_FALSE(points[1].converged);
  EXPECT_EQ(points[1].substeps, 3);
  EXPECT_TRUE(starts_with(points[1].status, "gave up after 3 sub-steps: ")) << points[1].status;
}

TEST(SolveBounds, APointStopsAtItsTimeBudget) {
  SolveOptions o;
  o.point_time_budget_s = 1e-9;  // used up by the first solve
  const StaticSolver solver(ker().model, ker().intact(), o);
  const auto points = solver.sweep({300, 1e6});
  EXPECT_FALSE(points[1].converged);
  EXPECT_NE(points[1].status.find("(the point's time budget)"), std::string::npos) << points[1].status;
  EXPECT_EQ(points[1].substeps, 0);
}

TEST(SolveBounds, PointsAfterTheSweepsTimeBudgetAreNotAttempted) {
  SolveOptions o;
  o.sweep_time_budget_s = 0;
  const StaticSolver solver(ker().model, ker().intact(), o);
  const auto points = solver.sweep({0, 300});
  for (const PointResult& p : points) {
    EXPECT_FALSE(p.converged);
    EXPECT_EQ(p.status, "not attempted: the sweep's time budget of 0 s was used up");
    EXPECT_EQ(p.x.size(), static_cast<std::size_t>(solver.layout().size));
  }
}

TEST(SolveBounds, AfterARunOfFailuresTheRestIsNotAttempted) {
  SolveOptions o;
  o.max_substep_depth = 0;
  o.max_consecutive_failures = 2;
  const StaticSolver solver(ker().model, ker().intact(), o);
  const auto points = solver.sweep({300, 1e6, 2e6, 3e6, 4e6});
  ASSERT_EQ(points.size(), 5u);
  EXPECT_TRUE(points[0].converged);
  EXPECT_FALSE(points[1].converged);
  EXPECT_FALSE(starts_with(points[1].status, "not attempted")) << points[1].status;
  EXPECT_FALSE(starts_with(points[2].status, "not attempted")) << points[2].status;
  for (int i : {3, 4}) {
    EXPECT_FALSE(points[i].converged);
    EXPECT_EQ(points[i].status, "not attempted: the 2 loads before it failed");
    EXPECT_EQ(points[i].iterations, 0);
  }
}

TEST(SolveBounds, DefaultsLeaveTheNominalSweepAlone) {
  // The nominal Ker intact sweep converges everywhere within a few iterations and no sub-steps.
  const StaticSolver solver(ker().model, ker().intact());
  const auto points = solver.sweep(ker().ker.find_case("1_intact_natali")->loads);
  for (const PointResult& p : points) {
    EXPECT_TRUE(p.converged) << p.load << ": " << p.status;
    EXPECT_LE(p.iterations, 10);
    EXPECT_EQ(p.substeps, 0);
  }
}

}  // namespace
}  // namespace footbench
