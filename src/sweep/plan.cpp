#include "sweep/plan.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>

#include "fit/law_edits.hpp"
#include "io/sha256.hpp"
#include "io/toml_reader.hpp"
#include "model/law_choice.hpp"
#include "model/load_model.hpp"
#include "model/toml_overrides.hpp"
#include "sweep/atomic_file.hpp"
#include "sweep/csv_text.hpp"

namespace footbench::sweep {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// ---- sampling -------------------------------------------------------------------------------

std::vector<std::vector<ParameterValue>> sample(const Study& s, std::vector<std::optional<SaltelliRow>>& rows) {
  const std::size_t k = s.parameters.size();
  std::vector<std::vector<ParameterValue>> out;
  auto from_unit = [&](const UnitSample& u) {
    for (std::size_t r = 0; r < u.rows; ++r) {
      std::vector<ParameterValue> v;
      for (std::size_t c = 0; c < k; ++c) {
        const Parameter& p = s.parameters[c];
        v.push_back(numeric_value(map_unit(u.at(r, c), p.lo, p.hi, p.distribution)));
      }
      out.push_back(std::move(v));
    }
  };
  Rng rng(s.seed);
  switch (s.method) {
    case Method::kList:
      for (std::size_t i = 0; i < s.parameters.front().values.size(); ++i) {
        std::vector<ParameterValue> v;
        for (const Parameter& p : s.parameters) v.push_back(p.values[i]);
        out.push_back(std::move(v));
      }
      break;
    case Method::kGrid: {
      std::vector<std::vector<ParameterValue>> levels;
      std::vector<std::size_t> sizes;
      for (const Parameter& p : s.parameters) {
        std::vector<ParameterValue> l = p.values;
        if (l.empty())
          for (double x : grid_levels(p.lo, p.hi, p.levels, p.distribution)) l.push_back(numeric_value(x));
        sizes.push_back(l.size());
        levels.push_back(std::move(l));
      }
      for (const auto& idx : grid_indices(sizes)) {
        std::vector<ParameterValue> v;
        for (std::size_t c = 0; c < k; ++c) v.push_back(levels[c][idx[c]]);
        out.push_back(std::move(v));
      }
      break;
    }
    case Method::kRandom: from_unit(random_sample(s.samples, k, rng)); break;
    case Method::kLatinHypercube: from_unit(latin_hypercube(s.samples, k, rng)); break;
    case Method::kSaltelli:
      from_unit(saltelli(s.samples, k, s.saltelli_base, rng));
      for (std::size_t r = 0; r < out.size(); ++r) rows.push_back(saltelli_row(r, k));
      break;
  }
  if (rows.empty()) rows.resize(out.size());
  return out;
}

// ---- set keys with [*] ----------------------------------------------------------------------

std::vector<std::string> expand_key(const toml::table& doc, const std::string& model_label,
                                    const std::string& key, const std::string& file, const std::string& where) {
  const std::size_t star = key.find("[*]");
  if (star == std::string::npos) return {key};
  if (key.find("[*]", star + 3) != std::string::npos)
    throw InputError(file, where, quote(key), "one [*] per key path");
  const std::string prefix = key.substr(0, star), suffix = key.substr(star + 3);
  if (prefix.empty() || prefix.find_first_of("[]") != std::string::npos)
    throw InputError(file, where, quote(key), "[*] must follow a plain key path such as muscles or ligaments");
  const toml::node* n = &doc;
  std::size_t b = 0;
  while (n && b <= prefix.size()) {
    const std::size_t e = std::min(prefix.find('.', b), prefix.size());
    const toml::table* t = n->as_table();
    n = t ? t->get(prefix.substr(b, e - b)) : nullptr;
    b = e + 1;
  }
  const toml::array* a = n ? n->as_array() : nullptr;
  if (!a || a->empty())
    throw InputError(file, where, quote(key), prefix + " is not a non-empty array of tables in " + model_label);
  std::vector<std::string> out;
  std::vector<std::string> used;
  for (std::size_t i = 0; i < a->size(); ++i) {
    std::string label = std::to_string(i);
    if (const toml::table* t = (*a)[i].as_table())
      if (const toml::node* nm = t->get("name"); nm && nm->is_string()) {
        const std::string& s = nm->as_string()->get();
        if (is_label_name(s) && std::find(used.begin(), used.end(), s) == used.end()) label = s;
      }
    used.push_back(label);
    out.push_back(prefix + "[" + label + "]" + suffix);
  }
  return out;
}

// ---- law parameters -------------------------------------------------------------------------

struct LawTarget {
  LawPart part;
  std::string name, law;
};

double min_value(const Parameter& p) {
  if (p.has_range) return p.lo;
  double m = HUGE_VAL;
  for (const ParameterValue& v : p.values) m = std::min(m, v.number);
  return m;
}

double max_value(const Parameter& p) {
  if (p.has_range) return p.hi;
  double m = -HUGE_VAL;
  for (const ParameterValue& v : p.values) m = std::max(m, v.number);
  return m;
}

// ---- JSON of the plan -----------------------------------------------------------------------

json spec_json(const TaskSpec& s) {
  return {{"command", s.command}, {"experiment", s.experiment}, {"experiments", s.experiments},
          {"model", s.model.string()}, {"set", s.set}, {"laws", s.laws}, {"case_set", s.case_set},
          {"case", s.gait_case}, {"mesh", s.mesh}, {"tolerance", s.tolerance}, {"guess", s.guess},
          {"threads", s.threads}};
}

TaskSpec spec_from(const json& j) {
  TaskSpec s;
  s.command = j.at("command").get<std::string>();
  s.experiment = j.at("experiment").get<std::string>();
  s.experiments = j.at("experiments").get<std::vector<std::string>>();
  s.model = j.at("model").get<std::string>();
  s.set = j.at("set").get<std::vector<std::string>>();
  s.laws = j.at("laws").get<std::vector<std::string>>();
  s.case_set = j.at("case_set").get<std::vector<std::string>>();
  // Plans of earlier footbench versions have no gait keys.
  s.gait_case = j.value("case", std::string());
  s.mesh = j.value("mesh", 0);
  s.tolerance = j.value("tolerance", 0.0);
  s.guess = j.value("guess", std::string());
  s.threads = j.at("threads").get<int>();
  return s;
}

json value_json(const ParameterValue& v) {
  if (v.numeric) return v.number;
  return {{"text", v.text}, {"label", v.label}};
}

ParameterValue value_from(const json& j) {
  if (j.is_number()) return numeric_value(j.get<double>());
  ParameterValue v;
  v.numeric = false;
  v.text = j.at("text").get<std::string>();
  v.label = j.at("label").get<std::string>();
  return v;
}

const char* distribution_name(Distribution d) { return d == Distribution::kLogUniform ? "log_uniform" : "uniform"; }

json parameter_json(const Parameter& p) {
  json j = {{"name", p.name}, {"unit", p.unit}, {"column", p.column()}, {"key", p.key},
            {"set", p.set_keys}, {"law", p.law}, {"distribution", distribution_name(p.distribution)}};
  if (p.has_range) j["range"] = {p.lo, p.hi};
  return j;
}

Parameter parameter_from(const json& j) {
  Parameter p;
  p.name = j.at("name").get<std::string>();
  p.unit = j.at("unit").get<std::string>();
  p.key = j.at("key").get<std::string>();
  p.set_keys = j.at("set").get<std::vector<std::string>>();
  p.law = j.at("law").get<std::string>();
  p.distribution = j.at("distribution").get<std::string>() == "log_uniform" ? Distribution::kLogUniform
                                                                             : Distribution::kUniform;
  if (j.contains("range")) {
    p.has_range = true;
    p.lo = j["range"].at(0).get<double>();
    p.hi = j["range"].at(1).get<double>();
  }
  return p;
}

Method method_from(const std::string& m) {
  for (Method x : {Method::kList, Method::kGrid, Method::kRandom, Method::kLatinHypercube, Method::kSaltelli})
    if (m == to_string(x)) return x;
  throw std::invalid_argument("unknown method " + m);
}

json read_json_file(const fs::path& file, const std::string& what) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string(), what, "", "missing: not a footbench sweep folder (made by `footbench sweep plan`)");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw InputError(file.string(), what, "", std::string("not valid JSON (") + e.what() + ")");
  }
}


}  // namespace

