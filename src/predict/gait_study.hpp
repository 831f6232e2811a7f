// Gait studies as data (experiments/gait2024.toml; docs/gait-study-format.md): named cases of the
// predictive gait simulation, each the `[defaults]` plus what the case (and its `base` case, if
// any) changes. A case says which model file to use and how to edit it (model overrides by the
// model's key paths, locked coordinates, removed muscles, an insole moment), and the optimal
// control settings (mesh, speed, bounds rules, distances, weights, guess, tolerance).
//
// Merging: scalars and tables of settings replace the inherited value; `set`, `remove_muscles`
// and `fixed_activation` append to it; `lock` adds coordinates. A case's `base` is another case
// of the same study (chains allowed, cycles refused).
//
// Errors: InputError(study file, "cases.X.key" or "defaults.key", value, rule) for every problem
// of the file, including an unknown case asked for (listing the known ones).
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "model/law_choice.hpp"
#include "model/model.hpp"
#include "ocp/ipopt_option.hpp"
#include "predict/gait_problem.hpp"

namespace footbench {

// The values of the study key `hessian` and of --hessian.
inline const std::vector<std::string>& gait_hessians() {
  static const std::vector<std::string> names{"limited_memory", "limited_memory_nonlinear", "finite_difference",
                                              "exact"};
  return names;
}

// kFile is the command line's --guess (the study file has no such key): a .mot/.sto of
// coordinates, a footbench solution folder or its solution.iterate, or the .last_iterate of a
// stopped solve (resumed with its multipliers if it has them); its refusals name the command line.
enum class GuessKind { kQuasiRandom, kAntiphase, kTrajectory, kCase, kFile };

struct GaitGuess {
  GuessKind kind = GuessKind::kQuasiRandom;
  std::filesystem::path file;  // kTrajectory: an OpenSim .mot/.sto of coordinates; kFile: --guess
  std::string case_name;       // kCase: warm start from that case's solution
  // A trajectory guess without a column for a free coordinate: an error (false), or the
  // coordinate at its default (true, --guess-missing default; Falisse et al. 2019, data-informed
  // guess holds e.g. mtj at 0).
  bool hold_missing = false;
  // --warm-start: IPOPT starts near the guess, a solution (or an x-only iterate) near an optimum,
  // with warm_start_ipopt_options() (predict/gait_prediction.hpp) among the case's IPOPT options.
  // Refused for a guess that is no solution (the quasi-random guess, a .mot) and for a resumed
  // solve's state.
  bool warm_start = false;
  // --warm-start-multipliers: with warm_start, a solution written with IPOPT's state
  // (solution.iterate's multipliers and scaling) starts from those too; refused for one without.
  bool with_multipliers = false;
  std::string text() const;  // as written in the study ("quasi_random", ...); kFile: the path
};

// An extra coordinate moment added to the model by the case (the insole of D'Hondt et al. 2024).
struct AddedCoordinateMoment {
  std::string law;                     // a coordinate-moment law of the registry
  std::vector<std::string> coordinates;
  std::map<std::string, double> parameters;
};

// One case as it is solved: the study's settings, overlaid by the command line (gait predict's
// --mesh, --tol, --guess, ...: cli/cmd_gait_predict.cpp). This one value reaches the solver
// (predict_gait, predict/gait_prediction.hpp) and the report, which records it as run.
struct GaitCase {
  std::string study, name, description;
  std::vector<std::string> bases;  // the chain of base cases, nearest first
  std::filesystem::path model_file;  // absolute or relative to the working directory
  std::vector<std::string> model_overrides;  // "KEY=VALUE" (model/toml_overrides.hpp)
  // The command line's model edits, applied after the case's own (--set, then the edits of the
  // --law choices, added once the model is loaded), and the --law texts as given; both reported.
  std::vector<std::string> command_line_overrides, laws;
  std::vector<LawChoice> law_choices;  // the --law texts parsed, installed by load_case_model
  std::vector<std::pair<std::string, double>> lock;  // coordinate, value [rad or m]
  std::vector<std::string> remove_muscles;
  std::optional<AddedCoordinateMoment> insole;
  GaitOcpSettings ocp;  // mesh, speed, bounds rules, distances, weights, nerve block, ...
  double tolerance = 1e-4;
  int max_iterations = 10000;
  double max_wall_time_s = 0;  // 0: none
  // "limited_memory" (L-BFGS, as PredSim), "limited_memory_nonlinear" (L-BFGS over the variables
  // that enter nonlinearly, GaitOcp::nonlinear_variables), "finite_difference" (GaitOcpSettings::
  // differenced_hessian) or "exact" (second derivatives by AD: not available, refused by name).
  std::string hessian = "limited_memory";
  std::string ordering = "scotch";  // MUMPS ordering (ocp/ipopt_solver.hpp: scotch is the fastest reproducible one)
  // Further IPOPT options by name (study key `ipopt`; then a warm start's, then --ipopt's), applied
  // after footbench's own, in this order; IPOPT checks names, types and ranges when the solve
  // starts. As run, they are the report's `ipopt_options`.
  ocp::IpoptOptionList ipopt_options;
  GaitGuess guess;
  std::string label() const { return study + "/" + name; }
};

struct GaitStudy {
  std::string file, name, description, source;
  // condition_start: "warm" (the default) starts each condition from its base's solution, "cold"
  // from the condition's own guess (`footbench gait study`, docs/gait-study.md).
  bool warm_conditions = true;
  std::vector<std::string> case_names;  // in file order
  std::map<std::string, GaitCase> cases;
  const GaitCase& at(const std::string& case_name) const;  // InputError listing the cases
};

// The study file: an existing path, or a bare study name looked up as experiments/<name>.toml of
// the source tree.
std::filesystem::path gait_study_path(const std::string& study);
GaitStudy read_gait_study(const std::filesystem::path& file);
// The same from the file's text; relative paths in it are taken from `file`'s folder.
GaitStudy parse_gait_study(std::string_view text, const std::filesystem::path& file);
// "<study>/<case>" -> the case (InputError("command line", "case", text, ...) if malformed).
GaitCase find_gait_case(const std::string& study_slash_case);

// The case's model: its file with the case's edits, then `extra_overrides` (the command line's
// --set edits) and the law choices (--law, model/law_choice.hpp), applied last, read and
// validated like any model file (model/load_model.hpp).
Model load_case_model(const GaitCase& c, const std::vector<std::string>& extra_overrides = {},
                      const std::vector<LawChoice>& laws = {});

}  // namespace footbench
