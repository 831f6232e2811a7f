#include "experiments/experiment.hpp"

#include <cmath>
#include <set>

#include "io/toml_reader.hpp"
#include "laws/registry.hpp"
#include "model/toml_overrides.hpp"

namespace footbench {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

const std::vector<std::string> kCaseKeys = {
    "name", "label", "reference", "toe_angle_deg", "activation", "plantar_fascia_law",
    "removed_muscles", "removed_ligament_groups", "loads_N", "set", "toe_hold", "horizontal",
    "tendon_bound", "displacement_reference_case", "normalisation_group", "source"};

// Loads: numbers and {from, to, step} ranges (inclusive of `to` within 1e-9 of a step).
// Most load points a case may have (a range is expanded before it is solved; the published
// experiments have 8 to 40).
constexpr double kMaxLoads = 100000;

std::vector<double> read_loads(const toml::node& n, const std::string& file, const std::string& key) {
  const toml::array* arr = n.as_array();
  if (!arr || arr->empty())
    throw InputError(file, key, node_text(n), "must be a non-empty array of loads in N or {from, to, step} ranges");
  std::vector<double> loads;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const std::string k = index_key(key, i);
    const toml::node& e = *arr->get(i);
    if (const toml::table* t = e.as_table()) {
      TableReader r(*t, file, k, {"from", "to", "step"});
      const double from = r.get_float("from"), to = r.get_float("to"), step = r.get_float("step");
      if (!(step > 0)) r.fail("step", "must be > 0");
      if (!(to >= from)) r.fail("to", "must be >= from");
      const double steps = std::floor((to - from) / step + 1e-9);
      if (!(steps + static_cast<double>(loads.size()) < kMaxLoads))
        r.fail("step", "gives " + number_text(steps + 1) + " loads from " + number_text(from) + " to " +
                           number_text(to) + "; a case may have at most " + number_text(kMaxLoads));
      const long n_steps = std::lround(steps);
      for (long s = 0; s <= n_steps; ++s) loads.push_back(from + step * static_cast<double>(s));
    } else {
      loads.push_back(node_float(e, file, k));
    }
  }
  for (std::size_t i = 0; i < loads.size(); ++i) {
    if (loads[i] < 0) throw InputError(file, key, number_text(loads[i]), "loads must be >= 0 N");
    if (i > 0 && !(loads[i] > loads[i - 1]))
      throw InputError(file, key, number_text(loads[i]),
                       "loads must increase strictly (previous " + number_text(loads[i - 1]) + ")");
  }
  return loads;
}

template <typename E>
E parse_choice(const TableReader& r, std::string_view k, const std::vector<std::pair<std::string, E>>& options) {
  const std::string v = r.get_string(k);
  std::string list;
  for (const auto& [name, value] : options) {
    if (v == name) return value;
    list += (list.empty() ? "" : ", ") + name;
  }
  r.fail(k, "must be one of: " + list);
}

