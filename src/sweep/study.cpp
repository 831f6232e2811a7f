#include "sweep/study.hpp"

#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include "io/toml_reader.hpp"
#include "sweep/task_kinds.hpp"

namespace footbench::sweep {
namespace {

bool is_word(const std::string& s, bool allow_dash_dot) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && !(allow_dash_dot && (c == '-' || c == '.')))
      return false;
  return true;
}

std::filesystem::path relative_to(const std::filesystem::path& base_dir, const std::string& p) {
  const std::filesystem::path path(p);
  return path.is_absolute() ? path : std::filesystem::absolute(base_dir / path).lexically_normal();
}

Method parse_method(const TableReader& r) {
  const std::string m = r.get_string("method");
  if (m == "list") return Method::kList;
  if (m == "grid") return Method::kGrid;
  if (m == "random") return Method::kRandom;
  if (m == "latin_hypercube") return Method::kLatinHypercube;
  if (m == "saltelli") return Method::kSaltelli;
  r.fail("method", "must be list, grid, random, latin_hypercube or saltelli");
}

bool sampled(Method m) { return m == Method::kRandom || m == Method::kLatinHypercube || m == Method::kSaltelli; }

ParameterValue read_value(const toml::node& n, const std::string& file, const std::string& key,
                          bool numbers_only) {
  if (n.is_number()) return numeric_value(node_float(n, file, key));
  if (!numbers_only) {
    if (const auto* s = n.as_string()) return ParameterValue{std::numeric_limits<double>::quiet_NaN(), quote(s->get()), s->get(), false};
    if (const auto* b = n.as_boolean()) return ParameterValue{std::numeric_limits<double>::quiet_NaN(), b->get() ? "true" : "false", b->get() ? "true" : "false", false};
  }
  throw InputError(file, key, node_text(n),
                   numbers_only ? "must be a number (law parameters and sampled ranges are numeric)"
                                : "must be a number, a string or a boolean");
}

TaskSpec read_task(const TableReader& root, const std::filesystem::path& dir) {
  const toml::table& t = root.get_table("task");
  const toml::node* c = t.get("command");
  if (!c) throw InputError(root.file(), "task.command", "", "missing key");
  if (!c->is_string()) throw InputError(root.file(), "task.command", node_text(*c), "must be a string");
  const std::string command = c->as_string()->get();
  const TaskKind* kind = find_task_kind(command);
  if (!kind) throw InputError(root.file(), "task.command", node_text(*c), "must be " + task_kind_names());
  std::vector<std::string> allowed = {"command"};
  allowed.insert(allowed.end(), kind->task_keys.begin(), kind->task_keys.end());
  const TableReader r(t, root.file(), "task", allowed);
  TaskSpec s;
  s.command = command;
  auto experiment_text = [&](const std::string& e) {
    return e.ends_with(".toml") ? relative_to(dir, e).string() : e;
  };
  if (r.has("experiment")) s.experiment = experiment_text(r.get_string("experiment"));
  if (r.has("experiments"))
    for (const std::string& e : r.get_strings("experiments")) s.experiments.push_back(experiment_text(e));
  if (r.has("model")) s.model = relative_to(dir, r.get_string("model"));
  if (r.has("set")) s.set = r.get_strings("set");
  if (r.has("laws")) s.laws = r.get_strings("laws");
  if (r.has("case_set")) s.case_set = r.get_strings("case_set");
  if (r.has("case")) s.gait_case = r.get_string("case");
  if (r.has("mesh")) {
    const std::int64_t n = r.get_int("mesh");
    if (n < 2 || n > 1000) r.fail("mesh", "must be an integer from 2 to 1000");
    s.mesh = static_cast<int>(n);
  }
  if (r.has("tolerance")) {
    s.tolerance = r.get_float("tolerance");
    if (!(s.tolerance > 0)) r.fail("tolerance", "must be > 0");
  }
  if (r.has("guess")) s.guess = relative_to(dir, r.get_string("guess")).string();
  if (r.has("threads")) {
    const std::int64_t n = r.get_int("threads");
    if (n < 1 || n > 1024) r.fail("threads", "must be an integer from 1 to 1024");
    s.threads = static_cast<int>(n);
  }
  for (const std::string& k : kind->required_keys)
    if (!r.has(k)) r.node(k);  // "missing key"
  return s;
}

