// The three experiments of D'Hondt et al. (2024) Fig 2 (experiments/*.toml), run once per test
// process on the nominal model with the default solver settings and shared by the Slow* suites
// (findings, golden files, agreement with the digitised curves). One full run takes ~5-15 s.
#pragma once

#include <map>
#include <mutex>
#include <string>

#include "experiments/runner.hpp"
#include "model/load_model.hpp"
#include "report/report.hpp"

namespace footbench::test {

inline const ExperimentResult& experiment_run(const std::string& name) {
  static std::mutex mutex;
  static std::map<std::string, ExperimentResult> runs;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = runs.find(name);
  if (it == runs.end()) {
    RunSettings settings;
    settings.model_file = default_model_path();
    it = runs.emplace(name, run_experiment(load_experiment(experiment_path(name)), settings)).first;
  }
  return it->second;
}

inline const CaseResult& case_run(const std::string& experiment, const std::string& case_name) {
  const CaseResult* c = experiment_run(experiment).find_case(case_name);
  if (!c) throw std::runtime_error("no case " + case_name + " in experiment " + experiment);
  return *c;
}

// Value of `column` at `load` [N] in a case (the load must be one of the case's loads and the
// point converged; otherwise throws, which fails the calling test).
inline double value_at_load(const CaseResult& c, double load, const std::string& column) {
  for (std::size_t i = 0; i < c.points.size(); ++i) {
    if (c.points[i].load != load) continue;
    if (!c.points[i].converged)
      throw std::runtime_error(c.experiment_case->name + ": the point at " + std::to_string(load) +
                               " N did not converge: " + c.points[i].status);
    return c.rows[i].get(column);
  }
  throw std::runtime_error(c.experiment_case->name + " has no load " + std::to_string(load) + " N");
}

}  // namespace footbench::test
