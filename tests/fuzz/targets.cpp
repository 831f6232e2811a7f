// The fuzz targets; see targets.hpp. Targets whose reader needs more than the file's text (the
// file name of a reference curve, the kind of a law table or storage file, the import mode of an
// .osim) take it from the input's first line, so that the fuzzer mutates it too:
//   reference   FILE_NAME.csv            then the CSV text
//   law_table   stress_strain | force_strain | moment_angle
//   storage     mot | sto
//   osim        tibia_foot r | tibia_foot l | whole_body
//   trajectory  the options' words: auto (--filter auto), none (no filter), hold (--missing
//               default, --guess-missing default), periodic / aperiodic; then the .mot/.sto text
//   sweep_dir   a sweep folder as "--- RELATIVE/PATH" lines, each followed by that file's text
//   cli         the arguments after `footbench`, one per line, up to an empty line (@SRC@ stands
//               for the source tree); then the text of the file input.txt (arguments may name it)
#include "targets.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>

#include "cli/commands.hpp"
#include "cli/exit_status.hpp"
#include "experiments/experiment.hpp"
#include "gait/trajectory.hpp"
#include "experiments/reference_data.hpp"
#include "io/input_error.hpp"
#include "io/osim_import.hpp"
#include "io/storage.hpp"
#include "laws/law_table.hpp"
#include "laws/tabulated_law.hpp"
#include "ocp/iterate_file.hpp"
#include "model/law_defaults.hpp"
#include "model/load_model.hpp"
#include "predict/gait_study.hpp"
#include "sweep/collect.hpp"
#include "sweep/study.hpp"
#include "sweep/task.hpp"

