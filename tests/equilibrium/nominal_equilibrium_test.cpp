// The static equilibrium of the nominal model (models/dhondt2024_4seg.toml) solved by the real
// StaticSolver: checks that do not trust the solver's own residuals.
//   - whole-chain vertical balance: the sum of the contact forces equals load + total weight
//     (D'Hondt et al. 2024 static tests: 4.80 kg, 47.08 N) and the virtual-work check of every
//     balance;
//   - the paper's horizontal condition at activation 0 (ankle centre below the knee => tibia
//     vertical: tilt = list = 0, the tibia has no other offset, D'Hondt et al. 2024 static tests);
//   - how the toes are held: q_mtp = theta - 0.4751 q_mtj (paper), or the toes segment pitched at
//     theta (toe_hold = fixed_orientation);
//   - the residual Jacobian Ceres uses (autodiff through static_residuals) against central finite
//     differences at a solved point;
//   - a solve that cannot succeed is reported as failed, with its reason, and kept.
#include <gtest/gtest.h>

#include <ceres/jet.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include "equilibrium/static_solver.hpp"
#include "experiments/experiment.hpp"
#include "experiments/runner.hpp"
#include "model/load_model.hpp"
#include "../temp_path.hpp"

namespace footbench {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Nominal {
  Model model = load_model(default_model_path());
  Experiment ker = load_experiment(experiment_path("ker1987"));
  StaticCase case_of(const std::string& name) const {
    return make_static_case(model, ker, *ker.find_case(name));
  }
};

const Nominal& nominal() {
  static const Nominal n;
  return n;
}

double total_weight(const Model& m) {
  double w = 0;
  for (const Body& b : m.bodies)
    if (!b.is_frame) w += b.mass * -m.gravity.y();
  return w;
}

// A short Ker case-1 sweep (all tissues, Natali fascia, toes 0, activation 0), solved once.
struct KerSweep {
  StaticSolver solver{nominal().model, nominal().case_of("1_intact_natali")};
  std::vector<double> loads = {0, 100, 300, 600, 1000};
  std::vector<PointResult> points = solver.sweep(loads);
  std::vector<OutputRow> rows;
  KerSweep() {
    for (const PointResult& p : points) rows.push_back(evaluate_point(nominal().model, solver, p));
  }
};

const KerSweep& ker_sweep() {
  static const KerSweep s;
  return s;
}

TEST(NominalModelWeight, IsTheSpecsFourPointEightKilograms) {
  // D'Hondt et al. 2024 static tests: tibia 3.0056, talus 0.1146, calcn 0.6123, midfoot 0.2955,
  // forefoot 0.4988, toes 0.2742 kg; gravity 9.80665 => 4.8010 kg, 47.08 N (rounded).
  const Model& m = nominal().model;
  double mass = 0;
  for (const Body& b : m.bodies)
    if (!b.is_frame) mass += b.mass;
  EXPECT_NEAR(mass, 4.8010, 5e-4);  // six masses each rounded to 1e-4 kg
  EXPECT_NEAR(total_weight(m), 47.08, 0.005);
}

TEST(KerIntactSweep, GroundCarriesLoadPlusWeight) {
  const KerSweep& s = ker_sweep();
  const double W = total_weight(nominal().model);
  ASSERT_EQ(s.rows.size(), s.loads.size());
  for (std::size_t i = 0; i < s.rows.size(); ++i) {
    ASSERT_TRUE(s.points[i].converged) << s.loads[i] << " N: " << s.points[i].status;
    // 1e-6 N: the solver's force tolerance on the vertical tibia row (loads <= 1000 N).
    EXPECT_NEAR(s.rows[i].get("ground_reaction_N"), s.loads[i] + W, 1e-6) << s.loads[i] << " N";
    // The heel and forefoot spheres share it (both pairs loaded once the foot stands).
    double sum = 0;
    for (const ContactSphere& sp : nominal().model.contact_spheres)
      if (sp.in_static_tests) sum += s.rows[i].get("contact_" + sp.name + "_N");
    EXPECT_NEAR(sum, s.rows[i].get("ground_reaction_N"), 1e-9 * (1 + sum));
  }
}

TEST(KerIntactSweep, VirtualWorkCheckOfEveryBalanceIsBelowTenMicroNewtonMetres) {
  // free_body_max_Nm recomputes every generalized force by finite differences of positions and
  // lengths (virtual work), independently of the analytic Jacobians: 1e-5 N m covers the solver's
  // 1e-6 N m plus the O(h^2) differencing error (h = 1e-6).
  const KerSweep& s = ker_sweep();
  for (std::size_t i = 0; i < s.rows.size(); ++i) {
    EXPECT_LT(s.rows[i].get("free_body_max_Nm"), 1e-5) << s.loads[i] << " N";
    EXPECT_LT(std::abs(s.rows[i].get("free_body_vertical_N")), 1e-6) << s.loads[i] << " N";
  }
}

TEST(KerIntactSweep, PaperHorizontalConditionAtActivationZeroKeepsTheTibiaVertical) {
  // Activation 0: the ankle centre lies straight below the knee (tibia origin); the ankle sits on
  // the tibia's own y axis, so this is tilt = list = 0. The solver's offset tolerance is 1e-9 m on
  // a 0.40 m lever, i.e. 2.5e-9 rad: 1e-9 rad holds (the residual is far below its tolerance).
  const KerSweep& s = ker_sweep();
  for (std::size_t i = 0; i < s.rows.size(); ++i) {
    EXPECT_NEAR(s.rows[i].get("q_tibia_tilt_rad"), 0.0, 1e-9) << s.loads[i] << " N";
    EXPECT_NEAR(s.rows[i].get("q_tibia_list_rad"), 0.0, 1e-9) << s.loads[i] << " N";
  }
}

TEST(KerIntactSweep, ArchFlattensAndTibiaDescendsWithLoad) {
  // Physical direction of the deformation: more load, lower tibia, longer arch, more fascia force.
  const KerSweep& s = ker_sweep();
  for (std::size_t i = 1; i < s.rows.size(); ++i) {
    EXPECT_LT(s.rows[i].get("tibia_ty_m"), s.rows[i - 1].get("tibia_ty_m"));
    EXPECT_GT(s.rows[i].get("arch_length_mm"), s.rows[i - 1].get("arch_length_mm"));
    EXPECT_GT(s.rows[i].get("plantar_fascia_force_N"), s.rows[i - 1].get("plantar_fascia_force_N"));
  }
}

// Toes held as in the paper at theta = 15 deg (Yawar toe15 setting).
TEST(ToeHold, CoupledToesFollowThePapersFormulaExactly) {
  StaticCase c = nominal().case_of("1_intact_natali");
  c.toe_angle = 15 * kDeg;
  const StaticSolver solver(nominal().model, c);
  const auto points = solver.sweep({10, 500});
  for (const PointResult& p : points) {
    ASSERT_TRUE(p.converged) << p.status;
    const OutputRow r = evaluate_point(nominal().model, solver, p);
    // Set by fill_coordinates from the formula: equal to rounding (1e-15 rad).
    EXPECT_NEAR(r.get("q_mtp_angle_r_rad"), 15 * kDeg - 0.4751 * r.get("q_mtj_angle_r_rad"), 1e-15);
    // It is only the paper's approximation of the toe angle: the real pitch differs.
    EXPECT_GT(std::abs(r.get("toe_pitch_rad") - 15 * kDeg), 1e-4);
  }
}

TEST(ToeHold, FixedOrientationHoldsTheToePitchAtTheta) {
  for (double theta_deg : {-30.0, 15.0}) {
    StaticCase c = nominal().case_of("1_intact_natali");
    c.toe_angle = theta_deg * kDeg;
    c.toe_hold = ToeHold::kFixedOrientation;
    const StaticSolver solver(nominal().model, c);
    const auto points = solver.sweep({10, 300, 600});
    for (const PointResult& p : points) {
      ASSERT_TRUE(p.converged) << theta_deg << " deg, " << p.load << " N: " << p.status;
      const OutputRow r = evaluate_point(nominal().model, solver, p);
      // The toe row is held to 1e-9 rad by the solver's offset tolerance.
      EXPECT_NEAR(r.get("toe_pitch_rad"), theta_deg * kDeg, 1e-9) << p.load << " N";
    }
  }
}

// d r / d x by Ceres Jets (what the solver uses) against central differences of the double
// residuals, at the solved 600 N point of the Ker sweep.
TEST(StaticResidualJacobian, AutodiffMatchesCentralDifferencesAtASolvedPoint) {
  const KerSweep& s = ker_sweep();
  const StaticSolver& solver = s.solver;
  const StaticLayout& L = solver.layout();
  const PointResult& p = s.points[3];
  ASSERT_EQ(p.load, 600.0);
  constexpr int N = 24;
  ASSERT_LE(L.size, N);
  using J = ceres::Jet<double, N>;
  std::vector<J> xj(L.size), rj(L.size);
  for (int k = 0; k < L.size; ++k) xj[k] = J(p.x[k], k);
  StaticWorkspace<J> ws;
  static_residuals(solver.model(), solver.static_case(), L, p.load, xj.data(), rj.data(), ws);
  const double h = 1e-6;
  double worst = 0;
  int worst_row = -1, worst_col = -1;
  for (int k = 0; k < L.size; ++k) {
    std::vector<double> xp = p.x, xm = p.x;
    xp[k] += h;
    xm[k] -= h;
    const std::vector<double> rp = solver.residuals(p.load, xp), rm = solver.residuals(p.load, xm);
    for (int i = 0; i < L.size; ++i) {
      const double fd = (rp[i] - rm[i]) / (2 * h);
      const double ad = rj[i].v[k];
      // Rounding of the differences: eps |r| / h with |r| up to ~1e3 N before cancellation
      // (~1e-7); truncation h^2 |r'''| / 6, small for these smooth laws: 1e-5 relative to
      // max(1, |J|) bounds both with margin, while a wrong term (a missing chain-rule factor,
      // a sign) is off by O(|J|).
      const double err = std::abs(fd - ad) / std::max(1.0, std::abs(ad));
      if (err > worst) worst = err, worst_row = i, worst_col = k;
      EXPECT_LT(err, 1e-5) << "row " << i << " col " << k << ": autodiff " << ad << ", fd " << fd;
    }
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
  std::cout << "[ jacobian ] worst relative difference " << worst << " at row " << worst_row
            << ", col " << worst_col << "\n";
}

// --- Failures are reported, never dropped ----------------------------------------------------

TEST(SolveThatCannotSucceed, OneIterationIsReportedFailedWithItsReason) {
  SolveOptions o;
  o.max_iterations = 1;
  const StaticSolver solver(nominal().model, nominal().case_of("1_intact_natali"), o);
  const PointResult p = solver.solve(1000, solver.initial_guess());
  EXPECT_FALSE(p.converged);
  EXPECT_FALSE(p.status.empty());
  EXPECT_NE(p.status, "converged");
  EXPECT_EQ(p.x.size(), static_cast<std::size_t>(solver.layout().size));
}

TEST(SolveThatCannotSucceed, LoadBeyondTheTibiaHeightBoundIsKeptAsFailedInTheSweep) {
  // 1e6 N would push the tibia below ty = 0.40 m (the static tests' lower bound, D'Hondt et al.
  // 2024 static tests): the bounded solve stops on the bound with the vertical balance unmet.
  SolveOptions o;
  o.max_substep_depth = 1;  // keep the test fast: two bisections are enough to fail
  const StaticSolver solver(nominal().model, nominal().case_of("1_intact_natali"), o);
  const std::vector<double> loads = {300, 1.0e6, 1.1e6};
  const auto points = solver.sweep(loads);
  ASSERT_EQ(points.size(), loads.size());
  EXPECT_TRUE(points[0].converged) << points[0].status;
  for (std::size_t i = 1; i < points.size(); ++i) {
    EXPECT_EQ(points[i].load, loads[i]);
    EXPECT_FALSE(points[i].converged);
    EXPECT_FALSE(points[i].status.empty());
    EXPECT_NE(points[i].status, "converged");
    EXPECT_NEAR(points[i].x[0], 0.40, 1e-9) << "tibia_ty should sit on its lower bound";
  }
}

TEST(SolveThatCannotSucceed, RunnerKeepsTheFailedPointInItsRowsAndCsv) {
  const std::string text = R"(format = "footbench-experiment-1"
name = "overload"
title = "one case with a load the rig cannot carry"
source = "tests/equilibrium"
measure = "elongation"

[defaults]
toe_angle_deg = 0.0
activation = 0.0
plantar_fascia_law = "PlantarFasciaNatali2010"
removed_muscles = []
removed_ligament_groups = []

[[cases]]
name = "overload"
label = "300 N then 1e6 N"
reference = "none"
loads_N = [300, 1.0e6]
)";
  const Experiment e = load_experiment_from_string(text, "overload.toml");
  RunSettings settings;
  settings.solve.max_substep_depth = 1;
  settings.threads = 1;
  const ExperimentResult r = run_experiment(e, settings);
  ASSERT_EQ(r.cases.size(), 1u);
  const CaseResult& cr = r.cases[0];
  ASSERT_EQ(cr.points.size(), 2u);
  ASSERT_EQ(cr.rows.size(), 2u);
  EXPECT_TRUE(cr.points[0].converged);
  EXPECT_FALSE(cr.points[1].converged);
  EXPECT_EQ(cr.rows[1].get("load_N"), 1.0e6);
  EXPECT_EQ(cr.converged_count(), 1);
  const auto dir = test::process_temp_path("footbench_eq_overload");
  std::filesystem::remove_all(dir);
  write_case_csvs(r, dir);
  std::ifstream in(dir / "overload" / "overload.csv");
  ASSERT_TRUE(in) << "no CSV written";
  std::string line, failed_line;
  int data_rows = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("load_N", 0) == 0) continue;
    ++data_rows;
    if (line.rfind("1000000,0,", 0) == 0) failed_line = line;
  }
  EXPECT_EQ(data_rows, 2);
  EXPECT_FALSE(failed_line.empty()) << "the failed 1e6 N row is missing from the CSV";
  EXPECT_EQ(failed_line.find(",converged,"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace footbench
