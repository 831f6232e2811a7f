// Running experiments end to end and reporting: the comparison of every case with its digitised
// curve (report/compare.hpp), the Yawar shift and the Welte stiffness ratio, written as
// report.md / report.json, and the provenance manifest (manifest.json: file hashes, git revision,
// every setting).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiments/reference_data.hpp"
#include "experiments/runner.hpp"

namespace footbench {

struct RunRequest {
  std::vector<std::filesystem::path> experiment_files;
  std::vector<std::string> experiment_overrides;  // applied to every experiment file
  RunSettings settings;
  std::filesystem::path out_dir = "results";
  std::filesystem::path reference_dir;  // default: <source>/reference_data
  // Applied to every experiment once loaded (run --law: candidate laws in the cases they concern).
  std::function<Experiment(Experiment)> edit_experiment;
};

struct RunOutcome {
  std::vector<ExperimentResult> results;
  nlohmann::json report;   // also written as report.json
  std::string summary_text;  // the printed table (also in report.md)
  int points = 0, failed = 0, comparison_errors = 0;
  double wall_time_s = 0;
};

// The simulated curve of a case as the paper compares it, converged points only:
// Ker force kN vs elongation_mm; Yawar (F - F_t0) BW vs displacement_mm; Welte BW vs
// compression_norm_1 up to compression_max_load_bw.
ForceDeformationCurve simulated_curve(const ExperimentResult& er, const CaseResult& cr,
                                      const std::string& deformation_column = "");

// The comparison block of one experiment (cases, shifts, ratios) as JSON.
nlohmann::json compare_experiment(const ExperimentResult& er, const std::filesystem::path& reference_dir);

// Run, write every file and build the report.
RunOutcome run_and_report(const RunRequest& request);

// Markdown table(s) of a report (the same text is printed by `footbench run`).
std::string report_markdown(const nlohmann::json& report);

}  // namespace footbench
