#include "plot/result_table.hpp"

#include <charconv>
#include <cstdio>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "io/input_error.hpp"
#include "io/input_file.hpp"
#include "util/trim.hpp"

namespace footbench::plot {
namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(s);
  while (std::getline(in, cell, sep)) out.emplace_back(trim(cell));
  if (!s.empty() && s.back() == sep) out.emplace_back();
  return out;
}

// Whole-string number parse (accepts nan/inf: failed rows may hold them).
bool parse_number(const std::string& s, double& v) {
  if (s.empty()) return false;
  const char* b = s.data();
  const char* e = s.data() + s.size();
  if (*b == '+') ++b;
  const auto r = std::from_chars(b, e, v);
  return r.ec == std::errc() && r.ptr == e;
}

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

}  // namespace

ResultTable ResultTable::read(const std::filesystem::path& file) {
  const std::string f = file.string();
  std::istringstream in(read_input_file(file, f));

  ResultTable t;
  t.file_ = file;
  std::string line;
  std::size_t line_no = 0;
  bool format_seen = false;
  // Comment block: "# key: value".
  while (true) {
    const auto pos = in.tellg();
    if (!std::getline(in, line)) break;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.rfind("#", 0) != 0) {
      in.seekg(pos);
      --line_no;
      break;
    }
    const std::string body(trim(std::string_view(line).substr(1)));
    if (line_no == 1) {
      const std::string want = std::string("format ") + kResultsFormat;
      if (body.find(want) == std::string::npos)
        throw InputError(f, "line 1", "\"" + line + "\"",
                         std::string("must name the results format (\"# footbench results, ") +
                             want + "\")");
      format_seen = true;
      continue;
    }
    const auto colon = body.find(':');
    if (colon == std::string::npos) continue;  // free comment
    t.meta_[std::string(trim(std::string_view(body).substr(0, colon)))] = trim(std::string_view(body).substr(colon + 1));
  }
  if (!format_seen)
    throw InputError(f, "line 1", "", std::string("missing format line (\"# footbench results, "
                                                  "format ") + kResultsFormat + "\")");

  // Header row.
  if (!std::getline(in, line)) throw InputError(f, "header", "", "missing header row");
  ++line_no;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  t.columns_ = split(line, ',');
  std::set<std::string> seen;
  for (const auto& c : t.columns_) {
    if (c.empty()) throw InputError(f, "header", "\"" + line + "\"", "empty column name");
    if (!seen.insert(c).second) throw InputError(f, "header", c, "duplicate column name");
  }
  if (!seen.count("converged"))
    throw InputError(f, "header", "\"" + line + "\"", "must have a 'converged' column");

  // Data rows.
  for (const auto& c : t.columns_)
    if (c != "status") t.values_[c];
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (trim(line).empty()) continue;
    const auto cells = split(line, ',');
    const std::string where = "line " + std::to_string(line_no);
    if (cells.size() != t.columns_.size())
      throw InputError(f, where, std::to_string(cells.size()) + " cells",
                       "row must have " + std::to_string(t.columns_.size()) +
                           " cells, one per header column");
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const std::string& name = t.columns_[i];
      if (name == "status") continue;
      double v = 0;
      if (!parse_number(cells[i], v))
        throw InputError(f, where + ", column " + name, "\"" + cells[i] + "\"",
                         "must be a number");
      if (name == "converged") {
        if (v != 0.0 && v != 1.0)
          throw InputError(f, where + ", column converged", cells[i], "must be 0 or 1");
        t.converged_.push_back(v == 1.0);
      }
      t.values_[name].push_back(v);
    }
  }

  // "# points: N, converged: C, failed: F" must agree with the rows.
  if (t.has_meta("points")) {
    const std::string text = "points: " + t.meta("points");
    std::size_t n = 0, c = 0, fl = 0;
    char tail = 0;
    if (std::sscanf(text.c_str(), "points: %zu, converged: %zu, failed: %zu%c", &n, &c, &fl,
                    &tail) != 3)
      throw InputError(f, "points", "\"" + t.meta("points") + "\"",
                       "must read 'N, converged: C, failed: F'");
    const std::size_t failed = t.failed_count();
    if (n != t.rows() || c != t.rows() - failed || fl != failed)
      throw InputError(f, "points", "\"" + t.meta("points") + "\"",
                       "disagrees with the rows (" + std::to_string(t.rows()) + " rows, " +
                           std::to_string(failed) + " with converged = 0)");
  }
  return t;
}

