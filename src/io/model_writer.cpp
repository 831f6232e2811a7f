// Writer of the footbench model format; see model_writer.hpp and docs/model-format.md.
#include "io/model_writer.hpp"
#include "util/toml_string.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace footbench {

namespace {

// Units of law parameters, in the order the laws declare them (laws/*.hpp). Hard-coded here so
// that the written file does not change when a law's documentation string changes.
struct ParamUnit {
  const char* name;
  const char* unit;
};
const std::map<std::string, std::vector<ParamUnit>, std::less<>>& law_parameter_units() {
  static const std::map<std::string, std::vector<ParamUnit>, std::less<>> table = {
      {"SmoothHuntCrossleyContact",
       {{"stiffness", "N/m^2"},
        {"dissipation", "s/m"},
        {"static_friction", "1"},
        {"dynamic_friction", "1"},
        {"viscous_friction", "s/m"},
        {"transition_velocity", "m/s"},
        {"constant_contact_force", "m^2 (and m^2/s^2 in the slip velocity)"},
        {"hertz_smoothing", "1/m"},
        {"hunt_crossley_smoothing", "s/m"}}},
      {"CoordinateLimitTorque",
       {{"K1", "N m"},
        {"K2", "1/rad"},
        {"K3", "N m"},
        {"K4", "1/rad"},
        {"theta1", "rad"},
        {"theta2", "rad"}}},
      {"LinearRotationalSpring", {{"stiffness", "N m/rad"}, {"rest_angle", "rad"}}},
      {"LinearRotationalDamper", {{"damping", "N m s/rad"}}},
  };
  return table;
}

constexpr std::size_t kWrapColumn = 100;  // strings longer than this are wrapped

// Context of one document: which coordinates are translations (for the "rad or m" units): the
// last three of a rig6 joint, the last two of a planar joint, and those of a custom joint that
// drive no rotation.
struct WriteContext {
  std::set<std::string> translational;
  std::vector<std::string> coordinate_order;
};

std::string entry_label(const ModelSectionSpec& s, const toml::table& t, std::size_t index,
                        bool as_array) {
  std::string label = s.name;
  if (!as_array) return label;
  if (auto n = t["name"].value<std::string>()) return label + "[" + *n + "]";
  return label + "[" + std::to_string(index) + "]";
}

std::string scalar_text(const toml::node& v, const std::string& where) {
  if (auto s = v.as_string()) return quote(s->get());
  if (auto f = v.as_floating_point()) return format_float(f->get());
  if (auto i = v.as_integer()) return std::to_string(i->get());
  if (auto b = v.as_boolean()) return b->get() ? "true" : "false";
  if (auto a = v.as_array()) {
    std::string out = "[";
    for (std::size_t k = 0; k < a->size(); ++k) {
      if (k) out += ", ";
      out += scalar_text(*a->get(k), where + "[" + std::to_string(k) + "]");
    }
    return out + "]";
  }
  if (auto t = v.as_table()) {
    // Inline table (path conditions): keys in the order they were inserted is not kept by
    // toml++, so callers that care use explicit orders; this is the generic fallback.
    std::string out = "{ ";
    bool first = true;
    for (auto&& [k, x] : *t) {
      if (!first) out += ", ";
      first = false;
      out += std::string(k.str()) + " = " + scalar_text(x, where + "." + std::string(k.str()));
    }
    return out + " }";
  }
  throw std::logic_error("model writer: " + where + ": value of unsupported type");
}

// key = "long string" wrapped as a multi-line basic string with line-ending backslashes, which
// TOML reads back as the same one-line string.
std::string string_assignment(const std::string& key, const std::string& s) {
  const std::string one_line = key + " = " + quote(s);
  if (one_line.size() <= kWrapColumn) return one_line;
  // Escape as in a basic string (quotes included, so no """ can occur inside).
  std::string esc = quote(s);
  esc = esc.substr(1, esc.size() - 2);
  std::string out = key + " = \"\"\"\\\n";
  std::string line = "  ";
  std::size_t pos = 0;
  while (pos < esc.size()) {
    std::size_t next = esc.find(' ', pos);
    std::string word = next == std::string::npos ? esc.substr(pos) : esc.substr(pos, next - pos + 1);
    pos = next == std::string::npos ? esc.size() : next + 1;
    if (line.size() + word.size() > kWrapColumn && line.size() > 2 && line.back() == ' ') {
      out += line + "\\\n";
      line = "  ";
    }
    line += word;
  }
  return out + line + "\"\"\"";
}

// "# text" wrapped at spaces to kWrapColumn; continuation lines are indented under the text.
std::string comment_lines(const std::string& text) {
  if (text.empty()) return "#\n";
  const std::size_t indent = text.find_first_not_of(' ');
  const std::string cont = "# " + std::string(indent == std::string::npos ? 0 : indent, ' ') + "    ";
  std::string out, line = "# ";
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t next = text.find(' ', pos);
    std::string word = next == std::string::npos ? text.substr(pos) : text.substr(pos, next - pos + 1);
    pos = next == std::string::npos ? text.size() : next + 1;
    if (line.size() + word.size() > kWrapColumn && line.find_first_not_of(' ', 2) != std::string::npos) {
      while (!line.empty() && line.back() == ' ') line.pop_back();
      out += line + "\n";
      line = cont;
    }
    line += word;
  }
  while (!line.empty() && line.back() == ' ') line.pop_back();
  return out + line + "\n";
}

