// The paper's own formulation (minimise the horizontal offset of the ankle / midtarsal centre
// subject to the equilibrium equations; D'Hondt et al. 2024 static tests) solved with NLopt SLSQP
// reaches the same pose as the Ceres root-find (static_solver.hpp), at a few loads of each
// experiment.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include "equilibrium/nlopt_crosscheck.hpp"
#include "experiments/experiment.hpp"
#include "model/load_model.hpp"

namespace footbench {
namespace {

// Tolerances on the pose, NLopt vs Ceres (see the report of each run printed below). Both solve
// the same equations: Ceres to residuals < 1e-6 N / N m, SLSQP to its constraint tolerance
// (1e-10 of the scaled rows: 1e-8 N on the vertical row, 1e-10 N m on moments). Measured
// differences are printed; the tolerances are the brief's targets, which SLSQP reaches.
constexpr double kAngleTolerance = 1e-5;  // rad
constexpr double kTyTolerance = 1e-6;     // m

struct CaseSetup {
  std::shared_ptr<const Model> model;
  std::unique_ptr<StaticSolver> solver;
};

// The model and static case of one experiment case, as the runner builds them (the case's
// plantar fascia law and model overrides applied).
CaseSetup make_case_setup(const std::string& experiment, const std::string& case_name) {
  const Experiment e = load_experiment(experiment_path(experiment));
  const ExperimentCase* c = e.find_case(case_name);
  EXPECT_NE(c, nullptr) << case_name;
  std::vector<std::string> overrides;
  if (c->plantar_fascia_law != "none")
    overrides.push_back("plantar_fascia.law=\"" + c->plantar_fascia_law + "\"");
  overrides.insert(overrides.end(), c->model_overrides.begin(), c->model_overrides.end());
  CaseSetup s;
  s.model = std::make_shared<const Model>(load_model(default_model_path(), overrides));
  s.solver = std::make_unique<StaticSolver>(*s.model, make_static_case(*s.model, e, *c));
  return s;
}

// Ceres along the case's own loads up to `load` (the paper's continuation), then SLSQP from the
// perturbed Ceres solution (or from the paper's initial guess), and the pose compared.
void cross_check(const std::string& experiment, const std::string& case_name, double load,
                 bool from_initial_guess = false) {
  const CaseSetup s = make_case_setup(experiment, case_name);
  const Experiment e = load_experiment(experiment_path(experiment));
  std::vector<double> loads;
  for (double l : e.find_case(case_name)->loads)
    if (l <= load) loads.push_back(l);
  ASSERT_EQ(loads.back(), load);
  const auto points = s.solver->sweep(loads);
  const PointResult& ceres = points.back();
  ASSERT_TRUE(ceres.converged) << ceres.status;

  const NloptCrossCheck xc(*s.solver);
  const std::vector<double> x0 = from_initial_guess ? s.solver->initial_guess() : xc.perturbed(ceres.x);
  const CrossCheckResult r = xc.solve(load, x0);
  EXPECT_TRUE(r.success) << r.status;

  const StaticLayout& L = s.solver->layout();
  double worst_angle = 0, d_ty = 0, worst_start = 0;
  for (std::size_t k = 0; k < L.free_coordinates.size(); ++k) {
    const double d = std::abs(r.x[k] - ceres.x[k]);
    worst_start = std::max(worst_start, std::abs(x0[k] - ceres.x[k]));
    if (L.free_coordinates[k] == L.c.ty) {
      d_ty = d;
      EXPECT_LT(d, kTyTolerance) << "tibia_ty";
    } else {
      worst_angle = std::max(worst_angle, d);
      EXPECT_LT(d, kAngleTolerance) << s.model->coordinates[L.free_coordinates[k]].name;
    }
  }
  double worst_tendon = 0;
  for (std::size_t k = 0; k < L.muscles.size(); ++k)
    worst_tendon = std::max(worst_tendon, std::abs(r.x[L.first_muscle + k] - ceres.x[L.first_muscle + k]));
  // The equality constraints hold at the end: within 1e-6 N / N m like the Ceres solve.
  EXPECT_LT(r.residual_max_N, 1e-6);
  EXPECT_LT(r.residual_max_Nm, 1e-6);
  EXPECT_LT(r.objective_m2, 1e-16);  // offset < 1e-8 m
  std::cout << "[ nlopt ] " << experiment << "/" << case_name << " at " << load << " N from "
            << (from_initial_guess ? "the paper's initial guess" : "perturbed Ceres") << " (start off by "
            << worst_start << "): " << r.status << ", " << r.evaluations << " evaluations, "
            << r.time_ms << " ms; |d ty| " << d_ty << " m, max |d angle| " << worst_angle
            << " rad, max |d F~T| " << worst_tendon << ", residuals " << r.residual_max_N << " N, "
            << r.residual_max_Nm << " N m, offset " << std::sqrt(r.objective_m2) << " m\n";
}

TEST(NloptSlsqpCrossCheck, KerIntactAt300N) { cross_check("ker1987", "1_intact_natali", 300); }
TEST(NloptSlsqpCrossCheck, KerIntactAt1000N) { cross_check("ker1987", "1_intact_natali", 1000); }
TEST(NloptSlsqpCrossCheck, YawarToe15At500N) { cross_check("yawar2021", "toe15", 500); }
TEST(NloptSlsqpCrossCheck, WelteBaselinePlus30At300N) {
  // Activation 0.01: the objective is the midtarsal centre below the knee.
  cross_check("welte2018", "baseline_toe_plus30", 300);
}

// The bounds are the Ceres solve's (D'Hondt et al. 2024 static tests): ty in [0.40, 0.55] m, tilt
// in [-20, 0] deg, ...
TEST(NloptSlsqpCrossCheck, UsesTheSpecBounds) {
  const CaseSetup s = make_case_setup("ker1987", "1_intact_natali");
  const NloptCrossCheck xc(*s.solver);
  const StaticLayout& L = s.solver->layout();
  const double deg = 3.14159265358979323846 / 180.0;
  for (std::size_t k = 0; k < L.free_coordinates.size(); ++k) {
    const int j = L.free_coordinates[k];
    if (j == L.c.ty) {
      EXPECT_DOUBLE_EQ(xc.lower_bounds()[k], 0.40);
      EXPECT_DOUBLE_EQ(xc.upper_bounds()[k], 0.55);
    } else if (j == L.c.tilt) {
      EXPECT_NEAR(xc.lower_bounds()[k], -20 * deg, 1e-9);
      EXPECT_NEAR(xc.upper_bounds()[k], 0.0, 1e-12);
    } else if (j == L.c.list) {
      EXPECT_NEAR(xc.lower_bounds()[k], -5 * deg, 1e-9);
      EXPECT_NEAR(xc.upper_bounds()[k], 5 * deg, 1e-9);
    }
  }
  EXPECT_EQ(xc.upper_bounds()[L.first_muscle], 5.0);
  EXPECT_TRUE(std::isinf(xc.lower_bounds()[L.toe_torque]));
}

}  // namespace
}  // namespace footbench
