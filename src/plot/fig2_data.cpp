// Loading the Fig 2 data: results files of `footbench run` and the experimental loops.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "experiments/reference_data.hpp"
#include "io/input_error.hpp"
#include "plot/fig2.hpp"
#include "plot/result_table.hpp"

namespace footbench::plot {
namespace fs = std::filesystem;
namespace {

// "15" -> "15°", "-30" -> "−30°", "30" -> "+30°" when `signed_label`.
std::string angle_label(double deg, bool signed_label) {
  std::string num = gp_number(std::abs(deg));
  if (deg < 0) return "−" + num + "°";
  return (signed_label && deg > 0 ? "+" : "") + num + "°";
}

bool is_absent(const std::string& v) {
  return v == "0" || v == "none" || v == "no" || v == "false" || v.empty();
}

// Ker variant from `# structures:`: the compliant-fascia run gets its own marker.
std::string ker_variant(const std::vector<std::pair<std::string, std::string>>& structures) {
  for (const auto& [name, value] : structures) {
    if (name != "plantar_fascia" || is_absent(value) || value == "1") continue;
    std::string lower = value;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (lower.find("natali") != std::string::npos) return "";
    if (lower.find("gefen") != std::string::npos) return "compliant fascia";
    return "fascia " + value;
  }
  return "";
}

void add_condition(Panel& p, const std::string& key, const std::string& label) {
  for (const auto& c : p.conditions)
    if (c.key == key) return;
  p.conditions.push_back({key, label});
}

void add_variant(Panel& p, const std::string& v) {
  if (std::find(p.variants.begin(), p.variants.end(), v) == p.variants.end())
    p.variants.push_back(v);
}

}  // namespace

ReferenceLookup project_reference_lookup() {
  const fs::path dir = default_reference_data_dir();
  return [dir](const std::string& id) {
    ExperimentLoop loop;
    loop.id = id;
    const ReferenceCurve loading = find_loading_reference(dir, id);
    const std::string unit = loading.force_unit;
    auto append = [&](const ForceDeformationCurve& c, bool reversed) {
      const std::size_t n = c.force.size();
      for (std::size_t k = 0; k < n; ++k) {
        const std::size_t i = reversed ? n - 1 - k : k;
        loop.x.push_back(c.deformation[i]);
        loop.y.push_back(c.force[i]);
      }
    };
    if (loading.branch == ReferenceBranch::kLoop) {
      append(loading.compared(), false);  // a whole loop in digitiser order (Ker e, f)
    } else {
      append(loading.loading_branch(), false);
      const ReferenceCurve unloading = find_reference_curve(dir, id + "_unloading");
      append(with_force_unit(unloading.unloading_branch(), unit), true);
    }
    // Short name: "ker1987_a_intact" -> "Ker a".
    if (loading.experiment == "ker1987" && id.size() > 8) {
      const std::string rest = id.substr(8);
      loop.label = "Ker " + rest.substr(0, rest.find('_'));
    } else {
      loop.label = id;
    }
    return loop;
  };
}

namespace {

// The <case>.csv results files of one experiment under the results folder, sorted.
std::vector<fs::path> results_files(const fs::path& results_dir, const std::string& experiment) {
  const std::string dir_s = results_dir.string();
  if (!fs::is_directory(results_dir))
    throw InputError(dir_s, "--from", dir_s,
                     "results folder not found (write it with `footbench run all --out " + dir_s +
                         "`)");
  const fs::path exp_dir = results_dir / experiment;
  if (!fs::is_directory(exp_dir))
    throw InputError(exp_dir.string(), "--from", dir_s,
                     "has no " + experiment + " results (folder " + exp_dir.string() +
                         " missing; run `footbench run " + experiment + " --out " + dir_s + "`)");
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(exp_dir))
    if (e.is_regular_file() && e.path().extension() == ".csv") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  if (files.empty())
    throw InputError(exp_dir.string(), "--from", dir_s, "no <case>.csv results files in it");
  return files;
}

// The panel of an experiment, with its letter, title and axis labels (no curves yet).
Panel panel_heading(const std::string& experiment) {
  Panel p;
  p.experiment = experiment;
  if (experiment == "ker1987") {
    p.letter = "A";
    p.title = "Ker et al. 1987";
    p.x_label = "arch elongation (mm)";
    p.y_label = "force (kN)";
  } else if (experiment == "yawar2021") {
    p.letter = "B";
    p.title = "Yawar et al. 2021";
    p.x_label = "ankle displacement (mm)";
    p.y_label = "force (BW)";
  } else if (experiment == "welte2018") {
    p.letter = "C";
    p.title = "Welte et al. 2018";
    p.x_label = "normalised arch compression (–)";
    p.y_label = "force (BW)";
  } else {
    throw InputError("", "experiment", experiment, "must be ker1987, yawar2021 or welte2018");
  }
  return p;
}

// The converged points of one results file as a series (Yawar: relative to the reference state
// when the file has it; Welte: only the loads up to compression_max_load_bw, as the paper).
SimSeries read_series(const ResultTable& t, const fs::path& f, const std::string& experiment) {
  const bool ker = experiment == "ker1987", yawar = experiment == "yawar2021",
             welte = experiment == "welte2018";
  const std::string y_column = ker ? "force_kN" : "force_bw";
  const std::string measure = t.meta("measure");
  // Yawar: the paper plots (F - F at the reference state) / BW when the file has it.
  const std::string y_col = yawar && t.has_column("force_rel_bw") ? "force_rel_bw" : y_column;
  const XYPoints pts = converged_points(t, measure, y_col, "measure", "force column");
  SimSeries s;
  s.source = experiment + "/" + f.filename().string();
  const std::string case_name = t.meta_or("case", f.stem().string());
  s.label = t.meta_or("label", case_name);
  // Welte: the paper normalises and plots only the loads up to compression_max_load_bw.
  const double y_max = welte && t.has_meta("compression_max_load_bw")
                           ? t.meta_number("compression_max_load_bw")
                           : std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < pts.x.size(); ++i) {
    if (pts.y[i] > y_max * (1 + 1e-12)) {
      ++s.beyond;
      continue;
    }
    s.x.push_back(pts.x[i]);
    s.y.push_back(pts.y[i]);
  }
  s.failed = pts.failed;
  s.total = pts.total;
  return s;
}