std::string comment(const std::string& unit) { return unit.empty() ? "" : "  # " + unit; }

std::string key_unit(const ModelSectionSpec& s, const ModelKeySpec& k, const toml::table& t,
                     const WriteContext& ctx) {
  const std::string section = s.name, key = k.key;
  if (section == "coordinates" && (key == "default" || key == "range")) {
    auto n = t["name"].value<std::string>();
    return n && ctx.translational.count(*n) ? "m" : "rad";
  }
  return k.unit;
}

// Inline text of a function table with its keys in a fixed order (a generic fallback orders
// alphabetically).
std::string function_text(const toml::node& v, const std::string& where) {
  const toml::table* f = v.as_table();
  if (!f) throw std::logic_error("model writer: " + where + ": a function must be a table");
  static const char* const kOrder[] = {"type", "value", "slope", "intercept", "x", "y", "scale"};
  std::string out = "{ ";
  bool first = true;
  for (const char* k : kOrder) {
    if (const toml::node* x = f->get(k)) {
      out += std::string(first ? "" : ", ") + k + " = " + scalar_text(*x, where + "." + k);
      first = false;
    }
  }
  for (auto&& [k, x] : *f) {
    (void)x;
    if (std::find(std::begin(kOrder), std::end(kOrder), k.str()) == std::end(kOrder))
      throw std::logic_error("model writer: " + where + "." + std::string(k.str()) + ": unknown key");
  }
  return out + " }";
}

bool path_has_moving_point(const toml::array& path) {
  for (const toml::node& p : path)
    if (const toml::table* t = p.as_table(); t && t->get("moving")) return true;
  return false;
}

// `key = [a, b, ...]` of numbers, wrapped at kWrapColumn, continuation lines aligned after '['.
std::string wrapped_array(const std::string& key, const toml::array& a, const std::string& where) {
  const std::string indent(key.size() + 4, ' ');
  std::string out, line = key + " = [";
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string item = scalar_text(*a.get(i), where) + (i + 1 < a.size() ? "," : "]");
    const std::string sep = line.back() == '[' ? "" : " ";
    if (line.size() + sep.size() + item.size() > kWrapColumn && line.size() > indent.size()) {
      out += line + "\n";
      line = indent + item;
    } else {
      line += sep + item;
    }
  }
  if (a.empty()) line += "]";
  return out + line;
}