// Reads the case keys present in `r` into `c` (defaults first, then each case on top).
void read_case_keys(const TableReader& r, ExperimentCase& c) {
  if (r.has("name")) c.name = r.get_string("name");
  if (r.has("label")) {
    c.label = r.get_string("label");
    // One line of text: it is a legend, a table cell and a `# label:` line of the case's CSV.
    if (c.label.size() > 200 || c.label.find_first_of("\r\n") != std::string::npos)
      r.fail("label", "must be one line of at most 200 characters");
  }
  if (r.has("reference")) c.reference = r.get_string("reference");
  if (r.has("toe_angle_deg")) {
    const double d = r.get_float("toe_angle_deg");
    if (std::abs(d) > 90) r.fail("toe_angle_deg", "must be within [-90, 90] degrees");
    c.toe_angle = d * kDeg;
  }
  if (r.has("activation")) {
    c.activation = r.get_float("activation");
    if (c.activation < 0 || c.activation > 1) r.fail("activation", "must be within [0, 1]");
  }
  if (r.has("plantar_fascia_law")) {
    c.plantar_fascia_law = r.get_string("plantar_fascia_law");
    if (c.plantar_fascia_law != "none") {
      const auto names = path_force_law_names();
      bool known = false;
      std::string list = "none";
      for (const auto& n : names) known |= n == c.plantar_fascia_law, list += ", " + n;
      if (!known) r.fail("plantar_fascia_law", "unknown path-force law (known: " + list + ")");
    }
  }
  if (r.has("removed_muscles")) c.removed_muscles = r.get_strings("removed_muscles");
  if (r.has("removed_ligament_groups")) {
    c.removed_ligament_groups = r.get_strings("removed_ligament_groups");
    static const std::set<std::string> groups = {"long_plantar", "short_plantar", "spring", "other"};
    for (const auto& g : c.removed_ligament_groups)
      if (!groups.count(g))
        r.fail("removed_ligament_groups",
               "unknown ligament group \"" + g + "\" (known: long_plantar, short_plantar, spring, other)");
  }
  if (r.has("loads_N")) c.loads = read_loads(r.node("loads_N"), r.file(), r.key("loads_N"));
  if (r.has("set")) c.model_overrides = r.get_strings("set");
  if (r.has("toe_hold"))
    c.toe_hold = parse_choice<ToeHold>(r, "toe_hold", {{"coupled", ToeHold::kCoupled},
                                                      {"fixed_orientation", ToeHold::kFixedOrientation}});
  if (r.has("horizontal"))
    c.horizontal = parse_choice<HorizontalCondition>(
        r, "horizontal",
        {{"paper", HorizontalCondition::kPaper},
         {"ankle_below_knee", HorizontalCondition::kAnkleBelowKnee},
         {"midtarsal_below_knee", HorizontalCondition::kMidtarsalBelowKnee},
         {"tibia_vertical", HorizontalCondition::kTibiaVertical}});
  if (r.has("tendon_bound"))
    c.tendon_bound = parse_choice<TendonForceBound>(
        r, "tendon_bound", {{"hill_domain", TendonForceBound::kHillDomain}, {"zero", TendonForceBound::kZero}});
  if (r.has("displacement_reference_case"))
    c.displacement_reference_case = r.get_string("displacement_reference_case");
  if (r.has("normalisation_group")) c.normalisation_group = r.get_string("normalisation_group");
}