namespace footbench::fuzz {
namespace {

namespace fs = std::filesystem;

// The first line (without its '\n') and the rest.
std::pair<std::string_view, std::string_view> split_first_line(std::string_view bytes) {
  const std::size_t nl = bytes.find('\n');
  if (nl == std::string_view::npos) return {bytes, {}};
  return {bytes.substr(0, nl), bytes.substr(nl + 1)};
}

// A folder of this process's own for the targets whose reader reads files, removed at the end.
struct ScratchDir {
  fs::path path;
  explicit ScratchDir(const std::string& target)
      : path(fs::temp_directory_path() / ("footbench_fuzz_" + target + "_" + std::to_string(getpid()))) {
    fs::create_directories(path);
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  // The bytes as the file `name` in the folder.
  fs::path file(const std::string& name, std::string_view bytes) const {
    const fs::path f = path / name;
    std::ofstream(f, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return f;
  }
};

void model(std::string_view bytes) {
  (void)load_model_from_string(bytes, "fuzz_model.toml");
}

// The experiment is read, then every case is made into a static case on the nominal model (which
// checks the names of removed structures), as `run` does.
void experiment(std::string_view bytes) {
  static const Model nominal = load_model(default_model_path());
  const Experiment e = load_experiment_from_string(std::string(bytes), "fuzz_experiment.toml");
  for (const ExperimentCase& c : e.cases) (void)make_static_case(nominal, e, c);
}

// The curve is read and its branches taken (an InputError for the branch a file does not have).
void reference(std::string_view bytes) {
  const auto [name, text] = split_first_line(bytes);
  const ReferenceCurve c = parse_reference_curve(text, fs::path(std::string(name)));
  (void)c.compared();
  for (auto branch : {&ReferenceCurve::loading_branch, &ReferenceCurve::unloading_branch}) {
    try {
      (void)(c.*branch)();
    } catch (const InputError&) {
    }
  }
}

// A table that validates becomes an interpolant that is finite at and between its rows and
// beyond its ends (linear extrapolation), and, for the tension kinds, non-decreasing.
void law_table(std::string_view bytes) {
  const auto [kind_text, text] = split_first_line(bytes);
  LawTableKind kind;
  if (kind_text == "stress_strain") kind = LawTableKind::kStressStrain;
  else if (kind_text == "force_strain") kind = LawTableKind::kForceStrain;
  else if (kind_text == "moment_angle") kind = LawTableKind::kMomentAngle;
  else return;
  const LawTable t = parse_law_table(std::string(text), "fuzz_table.csv", kind);
  const auto curve = make_law_curve(t, kind, Extrapolation::kLinear, Extrapolation::kLinear);
  std::vector<double> xs;
  for (std::size_t i = 0; i < t.x.size(); ++i) {
    xs.push_back(t.x[i]);
    if (i + 1 < t.x.size()) xs.push_back(t.x[i] + 0.5 * (t.x[i + 1] - t.x[i]));
  }
  const double span = t.x.back() - t.x.front();
  xs.insert(xs.begin(), t.x.front() - span);
  xs.push_back(t.x.back() + span);
  double scale = 0;
  for (double y : t.y) scale = std::max(scale, std::abs(y));
  double previous = -INFINITY;
  for (double x : xs) {
    if (!std::isfinite(x)) continue;
    const double y = (*curve)(x);
    if (!std::isfinite(y))
      throw PropertyViolation("law table: interpolant not finite at x = " + to_text(x));
    if (kind != LawTableKind::kMomentAngle && y < previous - 1e-9 * scale)
      throw PropertyViolation("law table: interpolant decreases at x = " + to_text(x));
    previous = y;
  }
}

// What the reader accepts the writer writes, and it reads back equal.
void storage(std::string_view bytes) {
  const auto [kind_text, text] = split_first_line(bytes);
  StorageKind kind;
  if (kind_text == "mot") kind = StorageKind::kMotion;
  else if (kind_text == "sto") kind = StorageKind::kStorage;
  else return;
  const StorageTable a = parse_storage(text, "fuzz_storage", kind);
  std::string written;
  try {
    written = storage_text(a, kind);
  } catch (const std::invalid_argument& e) {
    throw PropertyViolation(std::string("storage: the writer refuses what the reader read: ") + e.what());
  }
  const StorageTable b = parse_storage(written, "fuzz_storage (written)", kind);
  if (b.columns != a.columns || b.in_degrees != a.in_degrees || b.data.rows() != a.data.rows() ||
      b.data.cols() != a.data.cols() || b.data != a.data)
    throw PropertyViolation("storage: the written file does not read back equal");
}

// The .osim is written to a file of its own (the importer reads files: it hashes its input for
// the output's header), imported, and the result read back by the model reader, as import-osim
// does before it writes anything.
void osim(std::string_view bytes) {
  const auto [mode, text] = split_first_line(bytes);
  OsimImportOptions options;
  options.law_defaults = default_law_parameters;
  bool whole_body = false;
  if (mode == "tibia_foot r") options.side = "r";
  else if (mode == "tibia_foot l") options.side = "l";
  else if (mode == "whole_body") whole_body = true;
  else return;
  const ScratchDir scratch("osim");
  const fs::path& dir = scratch.path;
  const fs::path file = scratch.file("model.osim", text);
  if (whole_body) {
    options.settings_path = (dir / "settings.toml").string();
    std::ofstream(options.settings_path, std::ios::trunc) << "[import]\nsubsystem = \"whole_body\"\n";
  }
  const std::string model_text = import_osim_to_text(file.string(), options);
  (void)load_model_from_string(model_text, (dir / "imported.toml").string());
}

// An NLP iterate (the warm starts and resumes of gait predict; the reader reads files): what the
// reader accepts the writer writes, and it reads back equal, the solver's state included.
void iterate(std::string_view bytes) {
  const ScratchDir scratch("iterate");
  const fs::path& dir = scratch.path;
  const fs::path file = scratch.file("fuzz.last_iterate", bytes);
  const ocp::NlpIterate a = ocp::read_iterate_file(file);
  ocp::write_iterate(dir / "written.last_iterate", a, "written back");
  const ocp::NlpIterate b = ocp::read_iterate_file(dir / "written.last_iterate");
  if (b.x != a.x || b.has_state != a.has_state || b.state.mu != a.state.mu || b.state.z_lower != a.state.z_lower ||
      b.state.z_upper != a.state.z_upper || b.state.lambda != a.state.lambda ||
      b.state.objective_scaling != a.state.objective_scaling || b.state.constraint_scaling != a.state.constraint_scaling)
    throw PropertyViolation("iterate: the written file does not read back equal");
}

void study(std::string_view bytes) {
  const sweep::Study s = sweep::parse_study(std::string(bytes), "fuzz_study.toml");
  (void)s.task_count();
}

// A gait study (experiments/gait2024.toml's format): read, every case merged with its bases and
// checked. The cases' model files are not loaded (the model reader has its own target).
void gait_study(std::string_view bytes) {
  const GaitStudy s = parse_gait_study(bytes, fs::path(FOOTBENCH_SOURCE_DIR) / "experiments" / "fuzz_gait.toml");
  for (const std::string& name : s.case_names) (void)s.at(name).label();
}

bool all_finite(const Eigen::MatrixXd& m) { return m.allFinite(); }

// A trajectory as gait analyze and gait predict --guess read it: read against gait1018 (loaded
// once), then differentiated. What is read and differentiated is finite (a refusal is an
// InputError: the reader's range, units and sampling checks).
void trajectory(std::string_view bytes) {
  static const Model model = load_model(fs::path(FOOTBENCH_SOURCE_DIR) / "models" / "gait1018.toml");
  const auto [words, text] = split_first_line(bytes);
  TrajectoryOptions o;
  o.filter_auto = words.find("auto") != std::string_view::npos;
  if (words.find("none") != std::string_view::npos) o.filter_cutoff_hz = 0;
  o.hold_missing_at_default = words.find("hold") != std::string_view::npos;
  if (words.find("aperiodic") != std::string_view::npos) o.periodic = Periodicity::kNo;
  else if (words.find("periodic") != std::string_view::npos) o.periodic = Periodicity::kYes;
  const ScratchDir scratch("trajectory");
  const fs::path file = scratch.file(words.find("sto") != std::string_view::npos ? "fuzz.sto" : "fuzz.mot", text);
  CoordinateTrajectory t = read_coordinate_trajectory(file, model, o);
  if (!t.time.allFinite() || !all_finite(t.q)) throw PropertyViolation("trajectory: a value read is not finite");
  differentiate(t, model, o);
  if (!all_finite(t.qdot) || !all_finite(t.qddot) || t.qdot.rows() != t.q.rows() || t.qddot.rows() != t.q.rows())
    throw PropertyViolation("trajectory: the speeds or accelerations are not finite (or not one per sample)");
}

// The files of a "--- PATH" archive (sweep_dir) under `root`; false if a path is not a plain
// relative one (absolute, "..", empty).
bool unpack(std::string_view bytes, const fs::path& root) {
  std::size_t at = 0;
  fs::path current;
  std::string content;
  bool ok = true;
  const auto flush = [&] {
    if (current.empty()) return;
    std::error_code ec;  // a path the file system refuses (too long, a file in the way): not unpacked
    fs::create_directories((root / current).parent_path(), ec);
    if (ec) ok = false;
    else std::ofstream(root / current, std::ios::binary | std::ios::trunc) << content;
    content.clear();
  };
  while (at < bytes.size()) {
    std::size_t nl = bytes.find('\n', at);
    if (nl == std::string_view::npos) nl = bytes.size();
    const std::string_view line = bytes.substr(at, nl - at);
    at = nl + 1;
    if (line.starts_with("--- ")) {
      flush();
      const fs::path p(std::string(line.substr(4)));
      if (p.empty() || p.is_absolute() || p.filename().empty() || line.size() > 200) return false;
      for (const fs::path& part : p)
        if (part == ".." || part == ".") return false;
      current = p;
    } else if (!current.empty()) {
      content.append(line).append("\n");
    }
  }
  flush();
  return ok;
}

// A sweep folder as `sweep collect` and `sweep resume` read it: the plan, every task's state with
// its outputs verified, the problems, and the collected tables (no figure).
void sweep_dir(std::string_view bytes) {
  const ScratchDir scratch("sweep_dir");
  const fs::path dir = scratch.path / "sweep";
  fs::create_directories(dir);
  if (!unpack(bytes, dir)) return;
  const sweep::Collected c = sweep::collect(dir, false);
  if (c.done + c.incomplete + c.failed + c.missing != c.plan.tasks.size())
    throw PropertyViolation("sweep_dir: the task counts do not add up");
  (void)sweep::task_problems(c);
  for (const sweep::PlannedTask& t : c.plan.tasks) (void)sweep::read_task_status(dir, t.index).complete();
}

// The command line of `gait` and `sweep` in this process (run_command_line, as main() does),
// output into a folder of its own: only the exit statuses of the contract 0, 2 and 3
// are acceptable (1, an internal error, is a finding). Arguments that would leave the folder
// (absolute paths other than the source tree's, "..") and the verbs that start processes or long
// solves (gait study, gait animate, sweep run, task, resume) are not run; gait predict gets
// --mesh=2 --max-iter=1 and sweep slurm --dry-run after the input's arguments (given twice, such
// an option is refused: exit status 2).
void cli(std::string_view bytes) {
  const ScratchDir scratch("cli");
  const fs::path& work = scratch.path;
  std::vector<std::string> args;
  std::size_t at = 0;
  while (at < bytes.size()) {
    std::size_t nl = bytes.find('\n', at);
    if (nl == std::string_view::npos) nl = bytes.size();
    const std::string_view line = bytes.substr(at, nl - at);
    at = nl + 1;
    if (line.empty()) break;
    args.emplace_back(line);
    if (args.size() > 40) return;
  }
  if (args.size() < 2 || (args[0] != "gait" && args[0] != "sweep")) return;
  const std::string& verb = args[1];
  if (args[0] == "gait" && verb != "analyze" && verb != "predict") return;
  if (args[0] == "sweep" && verb != "plan" && verb != "collect" && verb != "slurm") return;
  const std::string source = FOOTBENCH_SOURCE_DIR;
  // A relative sweep folder would be the test process's working folder's: only input.txt.
  if (args[0] == "sweep" && verb != "plan")
    for (std::size_t i = 2; i < args.size(); ++i)
      if (!args[i].starts_with("-") && args[i] != "input.txt" && !args[i].starts_with("/")) return;
  for (const std::string& a : args) {
    const std::size_t eq = a.find('=');
    const std::string value = a.starts_with("-") && eq != std::string::npos ? a.substr(eq + 1) : a;
    if (a.find("..") != std::string::npos || a.find('\0') != std::string::npos) return;
    if (value.starts_with("/") && !value.starts_with(source + "/")) return;
    if (a.starts_with("--out") || a == "-o") return;  // the output goes where this target says
  }
  // The working folder holds input.txt; an argument naming it (alone or as an option's value)
  // names that file. The process's own working folder is not changed (the tests share it).
  (void)scratch.file("input.txt", at < bytes.size() ? bytes.substr(at) : std::string_view());
  for (std::string& a : args) {
    // @SRC@ names the source tree (the seeds' models and studies, on any machine).
    for (std::size_t p = a.find("@SRC@"); p != std::string::npos; p = a.find("@SRC@")) a.replace(p, 5, source);
    if (a == "input.txt") a = (work / "input.txt").string();
    else if (a.ends_with("=input.txt")) a = a.substr(0, a.size() - 9) + (work / "input.txt").string();
  }
  if (args[0] == "gait" && verb == "predict") args.insert(args.end(), {"--mesh=2", "--max-iter=1", "--threads=1"});
  if (args[0] == "sweep" && verb == "slurm") args.emplace_back("--dry-run");
  if (args[0] == "gait" || (args[0] == "sweep" && verb == "plan")) args.push_back("--out=" + (work / "out").string());
  std::vector<const char*> argv = {"footbench"};
  for (const std::string& a : args) argv.push_back(a.c_str());

  CLI::App app{"footbench"};
  app.require_subcommand(1);
  cli::VerbOutcome outcome;
  cli::add_gait_command(app, outcome);
  cli::add_sweep_command(app, outcome);
  std::ostringstream out, err;
  std::streambuf* const cout_buf = std::cout.rdbuf(out.rdbuf());
  std::streambuf* const cerr_buf = std::cerr.rdbuf(err.rdbuf());
  int status = -1;
  try {
    status = cli::run_command_line(app, static_cast<int>(argv.size()), argv.data(), outcome, out, err);
  } catch (...) {
    std::cout.rdbuf(cout_buf);
    std::cerr.rdbuf(cerr_buf);
    throw;
  }
  std::cout.rdbuf(cout_buf);
  std::cerr.rdbuf(cerr_buf);
  if (status != 0 && status != 2 && status != 3)
    throw PropertyViolation("cli: exit status " + std::to_string(status) + ": " + InputError::short_value(err.str(), 400));
  // No message echoes more than a line of input.
  std::istringstream lines(err.str());
  for (std::string l; std::getline(lines, l);)
    if (l.size() > 2000) throw PropertyViolation("cli: a line of " + std::to_string(l.size()) + " bytes on stderr");
}

}  // namespace

const std::vector<NamedTarget>& targets() {
  static const std::vector<NamedTarget> all = {
      {"model", model},         {"experiment", experiment}, {"reference", reference},
      {"law_table", law_table}, {"osim", osim},             {"storage", storage},
      {"study", study},         {"gait_study", gait_study}, {"iterate", iterate},
      {"trajectory", trajectory}, {"sweep_dir", sweep_dir}, {"cli", cli},
  };
  return all;
}

Target find_target(std::string_view name) {
  for (const NamedTarget& t : targets())
    if (name == t.name) return t.run;
  throw std::invalid_argument("no fuzz target " + std::string(name));
}

}  // namespace footbench::fuzz