// A path with a moving point: [[SECTION.path]] tables, each point's keys on their own lines and
// a moving point's functions as [SECTION.path.moving.x] tables.
void write_path_tables(std::ostringstream& o, const std::string& section, const toml::array& path,
                       const std::string& where) {
  for (std::size_t i = 0; i < path.size(); ++i) {
    const toml::table* p = path.get(i)->as_table();
    const std::string w = where + ".path[" + std::to_string(i) + "]";
    if (!p) throw std::logic_error("model writer: " + w + ": not a table");
    o << "\n[[" << section << ".path]]\n";
    o << "body = " << scalar_text(*p->get("body"), w + ".body") << "\n";
    if (const toml::node* l = p->get("location"))
      o << "location = " << scalar_text(*l, w + ".location") << "  # m, body frame\n";
    if (const toml::table* c = (*p)["condition"].as_table())
      o << "condition = { coordinate = " << scalar_text(*c->get("coordinate"), w)
        << ", range = " << scalar_text(*c->get("range"), w) << " }  # rad or m\n";
    if (const toml::table* m = (*p)["moving"].as_table()) {
      o << "\n[" << section << ".path.moving]\n";
      o << "coordinate = " << scalar_text(*m->get("coordinate"), w + ".moving.coordinate") << "\n";
      for (const char* axis : {"x", "y", "z"}) {
        const toml::table* f = (*m)[axis].as_table();
        const std::string fw = w + ".moving." + axis;
        if (!f) throw std::logic_error("model writer: " + fw + ": missing function");
        o << "\n[" << section << ".path.moving." << axis << "]  # m, body frame, as a function of "
          << "the coordinate\n";
        for (const char* k : {"type", "value", "slope", "intercept", "x", "y", "scale"}) {
          const toml::node* v = f->get(k);
          if (!v) continue;
          if (const toml::array* a = v->as_array())
            o << wrapped_array(k, *a, fw + "." + k) << "\n";
          else
            o << k << " = " << scalar_text(*v, fw + "." + k) << "\n";
        }
      }
    }
    for (auto&& [k, x] : *p) {
      (void)x;
      if (k != "body" && k != "location" && k != "condition" && k != "moving")
        throw std::logic_error("model writer: " + w + "." + std::string(k.str()) + ": unknown key");
    }
  }
}

// A custom joint's transform: one inline axis per line, keys in a fixed order.
void write_transform(std::ostringstream& o, const toml::array& transform, const std::string& where) {
  o << "transform = [  # axis: unit on load; rotations in sequence (body-fixed), translations "
       "along the parent frame; rad or m\n";
  for (std::size_t i = 0; i < transform.size(); ++i) {
    const toml::table* a = transform.get(i)->as_table();
    const std::string w = where + ".transform[" + std::to_string(i) + "]";
    if (!a || !a->get("type") || !a->get("axis") || !a->get("function"))
      throw std::logic_error("model writer: " + w + ": needs type, axis and function");
    for (auto&& [k, x] : *a) {
      (void)x;
      if (k != "type" && k != "axis" && k != "coordinate" && k != "function")
        throw std::logic_error("model writer: " + w + "." + std::string(k.str()) + ": unknown key");
    }
    o << "  { type = " << scalar_text(*a->get("type"), w);
    if (const toml::node* c = a->get("coordinate")) o << ", coordinate = " << scalar_text(*c, w);
    o << ", axis = " << scalar_text(*a->get("axis"), w)
      << ", function = " << function_text(*a->get("function"), w + ".function") << " },\n";
  }
  o << "]\n";
}

