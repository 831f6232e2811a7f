// Options that `validate` and `fit` share: the base model, its overrides, the reference curves and
// the threads, turned into fit::StudySettings.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "cli/option_checks.hpp"
#include "fit/study.hpp"

namespace footbench::cli {

struct StudyOptions {
  std::string model, reference_dir;
  std::vector<std::string> set;
  int threads = 0;
};

inline void add_study_options(CLI::App* cmd, StudyOptions& o, const std::string& set_help) {
  cmd->add_option("--model", o.model, "model file (default models/dhondt2024_4seg.toml)");
  cmd->add_option("--set", o.set, set_help);
  cmd->add_option("--reference-dir", o.reference_dir, "reference curves (default reference_data/)");
  add_threads_option(cmd, o.threads);
}

inline void apply_study_options(const StudyOptions& o, fit::StudySettings& s) {
  s.model_file = o.model;
  s.model_overrides = o.set;
  s.reference_dir = o.reference_dir;
  s.threads = o.threads;
}

}  // namespace footbench::cli