Parameter read_parameter(const TableEntry& e, const std::string& file, Method method) {
  const TableReader r(*e.table, file, e.path,
                      {"name", "unit", "set", "law", "values", "range", "levels", "distribution"});
  Parameter p;
  p.key = e.path;
  p.name = r.get_string("name");
  if (!is_word(p.name, false)) r.fail("name", "must be letters, digits and _ (it names a column)");
  p.unit = r.get_string("unit");
  if (!is_word(p.unit, false))
    r.fail("unit", "must be letters, digits and _, e.g. m2, Pa, N_per_m, 1 for a dimensionless value");
  if (r.has("set") == r.has("law")) {
    if (r.has("set")) r.fail("law", "give either set (model key paths) or law (PART.NAME), not both");
    throw InputError(file, r.key("set"), "", "missing key: give set (model key paths) or law (PART.NAME)");
  }
  if (r.has("set")) {
    const toml::node& n = r.node("set");
    if (n.is_string()) p.set_keys = {n.as_string()->get()};
    else p.set_keys = r.get_strings("set");
    if (p.set_keys.empty()) r.fail("set", "must name at least one key path");
    for (const std::string& k : p.set_keys)
      if (k.empty() || k.find('=') != std::string::npos)
        r.fail("set", "must be key paths such as plantar_fascia.area (no '=', no empty entry)");
  } else {
    p.law = r.get_string("law");
    const std::size_t dot = p.law.find('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == p.law.size() ||
        p.law.find('.', dot + 1) != std::string::npos)
      r.fail("law", "must be PART.NAME, e.g. plantar_fascia.k or long_plantar.c1");
  }
  if (r.has("distribution")) {
    const std::string d = r.get_string("distribution");
    if (d == "uniform") p.distribution = Distribution::kUniform;
    else if (d == "log_uniform") p.distribution = Distribution::kLogUniform;
    else r.fail("distribution", "must be uniform or log_uniform");
  }
  const bool numbers_only = !p.law.empty() || sampled(method);
  if (r.has("values")) {
    if (sampled(method)) r.fail("values", std::string("method ") + to_string(method) + " samples a range: give range = [lo, hi]");
    const toml::array* a = r.node("values").as_array();
    if (!a || a->empty()) r.fail("values", "must be a non-empty array");
    for (std::size_t i = 0; i < a->size(); ++i)
      p.values.push_back(read_value((*a)[i], file, index_key(r.key("values"), i), numbers_only));
    if (r.has("range")) r.fail("range", "give either values or range, not both");
    if (r.has("distribution")) r.fail("distribution", "applies to a range, not to values");
  }
  if (r.has("range")) {
    if (method == Method::kList) r.fail("range", "method list takes values = [...]");
    const std::vector<double> lh = r.get_floats("range", 2);
    p.has_range = true;
    p.lo = lh[0];
    p.hi = lh[1];
    if (!(p.lo < p.hi)) r.fail("range", "must be [lo, hi] with lo < hi");
    if (p.distribution == Distribution::kLogUniform && !(p.lo > 0))
      r.fail("range", "log_uniform needs lo > 0");
  }
  if (r.has("levels")) {
    if (method != Method::kGrid || !p.has_range) r.fail("levels", "applies to a grid over a range");
    const std::int64_t n = r.get_int("levels");
    if (n < 2 || n > static_cast<std::int64_t>(kMaxTasks)) r.fail("levels", "must be an integer from 2 to " + std::to_string(kMaxTasks));
    p.levels = static_cast<std::size_t>(n);
  }
  if (method == Method::kList && p.values.empty()) r.node("values");
  if (method == Method::kGrid && p.values.empty() && !(p.has_range && p.levels >= 2)) {
    if (!p.has_range) throw InputError(file, r.key("values"), "", "missing key: a grid needs values or range with levels");
    r.node("levels");
  }
  if (sampled(method) && !p.has_range) r.node("range");
  return p;
}

}  // namespace

const char* to_string(Method m) {
  switch (m) {
    case Method::kList: return "list";
    case Method::kGrid: return "grid";
    case Method::kRandom: return "random";
    case Method::kLatinHypercube: return "latin_hypercube";
    case Method::kSaltelli: return "saltelli";
  }
  return "";
}

ParameterValue numeric_value(double v) { return ParameterValue{v, number_text(v), number_text(v), true}; }

std::size_t Study::task_count() const {
  switch (method) {
    case Method::kList: return parameters.empty() ? 0 : parameters.front().values.size();
    case Method::kGrid: {
      std::size_t n = 1;
      for (const Parameter& p : parameters) {
        const std::size_t m = p.values.empty() ? p.levels : p.values.size();
        if (m != 0 && n > kMaxTasks * 10 / m) return kMaxTasks * 10;  // no overflow
        n *= m;
      }
      return n;
    }
    case Method::kRandom:
    case Method::kLatinHypercube: return samples;
    case Method::kSaltelli: return samples * (parameters.size() + 2);
  }
  return 0;
}