void write_path(std::ostringstream& o, const toml::array& path, const std::string& where) {
  o << "path = [  # location: m, in the body frame; condition range: rad\n";
  for (std::size_t i = 0; i < path.size(); ++i) {
    const toml::table* p = path.get(i)->as_table();
    const std::string w = where + ".path[" + std::to_string(i) + "]";
    if (!p) throw std::logic_error("model writer: " + w + ": not a table");
    for (auto&& [k, x] : *p) {
      (void)x;
      if (k != "body" && k != "location" && k != "condition")
        throw std::logic_error("model writer: " + w + "." + std::string(k.str()) + ": unknown key");
    }
    o << "  { body = " << scalar_text(*p->get("body"), w + ".body")
      << ", location = " << scalar_text(*p->get("location"), w + ".location");
    if (const toml::table* c = (*p)["condition"].as_table()) {
      o << ", condition = { coordinate = " << scalar_text(*c->get("coordinate"), w)
        << ", range = " << scalar_text(*c->get("range"), w) << " }";
    }
    o << " },\n";
  }
  o << "]\n";
}

void write_wraps(std::ostringstream& o, const toml::array& wraps, const std::string& where) {
  o << "wraps = [";
  for (std::size_t i = 0; i < wraps.size(); ++i) {
    const toml::table* w = wraps.get(i)->as_table();
    const std::string lbl = where + ".wraps[" + std::to_string(i) + "]";
    if (!w || !w->get("cylinder") || !w->get("range"))
      throw std::logic_error("model writer: " + lbl + ": needs cylinder and range");
    if (i) o << ", ";
    o << "{ cylinder = " << scalar_text(*w->get("cylinder"), lbl)
      << ", range = " << scalar_text(*w->get("range"), lbl) << " }";
  }
  o << "]  # range: 0-based path point indices\n";
}

// A sub-table ([x.parameters], [static_test.bounds]) with its keys in a meaningful order.
void write_subtable(std::ostringstream& o, const std::string& header, const toml::table& sub,
                    const std::vector<std::pair<std::string, std::string>>& order,
                    const std::string& where) {
  o << "[" << header << "]\n";
  std::set<std::string> done;
  for (const auto& [key, unit] : order) {
    if (const toml::node* v = sub.get(key)) {
      o << key << " = " << scalar_text(*v, where + "." + key) << comment(unit) << "\n";
      done.insert(key);
    }
  }
  for (auto&& [k, v] : sub) {  // keys without a declared order: alphabetical (toml++ order)
    const std::string key(k.str());
    if (!done.count(key)) o << key << " = " << scalar_text(v, where + "." + key) << "\n";
  }
}

void write_entry(std::ostringstream& o, const ModelSectionSpec& s, const toml::table& t,
                 std::size_t index, const WriteContext& ctx, bool as_array) {
  const std::string where = entry_label(s, t, index, as_array);
  for (auto&& [k, v] : t) {
    (void)v;
    if (!find_model_key(s, k.str()))
      throw std::logic_error("model writer: " + where + "." + std::string(k.str()) +
                             ": unknown key (allowed: " + allowed_keys_text(s) + ")");
  }
  o << "\n" << (as_array ? "[[" : "[") << s.name << (as_array ? "]]" : "]") << "\n";
  std::vector<std::string> subtables;
  const toml::array* path_tables = nullptr;  // a path with a moving point, written last
  for (const ModelKeySpec& k : s.keys) {
    const toml::node* v = t.get(k.key);
    if (!v) {
      if (k.required)
        throw std::logic_error("model writer: " + where + ": missing required key " + k.key);
      continue;
    }
    const std::string key = k.key;
    if (v->is_table()) {
      subtables.push_back(key);
    } else if (key == "path") {
      if (path_has_moving_point(*v->as_array()))
        path_tables = v->as_array();
      else
        write_path(o, *v->as_array(), where);
    } else if (key == "transform") {
      write_transform(o, *v->as_array(), where);
    } else if (key == "wraps") {
      write_wraps(o, *v->as_array(), where);
    } else if (auto str = v->as_string()) {
      o << string_assignment(key, str->get()) << comment(key_unit(s, k, t, ctx)) << "\n";
    } else {
      o << key << " = " << scalar_text(*v, where + "." + key) << comment(key_unit(s, k, t, ctx))
        << "\n";
    }
  }
  for (const std::string& key : subtables) {
    const toml::table& sub = *t.get(key)->as_table();
    std::vector<std::pair<std::string, std::string>> order;
    if (key == "parameters") {
      const auto law = t["law"].value<std::string>().value_or("");
      auto it = law_parameter_units().find(law);
      if (it != law_parameter_units().end())
        for (const ParamUnit& p : it->second) order.emplace_back(p.name, p.unit);
    } else if (key == "bounds") {
      for (const std::string& c : ctx.coordinate_order)
        order.emplace_back(c, ctx.translational.count(c) ? "m" : "rad");
    }
    write_subtable(o, std::string(s.name) + "." + key, sub, order, where + "." + key);
  }
  if (path_tables) write_path_tables(o, s.name, *path_tables, where);
}

}  // namespace