std::string task_id(std::size_t index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%05zu", index);
  return buf;
}

fs::path task_dir(const fs::path& dir, std::size_t index) { return dir / "tasks" / task_id(index); }

std::string values_text(const Plan& plan, const PlannedTask& task) {
  std::string s;
  for (std::size_t i = 0; i < plan.parameters.size() && i < task.values.size(); ++i)
    s += (i ? ", " : "") + plan.parameters[i].column() + " = " + task.values[i].label;
  return s;
}

std::string saltelli_matrix_name(const Plan& plan, std::size_t matrix) {
  if (matrix == 0) return "A";
  if (matrix == 1) return "B";
  return "AB_" + plan.parameters.at(matrix - 2).name;
}

// The model as the study's fixed settings make it; the parameters' set keys with [*] expanded
// against its document.
Model base_model_with_keys(const Study& study, const std::string& file, Plan& plan) {
  const fs::path model_path = study.task.model.empty() ? default_model_path() : study.task.model;
  const std::string model_label = model_path.string();
  std::optional<ModelFileDocument> parsed;  // the file as read, for [*]
  std::optional<Model> base;
  try {
    parsed.emplace(parse_model_file(model_path, model_label));
    toml::table edited = parsed->root;
    apply_overrides(edited, study.task.set, model_label);
    base.emplace(model_from_document(edited, model_label, parsed->sha256));
  } catch (const InputError& e) {
    throw InputError(file, study.task.model.empty() ? "task.set" : "task.model", "", e.what());
  }
  for (Parameter& p : plan.parameters) {
    std::vector<std::string> keys;
    for (const std::string& k : p.set_keys)
      for (std::string& x : expand_key(parsed->root, model_label, k, file, p.key + ".set")) keys.push_back(std::move(x));
    p.set_keys = std::move(keys);
  }
  return std::move(*base);
}

