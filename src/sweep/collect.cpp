#include "sweep/collect.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "io/toml_reader.hpp"
#include "util/number_text.hpp"
#include "sweep/atomic_file.hpp"
#include "sweep/csv_text.hpp"
#include "sweep/sweep_figure.hpp"

namespace footbench::sweep {
namespace {

namespace fs = std::filesystem;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();


std::string g4(double v) {
  if (!std::isfinite(v)) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string sweep_csv(const Collected& c) {
  std::string s = "task_id";
  for (const Parameter& p : c.plan.parameters) append_cell(s, p.column());
  s += ",state";
  for (const std::string& r : c.result_names) append_cell(s, r);
  s += "\n";
  for (const PlannedTask& t : c.plan.tasks) {
    s += std::to_string(t.index);
    for (const ParameterValue& v : t.values) append_cell(s, v.label);
    s += std::string(",") + to_string(c.status[t.index].state);
    for (const std::string& r : c.result_names) {
      const double v = c.value(t.index, r);
      append_cell(s, std::isfinite(v) ? number_text(v) : std::string());
    }
    s += "\n";
  }
  return s;
}

ResultIndices sobol_of(const Collected& c, const std::string& result) {
  ResultIndices ri;
  ri.result = result;
  const std::size_t k = c.plan.parameters.size(), n = c.plan.samples;
  std::vector<std::vector<double>> rows(n, std::vector<double>(k + 2, kNaN));
  for (const PlannedTask& t : c.plan.tasks)
    if (t.saltelli && t.saltelli->base_row < n && t.saltelli->matrix < k + 2)
      rows[t.saltelli->base_row][t.saltelli->matrix] = c.value(t.index, result);
  SaltelliValues v;
  v.ab.resize(k);
  for (const auto& row : rows) {
    if (!std::all_of(row.begin(), row.end(), [](double x) { return std::isfinite(x); })) {
      ++ri.rows_left_out;
      continue;
    }
    v.a.push_back(row[0]);
    v.b.push_back(row[1]);
    for (std::size_t i = 0; i < k; ++i) v.ab[i].push_back(row[2 + i]);
    ++ri.rows_used;
  }
  if (ri.rows_used < 2) {
    ri.why_not = "fewer than 2 base rows with every value (" + std::to_string(ri.rows_used) + ")";
    return ri;
  }
  BootstrapOptions o;
  o.resamples = c.plan.collect.bootstrap;
  o.confidence = c.plan.collect.confidence;
  o.seed = c.plan.seed;
  ri.indices = sobol_indices(v, o);
  ri.computed = ri.indices.variance > 0;
  if (!ri.computed) ri.why_not = "the result does not vary over the sample";
  return ri;
}

std::string interval(const IndexEstimate& e) { return "[" + fixed_text(e.lo) + ", " + fixed_text(e.hi) + "]"; }

std::string sweep_markdown(const Collected& c, bool figure) {
  std::ostringstream md;
  const Plan& p = c.plan;
  md << "# Sweep " << p.study_name << "\n\n";
  if (!p.study_description.empty()) md << p.study_description << "\n\n";
  md << "Study `" << p.study_file << "` (SHA-256 " << p.study_sha256.substr(0, 12) << "…), task `"
     << p.task.command << (p.task.experiment.empty() ? "" : " " + p.task.experiment) << "`, method "
     << to_string(p.method);
  if (p.method == Method::kSaltelli) md << " (" << p.samples << (p.samples == 1 ? " base row, " : " base rows, ") << p.parameters.size()
                                        << (p.parameters.size() == 1 ? " parameter)" : " parameters)");
  if (p.method == Method::kRandom || p.method == Method::kLatinHypercube || p.method == Method::kSaltelli)
    md << ", seed " << p.seed;
  md << ".\n\n";
  md << "Tasks: " << p.tasks.size() << " — done " << c.done << ", incomplete " << c.incomplete << ", failed "
     << c.failed << ", missing " << c.missing << ".\n\n";
  const Shortfalls problems = task_problems(c);
  if (!problems.empty()) {
    md << "## Tasks not done\n\n";
    for (const Shortfall& f : problems) md << "- " << f.item << ": " << f.reason << "\n";
    md << "\n";
  }
  md << "## Parameters\n\n| column | varies | values |\n|---|---|---|\n";
  for (const Parameter& q : p.parameters) {
    std::string what = q.law.empty() ? "" : "law parameter " + q.law;
    for (std::size_t i = 0; i < q.set_keys.size() && q.law.empty(); ++i) {
      if (i == 3) {
        what += ", … (" + std::to_string(q.set_keys.size()) + " keys)";
        break;
      }
      what += (i ? ", " : "") + q.set_keys[i];
    }
    std::string values;
    if (q.has_range)
      values = std::string(q.distribution == Distribution::kLogUniform ? "log-uniform" : "uniform") + " on [" +
               number_text(q.lo) + ", " + number_text(q.hi) + "]";
    else
      values = "listed";
    md << "| " << q.column() << " | " << what << " | " << values << " |\n";
  }
  md << "\n";
  if (p.method == Method::kSaltelli) {
    const int pct = static_cast<int>(std::lround(p.collect.confidence * 100));
    md << "## Sobol indices\n\n"
       << "First-order S (the share of the result's variance due to the parameter alone) and total ST "
          "(alone or with others), Saltelli (2010) and Jansen (1999) estimators; "
       << pct << " % bootstrap percentile intervals (" << p.collect.bootstrap << " resamples of the base rows).\n\n";
    md << "Total indices ST at a glance (S in parentheses):\n\n| result |";
    for (const Parameter& q : p.parameters) md << " " << q.name << " |";
    md << "\n|---|";
    for (std::size_t i = 0; i < p.parameters.size(); ++i) md << "---|";
    md << "\n";
    for (const ResultIndices& r : c.sobol) {
      md << "| " << r.result << " |";
      for (std::size_t i = 0; i < p.parameters.size(); ++i)
        md << " " << (r.computed ? fixed_text(r.indices.total[i].value, 2) + " (" + fixed_text(r.indices.first[i].value, 2) + ")" : "–") << " |";
      md << "\n";
    }
    md << "\n";
    for (const ResultIndices& r : c.sobol) {
      md << "### " << r.result << "\n\n";
      if (!r.computed) {
        md << "Not computed: " << r.why_not << ".\n\n";
        continue;
      }
      md << "Variance " << g4(r.indices.variance) << " over " << r.rows_used << " base rows";
      if (r.rows_left_out) md << " (" << r.rows_left_out << " left out: a task without a value)";
      md << ".\n\n| parameter | S | " << pct << " % interval | ST | " << pct << " % interval |\n|---|---|---|---|---|\n";
      for (std::size_t i = 0; i < p.parameters.size(); ++i)
        md << "| " << p.parameters[i].column() << " | " << fixed_text(r.indices.first[i].value) << " | "
           << interval(r.indices.first[i]) << " | " << fixed_text(r.indices.total[i].value) << " | "
           << interval(r.indices.total[i]) << " |\n";
      md << "\n";
    }
  } else {
    md << "## Results\n\n| result | tasks with a value | min | mean | max |\n|---|---|---|---|---|\n";
    for (const std::string& r : c.shown) {
      std::size_t n = 0;
      double lo = HUGE_VAL, hi = -HUGE_VAL, sum = 0;
      for (const PlannedTask& t : p.tasks) {
        const double v = c.value(t.index, r);
        if (!std::isfinite(v)) continue;
        ++n, sum += v, lo = std::min(lo, v), hi = std::max(hi, v);
      }
      md << "| " << r << " | " << n << " | " << g4(n ? lo : kNaN) << " | " << g4(n ? sum / n : kNaN) << " | "
         << g4(n ? hi : kNaN) << " |\n";
    }
    md << "\n";
  }
  if (figure) md << "![sweep](sweep.png)\n\n`sweep.png` (also .svg, .pdf; script sweep.gp).\n";
  md << "\nEvery task's values: `sweep.csv`; its files: `tasks/<id>/` (task.json, result.json, log.txt, out/).\n";
  return md.str();
}

}  // namespace

double Collected::value(std::size_t t, const std::string& r) const {
  for (const auto& [k, v] : status.at(t).results)
    if (k == r) return v;
  return kNaN;
}

bool matches(const std::string& pattern, const std::string& name) {
  // Iterative glob with one backtrack point (classic wildcard matching).
  std::size_t p = 0, n = 0, star = std::string::npos, mark = 0;
  while (n < name.size()) {
    if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      mark = n;
    } else if (p < pattern.size() && pattern[p] == name[n]) {
      ++p, ++n;
    } else if (star != std::string::npos) {
      p = star + 1;
      n = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

Collected gather(const fs::path& dir) {
  Collected c;
  c.plan = read_plan(dir);
  std::set<std::string> seen;
  for (const PlannedTask& t : c.plan.tasks) {
    c.status.push_back(read_task_status(dir, t.index));
    const TaskStatus& s = c.status.back();
    switch (s.state) {
      case TaskState::kDone: ++c.done; break;
      case TaskState::kIncomplete: ++c.incomplete; break;
      case TaskState::kFailed: ++c.failed; break;
      case TaskState::kMissing: ++c.missing; break;
    }
    for (const auto& [k, v] : s.results)
      if (seen.insert(k).second) c.result_names.push_back(k);
  }
  for (const std::string& r : c.result_names) {
    bool show = c.plan.collect.results.empty();
    for (const std::string& pat : c.plan.collect.results) show = show || matches(pat, r);
    if (show) c.shown.push_back(r);
  }
  if (c.plan.method == Method::kSaltelli)
    for (const std::string& r : c.shown) c.sobol.push_back(sobol_of(c, r));
  return c;
}

Shortfalls task_problems(const Collected& c) {
  Shortfalls out;
  for (const PlannedTask& t : c.plan.tasks) {
    const TaskStatus& s = c.status[t.index];
    if (s.state == TaskState::kDone) continue;
    out.push_back({"task " + task_id(t.index), std::string(to_string(s.state)) + " (" + values_text(c.plan, t) + "): " + s.reason});
  }
  return out;
}

Collected collect(const fs::path& dir, bool figure) {
  Collected c = gather(dir);
  write_file_atomically(dir / "sweep.csv", sweep_csv(c));
  c.files.push_back((dir / "sweep.csv").string());
  const bool draw = figure && !c.shown.empty() && c.done + c.incomplete > 0;
  write_file_atomically(dir / "sweep.md", sweep_markdown(c, draw));
  c.files.push_back((dir / "sweep.md").string());
  if (draw) {
    const plot::OutputPaths out{dir / "sweep"};
    draw_sweep_figure(c, out);
    c.files.push_back(out.png().string());
  }
  return c;
}

}  // namespace footbench::sweep
