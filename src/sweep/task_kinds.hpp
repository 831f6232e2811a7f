// What a task runs: one entry per footbench command a sweep can drive. Each task is that command
// run as a child `footbench` process (sweep/task.hpp says why), so a kind is four functions:
// its [task] keys, the checks made when the study is planned, the command line of one task and
// the key results read back from the command's output folder.
//
//   run       footbench run <experiment|all> [--model M] [--set K=V ...] [--law PART=LAW:k=v ...]
//                           [--case-set K=V ...] --threads T --out OUT
//   validate  footbench validate --law PART=LAW[:k=v] ... [--experiments a,b] [--model M]
//                           [--set K=V ...] --threads T --no-figure --out OUT
//             (results: the candidate's, OUT/candidate/)
//
//   gait_predict  footbench gait predict STUDY/CASE [--model M] [--set K=V ...] [--law ...]
//                           [--mesh N] [--tol X] [--guess G] --threads T --out OUT
//             (results: converged_1 and the report figures of OUT/<study>/<case>/report.json:
//             objective, iterations, solve_time_s, stride_time_s, stride_length_m, speed_m_per_s,
//             stance_percent_r, cost_of_transport_J_per_kg_m, peak_* ...; a solve that did not
//             converge makes the task incomplete)
//
// Adding a command is one more TaskKind in task_kinds.cpp: its keys, a check, its argument list
// and a reader of its report figures.
//
// Key results of `run` and `validate` (from report.json and the case CSVs), units in the names:
//   <experiment>/<case>/rms_<unit>                 RMS difference from the digitised curve at
//                                                  matched force (report/compare.hpp), mm or 1
//   <experiment>/<case>/<measure>_at_max_load_<unit>  the experiment's measure at the case's
//                                                  highest load (elongation, displacement: mm;
//                                                  Welte: compression in mm at the highest load
//                                                  within compression_max_load_bw); NaN if that
//                                                  point failed
//   yawar2021/shift_<second>_vs_<first>_mm         simulated mean shift at matched force
//   welte2018/stiffness_ratio_<group>_1            simulated slope ratio (first / second)
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "sweep/study.hpp"

namespace footbench::sweep {

// The overrides of one task: the fixed ones of the study followed by the parameters'.
struct TaskEdits {
  std::vector<std::string> set;   // model overrides KEY=VALUE (--set)
  std::vector<std::string> laws;  // law choices PART=LAW[:k=v,...] (--law), one per part
};

// The key results of a finished task, and why it is incomplete (failed load points, comparisons
// that could not be made), if it is.
struct KeyResults {
  std::vector<std::pair<std::string, double>> values;
  std::vector<std::string> problems;
};

struct TaskKind {
  std::string name;                        // [task] command
  std::vector<std::string> task_keys;      // [task] keys besides `command`
  std::vector<std::string> required_keys;  // of those, the required ones
  bool takes_laws = false;                 // law parameters allowed (--law)
  // Named errors for the fixed part of [task] (experiment names, at least one law, ...).
  std::function<void(const TaskSpec&, const std::string& study_file)> check_spec;
  // Named errors for one task's edits: the model loads and validates with them.
  std::function<void(const TaskSpec&, const TaskEdits&)> check_edits;
  // Arguments after the executable; the command writes everything into `out`.
  std::function<std::vector<std::string>(const TaskSpec&, const TaskEdits&, int threads,
                                         const std::filesystem::path& out)>
      arguments;
  // Key results of a finished command from its output folder (InputError if unreadable).
  std::function<KeyResults(const std::filesystem::path& out)> results;
};

const std::vector<TaskKind>& task_kinds();
const TaskKind* find_task_kind(const std::string& name);
std::string task_kind_names();  // "run or validate"

// Key results of a `footbench run` output folder (report.json and <experiment>/<case>.csv).
KeyResults run_results(const std::filesystem::path& dir);
// Key results of a `footbench gait predict` output root (its one <study>/<case>/report.json).
KeyResults gait_predict_results(const std::filesystem::path& out);

}  // namespace footbench::sweep
