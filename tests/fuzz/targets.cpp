// The fuzz targets; see targets.hpp. Targets whose reader needs more than the file's text (the
// file name of a reference curve, the kind of a law table or storage file, the import mode of an
// .osim) take it from the input's first line, so that the fuzzer mutates it too:
//   reference   FILE_NAME.csv            then the CSV text
//   law_table   stress_strain | force_strain | moment_angle
//   storage     mot | sto
//   osim        tibia_foot r | tibia_foot l | whole_body
#include "targets.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "experiments/experiment.hpp"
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
#include "sweep/study.hpp"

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

}  // namespace

const std::vector<NamedTarget>& targets() {
  static const std::vector<NamedTarget> all = {
      {"model", model},         {"experiment", experiment}, {"reference", reference},
      {"law_table", law_table}, {"osim", osim},             {"storage", storage},
      {"study", study},         {"gait_study", gait_study}, {"iterate", iterate},
  };
  return all;
}

Target find_target(std::string_view name) {
  for (const NamedTarget& t : targets())
    if (name == t.name) return t.run;
  throw std::invalid_argument("no fuzz target " + std::string(name));
}

}  // namespace footbench::fuzz
