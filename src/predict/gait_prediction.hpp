// One predictive gait simulation (footbench gait predict STUDY/CASE): the case's model and
// settings, the optimal control problem (predict/gait_problem.hpp) from its guess, solved with
// IPOPT, and the solution decoded: the half cycle, the full cycle rebuilt from it and started at
// right initial contact (docs/gait.md), its analysis (GRF, inverse dynamics, passive loads,
// gait/analysis.hpp) and the per-row muscle quantities (docs/gait.md). A failed solve is decoded
// the same way from its last iterate and marked as not converged; the files are written by
// report/gait_prediction_report.hpp.
// While IPOPT runs, the last iterate is kept on disk every 10 iterations (`iterate_file`), so a
// killed run leaves its state there (a warm start can read it back with --guess).
#pragma once

#include <atomic>
#include <filesystem>
#include <iosfwd>
#include <memory>
#include <span>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "gait/analysis.hpp"
#include "ocp/ipopt_solver.hpp"
#include "predict/gait_problem.hpp"
#include "predict/gait_study.hpp"

namespace footbench {

struct GaitPredictionOptions {
  std::vector<std::string> model_overrides;  // --set edits, after the case's own
  std::vector<LawChoice> laws;  // --law choices, installed after them (model/law_choice.hpp)
  std::optional<int> mesh_intervals;
  std::optional<double> tolerance;
  std::optional<int> max_iterations;
  std::optional<double> max_wall_time_s;
  std::optional<std::string> hessian;  // as the study key (the case's otherwise)
  std::optional<std::string> ordering;  // MUMPS ordering (the case's otherwise)
  // IPOPT options by name, after the case's (--ipopt NAME=VALUE).
  std::vector<std::pair<std::string, std::variant<std::string, int, double>>> ipopt_options;
  // --guess: a .mot/.sto of coordinates, a footbench solution folder or its solution.iterate, or
  // the .last_iterate of a stopped solve (resumed with its multipliers if it has them).
  std::filesystem::path guess;
  // --warm-start: IPOPT starts near the guess, a solution (or an x-only iterate) near an optimum,
  // with warm_start_ipopt_options() after the case's options and before ipopt_options. Refused for
  // a guess that is no solution (the quasi-random guess, a .mot) and for a resumed solve's state.
  bool warm_start = false;
  // A trajectory guess without a column for a free coordinate: an error (false), or the
  // coordinate at its default (true; Falisse et al. 2019, data-informed guess holds e.g. mtj at 0).
  bool guess_hold_missing = false;
  std::filesystem::path out_root = "results";  // the case goes to out_root/<study>/<case>
  std::filesystem::path out_dir;               // if given, exactly here instead
  int threads = 0;                             // 0: every core
  std::ostream* progress = nullptr;            // per-iteration lines
  const std::atomic<bool>* stop = nullptr;     // set to stop at the next iteration (not converged)
  // Where the last iterate is kept during the solve (empty: not kept).
  std::filesystem::path iterate_file;
};

// IPOPT's options for a start from a point near an optimum without its multipliers (--warm-start,
// the fine stage of --coarse-mesh): x pushed into its bounds by as little as IPOPT allows (its
// default, 1e-2 of the range, moves a converged point far), a small barrier parameter, bound
// multipliers mu / slack (complementarity mu from the start, not 1), and the least-squares
// constraint multipliers kept however large (IPOPT sets them to 0 above 1e3, which the gait
// problems' are). docs/gait.md "Starting from a coarser mesh" has the measurements.
const std::vector<std::pair<std::string, std::variant<std::string, int, double>>>& warm_start_ipopt_options();

// The full gait cycle rebuilt from a half-cycle solution (docs/gait.md), 2N rows.
struct GaitCycle {
  Eigen::VectorXd time;                       // s, from 0 in steps of h
  Eigen::MatrixXd q, qdot, qddot;             // rows x model coordinates (SI)
  Eigen::MatrixXd a, excitation, fT, dfT;     // rows x muscles
  Eigen::MatrixXd a_act, e_act;               // rows x actuators
  double stride_time_s = 0, stride_length_m = 0;
  int shifted_by = 0;             // rows moved to the end to start at right initial contact
  std::string initial_contact_foot = "right";
};

// Mirrors the half cycle into a full one (rows 0..2N-1), without the shift to initial contact.
GaitCycle mirror_half_cycle(const GaitOcp& ocp, const GaitTrajectories& half);
// Rotates the cycle so that row 0 is the first rising edge of `in_stance` (cyclically).
void start_cycle_at(GaitCycle& cycle, const std::vector<bool>& in_stance, int forward_coordinate);

struct GaitPrediction {
  GaitCase gait_case;
  std::shared_ptr<const Model> model;
  std::unique_ptr<GaitOcp> ocp;
  std::string guess_description;
  ocp::SolveResult solve;
  ObjectiveTerms terms;  // at the returned iterate
  GaitTrajectories half;
  GaitCycle cycle;       // started at right initial contact
  GaitAnalysis analysis; // of the cycle
  Eigen::MatrixXd metabolic_W;      // rows x muscles
  Eigen::VectorXd total_metabolic_W;  // rows: basal 1.2 W/kg x M + sum of the muscles
  double body_mass_kg = 0;
  double cost_of_transport = 0, cost_of_transport_predsim = 0;  // J / (kg m)
  double setup_time_s = 0, postprocess_time_s = 0;
  bool converged() const { return solve.converged; }
};

// Resolves the case's guess: `o.guess` (--guess) wins, then the case's; a warm start from another
// case reads <out_root>/<study>/<case>/solution.iterate. A .last_iterate that carries IPOPT's
// state (written during a solve) comes back with it (has_state), to resume that solve; every other
// guess is x only; with o.warm_start the description says so, and a guess that is no solution or
// that resumes a state is refused. InputError naming what is missing.
ocp::NlpIterate starting_point_for(const GaitOcp& ocp, const GaitCase& c,
                                   const GaitPredictionOptions& o, std::string& description);

// The case's folder: out_root/<study>/<case>.
std::filesystem::path gait_case_dir(const GaitCase& c, const GaitPredictionOptions& o);

// Throws InputError for bad input (case, model, guess); a solve that fails is returned with
// solve.converged == false.
GaitPrediction predict_gait(const GaitCase& c, const GaitPredictionOptions& o);

// Decodes an iterate (used by predict_gait; exposed for tests).
void decode_prediction(GaitPrediction& p, std::span<const double> x);

}  // namespace footbench
