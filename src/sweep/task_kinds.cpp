#include "sweep/task_kinds.hpp"

#include <cmath>
#include <fstream>
#include <limits>

#include <nlohmann/json.hpp>

#include "experiments/experiment.hpp"
#include "fit/study.hpp"
#include "io/toml_reader.hpp"
#include "model/law_choice.hpp"
#include "model/load_model.hpp"
#include "plot/result_table.hpp"
#include "predict/gait_study.hpp"

namespace footbench::sweep {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void check_experiment_name(const std::string& e, const std::string& file, const std::string& key) {
  if (e == "all") return;
  const fs::path p = e.ends_with(".toml") ? fs::path(e) : experiment_path(e);
  std::error_code ec;
  if (!fs::is_regular_file(p, ec))
    throw InputError(file, key, quote(e),
                     e.ends_with(".toml") ? "no such experiment file"
                                          : "no experiment of that name in " + default_experiments_dir().string() +
                                                " (ker1987, yawar2021, welte2018, all, or a .toml file)");
}

// The model loads and validates with the task's overrides and law choices.
void check_model_edits(const TaskSpec& spec, const TaskEdits& e) {
  fit::StudySettings st;
  st.model_file = spec.model;
  st.model_overrides = e.set;
  if (e.laws.empty()) {
    load_model(st.model_path(), e.set);
    return;
  }
  std::vector<LawChoice> laws;
  for (const std::string& t : e.laws) laws.push_back(parse_law_choice(t));
  fit::check_candidate_laws(st, laws);
}

void add_common(std::vector<std::string>& a, const TaskSpec& spec, const TaskEdits& e, int threads,
                const fs::path& out) {
  a.push_back("--out=" + out.string());
  a.push_back("--threads=" + std::to_string(threads));
  if (!spec.model.empty()) a.push_back("--model=" + spec.model.string());
  for (const std::string& s : e.set) a.push_back("--set=" + s);
  for (const std::string& l : e.laws) a.push_back("--law=" + l);
}

json read_json(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string(), "report", "", "missing: the command wrote no report");
  try {
    return json::parse(in);
  } catch (const json::exception& ex) {
    throw InputError(file.string(), "report", "", std::string("not valid JSON (") + ex.what() + ")");
  }
}

// "elongation_mm" -> ("elongation_mm", "elongation_at_max_load_mm"); Welte's normalised
// compression -> its compression in mm.
std::pair<std::string, std::string> end_measure(const std::string& measure) {
  std::string col = measure == "compression_norm_1" ? "compression_mm" : measure;
  const std::size_t u = col.rfind('_');
  return {col, col.substr(0, u) + "_at_max_load" + col.substr(u)};
}

// A case's CSV as `run` writes it, complete: it reads strictly (plot/result_table.hpp: format
// line, header, rows of the header's width, numbers, `# points:` agreeing with the rows), it is
// the case report.json names, it holds the load, the load in BW and the measure, one row per
// load point of the report with as many failed ones, and every number of a converged row is
// finite (a converged solve never holds NaN). A file truncated, emptied, garbled or edited
// after the task finished fails here: the task is then not done (sweep/task.hpp).
plot::ResultTable read_case_table(const fs::path& csv, const std::string& experiment, const json& c,
                                  const std::string& column) {
  std::error_code ec;
  if (!fs::is_regular_file(csv, ec)) throw InputError(csv.string(), "file", "", "missing: the case's results file");
  const plot::ResultTable t = plot::ResultTable::read(csv);
  const std::string name = c.at("name").get<std::string>();
  if (t.meta_or("experiment", "") != experiment || t.meta_or("case", "") != name)
    throw InputError(csv.string(), "case", quote(t.meta_or("experiment", "") + "/" + t.meta_or("case", "")),
                     "is not the case report.json names (" + experiment + "/" + name + ")");
  for (const std::string& col : {std::string("load_N"), std::string("force_bw"), column}) (void)t.column(col);
  const std::size_t points = c.at("points").get<std::size_t>(), failed = c.value("failed", std::size_t{0});
  if (t.rows() != points || t.failed_count() != failed)
    throw InputError(csv.string(), "rows", std::to_string(t.rows()) + " (" + std::to_string(t.failed_count()) + " failed)",
                     "report.json has " + std::to_string(points) + " load points (" + std::to_string(failed) + " failed)");
  for (const std::string& col : t.columns()) {
    if (col == "status" || !t.has_column(col)) continue;
    const std::vector<double>& v = t.column(col);
    for (std::size_t i = 0; i < t.rows(); ++i)
      if (t.converged(i) && !std::isfinite(v[i]))
        throw InputError(csv.string(), "row " + std::to_string(i + 1) + ", " + col, to_text(v[i]),
                         "a converged point must be finite");
  }
  return t;
}

