// Strict reading of a model document (docs/model-format.md) into a ModelDocument; the value rules
// are checked afterwards, in one place (validate_model.cpp).
#include "model/load_model.hpp"

#include "io/input_file.hpp"
#include "io/sha256.hpp"
#include "io/toml_reader.hpp"
#include "model/toml_overrides.hpp"
#include "model/validate_model.hpp"

namespace footbench {
namespace {

constexpr const char* kFormat = "footbench-model-1";

// Every table may carry a `source` string (provenance); it is allowed everywhere.
std::vector<std::string> keys(std::initializer_list<const char*> names) {
  std::vector<std::string> out(names.begin(), names.end());
  out.emplace_back("source");
  return out;
}

std::string read_source(const TableReader& r) {
  return r.has("source") ? r.get_string("source") : std::string();
}

DocLaw read_law(const TableReader& r) {
  DocLaw law;
  law.name = r.get_string("law");
  if (!r.has("parameters")) return law;
  const std::string key = r.key("parameters");
  for (const auto& [name, node] : r.get_table("parameters")) {
    const std::string entry_key = join_key(key, name.str());
    if (node.is_string()) {
      law.text_parameters[std::string(name.str())] = node.as_string()->get();
    } else if (node.is_number()) {
      law.parameters[std::string(name.str())] = node_float(node, r.file(), entry_key);
    } else {
      throw InputError(r.file(), entry_key, node_text(node),
                       "must be a number (or a string, for a text parameter of a table law)");
    }
  }
  return law;
}

// A function table: {type = "constant", value = c}, {type = "linear", slope = a, intercept = b}
// or {type = "simm_spline", x = [...], y = [...]}, each with an optional `scale`.
DocFunction read_function(const TableReader& parent, std::string_view k) {
  const std::string key = parent.key(k);
  const toml::table& t = parent.get_table(k);
  DocFunction f;
  f.key = key;
  {
    const TableReader probe(t, parent.file(), key,
                            {"type", "value", "slope", "intercept", "x", "y", "scale", "source"});
    f.type = probe.get_string("type");
  }
  std::vector<std::string> allowed{"type", "scale"};  // then the keys of the type, then source
  if (f.type == "constant") {
    allowed.emplace_back("value");
  } else if (f.type == "linear") {
    allowed.insert(allowed.end(), {"slope", "intercept"});
  } else if (f.type == "simm_spline") {
    allowed.insert(allowed.end(), {"x", "y"});
  } else {
    throw InputError(parent.file(), join_key(key, "type"), quote(f.type),
                     "must be \"constant\", \"linear\" or \"simm_spline\"");
  }
  allowed.emplace_back("source");
  const TableReader r(t, parent.file(), key, allowed);
  if (f.type == "constant") f.value = r.get_float("value");
  if (f.type == "linear") {
    f.slope = r.get_float("slope");
    f.intercept = r.get_float("intercept");
  }
  if (f.type == "simm_spline") {
    f.x = r.get_floats("x", 0);
    f.y = r.get_floats("y", 0);
  }
  if (r.has("scale")) f.scale = r.get_float("scale");
  return f;
}

// `path` (>= 1 entry here; the >= 2 rule is validation's) and optional `wraps`.
DocPath read_path(const TableReader& r) {
  DocPath p;
  p.key = r.key("path");
  for (const TableEntry& e : r.get_table_array("path")) {
    TableReader pr(*e.table, r.file(), e.path, keys({"body", "location", "condition", "moving"}));
    read_source(pr);
    DocPathPoint point;
    point.key = e.path;
    point.body = pr.get_string("body");
    if (pr.has("moving")) {
      // A moving point: its x, y, z are functions of one coordinate; no fixed location.
      if (pr.has("location"))
        pr.fail("location", "a moving point has no location (its x, y and z are functions)");
      if (pr.has("condition"))
        pr.fail("condition", "a path point is either conditional or moving, not both");
      const TableReader mr = pr.get_table("moving", keys({"coordinate", "x", "y", "z"}));
      read_source(mr);
      point.is_moving = true;
      point.moving_key = mr.path();
      point.moving_coordinate = mr.get_string("coordinate");
      point.moving = {read_function(mr, "x"), read_function(mr, "y"), read_function(mr, "z")};
    } else {
      point.location = pr.get_vec3("location");
    }
    if (pr.has("condition")) {
      TableReader cr = pr.get_table("condition", keys({"coordinate", "range"}));
      read_source(cr);
      point.has_condition = true;
      point.condition_coordinate = cr.get_string("coordinate");
      const std::vector<double> range = cr.get_floats("range", 2);
      point.condition_min = range[0];
      point.condition_max = range[1];
    }
    p.points.push_back(point);
  }
  for (const TableEntry& e : r.get_table_array("wraps", /*optional=*/true)) {
    TableReader wr(*e.table, r.file(), e.path, keys({"cylinder", "range"}));
    read_source(wr);
    DocWrap w;
    w.key = e.path;
    w.cylinder = wr.get_string("cylinder");
    const std::vector<std::int64_t> range = wr.get_ints("range", 2);
    w.first = range[0];
    w.last = range[1];
    p.wraps.push_back(w);
  }
  return p;
}

DocPathForce read_path_force(const TableReader& r) {
  read_source(r);
  DocPathForce f;
  f.key = r.path();
  f.name = r.get_string("name");
  f.group = r.get_string("group");
  f.slack_length = r.get_float("slack_length");
  f.area = r.get_float("area");
  f.law = read_law(r);
  f.path = read_path(r);
  return f;
}

const std::vector<std::string> kPathForceKeys =
    keys({"name", "group", "slack_length", "area", "law", "parameters", "path", "wraps"});

// [[bodies]], then [[frames]] (bodies without mass).
void read_bodies(const TableReader& top, const std::string& file, ModelDocument& doc) {
  for (const TableEntry& e : top.get_table_array("bodies")) {
    TableReader r(*e.table, file, e.path, keys({"name", "mass", "com", "inertia"}));
    DocBody b;
    b.key = e.path;
    b.name = r.get_string("name");
    b.mass = r.get_float("mass");
    b.com = r.get_vec3("com");
    const std::vector<double> inertia = r.get_floats("inertia", 6);
    std::copy(inertia.begin(), inertia.end(), b.inertia.begin());
    b.source = read_source(r);
    doc.bodies.push_back(b);
  }
  for (const TableEntry& e : top.get_table_array("frames", /*optional=*/true)) {
    TableReader r(*e.table, file, e.path, keys({"name"}));
    DocBody b;
    b.key = e.path;
    b.is_frame = true;
    b.name = r.get_string("name");
    b.source = read_source(r);
    doc.bodies.push_back(b);
  }
}

// [[joints]], with a custom joint's transform axes.
void read_joints(const TableReader& top, const std::string& file, ModelDocument& doc) {
  for (const TableEntry& e : top.get_table_array("joints")) {
    TableReader r(*e.table, file, e.path,
                  keys({"name", "type", "parent", "child", "location_in_parent",
                        "orientation_in_parent", "location_in_child", "orientation_in_child",
                        "axis", "coordinates", "transform"}));
    read_source(r);
    DocJoint j;
    j.key = e.path;
    j.name = r.get_string("name");
    j.type = r.get_string("type");
    j.parent = r.get_string("parent");
    j.child = r.get_string("child");
    j.location_in_parent = r.get_vec3("location_in_parent");
    j.location_in_child = r.get_vec3("location_in_child");
    if (r.has("orientation_in_parent")) j.orientation_in_parent = r.get_vec3("orientation_in_parent");
    if (r.has("orientation_in_child")) j.orientation_in_child = r.get_vec3("orientation_in_child");
    if (r.has("axis")) j.axis = r.get_vec3("axis");
    if (r.has("coordinates")) j.coordinates = r.get_strings("coordinates");
    if (r.has("transform")) {
      std::vector<DocTransformAxis> transform;
      for (const TableEntry& te : r.get_table_array("transform")) {
        TableReader ar(*te.table, file, te.path, keys({"type", "axis", "coordinate", "function"}));
        read_source(ar);
        DocTransformAxis a;
        a.key = te.path;
        a.type = ar.get_string("type");
        a.axis = ar.get_vec3("axis");
        if (ar.has("coordinate")) a.coordinate = ar.get_string("coordinate");
        a.function = read_function(ar, "function");
        transform.push_back(a);
      }
      j.transform = std::move(transform);
    }
    doc.joints.push_back(j);
  }
}

// [[coordinates]].
void read_coordinates(const TableReader& top, const std::string& file, ModelDocument& doc) {
  for (const TableEntry& e : top.get_table_array("coordinates")) {
    TableReader r(*e.table, file, e.path,
                  keys({"name", "default", "range", "clamped", "locked"}));
    read_source(r);
    DocCoordinate c;
    c.key = e.path;
    c.name = r.get_string("name");
    c.default_value = r.get_float("default");
    const std::vector<double> range = r.get_floats("range", 2);
    c.range_min = range[0];
    c.range_max = range[1];
    c.clamped = r.get_bool("clamped");
    c.locked = r.get_bool("locked");
    doc.coordinates.push_back(c);
  }
}

// [[stations]] and [[wrap_cylinders]].
void read_stations_and_cylinders(const TableReader& top, const std::string& file, ModelDocument& doc) {
  for (const TableEntry& e : top.get_table_array("stations", /*optional=*/true)) {
    TableReader r(*e.table, file, e.path, keys({"name", "body", "location", "description"}));
    read_source(r);
    DocStation s;
    s.key = e.path;
    s.name = r.get_string("name");
    s.body = r.get_string("body");
    s.location = r.get_vec3("location");
    s.description = r.get_string("description");
    doc.stations.push_back(s);
  }
  for (const TableEntry& e : top.get_table_array("wrap_cylinders", /*optional=*/true)) {
    TableReader r(*e.table, file, e.path,
                  keys({"name", "body", "translation", "rotation", "radius", "length",
                        "quadrant"}));
    read_source(r);
    DocCylinder c;
    c.key = e.path;
    c.name = r.get_string("name");
    c.body = r.get_string("body");
    c.translation = r.get_vec3("translation");
    c.rotation = r.get_vec3("rotation");
    c.radius = r.get_float("radius");
    c.length = r.get_float("length");
    c.quadrant = r.get_string("quadrant");
    doc.cylinders.push_back(c);
  }
}

// [floor], [[contact_spheres]] and the plantar fascia.
void read_floor_contact_and_fasciae(const TableReader& top, const std::string& file, ModelDocument& doc) {
  if (top.has("floor")) {  // required when there are contact spheres (validation)
    const TableReader r = top.get_table("floor", keys({"height"}));
    read_source(r);
    doc.floor_height = r.get_float("height");
  }
  for (const TableEntry& e : top.get_table_array("contact_spheres", /*optional=*/true)) {
    TableReader r(*e.table, file, e.path,
                  keys({"name", "body", "center", "radius", "in_static_tests", "law",
                        "parameters"}));
    read_source(r);
    DocContactSphere s;
    s.key = e.path;
    s.name = r.get_string("name");
    s.body = r.get_string("body");
    s.center = r.get_vec3("center");
    s.radius = r.get_float("radius");
    s.in_static_tests = r.get_bool("in_static_tests");
    s.law = read_law(r);
    doc.contact_spheres.push_back(s);
  }
  // [plantar_fascia] (one table: the static models) or [[plantar_fascia]] (one per foot).
  if (top.has("plantar_fascia")) {
    if (top.node("plantar_fascia").is_table()) {
      doc.plantar_fasciae.push_back(read_path_force(top.get_table("plantar_fascia", kPathForceKeys)));
    } else {
      const std::vector<TableEntry> entries = top.get_table_array("plantar_fascia");
      if (entries.empty())
        top.fail("plantar_fascia", "must be a table or a non-empty array of tables (omit it for none)");
      for (const TableEntry& e : entries)
        doc.plantar_fasciae.push_back(
            read_path_force(TableReader(*e.table, file, e.path, kPathForceKeys)));
    }
  }
}

// [[ligaments]] and [[muscles]].
void read_ligaments_and_muscles(const TableReader& top, const std::string& file, ModelDocument& doc) {
  for (const TableEntry& e : top.get_table_array("ligaments", /*optional=*/true))
    doc.ligaments.push_back(read_path_force(TableReader(*e.table, file, e.path, kPathForceKeys)));
  for (const TableEntry& e : top.get_table_array("muscles", /*optional=*/true)) {
    TableReader r(*e.table, file, e.path,
                  keys({"name", "max_isometric_force", "optimal_fiber_length",
                        "tendon_slack_length", "pennation_at_optimal", "max_contraction_velocity",
                        "tendon_stiffness", "passive_shift", "passive_scale", "strength",
                        "activation_time", "deactivation_time", "specific_tension",
                        "slow_twitch_ratio", "path", "wraps"}));
    read_source(r);
    DocMuscle m;
    m.key = e.path;
    m.name = r.get_string("name");
    m.hill.max_isometric_force = r.get_float("max_isometric_force");
    m.hill.optimal_fiber_length = r.get_float("optimal_fiber_length");
    m.hill.tendon_slack_length = r.get_float("tendon_slack_length");
    m.hill.pennation_at_optimal = r.get_float("pennation_at_optimal");
    m.hill.max_contraction_velocity = r.get_float("max_contraction_velocity");
    m.hill.tendon_stiffness = r.get_float("tendon_stiffness");
    m.hill.passive_shift = r.get_float("passive_shift");
    m.hill.passive_scale = r.get_float("passive_scale");
    m.hill.strength = r.get_float("strength");
    auto optional_float = [&r](const char* k) {
      return r.has(k) ? std::optional<double>(r.get_float(k)) : std::nullopt;
    };
    m.activation_time = optional_float("activation_time");
    m.deactivation_time = optional_float("deactivation_time");
    m.specific_tension = optional_float("specific_tension");
    m.slow_twitch_ratio = optional_float("slow_twitch_ratio");
    m.path = read_path(r);
    doc.muscles.push_back(m);
  }
}

// [[coordinate_moments]] and [[actuators]].
void read_moments_and_actuators(const TableReader& top, const std::string& file, ModelDocument& doc) {
  for (const TableEntry& e : top.get_table_array("coordinate_moments", /*optional=*/true)) {
    TableReader r(*e.table, file, e.path,
                  keys({"name", "coordinate", "law", "parameters", "in_static_tests", "in_gait"}));
    read_source(r);
    DocCoordinateMoment m;
    m.key = e.path;
    m.name = r.get_string("name");
    m.coordinate = r.get_string("coordinate");
    m.law = read_law(r);
    m.in_static_tests = r.get_bool("in_static_tests");
    m.in_gait = r.get_bool("in_gait");
    doc.coordinate_moments.push_back(m);
  }
  for (const TableEntry& e : top.get_table_array("actuators", /*optional=*/true)) {
    TableReader r(*e.table, file, e.path,
                  keys({"name", "coordinate", "optimal_force", "activation_time", "min_control",
                        "max_control"}));
    read_source(r);
    DocActuator a;
    a.key = e.path;
    a.name = r.get_string("name");
    a.coordinate = r.get_string("coordinate");
    a.optimal_force = r.get_float("optimal_force");
    a.activation_time = r.get_float("activation_time");
    a.min_control = r.get_float("min_control");
    a.max_control = r.get_float("max_control");
    doc.actuators.push_back(a);
  }
}

// [static_test] and [gait].
void read_settings(const TableReader& top, const std::string& file, ModelDocument& doc) {
  if (top.has("static_test")) {
    const TableReader r = top.get_table(
        "static_test", keys({"knee_angle", "mtp_coupling", "body_mass", "body_weight_gravity",
                             "midtarsal_ligaments", "bounds"}));
    read_source(r);
    DocStaticTest& s = doc.static_test.emplace();
    s.knee_angle = r.get_float("knee_angle");
    s.mtp_coupling = r.get_float("mtp_coupling");
    s.body_mass = r.get_float("body_mass");
    s.body_weight_gravity = r.get_float("body_weight_gravity");
    s.midtarsal_ligaments = r.get_string("midtarsal_ligaments");
    for (const auto& [name, node] : r.get_table("bounds")) {
      DocBound b;
      b.key = join_key(r.key("bounds"), name.str());
      b.coordinate = std::string(name.str());
      const std::vector<double> v = node_floats(node, 2, file, b.key);
      b.min = v[0];
      b.max = v[1];
      s.bounds.push_back(b);
    }
  }
  if (top.has("gait")) {
    const TableReader r = top.get_table(
        "gait", keys({"no_muscle_moment_coordinates", "midtarsal_ligaments",
                      "conditional_point_blend_width"}));
    read_source(r);
    DocGait& g = doc.gait.emplace();
    g.no_muscle_moment_coordinates = r.get_strings("no_muscle_moment_coordinates");
    g.midtarsal_ligaments = r.get_string("midtarsal_ligaments");
    g.conditional_point_blend_width = r.get_float("conditional_point_blend_width");
  }
}

}  // namespace

ModelDocument read_model_document(const toml::table& root, const std::string& file) {
  // The format tag first: a file of another format is not reported key by key.
  if (!root.contains("format")) throw InputError(file, "format", "", "missing key");
  const std::string format = node_string(*root.get("format"), file, "format");
  if (format != kFormat)
    throw InputError(file, "format", quote(format), std::string("must be ") + quote(kFormat));

  const TableReader top(root, file, "",
                        {"format", "name", "source", "gravity", "bodies", "frames", "joints",
                         "coordinates", "stations", "wrap_cylinders", "floor", "contact_spheres",
                         "plantar_fascia", "ligaments", "muscles", "coordinate_moments",
                         "actuators", "static_test", "gait"});
  ModelDocument doc;
  doc.file = file;
  doc.name = top.get_string("name");
  doc.source = read_source(top);
  doc.gravity = top.get_vec3("gravity");

  read_bodies(top, file, doc);
  read_joints(top, file, doc);
  read_coordinates(top, file, doc);
  read_stations_and_cylinders(top, file, doc);
  read_floor_contact_and_fasciae(top, file, doc);
  read_ligaments_and_muscles(top, file, doc);
  read_moments_and_actuators(top, file, doc);
  read_settings(top, file, doc);
  return doc;
}

std::filesystem::path default_model_path() {
  return std::filesystem::path(FOOTBENCH_SOURCE_DIR) / "models" / "dhondt2024_4seg.toml";
}

ModelFileDocument parse_model_file(const std::filesystem::path& file, const std::string& label) {
  const std::string text = read_input_file(file, label);
  return {parse_toml(text, label), sha256_hex(text)};
}

Model model_from_document(const toml::table& root, const std::string& label, const std::string& sha256,
                          const std::vector<LawChoice>& laws) {
  ModelDocument doc = read_model_document(root, label);
  doc.file_sha256 = sha256;
  doc.law_overrides = install_law_choices(doc, laws);
  return validate_model(doc);
}

Model load_model_from_string(std::string_view toml_text, const std::string& file_label,
                             const std::vector<std::string>& overrides, const std::vector<LawChoice>& laws) {
  toml::table root = parse_toml(toml_text, file_label);
  apply_overrides(root, overrides, file_label);
  return model_from_document(root, file_label, sha256_hex(toml_text), laws);
}

Model load_model(const std::filesystem::path& file, const std::vector<std::string>& overrides,
                 const std::vector<LawChoice>& laws) {
  const std::string label = file.string();
  ModelFileDocument parsed = parse_model_file(file, label);
  apply_overrides(parsed.root, overrides, label);
  return model_from_document(parsed.root, label, parsed.sha256, laws);
}

}  // namespace footbench