// The study's fixed law choices (table paths relative to the study file), also written back to
// plan.task.laws as canonical texts.
std::vector<LawChoice> fixed_law_choices(const Study& study, const std::string& file, Plan& plan) {
  const fs::path study_dir = fs::absolute(study.file).parent_path();
  std::vector<LawChoice> fixed;
  for (std::size_t i = 0; i < study.task.laws.size(); ++i) {
    try {
      fixed.push_back(parse_law_choice(study.task.laws[i], study_dir));
    } catch (const InputError& e) {
      throw InputError(file, index_key("task.laws", i), quote(study.task.laws[i]), e.rule());
    }
  }
  plan.task.laws.clear();
  for (const LawChoice& c : fixed) plan.task.laws.push_back(law_choice_text(c));
  return fixed;
}

// The law each law parameter varies (its part's law in the fixed choices, else the model's),
// checked against the law's admissible range; nothing for a parameter that is not a law's.
std::vector<std::optional<LawTarget>> law_targets(const Plan& plan, const TaskKind& kind, const Model& base_model,
                                                  const std::vector<LawChoice>& fixed, const std::string& file) {
  std::vector<std::optional<LawTarget>> targets(plan.parameters.size());
  for (std::size_t i = 0; i < plan.parameters.size(); ++i) {
    const Parameter& p = plan.parameters[i];
    if (p.law.empty()) continue;
    const std::string key = p.key + ".law";
    if (!kind.takes_laws)
      throw InputError(file, key, quote(p.law), "task command " + kind.name + " takes no law parameters");
    const std::size_t dot = p.law.find('.');
    LawTarget t{parse_law_part(p.law.substr(0, dot), file, key, p.law), p.law.substr(dot + 1), ""};
    try {
      for (const LawChoice& c : fixed)
        if (c.part == t.part) t.law = c.law;
      if (t.law.empty()) {
        const std::vector<std::string> laws = part_laws(base_model, t.part, fixed);
        for (const std::string& l : laws)
          if (l != laws.front())
            throw InputError(file, key, quote(p.law),
                             std::string("the elements of ") + to_string(t.part) +
                                 " have different laws; give the part one in task.laws");
        t.law = laws.front();
      }
      fit::FitParameter fp;
      fp.text = p.law;
      fp.part = t.part;
      fp.name = t.name;
      fp.lo = min_value(p);
      fp.hi = max_value(p);
      fp.start = fp.lo;
      fit::check_fit_parameter(base_model, fixed, fp);
    } catch (const InputError& e) {
      if (e.file() == file) throw;
      throw InputError(file, key, quote(p.law), e.rule());
    }
    for (std::size_t j = 0; j < i; ++j)
      if (targets[j] && targets[j]->part == t.part && targets[j]->name == t.name)
        throw InputError(file, key, quote(p.law), "is varied by " + plan.parameters[j].key + " too");
    targets[i] = t;
  }
  return targets;
}