// The measure at the case's highest load (within compression_max_load_bw, when given).
double measure_at_max_load(const plot::ResultTable& t, const std::string& column) {
  const std::vector<double>& load = t.column("load_N");
  const std::vector<double>& value = t.column(column);
  double max_bw = HUGE_VAL;
  if (t.has_meta("compression_max_load_bw")) max_bw = t.meta_number("compression_max_load_bw");
  const std::vector<double>& bw = t.column("force_bw");
  std::size_t best = t.rows();
  for (std::size_t i = 0; i < t.rows(); ++i)
    if (bw[i] <= max_bw * (1 + 1e-12) && (best == t.rows() || load[i] > load[best])) best = i;
  if (best == t.rows() || !t.converged(best)) return kNaN;
  return value[best];
}

std::string unit_suffix(const json& agreement) {
  const std::string u = agreement.value("deformation_unit", "1");
  return u.empty() ? "1" : u;
}

// The report figures of gait predict a sweep collects (report.json keys, units in the names).
const char* const kGaitResults[] = {
    "objective", "iterations", "solve_time_s", "constraint_violation", "stride_time_s",
    "stride_length_m", "speed_m_per_s", "stance_percent_r", "cost_of_transport_J_per_kg_m",
    "peak_ankle_dorsiflexion_stance_deg", "peak_mtp_extension_deg", "midtarsal_range_deg",
    "peak_plantar_fascia_force_N", "peak_ankle_power_W_per_kg"};

}  // namespace

KeyResults gait_predict_results(const fs::path& out) {
  // gait predict writes OUT/<study>/<case>/: the one report.json two levels down.
  fs::path file;
  std::error_code ec;
  if (!fs::is_directory(out, ec)) throw InputError(out.string(), "folder", "", "missing: the command's output folder");
  for (const auto& study : fs::directory_iterator(out, ec))
    if (study.is_directory())
      for (const auto& c : fs::directory_iterator(study.path(), ec))
        if (fs::exists(c.path() / "report.json")) file = c.path() / "report.json";
  if (file.empty()) throw InputError(out.string(), "report", "", "missing: gait predict wrote no report.json");
  const json report = read_json(file);
  KeyResults r;
  // Each figure is a finite number, or null where the case has none (no fascia, no MTP joint).
  const auto number = [&](const char* k) {
    if (!report.contains(k) || report[k].is_null()) return kNaN;
    if (!report[k].is_number() || !std::isfinite(report[k].get<double>()))
      throw InputError(file.string(), k, report[k].dump(), "must be a finite number or null");
    return report[k].get<double>();
  };
  if (!report.is_object() || !report.contains("converged") || !report["converged"].is_boolean())
    throw InputError(file.string(), "converged", "", "missing: not a report of gait predict");
  const bool converged = report["converged"].get<bool>();
  r.values.emplace_back("converged_1", converged ? 1.0 : 0.0);
  for (const char* k : kGaitResults) r.values.emplace_back(k, number(k));
  if (!converged)
    r.problems.push_back("gait predict: IPOPT did not converge (" + report.value("ipopt_status", std::string("?")) + ")");
  return r;
}

KeyResults run_results(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir.string(), "folder", "", "missing: the command's output folder");
  const json report = read_json(dir / "report.json");
  KeyResults r;
  try {
    for (const json& ex : report.at("experiments")) {
      const std::string en = ex.at("name").get<std::string>();
      const auto [column, result_name] = end_measure(ex.at("measure").get<std::string>());
      for (const json& c : ex.at("cases")) {
        const std::string cn = c.at("name").get<std::string>();
        const std::string id = en + "/" + cn;
        if (c.contains("agreement"))
          r.values.emplace_back(id + "/rms_" + unit_suffix(c["agreement"]), c["agreement"].at("rms").get<double>());
        if (c.contains("agreement_error"))
          r.problems.push_back(id + ": not compared (" + c["agreement_error"].get<std::string>() + ")");
        const int failed = c.value("failed", 0);
        if (failed > 0) {
          std::string first;
          if (c.contains("failures") && !c["failures"].empty())
            first = ", first at " + number_text(c["failures"][0].value("load_N", kNaN)) + " N: " +
                    c["failures"][0].value("status", "");
          r.problems.push_back(id + ": " + std::to_string(failed) + " of " +
                               std::to_string(c.value("points", 0)) + " load points failed" + first);
        }
        r.values.emplace_back(id + "/" + result_name,
                              measure_at_max_load(read_case_table(dir / en / (cn + ".csv"), en, c, column), column));
      }
      for (const json& s : ex.value("shifts", json::array())) {
        const std::string id = en + "/shift_" + s.at("second").get<std::string>() + "_vs_" +
                               s.at("first").get<std::string>() + "_mm";
        if (s.contains("simulated")) r.values.emplace_back(id, s["simulated"].at("mean_shift").get<double>());
        else r.values.emplace_back(id, kNaN);
        if (s.contains("simulated_error"))
          r.problems.push_back(id + ": not computed (" + s["simulated_error"].get<std::string>() + ")");
      }
      for (const json& s : ex.value("stiffness_ratios", json::array())) {
        const std::string id = en + "/stiffness_ratio_" + s.at("group").get<std::string>() + "_1";
        if (s.contains("simulated")) r.values.emplace_back(id, s["simulated"].at("slope_ratio").get<double>());
        else r.values.emplace_back(id, kNaN);
        if (s.contains("simulated_error"))
          r.problems.push_back(id + ": not computed (" + s["simulated_error"].get<std::string>() + ")");
      }
    }
  } catch (const json::exception& ex) {
    throw InputError((dir / "report.json").string(), "experiments", "", std::string("unexpected content (") + ex.what() + ")");
  }
  return r;
}

