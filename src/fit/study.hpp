// What validate and fit share: the base model and settings, experiments with candidate edits,
// fit targets (experiment cases compared with their digitised curve) and the objective.
//
// Objective (docs/validate-and-fit.md): for target i, rms_i is the RMS difference of deformation
// between simulation and experiment at matched force over the experimental loading branch
// (report/compare.hpp, compare_loading_branch: each experimental point inside the overlapping
// force range is compared with the simulation interpolated at its force), and s_i is the
// deformation range of that experimental loading branch (max - min, in the same unit). Then
//     J = sum_i (rms_i / s_i)^2
// is dimensionless, so Ker (mm vs kN), Yawar (mm vs BW) and Welte (normalised compression vs BW)
// targets mix on a common footing: each counts by its RMS as a fraction of its own curve's size.
// A target whose comparison is impossible (too few converged points in the force range, a model
// that does not load, an exception in a solve) contributes kPenaltyTerm instead, and the
// evaluation is counted as penalised; converged points of a case with failures are still used.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "equilibrium/static_solver.hpp"
#include "experiments/experiment.hpp"
#include "experiments/reference_data.hpp"
#include "experiments/runner.hpp"
#include "fit/law_edits.hpp"
#include "report/compare.hpp"

namespace footbench::fit {

// Contribution of a target that cannot be compared: (rms / s)^2 = 100 is an RMS ten times the
// curve's own deformation range, far above any comparison that works (the nominal model's
// worst case is below 1).
inline constexpr double kPenaltyTerm = 100.0;

// The base of every run: model file and --set overrides, reference data, solver settings.
struct StudySettings {
  std::filesystem::path model_file;           // default: models/dhondt2024_4seg.toml
  std::vector<std::string> model_overrides;   // --set, applied to nominal and candidate alike
  std::filesystem::path reference_dir;        // default: <source>/reference_data
  SolveOptions solve;
  int threads = 0;                            // cases in parallel; 0 = hardware concurrency
  std::filesystem::path model_path() const;
  std::filesystem::path reference_path() const;
  RunSettings run_settings() const;
};

// "ker1987,yawar2021" -> experiment files; names or .toml files. Empty -> all three.
std::vector<std::filesystem::path> experiment_files(const std::vector<std::string>& names);

// The base model with every edit applied (the model of a case that uses the nominal fascia law),
// loaded and validated once, so that a bad law, parameter or table file is an InputError before
// any solve (inside a fit, a failing load would only be a penalty).
Model load_edited_model(const StudySettings& settings, const ModelEdits& edits);

// Candidate laws checked against the base model (check_law_choices) and turned into edits, the
// edited model loaded once (load_edited_model): a bad law, parameter or table file is an
// InputError before any solve. Used by validate, run --law and the sweep tasks.
struct CandidateLaws {
  ModelEdits edits;
  std::string nominal_fascia_law;  // the base model's fascia law ("" without a fascia)
  // The experiment with the edits in the cases they concern (apply_edits).
  Experiment apply(Experiment e, std::vector<bool>* changed = nullptr) const {
    return apply_edits(std::move(e), nominal_fascia_law, edits, changed);
  }
};
CandidateLaws check_candidate_laws(const StudySettings& settings, const std::vector<LawChoice>& laws);

// One fit target: an experiment case and the curve it is compared with.
struct Target {
  std::string text;        // as given
  std::string experiment;  // experiment name
  std::string case_name;
  std::string reference;   // curve id (reference_data/<id>_loading.csv or _loop.csv)
  std::string label() const { return experiment + "/" + case_name; }
};

// Resolves --target tokens against the experiments: "EXPERIMENT/CASE", a case name found in
// exactly one experiment, or a reference curve id (e.g. ker1987_a_intact; the first case in file
// order that is compared with it). InputError for an unknown or ambiguous token, a case without
// reference curve, or a target given twice.
std::vector<Target> resolve_targets(const std::vector<Experiment>& experiments,
                                    const std::vector<std::string>& tokens);

// The experiment reduced to the cases the targets need: the targets themselves, Yawar's
// displacement reference case and Welte's normalisation group (their measure depends on them).
Experiment reduce_to_targets(const Experiment& e, const std::vector<Target>& targets);

// The comparison of one target in one evaluation.
struct TargetEvaluation {
  std::string target;       // label
  bool compared = false;
  double rms = 0, max_abs = 0, mean = 0;  // deformation unit
  int overlap_points = 0;
  double scale = 0;         // s_i: deformation range of the experimental loading branch
  double term = 0;          // (rms / s)^2, or kPenaltyTerm
  int points = 0, failed_points = 0;
  std::string unit;
  std::string error;        // why it was not compared
};

struct Evaluation {
  double objective = 0;
  std::vector<TargetEvaluation> targets;
  int sweeps = 0;         // cases solved (one equilibrium sweep each)
  int load_points = 0;    // equilibrium solves at the requested loads
  int substeps = 0;       // extra intermediate loads solved by the sweeps' bisection
  int failed_points = 0;
  bool penalised = false;
  double wall_time_s = 0;
};

// Experiments, targets and their reference curves, loaded once; evaluates candidate edits.
class TargetSet {
 public:
  TargetSet(const StudySettings& settings, const std::vector<Experiment>& experiments,
            const std::vector<Target>& targets);

  // Runs the target cases with `edits` (never throws for a failing model or solve: penalty).
  // `results` (optional) receives the experiment results.
  Evaluation evaluate(const ModelEdits& edits, std::vector<ExperimentResult>* results = nullptr) const;

  const std::vector<Target>& targets() const { return targets_; }
  const std::string& nominal_fascia_law() const { return nominal_fascia_law_; }
  const Model& base_model() const { return *base_model_; }
  const StudySettings& settings() const { return settings_; }

 private:
  StudySettings settings_;
  std::shared_ptr<const Model> base_model_;
  std::string nominal_fascia_law_;
  std::vector<Target> targets_;
  std::vector<Experiment> reduced_;                 // per experiment with targets
  std::vector<ForceDeformationCurve> experimental_;  // per target
  std::vector<double> scale_;                        // per target
};

// Writes `curve` (force and deformation as compared) as the loading branch of reference curve
// `curve_id` in format footbench-reference-1: <dir>/<curve_id>_loading.csv, scales 1, offset 0,
// tolerances TBD. Points that would make the deformation decrease are left out (the format
// requires a non-decreasing loading branch). For synthetic targets (tests, recovery studies).
std::filesystem::path write_synthetic_reference(const std::filesystem::path& dir,
                                                const std::string& curve_id,
                                                const std::string& experiment,
                                                const ForceDeformationCurve& curve,
                                                const std::string& provenance,
                                                double body_weight_N = kPaperBodyWeight_N);

}  // namespace footbench::fit
