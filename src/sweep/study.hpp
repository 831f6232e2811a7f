// A study file (format footbench-study-1, docs/sweep.md): what every task runs, the parameters
// that vary and how they are sampled. Read strictly (io/toml_reader.hpp): an unknown key, a
// missing key, a wrong type or a value outside its rule is an InputError "FILE: KEY = VALUE: RULE".
// Checks that need the model (key paths, law parameters and their ranges) are made when the study
// is planned (sweep/plan.hpp).
//
//   format = "footbench-study-1"
//   name = "fascia_area"                       # label of the study (letters, digits, _ - .)
//   [task]                                     # what each task runs (sweep/task_kinds.hpp)
//   command = "run"                            #   run | validate | gait_predict
//   experiment = "ker1987"                     #   run: ker1987 | yawar2021 | welte2018 | all | FILE.toml
//   [sampling]
//   method = "grid"                            # list | grid | random | latin_hypercube | saltelli
//   [[parameters]]
//   name = "fascia_area"  unit = "m2"          # column fascia_area_m2 of plan.csv and sweep.csv
//   set = "plantar_fascia.area"                # model key path(s) (--set), or law = "PART.NAME"
//   values = [3.5e-5, 7.0e-5, 1.4e-4]          # or range = [lo, hi] (+ levels for a grid)
#pragma once

#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "sweep/sampling.hpp"

namespace footbench::sweep {

inline constexpr const char* kStudyFormat = "footbench-study-1";
// Largest number of tasks a study may expand to (a named error beyond: a typo in `samples` or
// `levels` must not fill a disk with task folders).
inline constexpr std::size_t kMaxTasks = 100000;

enum class Method { kList, kGrid, kRandom, kLatinHypercube, kSaltelli };
const char* to_string(Method m);

// One value of a parameter: a number, or (list and grid of `set` parameters) a TOML string or
// boolean such as a law name or a lock flag.
struct ParameterValue {
  double number = std::numeric_limits<double>::quiet_NaN();
  std::string text;   // as written into the override: 7e-05, "PlantarFasciaGefen2002", true
  std::string label;  // as written in plan.csv and sweep.csv: 7e-05, PlantarFasciaGefen2002, true
  bool numeric = true;
};
ParameterValue numeric_value(double v);

struct Parameter {
  std::string name, unit;
  std::string key;                    // its key path in the study file: parameters[name]
  std::vector<std::string> set_keys;  // model key paths; [*] = every entry (expanded when planned)
  std::string law;                    // or "PART.NAME": a numeric parameter of a part's law
  std::vector<ParameterValue> values; // list, grid
  bool has_range = false;
  double lo = 0, hi = 0;
  std::size_t levels = 0;             // grid over a range
  Distribution distribution = Distribution::kUniform;
  // Column of plan.csv / sweep.csv: name_unit (e.g. fascia_area_m2).
  std::string column() const { return name + "_" + unit; }
};

// What every task runs. Paths are absolute (relative ones in the file are relative to it).
struct TaskSpec {
  std::string command;                   // a task kind (sweep/task_kinds.hpp)
  std::string experiment;                // run: name, "all" or an absolute .toml path
  std::vector<std::string> experiments;  // validate: names or absolute .toml paths (empty: all)
  std::filesystem::path model;           // empty: the default model
  std::vector<std::string> set;          // fixed model overrides
  std::vector<std::string> laws;         // fixed law choices PART=LAW[:k=v,...]
  std::vector<std::string> case_set;     // run: fixed experiment-file overrides
  std::string gait_case;                 // gait_predict: STUDY/CASE
  int mesh = 0;                          // gait_predict: mesh intervals (0: the case's)
  double tolerance = 0;                  // gait_predict: IPOPT tolerance (0: the case's)
  std::string guess;                     // gait_predict: --guess (absolute path; empty: the case's)
  int threads = 1;                       // cases solved (or collocation points) in parallel inside one task
};

struct CollectSpec {
  std::vector<std::string> results;  // patterns (* = any text) of the results sweep.md and the
                                     // figure show; empty: every result
  int bootstrap = 1000;              // Saltelli: bootstrap resamples
  double confidence = 0.95;          // Saltelli: confidence of the intervals
};

struct Study {
  std::filesystem::path file;  // as given
  std::string text;            // the file's text (copied into the sweep folder)
  std::string name, description;
  TaskSpec task;
  Method method = Method::kList;
  std::size_t samples = 0;        // random, latin_hypercube: tasks; saltelli: base rows
  std::uint64_t seed = 1;
  SaltelliBase saltelli_base = SaltelliBase::kLatinHypercube;
  std::vector<Parameter> parameters;
  CollectSpec collect;
  std::size_t task_count() const;
};

// Reads and checks a study file (everything that does not need the model).
Study load_study(const std::filesystem::path& file);
Study parse_study(const std::string& text, const std::filesystem::path& file);

}  // namespace footbench::sweep
