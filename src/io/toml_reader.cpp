#include "io/toml_reader.hpp"

#include "io/input_file.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <tuple>

namespace footbench {

// Shortest round trip in %g style: 0.0008 (not 8e-04), 2.4e-05, 1e+07, 1558.
std::string number_text(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general);
  return std::string(buf, r.ptr);
}

std::string numbers_text(const double* v, std::size_t n) {
  std::string s = "[";
  for (std::size_t i = 0; i < n; ++i) s += (i ? ", " : "") + number_text(v[i]);
  return s + "]";
}

namespace {

std::string full_node_text(const toml::node& n) {
  if (const auto* v = n.as_integer()) return std::to_string(v->get());
  if (const auto* v = n.as_floating_point()) {
    // As TOML writes it: a float always shows that it is one (1.0, not 1).
    std::string t = number_text(v->get());
    if (t.find_first_of(".en") == std::string::npos) t += ".0";
    return t;
  }
  if (const auto* v = n.as_string()) return quote(v->get());
  if (const auto* v = n.as_boolean()) return v->get() ? "true" : "false";
  if (const auto* a = n.as_array()) {
    std::string s = "[";
    for (std::size_t i = 0; i < a->size(); ++i) s += (i ? ", " : "") + full_node_text((*a)[i]);
    return s + "]";
  }
  if (const auto* t = n.as_table()) {
    std::string s = "{";
    bool first = true;
    for (const auto& [k, v] : *t) {
      s += (first ? "" : ", ") + std::string(k.str()) + " = " + full_node_text(v);
      first = false;
    }
    return s + "}";
  }
  // Dates and times: toml++ prints them in TOML syntax.
  std::ostringstream s;
  if (const auto* d = n.as_date()) s << *d;
  if (const auto* t = n.as_time()) s << *t;
  if (const auto* dt = n.as_date_time()) s << *dt;
  return s.str();
}

// Position of a node in its file, for ordering messages (nodes set by --set have none).
std::tuple<toml::source_index, toml::source_index> position(const toml::key& k) {
  const auto& b = k.source().begin;
  if (!b) return {std::numeric_limits<toml::source_index>::max(), 0};
  return {b.line, b.column};
}

std::string type_rule_for_count(std::size_t n, const char* what) {
  if (n == 0) return std::string("must be an array of ") + what + "s";
  return "must be an array of " + std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

}  // namespace

std::string node_text(const toml::node& n) {
  std::string s = full_node_text(n);
  constexpr std::size_t kMax = 80;
  if (s.size() > kMax) s = s.substr(0, kMax - 3) + "...";
  return s;
}

toml::table parse_toml(std::string_view text, const std::string& file) {
  try {
    return toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw InputError(file, "line " + std::to_string(b.line) + ", column " + std::to_string(b.column),
                     "", "invalid TOML: " + std::string(e.description()));
  }
}

toml::table parse_toml_file(const std::filesystem::path& path, const std::string& file) {
  return parse_toml(read_input_file(path, file), file);
}

std::string join_key(std::string_view prefix, std::string_view key) {
  if (prefix.empty()) return std::string(key);
  return std::string(prefix) + "." + std::string(key);
}

std::string index_key(std::string_view key, std::size_t index) {
  return std::string(key) + "[" + std::to_string(index) + "]";
}

bool is_label_name(std::string_view name) {
  if (name.empty()) return false;
  for (char c : name) {
    if (std::isspace(static_cast<unsigned char>(c)) || c == '.' || c == '[' || c == ']' ||
        c == '=' || c == '"')
      return false;
  }
  return true;
}

bool is_identifier(std::string_view name) {
  if (name.empty() || name.size() > 64 || name.find("..") != std::string_view::npos) return false;
  const auto alnum = [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9');
  };
  if (!alnum(name.front())) return false;
  for (char c : name)
    if (!alnum(c) && c != '_' && c != '.' && c != '-') return false;
  return true;
}

double node_float(const toml::node& n, const std::string& file, const std::string& key) {
  if (!n.is_number()) throw InputError(file, key, node_text(n), "must be a number");
  const double v = n.is_integer() ? static_cast<double>(n.as_integer()->get())
                                  : n.as_floating_point()->get();
  if (!std::isfinite(v)) throw InputError(file, key, node_text(n), "must be a finite number");
  return v;
}

std::int64_t node_int(const toml::node& n, const std::string& file, const std::string& key) {
  if (!n.is_integer()) throw InputError(file, key, node_text(n), "must be an integer");
  return n.as_integer()->get();
}

std::string node_string(const toml::node& n, const std::string& file, const std::string& key) {
  if (!n.is_string()) throw InputError(file, key, node_text(n), "must be a string");
  return n.as_string()->get();
}

std::vector<double> node_floats(const toml::node& n, std::size_t count, const std::string& file,
                                const std::string& key) {
  const toml::array* a = n.as_array();
  const std::string rule = type_rule_for_count(count, "number");
  if (!a || (count != 0 && a->size() != count))
    throw InputError(file, key, node_text(n), rule);
  std::vector<double> out;
  out.reserve(a->size());
  for (std::size_t i = 0; i < a->size(); ++i) {
    if (!(*a)[i].is_number()) throw InputError(file, key, node_text(n), rule);
    out.push_back(node_float((*a)[i], file, index_key(key, i)));
  }
  return out;
}

TableReader::TableReader(const toml::table& table, std::string file, std::string path,
                         std::vector<std::string> allowed)
    : table_(&table), file_(std::move(file)), path_(std::move(path)), allowed_(std::move(allowed)) {
  // Report the unknown key that comes first in the file.
  const toml::key* unknown = nullptr;
  for (const auto& [k, v] : table) {
    if (std::find(allowed_.begin(), allowed_.end(), k.str()) != allowed_.end()) continue;
    if (!unknown || position(k) < position(*unknown)) unknown = &k;
  }
  if (unknown) {
    std::string list;
    for (const auto& a : allowed_) list += (list.empty() ? "" : ", ") + a;
    throw InputError(file_, key(unknown->str()), "",
                     "unknown key (allowed: " + (list.empty() ? std::string("none") : list) + ")");
  }
}

void TableReader::fail(std::string_view k, const std::string& rule) const {
  const toml::node* n = table_->get(k);
  throw InputError(file_, key(k), n ? node_text(*n) : "", rule);
}

const toml::node& TableReader::node(std::string_view k) const {
  const toml::node* n = table_->get(k);
  if (!n) throw InputError(file_, key(k), "", "missing key");
  return *n;
}

double TableReader::get_float(std::string_view k) const { return node_float(node(k), file_, key(k)); }

std::int64_t TableReader::get_int(std::string_view k) const {
  return node_int(node(k), file_, key(k));
}

bool TableReader::get_bool(std::string_view k) const {
  const toml::node& n = node(k);
  if (!n.is_boolean()) fail(k, "must be true or false");
  return n.as_boolean()->get();
}

std::string TableReader::get_string(std::string_view k) const {
  return node_string(node(k), file_, key(k));
}

Eigen::Vector3d TableReader::get_vec3(std::string_view k) const {
  const std::vector<double> v = get_floats(k, 3);
  return {v[0], v[1], v[2]};
}

std::vector<double> TableReader::get_floats(std::string_view k, std::size_t n) const {
  return node_floats(node(k), n, file_, key(k));
}

std::vector<std::int64_t> TableReader::get_ints(std::string_view k, std::size_t n) const {
  const toml::array* a = node(k).as_array();
  const std::string rule = type_rule_for_count(n, "integer");
  if (!a || (n != 0 && a->size() != n)) fail(k, rule);
  std::vector<std::int64_t> out;
  for (const toml::node& e : *a) {
    if (!e.is_integer()) fail(k, rule);
    out.push_back(e.as_integer()->get());
  }
  return out;
}

std::vector<std::string> TableReader::get_strings(std::string_view k) const {
  const toml::array* a = node(k).as_array();
  if (!a) fail(k, "must be an array of strings");
  std::vector<std::string> out;
  for (const toml::node& e : *a) {
    if (!e.is_string()) fail(k, "must be an array of strings");
    out.push_back(e.as_string()->get());
  }
  return out;
}

const toml::table& TableReader::get_table(std::string_view k) const {
  const toml::table* t = node(k).as_table();
  if (!t) fail(k, "must be a table");
  return *t;
}

TableReader TableReader::get_table(std::string_view k, std::vector<std::string> allowed) const {
  return TableReader(get_table(k), file_, key(k), std::move(allowed));
}

std::vector<std::pair<std::string, double>> TableReader::get_float_table(std::string_view k) const {
  const toml::table& t = get_table(k);
  std::vector<std::pair<std::string, double>> out;
  for (const auto& [name, v] : t) {
    const std::string entry_key = join_key(key(k), name.str());
    out.emplace_back(std::string(name.str()), node_float(v, file_, entry_key));
  }
  return out;
}

std::vector<TableEntry> TableReader::get_table_array(std::string_view k, bool optional) const {
  std::vector<TableEntry> out;
  if (optional && !has(k)) return out;
  const toml::array* a = node(k).as_array();
  if (!a) fail(k, "must be an array of tables");
  std::set<std::string> used;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::table* t = (*a)[i].as_table();
    if (!t) throw InputError(file_, index_key(key(k), i), node_text((*a)[i]), "must be a table");
    std::string label = index_key(key(k), i);
    if (const toml::node* name = t->get("name"); name && name->is_string()) {
      const std::string& s = name->as_string()->get();
      if (is_label_name(s) && used.insert(s).second) label = key(k) + "[" + s + "]";
    }
    out.push_back({t, label, i});
  }
  return out;
}

}  // namespace footbench
