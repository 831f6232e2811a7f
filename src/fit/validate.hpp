// `footbench validate`: every experiment run twice, with the nominal model and with candidate
// laws (fit/law_edits.hpp), compared side by side with the experiments using the metrics of
// `footbench run` (report/report.hpp: RMS and largest difference per case at matched force,
// Yawar shift, Welte stiffness ratio).
//
// Writes DIR/validate.md, DIR/validate.json, the two runs' results as `footbench run` writes them
// (DIR/nominal/<experiment>/<case>.csv and DIR/candidate/..., each with report.json) and Fig 2
// with the candidate overlaid on the nominal (DIR/fig2_validate.{png,svg,pdf,gp}; one panel per
// experiment, DIR/fig2<letter>_validate.*, when not all three experiments were run).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fit/law_edits.hpp"
#include "fit/study.hpp"
#include "io/shortfall.hpp"

namespace footbench::fit {

struct ValidateRequest {
  StudySettings settings;
  std::vector<std::filesystem::path> experiment_files;  // default: all three
  std::vector<LawChoice> laws;
  std::string candidate_name;  // legend name; default: the --law texts
  std::filesystem::path out_dir = "results/validate";
  bool figure = true;
};

struct ValidateOutcome {
  nlohmann::json report;  // also DIR/validate.json
  std::string table;      // the printed table, also DIR/validate.md
  int points = 0, failed_nominal = 0, failed_candidate = 0;
  std::vector<std::string> figures;  // files written
  Shortfalls shortfalls;  // failed points and comparisons not made, both runs (also in validate.json)
  double wall_time_s = 0;
};

ValidateOutcome run_validate(const ValidateRequest& request);

// Markdown of a validate.json report.
std::string validate_markdown(const nlohmann::json& report);

}  // namespace footbench::fit
