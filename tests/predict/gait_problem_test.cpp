// The gait optimal control problem (predict/gait_problem.hpp) and its study file:
//   * NLP sizes against docs/gait.md (computed there from the variables and constraints and equal to PredSim's log
//     for the 4-segment model at N = 100);
//   * coordinate bounds and scale factors against reference_data/gait/predsim/ocp_coordinates_*.csv (PredSim's
//     rules applied to these models; docs/gait.md: to 1e-12) and the symmetry classes against
//     the same files' half_cycle_symmetry column;
//   * the constraint Jacobian and objective gradient against central finite differences at random
//     points inside the bounds (planar model, small mesh; a sample of columns of the sagittal
//     4-segment model);
//   * the objective at the quasi-random guess after IPOPT's bound push against PredSim's
//     iteration-0 objective 7503.0403 (docs/gait.md: "to a few tenths of a percent");
//   * every case of experiments/gait2024.toml gives a valid model, and bad study files, cases and
//     guesses get named errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "../predsim_csv.hpp"
#include "io/input_error.hpp"
#include "ocp/derivative_check.hpp"
#include "predict/gait_prediction.hpp"
#include "predict/gait_study.hpp"
#include "../temp_path.hpp"

namespace footbench {
namespace {

namespace fs = std::filesystem;

const GaitStudy& study() {
  static const GaitStudy s = read_gait_study(gait_study_path("gait2024"));
  return s;
}

struct Problem {
  std::shared_ptr<const Model> model;
  std::unique_ptr<GaitOcp> ocp;
};

Problem make_problem(const std::string& case_name, int mesh, bool differenced_hessian = false) {
  GaitCase c = study().at(case_name);
  c.ocp.mesh_intervals = mesh;
  c.ocp.differenced_hessian = differenced_hessian;
  Problem p;
  p.model = std::make_shared<const Model>(load_case_model(c));
  p.ocp = std::make_unique<GaitOcp>(*p.model, c.ocp);
  return p;
}

// IPOPT's initial bound push (bound_push = bound_frac = 0.01; IpoptAlgorithm / IpDefaultIterateInitializer):
// a value is moved inside [lo + p_l, hi - p_u], p = min(0.01 max(1, |bound|), 0.01 (hi - lo)).
std::vector<double> bound_pushed(const GaitOcp& ocp, std::vector<double> x) {
  const int n = ocp.num_variables();
  std::vector<double> lo(n), hi(n);
  ocp.variable_bounds(lo, hi);
  for (int i = 0; i < n; ++i) {
    if (lo[i] == hi[i]) continue;
    const double pl = std::min(0.01 * std::max(1.0, std::abs(lo[i])), 0.01 * (hi[i] - lo[i]));
    const double pu = std::min(0.01 * std::max(1.0, std::abs(hi[i])), 0.01 * (hi[i] - lo[i]));
    x[i] = std::clamp(x[i], lo[i] + pl, hi[i] - pu);
  }
  return x;
}

std::vector<double> random_point(const GaitOcp& ocp, unsigned seed) {
  const int n = ocp.num_variables();
  std::vector<double> lo(n), hi(n), x(n);
  ocp.variable_bounds(lo, hi);
  std::vector<double> x0(n);
  ocp.starting_point(x0);
  x0 = bound_pushed(ocp, x0);
  std::mt19937 rng(seed);
  for (int i = 0; i < n; ++i) {
    // Near the guess, perturbed by 2 % of each range, inside the bounds. (At 10 % the objective
    // reaches 1e11 through the limit torques' exponentials and the metabolic rates of random
    // tendon forces, and central differences of it lose every digit: 1e11 x 1e-16 / 1e-6.)
    const double w = 0.02 * (hi[i] - lo[i]);
    std::uniform_real_distribution<double> u(-w, w);
    x[i] = lo[i] == hi[i] ? lo[i] : std::clamp(x0[i] + u(rng), lo[i] + 0.01 * (hi[i] - lo[i]), hi[i] - 0.01 * (hi[i] - lo[i]));
  }
  return x;
}

TEST(GaitStudy, EveryCaseOfThePaperGivesAValidModel) {
  const GaitStudy& s = study();
  EXPECT_EQ(s.name, "gait2024");
  for (const char* required : {"nominal_4seg", "nominal_3seg", "sagittal_4seg", "gait1018",
                               "compliant_contact_4seg", "stiff_achilles_4seg", "fascia_area_24",
                               "fascia_gefen2002", "intrinsic_strength_x2", "no_intrinsic_muscle",
                               "insole_walking", "nerve_block", "running"}) {
    EXPECT_TRUE(s.cases.count(required)) << required;
  }
  for (const std::string& name : s.case_names) {
    const GaitCase& c = s.at(name);
    SCOPED_TRACE(name);
    const Model m = load_case_model(c);
    if (name == "no_intrinsic_muscle") {
      EXPECT_EQ(m.muscles.size(), 92u);
    }
    if (name == "sagittal_4seg") {
      int free = 0;
      for (const Coordinate& co : m.coordinates) free += co.locked ? 0 : 1;
      EXPECT_EQ(free, 14);
    }
    if (name == "insole_walking") {
      int insoles = 0;
      for (const CoordinateMoment& cm : m.coordinate_moments) insoles += cm.law_spec.name == "MidtarsalInsoleStep";
      EXPECT_EQ(insoles, 2);
    }
  }
  // A case states only what it changes: the 3-segment compliant-contact case inherits the
  // 3-segment model from its base and the distances from the defaults.
  const GaitCase& cc3 = s.at("compliant_contact_3seg");
  EXPECT_EQ(cc3.model_file.filename(), "dhondt2024_3seg_gait.toml");
  EXPECT_EQ(cc3.ocp.distances.size(), 5u);
  EXPECT_EQ(cc3.ocp.mesh_intervals, 100);
  EXPECT_TRUE(s.at("gait1018").ocp.distances.empty());
  EXPECT_DOUBLE_EQ(s.at("running").ocp.speed, 2.7);
  EXPECT_EQ(s.at("nerve_block").guess.kind, GuessKind::kCase);
  EXPECT_EQ(s.at("nerve_block").ocp.fixed_activation_muscles.size(), 2u);
}

// docs/gait.md (IPOPT's count: pelvis_tx at mesh 0 has equal bounds and is not counted).
TEST(GaitOcpSizes, MatchTheSpecTable) {
  struct Row { const char* c; int N; int vars, eq, ineq; };
  for (const Row& r : {Row{"nominal_4seg", 100, 153362, 143162, 57900},
                       Row{"nominal_4seg", 50, 76812, 71712, 28950},
                       Row{"nominal_3seg", 100, 148754, 138754, 56700},
                       Row{"sagittal_4seg", 50, 64316, 59616, 28950},
                       Row{"gait1018", 50, 16607, 15657, 5400}}) {
    SCOPED_TRACE(std::string(r.c) + " N = " + std::to_string(r.N));
    const Problem p = make_problem(r.c, r.N);
    std::vector<double> lo(p.ocp->num_variables()), hi(p.ocp->num_variables());
    p.ocp->variable_bounds(lo, hi);
    int fixed = 0;
    for (std::size_t i = 0; i < lo.size(); ++i) fixed += lo[i] == hi[i];
    EXPECT_EQ(fixed, 1);  // pelvis_tx(0) = 0
    EXPECT_EQ(p.ocp->num_variables() - fixed, r.vars);
    EXPECT_EQ(p.ocp->num_equalities(), r.eq);
    EXPECT_EQ(p.ocp->num_inequalities(), r.ineq);
  }
}

void expect_bounds_match_csv(const std::string& case_name, const std::string& csv) {
  const Problem p = make_problem(case_name, 4);
  const Model& m = *p.model;
  const auto rows = test::read_predsim_csv(csv);
  ASSERT_FALSE(rows.empty()) << csv;
  const auto& b = p.ocp->bounds();
  const auto near = [](double a, double e) { return std::abs(a - e) <= 1e-12 * std::max(1.0, std::abs(e)); };
  for (const auto& r : rows) {
    const std::string name = r.at("coordinate");
    const int c = m.coordinate_index(name);
    ASSERT_GE(c, 0) << name;
    SCOPED_TRACE(name);
    const OcpCoordinateBounds& cb = b[static_cast<std::size_t>(c)];
    EXPECT_PRED2(near, cb.q_lo, std::stod(r.at("q_lower")));
    EXPECT_PRED2(near, cb.q_hi, std::stod(r.at("q_upper")));
    EXPECT_PRED2(near, cb.qdot_lo, std::stod(r.at("qdot_lower_per_s")));
    EXPECT_PRED2(near, cb.qdot_hi, std::stod(r.at("qdot_upper_per_s")));
    EXPECT_PRED2(near, cb.qddot_lo, std::stod(r.at("qddot_lower_per_s2")));
    EXPECT_PRED2(near, cb.qddot_hi, std::stod(r.at("qddot_upper_per_s2")));
    EXPECT_PRED2(near, cb.q_scale, std::stod(r.at("q_scale")));
    EXPECT_PRED2(near, cb.qdot_scale, std::stod(r.at("qdot_scale")));
    EXPECT_PRED2(near, cb.qddot_scale, std::stod(r.at("qddot_scale")));
    // "swap:<partner>", "same", "opposite", "forward".
    const Symmetry kind = p.ocp->symmetry().kind[static_cast<std::size_t>(c)];
    std::string expected = to_string(kind);
    if (kind == Symmetry::kSwap)
      expected += ":" + m.coordinates[static_cast<std::size_t>(p.ocp->symmetry().partner[static_cast<std::size_t>(c)])].name;
    EXPECT_EQ(expected, r.at("half_cycle_symmetry"));
  }
}

TEST(GaitOcpBounds, FourSegmentModelMatchesPredSimRules) {
  expect_bounds_match_csv("nominal_4seg", "ocp_coordinates_DHondt2024_4seg.csv");
}
TEST(GaitOcpBounds, ThreeSegmentModelMatchesPredSimRules) {
  expect_bounds_match_csv("nominal_3seg", "ocp_coordinates_DHondt2024_3seg.csv");
}
TEST(GaitOcpBounds, PlanarModelMatchesPredSimRules) {
  expect_bounds_match_csv("gait1018", "ocp_coordinates_gait1018.csv");
}

// Central differences with h = 1e-6 max(1, |x|) on scaled variables of order 1: truncation
// ~h^2 and rounding ~1e-16 |g| / h; rows reach 1e3 (contact, N), so entries are compared
// relative to max(|analytic|, |fd|, 1) at 1e-5 (errors seen: ~1e-8).
void expect_derivatives_agree(const std::string& case_name, int mesh, int columns_per_block) {
  Problem p = make_problem(case_name, mesh);
  for (unsigned seed : {1u, 2u}) {
    const std::vector<double> x = random_point(*p.ocp, seed);
    ocp::DerivativeCheckOptions o;
    o.tolerance = 1e-5;
    o.columns_per_block = columns_per_block;
    const ocp::DerivativeCheck check = ocp::check_derivatives(*p.ocp, x, o);
    std::cout << case_name << " seed " << seed << ":\n" << ocp::format_derivative_check(check);
    EXPECT_GT(check.columns_checked, 0);
    for (const ocp::BlockCheck& b : check.blocks) {
      EXPECT_EQ(b.failures, 0) << b.name << ": worst at " << b.worst_row_name << ", " << b.worst_col_name
                               << " analytic " << b.worst_analytic << " fd " << b.worst_fd;
      EXPECT_EQ(b.outside_pattern, 0) << b.name;
    }
  }
}

TEST(GaitOcpDerivatives, PlanarModelJacobianAndGradientMatchFiniteDifferences) {
  expect_derivatives_agree("gait1018", 3, 0);
}
TEST(GaitOcpDerivatives, SagittalFourSegmentSampleMatchesFiniteDifferences) {
  expect_derivatives_agree("sagittal_4seg", 2, 12);
}

// The Hessian of the Lagrangian by differences of the exact gradient and Jacobian along the
// problem's structure (GaitOcp::hessian_recovery) against the checker's central differences of
// the same exact first derivatives, column by column, one constraint block at a time (random
// multipliers) and the objective: a second derivative the structure misses shows up outside the
// pattern, a wrong grouping as a wrong value (off by the size of an entry: an error of ~1).
// Ours are forward differences (h = 1e-7 max(1, |x|)): truncation h |d3 L| / 2 and rounding
// eps |J^T lambda| / h. Measured worst: 2.3e-4 relative (truncation, a tendon force against a
// speed in the objective, where the stiff limit torques and contact make d3 L / d2 L ~ 2e3) and
// 2.3e-3 absolute (rounding, in a Hessian entry whose true value is 0); the checker's central
// differences are ~h^2 accurate. Hence 1e-2 (floor 1): 4x the rounding seen, 100x below a
// misread entry. IPOPT needs no more: the gradient is exact, so the Hessian's error slows the
// Newton steps' convergence slightly and does not move the solution.
void expect_hessian_agrees(const std::string& case_name, int mesh, int columns_per_block) {
  Problem p = make_problem(case_name, mesh, true);
  ASSERT_TRUE(p.ocp->has_hessian());
  EXPECT_EQ(p.ocp->hessian_directions(), 2 * static_cast<int>(p.ocp->free_coordinates().size()) + 8 +
                                             (p.ocp->actuators().empty() ? 0 : 1));
  const std::vector<double> x = random_point(*p.ocp, 5);
  ocp::DerivativeCheckOptions o;
  o.tolerance = 1e-2;
  o.columns_per_block = columns_per_block;
  const ocp::DerivativeCheck check = ocp::check_derivatives(*p.ocp, x, o);
  std::cout << case_name << ":\n" << ocp::format_derivative_check(check);
  int hessian_entries = 0;
  for (const ocp::BlockCheck& b : check.blocks) {
    if (b.name.rfind("Hessian", 0) == 0) hessian_entries += b.entries;
    EXPECT_EQ(b.failures, 0) << b.name << ": worst at " << b.worst_row_name << ", " << b.worst_col_name
                             << " analytic " << b.worst_analytic << " fd " << b.worst_fd;
    EXPECT_EQ(b.outside_pattern, 0) << b.name;
  }
  EXPECT_GT(hessian_entries, 100);
}

TEST(GaitOcpHessian, PlanarModelDifferencedHessianMatchesFiniteDifferences) {
  expect_hessian_agrees("gait1018", 3, 0);
}
TEST(GaitOcpHessian, SagittalFourSegmentSampleMatchesFiniteDifferences) {
  expect_hessian_agrees("sagittal_4seg", 2, 6);
}

// GaitOcp::nonlinear_variables, the space of L-BFGS under hessian = "limited_memory_nonlinear",
// leaves out the states at the mesh points (but pelvis_tx at 0 and N). Each left-out variable's
// column of the Lagrangian's Hessian (objective factor 1, random multipliers in [-1, 1]) must be
// zero: the gradient of the Lagrangian, from the exact Jacobian and objective gradient, is the
// same at x +- h e_v. Linear in v, nothing in it depends on v, so the two agree to the bit
// (measured: 0 for every column); a term nonlinear in v would change it by ~h |d2L| (t_f, a
// variable on the list and the control here: 0.13 on gait1018, 1.7e-3 on sagittal_4seg).
// Allowed: rounding, 1e-14 of the gradient's largest entry; the control must exceed that 1000-fold.
void expect_mesh_states_enter_linearly(const std::string& case_name, int mesh, int stride) {
  Problem p = make_problem(case_name, mesh);
  const int n = p.ocp->num_variables(), m = p.ocp->num_constraints();
  const std::vector<double> x = random_point(*p.ocp, 11);
  const std::optional<std::vector<int>> listed = p.ocp->nonlinear_variables();
  ASSERT_TRUE(listed.has_value());
  std::vector<char> nonlinear(static_cast<std::size_t>(n), 0);
  for (int v : *listed) nonlinear[static_cast<std::size_t>(v)] = 1;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<double> lambda(static_cast<std::size_t>(m));
  for (double& l : lambda) l = unit(rng);
  const ocp::SparsityPattern pattern = p.ocp->jacobian_pattern();
  const auto lagrangian_gradient = [&](const std::vector<double>& at) {
    std::vector<double> g(static_cast<std::size_t>(n)), values(pattern.size());
    p.ocp->new_point(at);
    p.ocp->objective_gradient(at, g);
    p.ocp->jacobian_values(at, values);
    for (std::size_t e = 0; e < pattern.size(); ++e)
      g[static_cast<std::size_t>(pattern.cols[e])] += lambda[static_cast<std::size_t>(pattern.rows[e])] * values[e];
    return g;
  };
  const std::vector<double> g0 = lagrangian_gradient(x);
  double scale = 1;
  for (double v : g0) scale = std::max(scale, std::abs(v));
  // The largest change of the gradient over x +- h e_v, and where.
  const auto column = [&](int v, int& worst_row) {
    const double h = 1e-6 * std::max(1.0, std::abs(x[static_cast<std::size_t>(v)]));
    std::vector<double> up = x, down = x;
    up[static_cast<std::size_t>(v)] += h;
    down[static_cast<std::size_t>(v)] -= h;
    const std::vector<double> gu = lagrangian_gradient(up), gd = lagrangian_gradient(down);
    double worst = 0;
    for (int i = 0; i < n; ++i)
      if (const double d = std::abs(gu[static_cast<std::size_t>(i)] - gd[static_cast<std::size_t>(i)]); d > worst) {
        worst = d;
        worst_row = i;
      }
    return worst;
  };
  int checked = 0, left_out = 0;
  double worst_linear = 0;
  for (int v = 0; v < n; ++v) {
    if (nonlinear[static_cast<std::size_t>(v)]) continue;
    if (left_out++ % stride != 0) continue;
    int row = -1;
    const double change = column(v, row);
    worst_linear = std::max(worst_linear, change);
    EXPECT_LE(change, 1e-14 * scale) << p.ocp->variable_name(v) << ": changes the gradient of the Lagrangian at "
                                    << p.ocp->variable_name(row);
    ++checked;
  }
  int row = -1;
  const double tf_change = column(0, row);
  EXPECT_TRUE(nonlinear[0]);
  EXPECT_GT(tf_change, 1e3 * 1e-14 * scale) << "t_f: the control of this check";
  std::cout << case_name << " at " << mesh << " intervals: " << listed->size() << " of " << n
            << " variables enter nonlinearly; " << checked << " of the other " << left_out
            << " differenced: largest change of the Lagrangian's gradient " << worst_linear << " (t_f's: " << tf_change
            << ", gradient up to " << scale << ")\n";
  EXPECT_GT(checked, 0);
}

TEST(GaitOcpNonlinearVariables, PlanarModelMeshStatesEnterLinearly) {
  expect_mesh_states_enter_linearly("gait1018", 3, 1);
}
TEST(GaitOcpNonlinearVariables, SagittalFourSegmentSampleOfMeshStatesEntersLinearly) {
  expect_mesh_states_enter_linearly("sagittal_4seg", 2, 7);
}

// Every value the solver asks for is written at every call and depends on x alone: the
// Jacobian values, gradient and constraints filled over NaN buffers are finite, and a second
// evaluation at the same x (after another point) is bit-identical.
TEST(GaitOcpEvaluation, EveryEntryIsWrittenAndDependsOnXAlone) {
  Problem p = make_problem("gait1018", 3);
  GaitOcp& ocp = *p.ocp;
  const int n = ocp.num_variables(), m = ocp.num_constraints();
  const std::size_t nnz = ocp.jacobian_pattern().size();
  const std::vector<double> x = random_point(ocp, 7), y = random_point(ocp, 8);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto evaluate = [&](const std::vector<double>& at) {
    std::vector<double> g(m, nan), grad(n, nan), jac(nnz, nan);
    ocp.new_point(at);
    const double f = ocp.objective(at);
    ocp.objective_gradient(at, grad);
    ocp.constraints(at, g);
    ocp.jacobian_values(at, jac);
    std::vector<double> all{f};
    all.insert(all.end(), g.begin(), g.end());
    all.insert(all.end(), grad.begin(), grad.end());
    all.insert(all.end(), jac.begin(), jac.end());
    return all;
  };
  const std::vector<double> first = evaluate(x);
  (void)evaluate(y);
  const std::vector<double> again = evaluate(x);
  for (std::size_t i = 0; i < first.size(); ++i) {
    ASSERT_TRUE(std::isfinite(first[i])) << "entry " << i;
    ASSERT_EQ(first[i], again[i]) << "entry " << i;
  }
}

// Every variable and constraint row has its own name (the diagnosis of a stalled solve names
// them), and the names say what the index accessors say.
TEST(GaitOcpNames, EveryVariableAndRowHasItsOwnName) {
  Problem p = make_problem("gait1018", 3);
  const GaitOcp& ocp = *p.ocp;
  std::set<std::string> variables, rows;
  for (int i = 0; i < ocp.num_variables(); ++i) variables.insert(ocp.variable_name(i));
  for (int r = 0; r < ocp.num_constraints(); ++r) rows.insert(ocp.constraint_name(r));
  EXPECT_EQ(variables.size(), static_cast<std::size_t>(ocp.num_variables()));
  EXPECT_EQ(rows.size(), static_cast<std::size_t>(ocp.num_constraints()));
  const Model& m = ocp.model();
  const int knee = m.coordinate_index("knee_angle_r");
  const int c = static_cast<int>(std::find(ocp.free_coordinates().begin(), ocp.free_coordinates().end(), knee) -
                                 ocp.free_coordinates().begin());
  EXPECT_EQ(ocp.variable_name(ocp.i_tf()), "final time");
  EXPECT_EQ(ocp.variable_name(ocp.i_q(c, 2)), "q[knee_angle_r] at mesh point 2");
  EXPECT_EQ(ocp.variable_name(ocp.i_qdd(c, 1, 3)), "qddot[knee_angle_r] at collocation point 3 of interval 1");
  EXPECT_EQ(ocp.variable_name(ocp.i_va(0, 2)), "v_A[" + m.muscles[0].name + "] in interval 2");
  EXPECT_EQ(ocp.constraint_name(ocp.num_constraints() - 1), "average speed");
  EXPECT_EQ(ocp.constraint_name(0), "activation collocation[" + m.muscles[0].name + "] at collocation point 1 of interval 0");
}

// docs/gait.md: PredSim's iteration 0 of the nominal 4-segment problem (N = 100) has objective
// 7503.0403, of which the arm-excitation term is 7443.6 and the activations 14.9.
TEST(GaitOcpObjective, QuasiRandomGuessMatchesPredSimsIterationZero) {
  Problem p = make_problem("nominal_4seg", 100);
  std::vector<double> x(p.ocp->num_variables());
  p.ocp->starting_point(x);
  x = bound_pushed(*p.ocp, x);
  p.ocp->new_point(x);
  const ObjectiveTerms t = p.ocp->objective_terms(x);
  std::cout << "objective " << t.total() << ": metabolic " << t.at("metabolic") << ", activation "
            << t.at("activation") << ", qddot " << t.at("joint_acceleration") << ", limit "
            << t.at("limit_torque") << ", arm excitation " << t.at("arm_excitation") << "\n";
  EXPECT_NEAR(t.at("arm_excitation"), 7443.6, 0.5);
  EXPECT_NEAR(t.at("activation"), 14.9, 0.1);
  EXPECT_NEAR(t.total(), 7503.0403, 7503.0403 * 3e-3);
}

// The objective's terms (predict/gait_objective.hpp) are the report's keys, in the objective's
// order; their values sum to the objective and their gradients to the objective's gradient but
// for t_f and the distance walked (the objective's own entries), to the bit: each entry is summed
// in the list's order either way.
TEST(GaitOcpObjective, TermsAreTheReportsKeysAndSumToTheObjective) {
  Problem p = make_problem("gait1018", 2);
  GaitOcp& ocp = *p.ocp;
  const std::vector<double> x = random_point(ocp, 3);
  ocp.new_point(x);
  const ObjectiveTerms t = ocp.objective_terms(x);
  std::vector<std::string> names;
  for (const ObjectiveTerms::Term& term : t.terms) names.push_back(term.name);
  EXPECT_EQ(names, (std::vector<std::string>{"metabolic", "activation", "joint_acceleration", "limit_torque",
                                             "activation_rate", "tendon_force_rate", "arm_excitation",
                                             "arm_acceleration"}));
  EXPECT_EQ(t.total(), ocp.objective(x));
  EXPECT_GT(t.at("metabolic"), 0.0);
  EXPECT_THROW(t.at("metabolic_rate"), std::out_of_range);
  const int n = ocp.num_variables();
  std::vector<double> g(static_cast<std::size_t>(n)), sum(static_cast<std::size_t>(n), 0.0), gt(g);
  ocp.objective_gradient(x, g);
  for (int term = 0; term < static_cast<int>(ocp.objective_term_list().size()); ++term) {
    ocp.term_gradient(x, term, gt);
    for (int v = 0; v < n; ++v) sum[static_cast<std::size_t>(v)] += gt[static_cast<std::size_t>(v)];
  }
  const Model& m = *p.model;
  const int tx = static_cast<int>(std::find(ocp.free_coordinates().begin(), ocp.free_coordinates().end(),
                                            m.coordinate_index(ocp.settings().bounds.forward_coordinate)) -
                                  ocp.free_coordinates().begin());
  const std::set<int> globals{ocp.i_tf(), ocp.i_q(tx, 0), ocp.i_q(tx, ocp.mesh_intervals())};
  int differ = 0;
  for (int v = 0; v < n; ++v)
    if (!globals.count(v) && g[static_cast<std::size_t>(v)] != sum[static_cast<std::size_t>(v)] && differ++ < 5)
      ADD_FAILURE() << ocp.variable_name(v) << ": objective gradient " << g[static_cast<std::size_t>(v)]
                    << ", sum of the terms' " << sum[static_cast<std::size_t>(v)];
  EXPECT_EQ(differ, 0);
}

// Each term's Hessian pairs (ObjectiveTerm::hessian_pairs, the sparsity it adds to the Hessian of
// the Lagrangian) against central differences of its own gradient (GaitOcp::term_gradient) along
// every variable but t_f and the distance walked (the objective's, paired with everything): a
// second derivative above rounding off the declared pairs fails. h = 1e-6 max(1, |x|): rounding
// ~1e-16 |g| / h = 1e-10 of the term's largest gradient entry; flagged above 1e-7 of it (1000x).
// The control: every term with a gradient has entries above that (its own squares).
TEST(GaitOcpObjective, EachTermsHessianPairsHoldItsSecondDerivatives) {
  Problem p = make_problem("gait1018", 2);
  GaitOcp& ocp = *p.ocp;
  const Model& m = *p.model;
  const int n = ocp.num_variables();
  const ObjectiveTermList& terms = ocp.objective_term_list();
  const std::size_t nt = terms.size();
  const std::vector<double> x = random_point(ocp, 7);
  std::vector<std::set<std::pair<int, int>>> pairs(nt);
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < ocp.mesh_intervals(); ++k)
      for (int j = 1; j <= kCollocationDegree; ++j)
        terms[t]->hessian_pairs(ocp.objective_layout(), k, j,
                                [&](int u, int v) { pairs[t].insert({std::min(u, v), std::max(u, v)}); });
  const auto gradients = [&](const std::vector<double>& at) {
    std::vector<std::vector<double>> g(nt, std::vector<double>(static_cast<std::size_t>(n)));
    ocp.new_point(at);
    for (std::size_t t = 0; t < nt; ++t) ocp.term_gradient(at, static_cast<int>(t), g[t]);
    return g;
  };
  const std::vector<std::vector<double>> g0 = gradients(x);
  std::vector<double> largest(nt, 0.0);
  for (std::size_t t = 0; t < nt; ++t)
    for (double v : g0[t]) largest[t] = std::max(largest[t], std::abs(v));
  const int tx = static_cast<int>(std::find(ocp.free_coordinates().begin(), ocp.free_coordinates().end(),
                                            m.coordinate_index(ocp.settings().bounds.forward_coordinate)) -
                                  ocp.free_coordinates().begin());
  const std::set<int> globals{ocp.i_tf(), ocp.i_q(tx, 0), ocp.i_q(tx, ocp.mesh_intervals())};
  std::vector<int> above(nt, 0), outside(nt, 0);
  for (int v = 0; v < n; ++v) {
    if (globals.count(v)) continue;
    const double h = 1e-6 * std::max(1.0, std::abs(x[static_cast<std::size_t>(v)]));
    std::vector<double> up = x, down = x;
    up[static_cast<std::size_t>(v)] += h;
    down[static_cast<std::size_t>(v)] -= h;
    const std::vector<std::vector<double>> gu = gradients(up), gd = gradients(down);
    for (std::size_t t = 0; t < nt; ++t)
      for (int u = 0; u < n; ++u) {
        const double fd = (gu[t][static_cast<std::size_t>(u)] - gd[t][static_cast<std::size_t>(u)]) / (2 * h);
        if (!(std::abs(fd) > 1e-7 * largest[t])) continue;
        ++above[t];
        if (pairs[t].count({std::min(u, v), std::max(u, v)})) continue;
        if (outside[t]++ < 3)
          ADD_FAILURE() << terms[t]->name() << ": d2/d(" << ocp.variable_name(u) << ") d(" << ocp.variable_name(v)
                        << ") = " << fd << " is not among its Hessian pairs";
      }
  }
  ocp.new_point(x);
  for (std::size_t t = 0; t < nt; ++t) {
    std::cout << terms[t]->name() << ": " << pairs[t].size() << " pairs, " << above[t]
              << " differenced second derivatives above 1e-7 of the largest gradient entry " << largest[t] << "\n";
    EXPECT_EQ(outside[t], 0) << terms[t]->name();
    if (largest[t] > 0) {
      EXPECT_GT(above[t], 0) << terms[t]->name() << ": the control";
    }
  }
}

// The 3D cases' floor on IPOPT's barrier parameter (`mu_min` in experiments/gait2024.toml) must
// stay below compl_inf_tol (IPOPT's default 1e-4) times the objective scaling that IPOPT's
// gradient-based scaling sets at the guess, 100 over the largest gradient entry
// (nlp_scaling_max_gradient 100): IPOPT's unscaled complementarity is the scaled one, about
// mu_min, over that factor, and must be under 1e-4 to stop. Kept with a margin of 2. For
// nominal_4seg at 100 intervals IPOPT prints "objective scaling factor = 0.00581919", which this
// reproduces; with 1e-7 the converged solve ends at 2.5e-5 unscaled (docs/decisions.md).
TEST(GaitStudy, TheBarrierFloorLetsTheUnscaledComplementarityTestPass) {
  for (const char* name : {"nominal_4seg", "nominal_3seg"}) {
    const GaitCase& c = study().at(name);
    double mu_min = 1e-11;  // IPOPT's default
    for (const auto& [key, value] : c.ipopt_options)
      if (key == "mu_min") mu_min = std::get<double>(value);
    Problem p = make_problem(name, c.ocp.mesh_intervals);
    std::vector<double> x(p.ocp->num_variables()), g(p.ocp->num_variables());
    p.ocp->starting_point(x);
    p.ocp->new_point(x);
    p.ocp->objective_gradient(x, g);
    double largest = 0;
    for (double e : g) largest = std::max(largest, std::abs(e));
    const double scaling = std::min(1.0, 100 / largest);
    std::cout << name << ": objective scaling " << scaling << ", mu_min " << mu_min << "\n";
    if (std::string(name) == "nominal_4seg") {
      EXPECT_NEAR(scaling, 0.00581919, 1e-7);
    }
    EXPECT_GT(mu_min, 1e-11) << name << ": the 3D cases have a floor";
    EXPECT_LT(mu_min, 0.5 * 1e-4 * scaling) << name;
  }
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// IPOPT options of a study: by type, and a case's value replaces its base's of the same name.
TEST(GaitStudy, IpoptOptionsAreReadByTypeAndOverlaidByName) {
  const std::string text = "format = \"footbench-gait-study-1\"\nname = \"s\"\ndescription = \"d\"\n"
                           "[defaults]\ndescription = \"x\"\nmodel = \"m.toml\"\n"
                           "ipopt = { limited_memory_max_history = 6, mu_strategy = \"monotone\" }\n"
                           "[cases.a]\ndescription = \"a\"\nipopt = { limited_memory_max_history = 20, mu_init = 0.01 }\n";
  const GaitStudy s = parse_gait_study(text, fs::temp_directory_path() / "s.toml");
  using Value = ocp::IpoptOptionValue;
  const std::vector<std::pair<std::string, Value>> expected = {
      {"limited_memory_max_history", Value(20)}, {"mu_strategy", Value(std::string("monotone"))}, {"mu_init", Value(0.01)}};
  EXPECT_EQ(s.at("a").ipopt_options, expected);
}

// condition_start: warm when absent, "cold" read, anything else refused by file, key and value.
TEST(GaitStudy, ConditionStartIsWarmOrCold) {
  const auto study = [](const std::string& line) {
    return "format = \"footbench-gait-study-1\"\nname = \"s\"\ndescription = \"d\"\n" + line +
           "[defaults]\ndescription = \"x\"\nmodel = \"m.toml\"\n[cases.a]\ndescription = \"a\"\n";
  };
  const fs::path f = fs::temp_directory_path() / "s.toml";
  EXPECT_TRUE(parse_gait_study(study(""), f).warm_conditions);
  EXPECT_TRUE(parse_gait_study(study("condition_start = \"warm\"\n"), f).warm_conditions);
  EXPECT_FALSE(parse_gait_study(study("condition_start = \"cold\"\n"), f).warm_conditions);
  EXPECT_FALSE(read_gait_study(fs::path(FOOTBENCH_SOURCE_DIR) / "experiments" / "gait2024.toml").warm_conditions);
  EXPECT_NE(error_of([&] { parse_gait_study(study("condition_start = \"hot\"\n"), f); })
                .find("s.toml: condition_start = \"hot\": must be \"warm\" or \"cold\""),
            std::string::npos);
}

TEST(GaitStudy, BadStudiesCasesAndGuessesGetNamedErrors) {
  const fs::path dir = test::process_temp_path("footbench_gait_study_test");
  fs::create_directories(dir);
  const std::string head = "format = \"footbench-gait-study-1\"\nname = \"s\"\ndescription = \"d\"\n"
                           "[defaults]\ndescription = \"x\"\nmodel = \"" +
                           (fs::path(FOOTBENCH_SOURCE_DIR) / "models/gait1018.toml").string() + "\"\n";
  const auto study_error = [&](const std::string& body) {
    write(dir / "s.toml", head + body);
    return error_of([&] { read_gait_study(dir / "s.toml"); });
  };
  EXPECT_NE(study_error("mesh_intervals = 0\n[cases.a]\ndescription = \"a\"\n").find("defaults.mesh_intervals = 0"), std::string::npos);
  EXPECT_NE(study_error("[cases.a]\ndescription = \"a\"\nspeed = -1\n").find("cases.a.speed = -1: must be > 0"), std::string::npos);
  EXPECT_NE(study_error("[cases.a]\ndescription = \"a\"\nsped = 1\n").find("cases.a.sped: unknown key"), std::string::npos);
  EXPECT_NE(study_error("[cases.a]\ndescription = \"a\"\nbase = \"b\"\n[cases.b]\ndescription = \"b\"\nbase = \"a\"\n").find("cycle"), std::string::npos);
  EXPECT_NE(study_error("[cases.a]\ndescription = \"a\"\nfinal_time = [1.0, 0.5]\n").find("cases.a.final_time"), std::string::npos);
  EXPECT_NE(study_error("[cases.a]\ndescription = \"a\"\nbounds = { pelvis_ty = [1.1, 0.5] }\n").find("cases.a.bounds.pelvis_ty"), std::string::npos);
  EXPECT_NE(study_error("[cases.a]\ndescription = \"a\"\ninsole = { law = \"NoSuchLaw\", coordinates = [\"knee_angle_r\"] }\n").find("NoSuchLaw"), std::string::npos);
  EXPECT_NE(study_error("[cases.a]\ndescription = \"a\"\nordering = \"nested\"\n").find("cases.a.ordering = \"nested\": must be one of \"amd\", \"amf\""), std::string::npos);
  EXPECT_NE(study_error("[cases.a]\ndescription = \"a\"\nipopt = { tol = 1e-3 }\n").find("cases.a.ipopt.tol: is set by footbench's own keys"), std::string::npos);
  EXPECT_NE(study_error("[cases.a]\ndescription = \"a\"\nipopt = { mu_init = nan }\n").find("cases.a.ipopt.mu_init = nan: must be a finite number"), std::string::npos);
  EXPECT_NE(study_error("[cases.a]\ndescription = \"a\"\nipopt = { max_soc = 4294967297 }\n").find("cases.a.ipopt.max_soc = 4294967297: must fit in a 32-bit integer"), std::string::npos);
  EXPECT_NE(study_error("[cases.a]\ndescription = \"a\"\nipopt = { mu_init = [1] }\n").find("cases.a.ipopt.mu_init: must be a string, an integer or a number"), std::string::npos);
  EXPECT_NE(study_error("[cases.a]\ndescription = \"a\"\nguess = \"case:zz\"\n").find("unknown case to warm-start from"), std::string::npos);
  EXPECT_NE(study_error("[cases.a]\ndescription = \"a\"\nhessian = \"newton\"\n").find("cases.a.hessian = \"newton\": must be \"limited_memory\", \"limited_memory_nonlinear\", \"finite_difference\" or \"exact\""), std::string::npos);
  {  // "exact" is read, and refused by the prediction before any work, by name.
    write(dir / "s.toml", head + "[cases.a]\ndescription = \"a\"\nhessian = \"exact\"\n");
    const GaitStudy st = read_gait_study(dir / "s.toml");
    const std::string exact = error_of([&] { predict_gait(st.at("a"), GaitRun{}); });
    EXPECT_NE(exact.find("hessian = \"exact\": the gait problem has no second derivatives by AD; use \"finite_difference\""), std::string::npos) << exact;
  }
  // An unknown case lists the known ones.
  const std::string unknown = error_of([] { find_gait_case("gait2024/no_such_case"); });
  EXPECT_NE(unknown.find("unknown case"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("sagittal_4seg"), std::string::npos) << unknown;
  EXPECT_NE(error_of([] { find_gait_case("gait2024"); }).find("STUDY/CASE"), std::string::npos);
  // A case edit of a key the model does not have, and a muscle to remove that it does not have.
  write(dir / "s.toml", head + "[cases.a]\ndescription = \"a\"\nset = [\"muscles[nope].strength=2\"]\n"
                               "[cases.b]\ndescription = \"b\"\nremove_muscles = [\"nope\"]\n"
                               "[cases.c]\ndescription = \"c\"\nfixed_activation = [\"nope\"]\n");
  const GaitStudy s = read_gait_study(dir / "s.toml");
  EXPECT_NE(error_of([&] { load_case_model(s.at("a")); }).find("muscles[nope]"), std::string::npos);
  EXPECT_NE(error_of([&] { load_case_model(s.at("b")); }).find("remove_muscles = \"nope\""), std::string::npos);
  const Model m = load_case_model(s.at("c"));
  EXPECT_NE(error_of([&] { GaitOcp ocp(m, s.at("c").ocp); }).find("fixed_activation = \"nope\""), std::string::npos);
  // A guess without a column for a free coordinate is an error naming it (unless held).
  std::string rows;
  for (int i = 0; i < 10; ++i) rows += std::to_string(0.01 * i) + "\t" + std::to_string(i) + "\n";
  write(dir / "guess.mot", "guess\nversion=1\nnRows=10\nnColumns=2\ninDegrees=yes\nendheader\n"
                           "time\tpelvis_tilt\n" + rows);
  GaitCase plain = s.at("c");
  plain.ocp.fixed_activation_muscles.clear();
  GaitOcp ocp(m, plain.ocp);
  GaitCase from_file = plain;
  from_file.guess.kind = GuessKind::kFile;
  from_file.guess.file = dir / "guess.mot";
  std::string description;
  const std::string missing = error_of([&] { starting_point_for(ocp, from_file, "results", description); });
  EXPECT_NE(missing.find("pelvis_tx"), std::string::npos) << missing;
  // A warm start from a case that has not been run names the file it needs.
  GaitCase warm = plain;
  warm.guess.kind = GuessKind::kCase;
  warm.guess.case_name = "b";
  const std::string cold = error_of([&] { starting_point_for(ocp, warm, dir / "no_results", description); });
  EXPECT_NE(cold.find("solution.iterate"), std::string::npos) << cold;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace footbench