Plan make_plan(const Study& study) {
  const std::string file = study.file.string();
  const TaskKind& kind = *find_task_kind(study.task.command);
  kind.check_spec(study.task, file);

  Plan plan;
  plan.study_name = study.name;
  plan.study_description = study.description;
  plan.study_file = fs::absolute(study.file).lexically_normal().string();
  plan.method = study.method;
  plan.seed = study.seed;
  plan.samples = study.samples;
  plan.task = study.task;
  plan.collect = study.collect;
  plan.parameters = study.parameters;

  const Model base = base_model_with_keys(study, file, plan);
  const std::vector<LawChoice> fixed = fixed_law_choices(study, file, plan);
  const std::vector<std::optional<LawTarget>> targets = law_targets(plan, kind, base, fixed, file);

  std::vector<std::optional<SaltelliRow>> rows;
  const std::vector<std::vector<ParameterValue>> values = sample(study, rows);
  for (std::size_t r = 0; r < values.size(); ++r) {
    PlannedTask t;
    t.index = r;
    t.values = values[r];
    t.saltelli = rows[r];
    t.edits.set = plan.task.set;
    std::vector<LawChoice> choices = fixed;
    for (std::size_t i = 0; i < plan.parameters.size(); ++i) {
      const Parameter& p = plan.parameters[i];
      for (const std::string& k : p.set_keys) t.edits.set.push_back(k + "=" + t.values[i].text);
      if (!targets[i]) continue;
      auto c = std::find_if(choices.begin(), choices.end(), [&](const LawChoice& x) { return x.part == targets[i]->part; });
      if (c == choices.end()) {
        LawChoice n;
        n.part = targets[i]->part;
        n.law = targets[i]->law;
        choices.push_back(n);
        c = choices.end() - 1;
      }
      c->parameters[targets[i]->name] = t.values[i].number;
    }
    for (const LawChoice& c : choices) t.edits.laws.push_back(law_choice_text(c));
    try {
      kind.check_edits(plan.task, t.edits);
    } catch (const InputError& e) {
      throw InputError(file, "task " + task_id(r) + " (" + values_text(plan, t) + ")", "", e.what());
    }
    plan.tasks.push_back(std::move(t));
  }
  return plan;
}

