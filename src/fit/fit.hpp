// Calibration of named law parameters against digitised (or synthetic) curves with NLopt.
//
// Each parameter p_j is scaled to u_j = (p_j - lo_j) / (hi_j - lo_j) in [0, 1]; the optimiser
// works on u. Every objective evaluation runs the equilibrium sweeps of the target cases (and
// the cases their measure needs) with the parameter edits and returns J (fit/study.hpp). The
// optimiser is derivative-free: BOBYQA (default), SBPLX, Nelder-Mead or COBYLA locally; CRS2-LM,
// ISRES, DIRECT-L or ESCH globally (bounds are always given). The random seed is fixed, so a fit
// repeats exactly.
//
// After the fit: the curvature d2J/du_j^2 at the optimum (central differences, step h in u, one
// sided at a bound), the mixed second derivatives when there are 2..4 parameters, and a profile of
// J with one parameter moved by -10, -5, +5, +10 % of its fitted value, the others fixed.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fit/study.hpp"
#include "io/shortfall.hpp"

namespace footbench::fit {

struct FitOptions {
  std::string algorithm = "bobyqa";
  int max_evals = 60;          // objective evaluations of the optimiser (analysis not included)
  double xtol_scaled = 1e-4;   // stop when a step moves every scaled parameter by less
  double ftol_abs = 0;         // stop when J improves by less (0: off)
  double initial_step = 0.05;  // first step of the local methods, in u
  unsigned seed = 1;           // nlopt::srand (global methods; fixed for repeatable fits)
  bool analyse = true;         // curvature and profiles after the fit
  double curvature_step = 0.01;                           // h, in u
  std::vector<double> profile = {-0.10, -0.05, 0.05, 0.10};  // relative changes of p_j
};

// The NLopt algorithm of an --algorithm name; InputError listing the known names.
int algorithm_id(const std::string& name);
std::vector<std::string> algorithm_names();

struct ProfilePoint {
  double relative_change = 0;  // of the parameter
  double value = 0;            // parameter value
  double objective = 0;
  bool penalised = false;
};

struct ParameterReport {
  FitParameter parameter;
  double fitted = 0;
  double scaled_start = 0, scaled_fitted = 0;
  bool at_bound = false;        // fitted within 1e-3 (scaled) of lo or hi
  double curvature_scaled = 0;  // d2J/du^2
  double curvature = 0;         // d2J/dp^2 = d2J/du^2 / (hi - lo)^2
  // Relative change of p that raises J by 10 % on the quadratic model (J* > 0 and curvature > 0;
  // NaN otherwise): delta = sqrt(0.2 J* / curvature) / |p*|. Small = well determined.
  double relative_change_for_10pct = 0;
  // The same from the profile: J(p*(1 + d)) - J* = b d + c d^2 fitted by least squares to the
  // profile points (robust where J is not smooth at the curvature step, e.g. when the matched-
  // force comparison gains or loses an experimental point): sqrt(0.1 J* / c) (NaN if c <= 0 or
  // fewer than 2 profile points).
  double relative_change_for_10pct_profile = 0;
  std::vector<ProfilePoint> profile;
};

struct FitResult {
  std::string algorithm;
  std::string nlopt_result;  // NLopt's return code or the exception that ended the run
  std::vector<ParameterReport> parameters;
  std::vector<std::vector<double>> hessian_scaled;  // d2J/du_i du_j (2..4 parameters)
  Evaluation start, best;     // J and per-target comparison at the start and at the optimum
  int evaluations = 0;        // optimiser evaluations
  int analysis_evaluations = 0;
  int penalised_evaluations = 0;  // over all evaluations
  int sweeps = 0, load_points = 0, substeps = 0, failed_points = 0;  // over all evaluations
  double optimiser_time_s = 0, wall_time_s = 0;
  std::vector<std::vector<double>> history;  // per optimiser evaluation: p..., J
  ModelEdits fitted_edits;    // the overrides that reproduce the fitted model
  // --law arguments of `footbench validate` that reproduce the fitted model (empty when a part's
  // elements have different laws).
  std::vector<std::string> reproduce_laws;
  // What the fit could not deliver: targets not compared at the fitted parameters, the fitted
  // model's failed points (when run_fit was given `best_results`), an optimiser failure.
  Shortfalls shortfalls;
};

struct FitRequest {
  StudySettings settings;
  std::vector<Experiment> experiments;   // the experiments the targets come from
  std::vector<std::string> target_tokens;
  std::vector<LawChoice> laws;           // candidate laws the parameters belong to (optional)
  std::vector<FitParameter> parameters;  // parsed (parse_fit_parameter); checked here
  FitOptions options;
};

// Runs the fit. InputError for bad targets, parameters or algorithm; never for a failing solve.
// `best_results` (optional) receives the experiment results of the fitted model.
FitResult run_fit(const FitRequest& request, std::vector<ExperimentResult>* best_results = nullptr);

nlohmann::json fit_json(const FitRequest& request, const FitResult& result);
std::string fit_markdown(const FitRequest& request, const FitResult& result);

// Writes DIR/fit.md, DIR/fit.json and the fitted model's CSVs under DIR/fitted.
void write_fit(const std::filesystem::path& dir, const FitRequest& request, const FitResult& result,
               const std::vector<ExperimentResult>& best_results);

}  // namespace footbench::fit
