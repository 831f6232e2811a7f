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
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "gait/analysis.hpp"
#include "ocp/ipopt_solver.hpp"
#include "predict/gait_problem.hpp"
#include "predict/gait_study.hpp"

namespace footbench {

// A solve at a coarser mesh whose solution started this one (gait predict --coarse-mesh).
struct CoarseStage {
  int mesh_intervals = 0;
  bool converged = false;
  std::string status;  // IPOPT's
  int iterations = 0;
  double solve_time_s = 0, objective = 0;
  std::filesystem::path folder;  // its own outputs
};

// What a prediction needs besides its case (GaitCase, predict/gait_study.hpp, which says what is
// solved): where it is written, its threads, where its progress goes, when it stops, and what the
// manifest says about how it was started.
struct GaitRun {
  std::filesystem::path out_root = "results";  // the case goes to out_root/<study>/<case>
  std::filesystem::path out_dir;               // if given, exactly here instead
  int threads = 0;                             // 0: every core
  std::ostream* progress = nullptr;            // per-iteration lines
  const std::atomic<bool>* stop = nullptr;     // set to stop at the next iteration (not converged)
  // Where the last iterate is kept during the solve (empty: not kept).
  std::filesystem::path iterate_file;
  std::string command_line;                    // reported (manifest.json)
  std::optional<CoarseStage> coarse_stage;     // reported (report.json)
};

// IPOPT's options for a start from a point near an optimum without its multipliers (--warm-start,
// the fine stage of --coarse-mesh): x pushed into its bounds by as little as IPOPT allows (its
// default, 1e-2 of the range, moves a converged point far), a small barrier parameter, bound
// multipliers mu / slack (complementarity mu from the start, not 1), and the least-squares
// constraint multipliers kept however large (IPOPT sets them to 0 above 1e3, which the gait
// problems' are). docs/gait.md "Starting from a coarser mesh" has the measurements.
const ocp::IpoptOptionList& warm_start_ipopt_options();

// An IPOPT option's value as the refusals name it: a string quoted, a number as written.
std::string ipopt_option_text(const ocp::IpoptOptionValue& value);

// --warm-start on the case: c.guess.warm_start, and warm_start_ipopt_options() appended to the case's
// IPOPT options (so that options given after them, --ipopt's, still override them).
void use_warm_start(GaitCase& c);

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

// Resolves the case's guess (c.guess: the study's, or the command line's file); a warm start from
// another case reads <out_root>/<study>/<case>/solution.iterate. A .last_iterate that carries
// IPOPT's state (written during a solve) comes back with it (has_state), to resume that solve;
// every other guess is x only; with c.guess.warm_start the description says so, and a guess that
// is no solution or that resumes a state is refused. InputError naming what is missing.
ocp::NlpIterate starting_point_for(const GaitOcp& ocp, const GaitCase& c, const std::filesystem::path& out_root,
                                   std::string& description);

// The case's folder: run.out_dir if given, else out_root/<study>/<case>.
std::filesystem::path gait_case_dir(const GaitCase& c, const GaitRun& run);

// Throws InputError for bad input (case, model, guess); a solve that fails is returned with
// solve.converged == false.
GaitPrediction predict_gait(const GaitCase& c, const GaitRun& run);

// Decodes an iterate (used by predict_gait; exposed for tests).
void decode_prediction(GaitPrediction& p, std::span<const double> x);

}  // namespace footbench