// What the files of a panel name besides their points: the reference curves and their
// conditions, Welte's activations, the conditions' toe angles.
struct PanelKeys {
  std::vector<std::pair<std::string, std::string>> ref_condition;  // (reference id, condition)
  std::vector<std::pair<double, std::string>> welte_variants;      // (activation, variant)
  std::map<std::string, double> toe_of;                            // condition -> toe angle
};

// A series' condition (colour) and variant (marker): Ker by reference curve and structures,
// Yawar and Welte by toe angle (Welte's variant: the activation).
void classify_series(Panel& p, SimSeries& s, const ResultTable& t, const fs::path& f, PanelKeys& keys) {
  const bool ker = p.experiment == "ker1987", welte = p.experiment == "welte2018";
  const std::string case_name = t.meta_or("case", f.stem().string());
  const std::string ref = t.meta_or("reference", "none");
  if (ker) {
    s.structures = t.structures();
    s.variant = ker_variant(s.structures);
    s.condition = ref != "none" ? ref : "case " + case_name;
    add_condition(p, s.condition, ref != "none" ? "" : s.label);
  } else {
    const double toe = t.meta_number("toe_angle_deg");
    s.condition = "toes " + angle_label(toe, welte);
    keys.toe_of[s.condition] = toe;
    add_condition(p, s.condition, s.condition);
    if (welte) {
      const double a = t.meta_number("activation");
      s.variant = "a = " + gp_number(a);  // the caption says what a is
      keys.welte_variants.emplace_back(a, s.variant);
    }
  }
  if (ker) add_variant(p, s.variant);
  if (ref != "none") {
    bool known = false;
    for (const auto& rc : keys.ref_condition) known = known || rc.first == ref;
    if (!known) keys.ref_condition.emplace_back(ref, s.condition);
  }
}

// The experimental loops the files name, each in its condition's colour; a curve that cannot be
// read is left out and said (the verb exits with status 3).
void add_experiment_loops(Panel& p, const PanelKeys& keys, const ReferenceLookup& refs) {
  const bool ker = p.experiment == "ker1987";
  for (const auto& [id, condition] : keys.ref_condition) {
    ExperimentLoop loop;
    try {
      loop = refs(id);
    } catch (const InputError& e) {
      p.not_drawn.push_back({"Fig 2" + p.letter + " experiment " + id, e.what()});
      continue;
    }
    loop.condition = condition;
    if (ker)
      for (auto& c : p.conditions)
        if (c.key == condition && c.label.empty()) c.label = loop.label;
    p.experiments.push_back(std::move(loop));
  }
}

}  // namespace

Panel load_panel(const fs::path& results_dir, const std::string& experiment,
                 const ReferenceLookup& refs) {
  const std::vector<fs::path> files = results_files(results_dir, experiment);
  Panel p = panel_heading(experiment);
  const bool ker = experiment == "ker1987", yawar = experiment == "yawar2021",
             welte = experiment == "welte2018";
  const fs::path exp_dir = results_dir / experiment;
  PanelKeys keys;
  for (const fs::path& f : files) {
    const ResultTable t = ResultTable::read(f);
    if (t.meta("experiment") != experiment)
      throw InputError(f.string(), "experiment", t.meta("experiment"),
                       "a file in " + exp_dir.string() + " must be of experiment " + experiment);
    SimSeries s = read_series(t, f, experiment);
    classify_series(p, s, t, f, keys);
    p.sims.push_back(std::move(s));
  }
  if (yawar) add_variant(p, "");
  if (welte) {
    // Baseline activation first (circles), no activation second (triangles).
    std::sort(keys.welte_variants.begin(), keys.welte_variants.end(),
              [](const auto& a, const auto& b) { return a.first > b.first; });
    for (const auto& wv : keys.welte_variants) add_variant(p, wv.second);
  }
  // Ker conditions are ordered as the files; Yawar and Welte by toe angle.
  if (!ker)
    std::stable_sort(p.conditions.begin(), p.conditions.end(),
                     [&](const Condition& a, const Condition& b) {
                       return keys.toe_of[a.key] < keys.toe_of[b.key];
                     });
  add_experiment_loops(p, keys, refs);
  for (auto& c : p.conditions)
    if (c.label.empty()) c.label = c.key;
  return p;
}

Fig2Data load_fig2_data(const fs::path& results_dir, const ReferenceLookup& refs) {
  Fig2Data d;
  d.ker = load_panel(results_dir, "ker1987", refs);
  d.yawar = load_panel(results_dir, "yawar2021", refs);
  d.welte = load_panel(results_dir, "welte2018", refs);
  return d;
}

Fig2Data load_fig2_data(const fs::path& results_dir) {
  return load_fig2_data(results_dir, project_reference_lookup());
}

}  // namespace footbench::plot