const std::vector<TaskKind>& task_kinds() {
  static const std::vector<TaskKind> kinds = [] {
    std::vector<TaskKind> k;
    TaskKind run;
    run.name = "run";
    run.task_keys = {"experiment", "model", "set", "laws", "case_set", "threads"};
    run.required_keys = {"experiment"};
    run.takes_laws = true;
    run.check_spec = [](const TaskSpec& s, const std::string& file) {
      check_experiment_name(s.experiment, file, "task.experiment");
    };
    run.check_edits = check_model_edits;
    run.arguments = [](const TaskSpec& s, const TaskEdits& e, int threads, const fs::path& out) {
      std::vector<std::string> a = {"run", s.experiment};
      add_common(a, s, e, threads, out);
      for (const std::string& c : s.case_set) a.push_back("--case-set=" + c);
      return a;
    };
    run.results = run_results;
    k.push_back(run);

    TaskKind validate;
    validate.name = "validate";
    validate.task_keys = {"experiments", "model", "set", "laws", "threads"};
    validate.takes_laws = true;
    validate.check_spec = [](const TaskSpec& s, const std::string& file) {
      for (const std::string& e : s.experiments) {
        if (e == "all") throw InputError(file, "task.experiments", quote(e), "list experiments by name (omit the key for all)");
        check_experiment_name(e, file, "task.experiments");
      }
    };
    validate.check_edits = [](const TaskSpec& s, const TaskEdits& e) {
      if (e.laws.empty())
        throw InputError("study", "task.laws", "", "validate needs a law: task.laws or a parameter with law = PART.NAME");
      check_model_edits(s, e);
    };
    validate.arguments = [](const TaskSpec& s, const TaskEdits& e, int threads, const fs::path& out) {
      std::vector<std::string> a = {"validate", "--no-figure"};
      add_common(a, s, e, threads, out);
      if (!s.experiments.empty()) {
        std::string list;
        for (const std::string& x : s.experiments) list += (list.empty() ? "" : ",") + x;
        a.push_back("--experiments=" + list);
      }
      return a;
    };
    validate.results = [](const fs::path& out) { return run_results(out / "candidate"); };
    k.push_back(validate);

    TaskKind gait;
    gait.name = "gait_predict";
    gait.task_keys = {"case", "model", "set", "laws", "mesh", "tolerance", "guess", "threads"};
    gait.required_keys = {"case"};
    gait.takes_laws = true;
    gait.check_spec = [](const TaskSpec& s, const std::string& file) {
      (void)file;
      (void)find_gait_case(s.gait_case);  // the study and the case exist
      if (!s.guess.empty() && !fs::exists(s.guess))
        throw InputError(file, "task.guess", quote(s.guess), "no such file or folder");
    };
    gait.check_edits = [](const TaskSpec& s, const TaskEdits& e) {
      GaitCase c = find_gait_case(s.gait_case);
      if (!s.model.empty()) c.model_file = s.model;
      std::vector<LawChoice> laws;
      for (const std::string& t : e.laws) laws.push_back(parse_law_choice(t));
      (void)load_case_model(c, e.set, laws);
    };
    gait.arguments = [](const TaskSpec& s, const TaskEdits& e, int threads, const fs::path& out) {
      std::vector<std::string> a = {"gait", "predict", s.gait_case};
      add_common(a, s, e, threads, out);
      if (s.mesh > 0) a.push_back("--mesh=" + std::to_string(s.mesh));
      if (s.tolerance > 0) a.push_back("--tol=" + number_text(s.tolerance));
      if (!s.guess.empty()) a.push_back("--guess=" + s.guess);
      return a;
    };
    gait.results = gait_predict_results;
    k.push_back(gait);
    return k;
  }();
  return kinds;
}

const TaskKind* find_task_kind(const std::string& name) {
  for (const TaskKind& k : task_kinds())
    if (k.name == name) return &k;
  return nullptr;
}

std::string task_kind_names() {
  std::string s;
  const auto& k = task_kinds();
  for (std::size_t i = 0; i < k.size(); ++i)
    s += (i == 0 ? "" : i + 1 == k.size() ? " or " : ", ") + k[i].name;
  return s;
}

}  // namespace footbench::sweep