const std::vector<ModelKeySpec>& model_top_level_keys() {
  static const std::vector<ModelKeySpec> keys = {
      {"format", "", true}, {"name", "", true}, {"source", "", false}, {"gravity", "m/s^2", true}};
  return keys;
}

namespace {

// Bodies, joints, coordinates and what is fixed to the bodies.
std::vector<ModelSectionSpec> skeleton_sections() {
  return {
    {"bodies",
     true,
     {{"name", "", true},
      {"mass", "kg", true},
      {"com", "m, body frame", true},
      {"inertia", "kg m^2 about the CoM: Ixx, Iyy, Izz, Ixy, Ixz, Iyz", true},
      {"source", "", false}}},
    {"frames", true, {{"name", "", true}, {"source", "", false}}},
    {"joints",
     true,
     {{"name", "", true},
      {"type", "", true},
      {"parent", "", true},
      {"child", "", true},
      {"location_in_parent", "m, parent frame", true},
      {"orientation_in_parent", "rad, X-Y-Z body-fixed, of the joint frame in the parent", false},
      {"location_in_child", "m, child frame", true},
      {"orientation_in_child", "rad, X-Y-Z body-fixed, of the joint frame in the child", false},
      {"axis", "parent frame, normalised on load", false},
      {"coordinates", "", false},
      {"transform", "", false},
      {"source", "", false}}},
    {"coordinates",
     true,
     {{"name", "", true},
      {"default", "rad or m", true},
      {"range", "rad or m", true},
      {"clamped", "", true},
      {"locked", "", true},
      {"source", "", false}}},
    {"stations",
     true,
     {{"name", "", true},
      {"body", "", true},
      {"location", "m, body frame", true},
      {"description", "", true},
      {"source", "", false}}},
    {"wrap_cylinders",
     true,
     {{"name", "", true},
      {"body", "", true},
      {"translation", "m, body frame", true},
      {"rotation", "rad, xyz body-fixed", true},
      {"radius", "m", true},
      {"length", "m", true},
      {"quadrant", "", true},
      {"source", "", false}}},
    {"floor", false, {{"height", "m", true}, {"source", "", false}}},
  };
}

// The keys of a ligament bundle, the same for a plantar fascia.
std::vector<ModelKeySpec> ligament_keys() {
  return {{"name", "", true},
          {"group", "", true},
          {"slack_length", "m", true},
          {"area", "m^2", true},
          {"law", "", true},
          {"parameters", "", false},
          {"path", "", true},
          {"wraps", "", false},
          {"source", "", false}};
}

// The force elements: contact, fascia, ligaments, muscles, coordinate moments, actuators.
std::vector<ModelSectionSpec> force_element_sections() {
  return {
    {"contact_spheres",
     true,
     {{"name", "", true},
      {"body", "", true},
      {"center", "m, body frame", true},
      {"radius", "m", true},
      {"in_static_tests", "", true},
      {"law", "", true},
      {"parameters", "", false},
      {"source", "", false}}},
    {"plantar_fascia", false, ligament_keys(), /*table_or_array=*/true},
    {"ligaments", true, ligament_keys()},
    {"muscles",
     true,
     {{"name", "", true},
      {"max_isometric_force", "N", true},
      {"optimal_fiber_length", "m", true},
      {"tendon_slack_length", "m", true},
      {"pennation_at_optimal", "rad", true},
      {"max_contraction_velocity", "m/s", true},
      {"tendon_stiffness", "normalised kT", true},
      {"passive_shift", "normalised fibre length", true},
      {"passive_scale", "1", true},
      {"strength", "1", true},
      {"activation_time", "s", false},
      {"deactivation_time", "s", false},
      {"specific_tension", "Pa", false},
      {"slow_twitch_ratio", "1", false},
      {"path", "", true},
      {"wraps", "", false},
      {"source", "", false}}},
    {"coordinate_moments",
     true,
     {{"name", "", true},
      {"coordinate", "", true},
      {"law", "", true},
      {"parameters", "", false},
      {"in_static_tests", "", true},
      {"in_gait", "", true},
      {"source", "", false}}},
    {"actuators",
     true,
     {{"name", "", true},
      {"coordinate", "", true},
      {"optimal_force", "N m (N for a translation) per unit activation", true},
      {"activation_time", "s", true},
      {"min_control", "1", true},
      {"max_control", "1", true},
      {"source", "", false}}},
  };
}

// How the static tests and the gait use the model.
std::vector<ModelSectionSpec> use_sections() {
  return {
    {"static_test",
     false,
     {{"knee_angle", "rad", true},
      {"mtp_coupling", "1", true},
      {"body_mass", "kg", true},
      {"body_weight_gravity", "m/s^2", true},
      {"midtarsal_ligaments", "", true},
      {"bounds", "", true},
      {"source", "", false}}},
    {"gait",
     false,
     {{"no_muscle_moment_coordinates", "", true},
      {"midtarsal_ligaments", "", true},
      {"conditional_point_blend_width", "rad or m", true},
      {"source", "", false}}},
  };
}

}  // namespace