json task_manifest(const Plan& plan, const PlannedTask& t, const fs::path& dir) {
  const TaskKind& kind = *find_task_kind(plan.task.command);
  json params = json::object();
  for (std::size_t i = 0; i < plan.parameters.size(); ++i) params[plan.parameters[i].column()] = value_json(t.values[i]);
  std::vector<std::string> command = {"footbench"};
  for (const std::string& a : kind.arguments(plan.task, t.edits, plan.task.threads, task_dir(dir, t.index) / "out"))
    command.push_back(a);
  json j = {{"format", kTaskFormat}, {"study", plan.study_name}, {"index", t.index}, {"id", task_id(t.index)},
            {"parameters", params}, {"spec", spec_json(plan.task)},
            {"edits", {{"set", t.edits.set}, {"laws", t.edits.laws}}}, {"command_line", command}};
  if (t.saltelli) j["saltelli"] = {{"row", t.saltelli->base_row}, {"matrix", saltelli_matrix_name(plan, t.saltelli->matrix)}};
  return j;
}

void write_plan(const Plan& plan, const std::string& study_text, const fs::path& dir_in, bool force) {
  const fs::path dir = fs::absolute(dir_in).lexically_normal();
  std::error_code ec;
  const bool exists = fs::exists(dir, ec);
  if (exists) {
    const bool is_sweep = fs::is_regular_file(dir / "plan.json", ec);
    const bool empty = fs::is_directory(dir, ec) && fs::is_empty(dir, ec);
    if (!empty && !force)
      throw InputError("command line", "--out", dir_in.string(),
                       is_sweep ? "holds a planned sweep already (give --force to replace it as a whole)"
                                : "exists and is not empty (choose a new folder)");
    if (!empty && !is_sweep)
      throw InputError("command line", "--out", dir_in.string(), "is not a sweep folder (no plan.json): not replaced");
  }
  const fs::path tmp = dir.parent_path() / (dir.filename().string() + ".tmp-" + std::to_string(getpid()));
  fs::remove_all(tmp, ec);
  fs::create_directories(tmp / "tasks");
  write_file_atomically(tmp / "study.toml", study_text);

  json tasks = json::array();
  std::string csv = "task_id";
  for (const Parameter& p : plan.parameters) append_cell(csv, p.column());
  if (plan.method == Method::kSaltelli) csv += ",saltelli_row,saltelli_matrix";
  csv += "\n";
  for (const PlannedTask& t : plan.tasks) {
    json values = json::array();
    for (const ParameterValue& v : t.values) values.push_back(value_json(v));
    json jt = {{"index", t.index}, {"values", values}};
    if (t.saltelli) jt["saltelli"] = {t.saltelli->base_row, t.saltelli->matrix};
    tasks.push_back(jt);
    csv += std::to_string(t.index);
    for (const ParameterValue& v : t.values) append_cell(csv, v.label);
    if (t.saltelli) {
      append_cell(csv, std::to_string(t.saltelli->base_row));
      append_cell(csv, saltelli_matrix_name(plan, t.saltelli->matrix));
    }
    csv += "\n";
    fs::create_directories(task_dir(tmp, t.index));
    write_file_atomically(task_dir(tmp, t.index) / "task.json", task_manifest(plan, t, dir).dump(2) + "\n");
  }
  json params = json::array();
  for (const Parameter& p : plan.parameters) params.push_back(parameter_json(p));
  const json j = {{"format", kPlanFormat},
                  {"study", {{"name", plan.study_name}, {"description", plan.study_description},
                             {"file", plan.study_file}, {"sha256", sha256_hex(study_text)},
                             {"method", to_string(plan.method)}, {"seed", plan.seed}, {"samples", plan.samples}}},
                  {"task", spec_json(plan.task)},
                  {"parameters", params},
                  {"collect", {{"results", plan.collect.results}, {"bootstrap", plan.collect.bootstrap},
                               {"confidence", plan.collect.confidence}}},
                  {"tasks", tasks}};
  write_file_atomically(tmp / "plan.csv", csv);
  write_file_atomically(tmp / "plan.json", j.dump(1) + "\n");

  if (exists) {
    const fs::path old = dir.parent_path() / (dir.filename().string() + ".old-" + std::to_string(getpid()));
    fs::rename(dir, old);
    fs::rename(tmp, dir);
    fs::remove_all(old, ec);
  } else {
    fs::rename(tmp, dir);
  }
}

