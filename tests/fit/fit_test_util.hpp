// Shared pieces of the fit tests: a temporary folder, experiments cut down to a few loads (the
// fit tests solve each case many times), and synthetic reference curves made by the model.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "experiments/experiment.hpp"
#include "experiments/runner.hpp"
#include "fit/study.hpp"
#include "report/report.hpp"
#include "../temp_path.hpp"

namespace footbench::fit::test {

class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(footbench::test::process_temp_path("footbench_fit_" + name)) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// The experiment reduced to one case with the given loads (N).
inline Experiment one_case(const std::string& experiment, const std::string& case_name,
                           const std::vector<double>& loads) {
  Experiment e = load_experiment(experiment_path(experiment));
  const ExperimentCase* found = e.find_case(case_name);
  if (!found) throw std::runtime_error("no case " + case_name);
  ExperimentCase c = *found;
  c.loads = loads;
  e.cases = {c};
  return e;
}

// Ker intact (case 1, Natali fascia) at 8 loads over the experiment's 0-3 kN.
inline Experiment ker_intact_8_loads() {
  return one_case("ker1987", "1_intact_natali", {0, 250, 500, 1000, 1500, 2000, 2500, 3000});
}

// Yawar toes 0 deg (its own displacement reference) at 8 loads over 10-2400 N.
inline Experiment yawar_toe0_8_loads() {
  return one_case("yawar2021", "toe0", {10, 100, 300, 600, 1000, 1400, 1900, 2400});
}

// Runs the (single-case) experiment with `overrides` added to its case and writes its simulated
// curve as the loading branch of the case's reference curve in `dir`.
inline void write_synthetic_curve(const std::filesystem::path& dir, Experiment e,
                                  const std::vector<std::string>& overrides) {
  ExperimentCase& c = e.cases.at(0);
  c.model_overrides.insert(c.model_overrides.end(), overrides.begin(), overrides.end());
  const ExperimentResult r = run_experiment(e, RunSettings{});
  const CaseResult& cr = r.cases.at(0);
  ASSERT_EQ(cr.converged_count(), static_cast<int>(cr.points.size())) << "synthetic run failed";
  std::string provenance;
  for (const auto& o : overrides) provenance += (provenance.empty() ? "" : ", ") + o;
  write_synthetic_reference(dir, c.reference, e.name, simulated_curve(r, cr), provenance);
}

}  // namespace footbench::fit::test