const std::vector<ModelSectionSpec>& model_sections() {
  static const std::vector<ModelSectionSpec> sections = [] {
    std::vector<ModelSectionSpec> all = skeleton_sections();
    for (auto part : {force_element_sections(), use_sections()}) all.insert(all.end(), part.begin(), part.end());
    return all;
  }();
  return sections;
}

const ModelSectionSpec* find_model_section(std::string_view name) {
  for (const ModelSectionSpec& s : model_sections())
    if (name == s.name) return &s;
  return nullptr;
}

const ModelKeySpec* find_model_key(const ModelSectionSpec& section, std::string_view key) {
  for (const ModelKeySpec& k : section.keys)
    if (key == k.key) return &k;
  return nullptr;
}

std::string allowed_keys_text(const ModelSectionSpec& section) {
  std::string out;
  for (const ModelKeySpec& k : section.keys) out += (out.empty() ? "" : ", ") + std::string(k.key);
  return out;
}

std::string format_float(double v) {
  if (!std::isfinite(v)) throw std::logic_error("model writer: non-finite number");
  if (v == 0.0) return "0.0";
  // Shortest round-trip digits in scientific form: "-d.ddde+XX".
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
  std::string sci(buf, res.ptr);
  const bool negative = sci[0] == '-';
  if (negative) sci.erase(0, 1);
  const std::size_t epos = sci.find('e');
  std::string digits = sci.substr(0, epos);
  digits.erase(std::remove(digits.begin(), digits.end(), '.'), digits.end());
  const int e = std::atoi(sci.c_str() + epos + 1);
  std::string out;
  if (e >= -4 && e < 7) {  // fixed notation
    if (e >= 0) {
      std::string ip = digits.substr(0, std::min<std::size_t>(digits.size(), e + 1));
      while (ip.size() < static_cast<std::size_t>(e + 1)) ip += '0';
      std::string fp = digits.size() > static_cast<std::size_t>(e + 1) ? digits.substr(e + 1) : "0";
      out = ip + "." + fp;
    } else {
      out = "0." + std::string(static_cast<std::size_t>(-e - 1), '0') + digits;
    }
  } else {  // scientific: d.ddd e X
    out = digits.substr(0, 1) + "." + (digits.size() > 1 ? digits.substr(1) : "0") + "e" +
          std::to_string(e);
  }
  return negative ? "-" + out : out;
}