Plan read_plan(const fs::path& dir) {
  const fs::path file = dir / "plan.json";
  const json j = read_json_file(file, "plan");
  try {
    if (j.at("format").get<std::string>() != kPlanFormat)
      throw InputError(file.string(), "format", quote(j["format"].get<std::string>()),
                       std::string("must be \"") + kPlanFormat + "\"");
    Plan p;
    const json& s = j.at("study");
    p.study_name = s.at("name").get<std::string>();
    p.study_description = s.at("description").get<std::string>();
    p.study_file = s.at("file").get<std::string>();
    p.study_sha256 = s.at("sha256").get<std::string>();
    p.method = method_from(s.at("method").get<std::string>());
    p.seed = s.at("seed").get<std::uint64_t>();
    p.samples = s.at("samples").get<std::size_t>();
    p.task = spec_from(j.at("task"));
    if (!find_task_kind(p.task.command))
      throw InputError(file.string(), "task.command", quote(p.task.command), "must be " + task_kind_names());
    for (const json& q : j.at("parameters")) p.parameters.push_back(parameter_from(q));
    const json& c = j.at("collect");
    p.collect.results = c.at("results").get<std::vector<std::string>>();
    p.collect.bootstrap = c.at("bootstrap").get<int>();
    p.collect.confidence = c.at("confidence").get<double>();
    for (const json& t : j.at("tasks")) {
      PlannedTask pt;
      pt.index = t.at("index").get<std::size_t>();
      for (const json& v : t.at("values")) pt.values.push_back(value_from(v));
      if (pt.values.size() != p.parameters.size())
        throw InputError(file.string(), "tasks[" + std::to_string(pt.index) + "].values", "", "one value per parameter");
      if (t.contains("saltelli")) pt.saltelli = SaltelliRow{t["saltelli"].at(0).get<std::size_t>(), t["saltelli"].at(1).get<std::size_t>()};
      if (pt.index != p.tasks.size())
        throw InputError(file.string(), "tasks", "", "task indices must be 0, 1, 2, ... in order");
      p.tasks.push_back(std::move(pt));
    }
    return p;
  } catch (const json::exception& e) {
    throw InputError(file.string(), "plan", "", std::string("unexpected content (") + e.what() + ")");
  } catch (const std::invalid_argument& e) {
    throw InputError(file.string(), "plan", "", e.what());
  }
}

TaskManifest read_task_manifest(const fs::path& dir, std::size_t index) {
  const fs::path file = task_dir(dir, index) / "task.json";
  const json j = read_json_file(file, "task");
  try {
    if (j.at("format").get<std::string>() != kTaskFormat || j.at("index").get<std::size_t>() != index)
      throw InputError(file.string(), "format", "", std::string("not the manifest of task ") + task_id(index));
    TaskManifest m;
    m.index = index;
    m.spec = spec_from(j.at("spec"));
    m.edits.set = j.at("edits").at("set").get<std::vector<std::string>>();
    m.edits.laws = j.at("edits").at("laws").get<std::vector<std::string>>();
    if (!find_task_kind(m.spec.command))
      throw InputError(file.string(), "spec.command", quote(m.spec.command), "must be " + task_kind_names());
    return m;
  } catch (const json::exception& e) {
    throw InputError(file.string(), "task", "", std::string("unexpected content (") + e.what() + ")");
  }
}

}  // namespace footbench::sweep
