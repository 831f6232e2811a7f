#include "model/toml_overrides.hpp"

#include <cctype>
#include <optional>

#include "io/input_error.hpp"
#include "io/model_writer.hpp"
#include "model/law_defaults.hpp"
#include "util/trim.hpp"

namespace footbench {
namespace {

struct Segment {
  std::string name;                    // table key
  std::vector<std::string> selectors;  // [SEL] after it, in order
};

bool is_bare_word(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '+' && c != '-' && c != '.')
      return false;
  return true;
}

bool is_index(std::string_view s) {
  if (s.empty() || s.size() > 9) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

// "a.b[x][2].c" -> {a}, {b, [x, 2]}, {c}.
std::vector<Segment> parse_key(const std::string& key, const std::string& file,
                               const std::string& value) {
  auto bad = [&](const std::string& why) {
    return InputError(file, key.empty() ? "--set" : key, value, "--set: malformed key (" + why + ")");
  };
  std::vector<Segment> out;
  std::size_t i = 0;
  while (true) {
    Segment seg;
    while (i < key.size() && key[i] != '.' && key[i] != '[' && key[i] != ']') seg.name += key[i++];
    if (seg.name.empty()) throw bad("empty key name");
    while (i < key.size() && key[i] == '[') {
      const std::size_t close = key.find(']', i);
      if (close == std::string::npos) throw bad("missing ']'");
      std::string sel = key.substr(i + 1, close - i - 1);
      if (sel.empty()) throw bad("empty []");
      seg.selectors.push_back(sel);
      i = close + 1;
    }
    out.push_back(std::move(seg));
    if (i == key.size()) break;
    if (key[i] != '.') throw bad(std::string("unexpected '") + key[i] + "'");
    ++i;
  }
  return out;
}

// VALUE text -> a one-entry table {value = ...}.
toml::table parse_value(const std::string& text, const std::string& file, const std::string& key) {
  toml::table parsed = [&]() -> toml::table {
    try {
      return toml::parse("value = " + text);
    } catch (const toml::parse_error& e) {
      if (is_bare_word(text)) {
        toml::table t;
        t.insert("value", text);
        return t;
      }
      throw InputError(file, key, text,
                       "--set: not a TOML value (" + std::string(e.description()) + ")");
    }
  }();
  toml::table& t = parsed;
  if (t.size() != 1 || !t.contains("value"))
    throw InputError(file, key, text, "--set: not a single TOML value");
  return t;
}

// Copy `value` into table `t` under `name`, or into array `a` at `index`.
void assign(toml::table& t, const std::string& name, const toml::node& value) {
  value.visit([&](const auto& v) { t.insert_or_assign(name, v); });
}
void assign(toml::array& a, std::size_t index, const toml::node& value) {
  value.visit([&](const auto& v) {
    a.replace(a.cbegin() + static_cast<std::ptrdiff_t>(index), v);
  });
}

// `--set ELEMENT.law=NEW` in a model document: when NEW differs from the element's law, the old
// law's parameters mean nothing to it, so they are replaced by NEW's published ones, written out
// (later edits of ELEMENT.parameters.NAME then change them).
void switch_law(toml::table& element, const std::string& section, const toml::node& value) {
  const std::optional<std::string> old = element["law"].value<std::string>();
  const std::optional<std::string> law = value.value<std::string>();
  if (!old || !law || *old == *law) return;
  element.erase("parameters");
  const auto defaults = default_law_parameters(section, *law);
  if (defaults.empty()) return;
  toml::table parameters;
  for (const auto& [name, v] : defaults) parameters.insert(name, v);
  element.insert("parameters", std::move(parameters));
}

}  // namespace

void apply_override(toml::table& root, std::string_view assignment, const std::string& file) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string_view::npos)
    throw InputError(file, "--set", std::string(assignment), "must be KEY=VALUE");
  const std::string key(trim(assignment.substr(0, eq)));
  const std::string text(trim(assignment.substr(eq + 1)));
  const std::vector<Segment> segs = parse_key(key, file, text);
  const toml::table value_table = parse_value(text, file, key);
  const toml::node& value = *value_table.get("value");
  auto fail = [&](const std::string& rule) { return InputError(file, key, text, "--set: " + rule); };
  const bool model_document =
      root.get("format") && root["format"].value_or(std::string()) == "footbench-model-1";

  toml::node* cur = &root;
  std::string where;  // key path walked so far, for messages
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const Segment& seg = segs[i];
    const bool last = i + 1 == segs.size();
    toml::table* t = cur->as_table();
    if (!t) throw fail(where + " is not a table");
    toml::node* next = t->get(seg.name);
    if (!next) {
      // Law parameters may be added: KEY ends in "parameters.NAME".
      const bool under_parameters =
          last && seg.selectors.empty() && i > 0 && segs[i - 1].name == "parameters";
      const bool parameters_table = seg.name == "parameters" && seg.selectors.empty() &&
                                    i + 2 == segs.size() && segs[i + 1].selectors.empty();
      // An optional key of the format that the file leaves out (a muscle's activation_time, a
      // joint's orientation_in_parent, ...) may be added; validation then checks it.
      const ModelSectionSpec* section =
          i == 1 && model_document ? find_model_section(segs[0].name) : nullptr;
      const bool format_key =
          last && seg.selectors.empty() && section && find_model_key(*section, seg.name);
      if (under_parameters || format_key) {
        assign(*t, seg.name, value);
        return;
      }
      if (parameters_table) {
        t->insert("parameters", toml::table{});
        next = t->get("parameters");
      } else {
        throw fail((where.empty() ? std::string("the file") : where) + " has no key '" + seg.name +
                   "'");
      }
    }
    where += (where.empty() ? "" : ".") + seg.name;
    if (last && seg.selectors.empty()) {
      if (model_document && seg.name == "law" && i > 0) switch_law(*t, segs[0].name, value);
      assign(*t, seg.name, value);
      return;
    }
    cur = next;
    for (std::size_t s = 0; s < seg.selectors.size(); ++s) {
      const std::string& sel = seg.selectors[s];
      toml::array* a = cur->as_array();
      if (!a) throw fail(where + " is not an array");
      std::size_t index = a->size();
      for (std::size_t k = 0; k < a->size() && index == a->size(); ++k) {
        const toml::table* entry = (*a)[k].as_table();
        const toml::node* name = entry ? entry->get("name") : nullptr;
        if (name && name->is_string() && name->as_string()->get() == sel) index = k;
      }
      if (index == a->size() && is_index(sel) && std::stoul(sel) < a->size()) index = std::stoul(sel);
      if (index == a->size()) throw fail(where + " has no entry named or numbered '" + sel + "'");
      where += "[" + sel + "]";
      if (last && s + 1 == seg.selectors.size()) {
        assign(*a, index, value);
        return;
      }
      cur = &(*a)[index];
    }
  }
}

void apply_overrides(toml::table& root, const std::vector<std::string>& overrides,
                     const std::string& file) {
  for (const std::string& o : overrides) apply_override(root, o, file);
}

}  // namespace footbench