Study parse_study(const std::string& text, const std::filesystem::path& file) {
  const std::string label = file.string();
  const toml::table doc = parse_toml(text, label);
  const TableReader r(doc, label, "", {"format", "name", "description", "task", "sampling", "parameters", "collect"});
  if (r.get_string("format") != kStudyFormat) r.fail("format", std::string("must be \"") + kStudyFormat + "\"");
  Study s;
  s.file = file;
  s.text = text;
  s.name = r.get_string("name");
  // It names the SLURM job (sweep.sbatch).
  if (!is_identifier(s.name)) r.fail("name", kIdentifierRule);
  if (r.has("description")) s.description = r.get_string("description");
  const std::filesystem::path dir = std::filesystem::absolute(file).parent_path();
  s.task = read_task(r, dir);

  const TableReader sr = r.get_table("sampling", {"method", "samples", "seed", "base"});
  s.method = parse_method(sr);
  if (sampled(s.method)) {
    const std::int64_t n = sr.get_int("samples");
    const std::int64_t min = s.method == Method::kSaltelli ? 2 : 1;
    if (n < min || n > static_cast<std::int64_t>(kMaxTasks))
      sr.fail("samples", "must be an integer from " + std::to_string(min) + " to " + std::to_string(kMaxTasks));
    s.samples = static_cast<std::size_t>(n);
    if (sr.has("seed")) {
      const std::int64_t seed = sr.get_int("seed");
      if (seed < 0) sr.fail("seed", "must be an integer >= 0");
      s.seed = static_cast<std::uint64_t>(seed);
    }
  } else {
    for (const char* k : {"samples", "seed"})
      if (sr.has(k)) sr.fail(k, std::string("does not apply to method ") + to_string(s.method));
  }
  if (sr.has("base")) {
    if (s.method != Method::kSaltelli) sr.fail("base", "applies to method saltelli");
    const std::string b = sr.get_string("base");
    if (b == "random") s.saltelli_base = SaltelliBase::kRandom;
    else if (b == "latin_hypercube") s.saltelli_base = SaltelliBase::kLatinHypercube;
    else sr.fail("base", "must be random or latin_hypercube");
  }

  const std::vector<TableEntry> entries = r.get_table_array("parameters");
  if (entries.empty()) r.fail("parameters", "must list at least one parameter");
  for (const TableEntry& e : entries) {
    Parameter p = read_parameter(e, label, s.method);
    for (const Parameter& q : s.parameters)
      if (q.column() == p.column() || q.name == p.name)
        throw InputError(label, p.key + ".name", quote(p.name), "is used by " + q.key + " too");
    s.parameters.push_back(std::move(p));
  }
  if (s.method == Method::kList)
    for (const Parameter& p : s.parameters)
      if (p.values.size() != s.parameters.front().values.size())
        throw InputError(label, p.key + ".values", std::to_string(p.values.size()) + " values",
                         "method list pairs the i-th values of every parameter: " + s.parameters.front().key +
                             " has " + std::to_string(s.parameters.front().values.size()));
  if (s.task_count() > kMaxTasks)
    throw InputError(label, "sampling", std::to_string(s.task_count()) + " tasks",
                     "a study may have at most " + std::to_string(kMaxTasks) + " tasks");

  if (r.has("collect")) {
    const TableReader cr = r.get_table("collect", {"results", "bootstrap", "confidence"});
    if (cr.has("results")) s.collect.results = cr.get_strings("results");
    if (cr.has("bootstrap")) {
      const std::int64_t b = cr.get_int("bootstrap");
      if (b < 100 || b > 100000) cr.fail("bootstrap", "must be an integer from 100 to 100000");
      s.collect.bootstrap = static_cast<int>(b);
    }
    if (cr.has("confidence")) {
      s.collect.confidence = cr.get_float("confidence");
      if (!(s.collect.confidence > 0.5 && s.collect.confidence < 1)) cr.fail("confidence", "must be in (0.5, 1)");
    }
  }
  return s;
}

Study load_study(const std::filesystem::path& file) {
  const std::string label = file.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw InputError(label, "study file", "", "not found or not a regular file");
  if (std::filesystem::file_size(file, ec) > (1u << 20))
    throw InputError(label, "study file", "", "larger than 1 MiB: not a study file");
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw InputError(label, "study file", "", "cannot be read");
  return parse_study(text.str(), file);
}

}  // namespace footbench::sweep
