// Planning a study: its parameters sampled (sweep/sampling.hpp), every task turned into the
// overrides of one footbench command (sweep/task_kinds.hpp) and checked against the model before
// anything is written, then the sweep folder:
//
//   DIR/study.toml                  the study file as planned (provenance)
//   DIR/plan.json                   the plan: study settings, parameters, every task's values
//   DIR/plan.csv                    task_id, one column per parameter (name_unit); a Saltelli
//                                   plan adds saltelli_row, saltelli_matrix (A, B, AB_<name>)
//   DIR/tasks/<id>/task.json        the task's manifest: its values, overrides and command line
//
// Task ids are the 0-based task indices; a task's folder is the index in five digits
// (tasks/00017), which is also the SLURM array index.
//
// `set` keys may use [*] for every entry of an array of tables (muscles[*].passive_shift); it is
// expanded against the model file, by entry name, when the study is planned. A law parameter
// (`law = "PART.NAME"`) becomes a --law choice PART=LAW:NAME=VALUE, LAW being the law the study
// gives the part in task.laws, else the model's law of the part (model/law_choice.hpp).
//
// The folder is written under a temporary name and renamed into place: a bad study leaves
// nothing, and an existing folder is refused unless `force` (and then replaced as a whole, only
// if it is a sweep folder).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sweep/study.hpp"
#include "sweep/task_kinds.hpp"

namespace footbench::sweep {

inline constexpr const char* kPlanFormat = "footbench-sweep-plan-1";
inline constexpr const char* kTaskFormat = "footbench-sweep-task-1";

struct PlannedTask {
  std::size_t index = 0;
  std::vector<ParameterValue> values;  // one per parameter
  TaskEdits edits;
  std::optional<SaltelliRow> saltelli;
};

struct Plan {
  std::string study_name, study_description, study_file, study_sha256;
  Method method = Method::kList;
  std::uint64_t seed = 1;
  std::size_t samples = 0;
  TaskSpec task;
  std::vector<Parameter> parameters;  // set keys expanded
  CollectSpec collect;
  std::vector<PlannedTask> tasks;
};

// Samples the study and checks every task (InputError naming the study file, the task and its
// values). Nothing is written.
Plan make_plan(const Study& study);

// Writes the sweep folder (see the header comment); `study_text` is copied to DIR/study.toml.
void write_plan(const Plan& plan, const std::string& study_text, const std::filesystem::path& dir,
                bool force);

// Reads DIR/plan.json (InputError if it is missing or malformed: not a sweep folder).
Plan read_plan(const std::filesystem::path& dir);

std::string task_id(std::size_t index);  // "00017"
std::filesystem::path task_dir(const std::filesystem::path& dir, std::size_t index);

// The task's manifest (task.json) content and its reading back.
nlohmann::json task_manifest(const Plan& plan, const PlannedTask& task, const std::filesystem::path& dir);
struct TaskManifest {
  std::size_t index = 0;
  TaskSpec spec;
  TaskEdits edits;
};
TaskManifest read_task_manifest(const std::filesystem::path& dir, std::size_t index);

// "fascia_area_m2 = 7e-05, c1_Pa = 8e+06" (for messages).
std::string values_text(const Plan& plan, const PlannedTask& task);

// Label of a Saltelli matrix: A, B, AB_<parameter name>.
std::string saltelli_matrix_name(const Plan& plan, std::size_t matrix);

}  // namespace footbench::sweep