const std::string& ResultTable::meta(const std::string& key) const {
  const auto it = meta_.find(key);
  if (it == meta_.end())
    throw InputError(file_.string(), key, "", "missing metadata line '# " + key + ": ...'");
  return it->second;
}

std::string ResultTable::meta_or(const std::string& key, const std::string& fallback) const {
  const auto it = meta_.find(key);
  return it == meta_.end() ? fallback : it->second;
}

double ResultTable::meta_number(const std::string& key) const {
  double v = 0;
  const std::string& s = meta(key);
  if (!parse_number(s, v) || !std::isfinite(v))
    throw InputError(file_.string(), key, "\"" + s + "\"", "must be a finite number");
  return v;
}

std::vector<std::pair<std::string, std::string>> ResultTable::structures() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& item : split(meta("structures"), ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || trim(std::string_view(item).substr(0, eq)).empty())
      throw InputError(file_.string(), "structures", "\"" + item + "\"",
                       "each entry must read name=value");
    out.emplace_back(trim(std::string_view(item).substr(0, eq)), trim(std::string_view(item).substr(eq + 1)));
  }
  return out;
}

bool ResultTable::has_column(const std::string& name) const {
  return values_.count(name) != 0;
}

const std::vector<double>& ResultTable::column(const std::string& name,
                                               const std::string& option) const {
  const auto it = values_.find(name);
  if (it == values_.end()) {
    std::vector<std::string> numeric;
    for (const auto& c : columns_)
      if (c != "status") numeric.push_back(c);
    throw InputError(file_.string(), option, name,
                     "no such numeric column (columns: " + join(numeric) + ")");
  }
  return it->second;
}

std::size_t ResultTable::failed_count() const {
  std::size_t n = 0;
  for (bool c : converged_) n += c ? 0 : 1;
  return n;
}

XYPoints converged_points(const ResultTable& table, const std::string& x_column,
                          const std::string& y_column, const std::string& x_option,
                          const std::string& y_option) {
  const auto& xs = table.column(x_column, x_option);
  const auto& ys = table.column(y_column, y_option);
  XYPoints p;
  p.total = table.rows();
  for (std::size_t i = 0; i < table.rows(); ++i) {
    if (!table.converged(i)) {
      ++p.failed;
      continue;
    }
    for (const auto& [name, v] : {std::pair{x_column, xs[i]}, std::pair{y_column, ys[i]}})
      if (!std::isfinite(v))
        throw InputError(table.file().string(), "row " + std::to_string(i + 1) + ", " + name,
                         to_text(v), "a converged point must be finite");
    p.x.push_back(xs[i]);
    p.y.push_back(ys[i]);
  }
  return p;
}

std::string column_unit(const std::string& column) {
  static const std::set<std::string> kUnits = {"N",  "m",  "mm", "rad", "deg", "Nm",
                                               "ms", "bw", "kN", "1"};
  const auto us = column.rfind('_');
  if (us == std::string::npos) return "";
  const std::string u = column.substr(us + 1);
  return kUnits.count(u) ? u : "";
}

std::string column_axis_label(const std::string& column) {
  const std::string unit = column_unit(column);
  std::string name = unit.empty() ? column : column.substr(0, column.size() - unit.size() - 1);
  for (char& ch : name)
    if (ch == '_') ch = ' ';
  if (unit.empty()) return name;
  static const std::map<std::string, std::string> kShown = {
      {"1", "–"}, {"bw", "BW"}, {"Nm", "N·m"}, {"deg", "°"}};
  const auto it = kShown.find(unit);
  return name + " (" + (it == kShown.end() ? unit : it->second) + ")";
}

}  // namespace footbench::plot
