// Gathering a sweep (`footbench sweep collect DIR`):
//
//   DIR/sweep.csv   one row per task: task_id, the parameters (name_unit), state, then every key
//                   result (sweep/task_kinds.hpp); empty cells where a task has no value. Numbers
//                   are written in their shortest round-trip form, so two runs of the same study
//                   give the same file byte for byte.
//   DIR/sweep.md    the tasks' states, every missing, failed or incomplete task by id with its
//                   reason; for a Saltelli sample the first-order and total Sobol indices of each
//                   shown result with bootstrap intervals (sweep/sobol.hpp), otherwise the range
//                   of each shown result.
//   DIR/sweep.png   (+ .svg, .pdf, .gp) Saltelli: the indices as bars with their intervals, one
//                   panel per shown result; otherwise each shown result against each numeric
//                   parameter.
// "Shown" results are those matching the study's [collect] results patterns (all if none).
// Sobol indices use the base rows whose A, B and AB_i tasks all have a finite value of the
// result; the others are left out and counted.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "io/shortfall.hpp"
#include "sweep/plan.hpp"
#include "sweep/sobol.hpp"
#include "sweep/task.hpp"

namespace footbench::sweep {

struct ResultIndices {
  std::string result;
  std::size_t rows_used = 0, rows_left_out = 0;
  bool computed = false;
  std::string why_not;  // when not computed
  SobolIndices indices;
};

struct Collected {
  Plan plan;
  std::vector<TaskStatus> status;          // per task
  std::vector<std::string> result_names;   // every result, in first-seen order
  std::vector<std::string> shown;          // those sweep.md and the figure show
  std::vector<ResultIndices> sobol;        // Saltelli: per shown result
  std::size_t done = 0, incomplete = 0, failed = 0, missing = 0;
  std::vector<std::string> files;          // written
  bool all_done() const { return incomplete + failed + missing == 0; }
  // Value of result `r` in task `t` (NaN if absent).
  double value(std::size_t t, const std::string& r) const;
};

// Reads every task's state; no file is written.
Collected gather(const std::filesystem::path& dir);

// Whether `name` matches `pattern` (* = any text, possibly empty).
bool matches(const std::string& pattern, const std::string& name);

// Gathers and writes sweep.csv, sweep.md and (unless !figure) the figure.
Collected collect(const std::filesystem::path& dir, bool figure = true);

// Every task that is not done, as a shortfall: item "task 00007", reason
// "missing (fascia_area_m2 = 7e-05): no result.json".
Shortfalls task_problems(const Collected& c);

}  // namespace footbench::sweep