Experiment read_experiment(const toml::table& root, const std::string& file) {
  TableReader top(root, file, "",
                  {"format", "name", "title", "source", "figure_panel", "measure",
                   "compression_max_load_bw", "defaults", "cases"});
  if (top.get_string("format") != "footbench-experiment-1")
    top.fail("format", "must be \"footbench-experiment-1\"");
  Experiment e;
  e.file = file;
  e.name = top.get_string("name");
  if (!is_identifier(e.name)) top.fail("name", kIdentifierRule);  // OUT/<name>/ of `run`
  e.title = top.get_string("title");
  if (e.title.size() > 200 || e.title.find_first_of("\r\n") != std::string::npos)
    top.fail("title", "must be one line of at most 200 characters");
  e.source = top.get_string("source");
  e.figure_panel = top.has("figure_panel") ? top.get_string("figure_panel") : "";
  e.measure = parse_choice<Measure>(top, "measure",
                                    {{"elongation", Measure::kElongation},
                                     {"displacement", Measure::kDisplacement},
                                     {"compression", Measure::kCompression}});
  if (top.has("compression_max_load_bw")) {
    e.compression_max_load_bw = top.get_float("compression_max_load_bw");
    if (!(e.compression_max_load_bw > 0)) top.fail("compression_max_load_bw", "must be > 0");
  }
  ExperimentCase defaults;
  defaults.plantar_fascia_law = "PlantarFasciaNatali2010";
  if (top.has("defaults")) {
    std::vector<std::string> keys(kCaseKeys.begin() + 1, kCaseKeys.end());  // no name
    read_case_keys(top.get_table("defaults", keys), defaults);
  }
  std::set<std::string> names;
  for (const TableEntry& entry : top.get_table_array("cases")) {
    TableReader r(*entry.table, file, entry.path, kCaseKeys);
    ExperimentCase c = defaults;
    c.name.clear();
    read_case_keys(r, c);
    if (!is_identifier(c.name)) r.fail("name", kIdentifierRule);  // OUT/<experiment>/<name>.csv
    if (!names.insert(c.name).second) r.fail("name", "duplicate case name");
    if (c.label.empty()) c.label = c.name;
    if (c.reference.empty()) r.fail("reference", "missing key (a reference curve id or \"none\")");
    if (c.loads.empty()) r.fail("loads_N", "missing key (in the case or in [defaults])");
    e.cases.push_back(std::move(c));
  }
  // Cross-references between cases.
  for (std::size_t i = 0; i < e.cases.size(); ++i) {
    const ExperimentCase& c = e.cases[i];
    const std::string k = "cases[" + c.name + "]";
    if (e.measure == Measure::kDisplacement) {
      if (c.displacement_reference_case.empty())
        throw InputError(file, k + ".displacement_reference_case", "", "missing key (displacement measure)");
      if (!e.find_case(c.displacement_reference_case))
        throw InputError(file, k + ".displacement_reference_case",
                         quote(c.displacement_reference_case), "no case of that name");
    }
    if (e.measure == Measure::kCompression && c.normalisation_group.empty())
      throw InputError(file, k + ".normalisation_group", "", "missing key (compression measure)");
  }
  return e;
}

}  // namespace

const char* to_string(Measure m) {
  switch (m) {
    case Measure::kElongation: return "elongation";
    case Measure::kDisplacement: return "displacement";
    case Measure::kCompression: return "compression";
  }
  return "?";
}

const ExperimentCase* Experiment::find_case(const std::string& n) const {
  for (const auto& c : cases)
    if (c.name == n) return &c;
  return nullptr;
}

Experiment load_experiment_from_string(const std::string& text, const std::string& file_label,
                                       const std::vector<std::string>& overrides) {
  toml::table root = parse_toml(text, file_label);
  apply_overrides(root, overrides, file_label);
  return read_experiment(root, file_label);
}

Experiment load_experiment(const std::filesystem::path& file,
                           const std::vector<std::string>& overrides) {
  toml::table root = parse_toml_file(file, file.string());
  apply_overrides(root, overrides, file.string());
  return read_experiment(root, file.string());
}

std::filesystem::path default_experiments_dir() {
  return std::filesystem::path(FOOTBENCH_SOURCE_DIR) / "experiments";
}

std::filesystem::path experiment_path(const std::string& name) {
  return default_experiments_dir() / (name + ".toml");
}

StaticCase make_static_case(const Model& model, const Experiment& e, const ExperimentCase& c) {
  StaticCase s = StaticCase::all_present(model);
  s.toe_angle = c.toe_angle;
  s.activation = c.activation;
  s.toe_hold = c.toe_hold;
  s.horizontal = c.horizontal;
  s.tendon_bound = c.tendon_bound;
  s.fascia_present = model.plantar_fascia() != nullptr && c.plantar_fascia_law != "none";
  const std::string k = "cases[" + c.name + "]";
  for (const std::string& name : c.removed_muscles) {
    const int i = model.muscle_index(name);
    if (i < 0)
      throw InputError(e.file, k + ".removed_muscles", quote(name),
                       "the model (" + model.file + ") has no muscle of that name");
    s.muscle_present[i] = false;
  }
  for (std::size_t i = 0; i < model.ligaments.size(); ++i)
    for (const std::string& g : c.removed_ligament_groups)
      if (model.ligaments[i].group == g) s.ligament_present[i] = false;
  return s;
}

}  // namespace footbench