std::string write_model_toml(const toml::table& doc, const std::vector<std::string>& header_lines) {
  // Context: translational coordinates (see WriteContext).
  WriteContext ctx;
  if (const toml::array* joints = doc["joints"].as_array()) {
    for (const toml::node& j : *joints) {
      const toml::table* t = j.as_table();
      if (!t) continue;
      const std::string type = (*t)["type"].value_or(std::string());
      const std::size_t first = type == "rig6" ? 3 : type == "planar" ? 1 : 0;
      if (first > 0)
        if (const toml::array* c = (*t)["coordinates"].as_array())
          for (std::size_t i = first; i < c->size(); ++i)
            if (auto n = c->get(i)->value<std::string>()) ctx.translational.insert(*n);
      if (type == "custom" && (*t)["transform"].is_array()) {
        std::set<std::string> rotational, translational;
        for (const toml::node& a : *(*t)["transform"].as_array()) {
          const toml::table* at = a.as_table();
          if (!at) continue;
          if (auto n = (*at)["coordinate"].value<std::string>())
            ((*at)["type"].value_or(std::string()) == "rotation" ? rotational : translational)
                .insert(*n);
        }
        for (const std::string& n : translational)
          if (!rotational.count(n)) ctx.translational.insert(n);
      }
    }
  }
  if (const toml::array* coords = doc["coordinates"].as_array())
    for (const toml::node& c : *coords)
      if (auto n = (*c.as_table())["name"].value<std::string>()) ctx.coordinate_order.push_back(*n);

  for (auto&& [k, v] : doc) {
    (void)v;
    bool known = find_model_section(k.str()) != nullptr;
    for (const ModelKeySpec& t : model_top_level_keys()) known = known || k == t.key;
    if (!known) throw std::logic_error("model writer: unknown top-level key " + std::string(k.str()));
  }

  std::ostringstream o;
  for (const std::string& h : header_lines) o << comment_lines(h);
  if (!header_lines.empty()) o << "\n";
  for (const ModelKeySpec& k : model_top_level_keys()) {
    const toml::node* v = doc.get(k.key);
    if (!v) {
      if (k.required) throw std::logic_error(std::string("model writer: missing ") + k.key);
      continue;
    }
    if (auto s = v->as_string())
      o << string_assignment(k.key, s->get()) << comment(k.unit) << "\n";
    else
      o << k.key << " = " << scalar_text(*v, k.key) << comment(k.unit) << "\n";
  }
  for (const ModelSectionSpec& s : model_sections()) {
    const toml::node* v = doc.get(s.name);
    if (!v) continue;
    if (s.is_array || (s.table_or_array && v->is_array())) {
      const toml::array* a = v->as_array();
      if (!a) throw std::logic_error(std::string("model writer: ") + s.name + " is not an array");
      for (std::size_t i = 0; i < a->size(); ++i) {
        const toml::table* t = a->get(i)->as_table();
        if (!t) throw std::logic_error(std::string("model writer: ") + s.name + " entry not a table");
        write_entry(o, s, *t, i, ctx, /*as_array=*/true);
      }
    } else {
      const toml::table* t = v->as_table();
      if (!t) throw std::logic_error(std::string("model writer: ") + s.name + " is not a table");
      write_entry(o, s, *t, 0, ctx, /*as_array=*/false);
    }
  }
  return o.str();
}

}  // namespace footbench
