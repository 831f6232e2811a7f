// Bodies, joints and coordinates of the OpenSim importer (osim_import_detail.hpp): the
// tibia-foot subsystem (pin-form CustomJoints, WeldJoints, the static-test rig, the inverted root
// joint) and the whole body (CustomJoint transforms, PinJoint, PlanarJoint, WeldJoint).
#include <algorithm>
#include <string>
#include <vector>

#include "io/osim_import_detail.hpp"

namespace footbench::osim_import_detail {

namespace {

// Resolve a joint's socket frame: a PhysicalOffsetFrame of the joint (translation; orientation
// must be 0 0 0 unless `orientation_ok`) or a body path.
JointFrame joint_frame(const Source& src, pugi::xml_node joint, const char* socket_name,
                       bool orientation_ok = false) {
  pugi::xml_node socket = require_child(src, joint, socket_name);
  const std::string ref(trim(socket.text().get()));
  if (!ref.empty() && ref[0] == '/') return {body_of_frame_path(src, socket), {0, 0, 0}, {0, 0, 0}};
  for (pugi::xml_node f : element_children(joint.child("frames"))) {
    if (ref != f.attribute("name").value()) continue;
    if (std::string(f.name()) != "PhysicalOffsetFrame")
      fail(src, xpath(f), "", "unsupported frame type (expected PhysicalOffsetFrame)");
    JointFrame jf;
    jf.body = body_of_frame_path(src, require_child(src, f, "socket_parent"));
    jf.translation = child_vec3(src, f, "translation");
    const V3 o = child_vec3(src, f, "orientation");
    if (orientation_ok) {
      jf.orientation = o;
      for (double& x : jf.orientation) x = x == 0.0 ? 0.0 : x;  // "-0" -> 0
      return jf;
    }
    if (o[0] != 0 || o[1] != 0 || o[2] != 0)
      fail(src, xpath(f.child("orientation")),
           dq(trim(f.child("orientation").text().get())),
           "orientation of frame " + ref + " must be 0 0 0 (rotated joint frames are not supported)");
    return jf;
  }
  fail(src, xpath(socket), dq(ref), "no frame of that name in the joint's <frames>");
}

// The body a joint socket refers to, without any checks (for finding the subsystem, so that a
// joint outside it never stops the import): "" if it cannot be told.
std::string joint_frame_body_lenient(pugi::xml_node joint, const char* socket_name) {
  const std::string ref(trim(joint.child_value(socket_name)));
  if (ref.find('/') != std::string::npos) return last_component(ref);
  for (pugi::xml_node f : element_children(joint.child("frames")))
    if (ref == f.attribute("name").value()) return last_component(trim(f.child_value("socket_parent")));
  return "";
}

Coord parse_coordinate(const Source& src, pugi::xml_node c) {
  Coord k;
  k.node = c;
  k.name = c.attribute("name").value();
  k.default_value = child_number(src, c, "default_value");
  const auto r = numbers_of(src, require_child(src, c, "range"), 2);
  k.range_min = r[0];
  k.range_max = r[1];
  k.clamped = child_bool(src, c, "clamped");
  k.locked = child_bool(src, c, "locked");
  return k;
}

// Function of a TransformAxis: zero (Constant 0, or a MultiplierFunction of a Constant 0),
// identity (LinearFunction, coefficients 1 0) or something else.
enum class AxisFunction { kZero, kIdentity, kOther };

AxisFunction classify_function(const Source& src, pugi::xml_node f) {
  const std::string type = f.name();
  if (type == "Constant") return child_number(src, f, "value") == 0.0 ? AxisFunction::kZero
                                                                      : AxisFunction::kOther;
  if (type == "MultiplierFunction") {
    const auto inner = element_children(require_child(src, f, "function"));
    if (inner.size() != 1) return AxisFunction::kOther;
    return classify_function(src, inner[0]) == AxisFunction::kZero ? AxisFunction::kZero
                                                                    : AxisFunction::kOther;
  }
  if (type == "LinearFunction") {
    const auto c = numbers_of(src, require_child(src, f, "coefficients"), 2);
    return c[0] == 1.0 && c[1] == 0.0 ? AxisFunction::kIdentity : AxisFunction::kOther;
  }
  return AxisFunction::kOther;
}

pugi::xml_node axis_function_node(pugi::xml_node axis) {
  for (pugi::xml_node c : element_children(axis))
    if (std::string(c.name()) != "coordinates" && std::string(c.name()) != "axis") return c;
  return {};
}

// A CustomJoint must be a pin: rotation1 = LinearFunction slope 1 of the joint's one coordinate,
// every other TransformAxis zero.
void parse_custom_joint_as_pin(const Source& src, Joint& j) {
  pugi::xml_node st = require_child(src, j.node, "SpatialTransform");
  const auto coords = element_children(require_child(src, j.node, "coordinates"));
  const char* names[] = {"rotation1", "rotation2",    "rotation3",
                         "translation1", "translation2", "translation3"};
  std::string driven;
  for (const char* an : names) {
    pugi::xml_node ax = st.find_child_by_attribute("TransformAxis", "name", an);
    if (!ax) fail(src, xpath(st) + "/TransformAxis[@name='" + an + "']", "", "missing element");
    pugi::xml_node fn = axis_function_node(ax);
    if (!fn) fail(src, xpath(ax) + "/function", "", "missing element");
    const AxisFunction kind = classify_function(src, fn);
    const std::vector<std::string> ac = split_ws(ax.child_value("coordinates"));
    // (Built by appending: GCC 12 warns falsely, -Werror=restrict, on "literal" + string here.)
    std::string what = "<";
    what += fn.name();
    what += "> of [";
    what += trim(ax.child_value("coordinates"));
    what += "]";
    const std::string rule = "unsupported TransformAxis " + std::string(an) + " in CustomJoint " +
                             j.name + ": only a pin is supported (rotation1 = LinearFunction "
                             "slope 1 of one coordinate, every other axis Constant 0 or a "
                             "MultiplierFunction of a Constant 0)";
    if (std::string(an) == "rotation1") {
      if (kind != AxisFunction::kIdentity || ac.size() != 1) fail(src, xpath(ax), what, rule);
      driven = ac[0];
      j.axis = child_vec3(src, ax, "axis");
      if (j.axis[0] == 0 && j.axis[1] == 0 && j.axis[2] == 0)
        fail(src, xpath(ax.child("axis")), "0 0 0", "axis must be non-zero");
    } else if (kind != AxisFunction::kZero) {
      fail(src, xpath(ax), what, rule);
    }
  }
  if (coords.size() != 1 || driven != coords[0].attribute("name").value())
    fail(src, xpath(j.node) + "/coordinates", std::to_string(coords.size()) + " coordinates",
         "CustomJoint " + j.name + ": a pin needs exactly one Coordinate, the one driving rotation1 (" +
             driven + ")");
  j.coord = parse_coordinate(src, coords[0]);
  j.is_pin = true;
}

bool is_constant_zero(const toml::table& f) {
  return f["type"].value_or(std::string()) == "constant" &&
         f["value"].value_or(1.0) * f["scale"].value_or(1.0) == 0.0;
}

// A Coordinate with OpenSim's defaults for absent properties (Coordinate::constructProperties:
// default_value 0, range [-10, 10], clamped false, locked false); `defaults` lists those used.
Coord parse_coordinate_with_defaults(const Source& src, pugi::xml_node c, std::string& defaults) {
  Coord k;
  k.node = c;
  k.name = c.attribute("name").value();
  auto note = [&](const std::string& d) { defaults += (defaults.empty() ? "" : ", ") + d; };
  if (c.child("default_value")) {
    k.default_value = child_number(src, c, "default_value");
  } else {
    note("default_value 0");
  }
  if (c.child("range")) {
    const auto r = numbers_of(src, c.child("range"), 2);
    k.range_min = r[0];
    k.range_max = r[1];
  } else {
    k.range_min = -10;
    k.range_max = 10;
    note("range -10 10");
  }
  if (c.child("clamped")) {
    k.clamped = child_bool(src, c, "clamped");
  } else {
    note("clamped false");
  }
  if (c.child("locked")) {
    k.locked = child_bool(src, c, "locked");
  } else {
    note("locked false");
  }
  return k;
}

}  // namespace

void Importer::select_subsystem() {
  if (!body_nodes_.count(root_)) fail(src_, xpath(model_) + "/BodySet", dq(root_), "no such body");
  // The bodies every joint connects (needed to find the tree), read leniently; the frames of the
  // joints that are imported are read again strictly, with their orientation checked.
  for (Joint& j : joints_) {
    j.parent.body = joint_frame_body_lenient(j.node, "socket_parent_frame");
    j.child.body = joint_frame_body_lenient(j.node, "socket_child_frame");
  }
  bodies_.insert(root_);
  body_order_.push_back(root_);
  for (const Joint& j : joints_)
    if (j.child.body == root_) {
      if (root_joint_) fail(src_, xpath(j.node), "", "body " + root_ + " is the child of two joints");
      root_joint_ = &j;
    }
  if (!root_joint_) fail(src_, xpath(model_) + "/JointSet", dq(root_), "root body has no parent joint");
  for (bool grew = true; grew;) {
    grew = false;
    for (const Joint& j : joints_) {
      if (!bodies_.count(j.parent.body) || bodies_.count(j.child.body)) continue;
      if (!body_nodes_.count(j.child.body))
        fail(src_, xpath(j.node) + "/socket_child_frame", dq(j.child.body), "no such body in the BodySet");
      bodies_.insert(j.child.body);
      body_order_.push_back(j.child.body);
      tree_joints_.push_back(&j);
      grew = true;
    }
  }
  for (const Joint& j : joints_) {
    const bool in_tree =
        std::find(tree_joints_.begin(), tree_joints_.end(), &j) != tree_joints_.end();
    if (!in_tree && &j != root_joint_ && bodies_.count(j.child.body))
      fail(src_, xpath(j.node), "", "body " + j.child.body + " is the child of two joints (closed loop)");
    if (!in_tree && &j != root_joint_) report_.ignored[j.type]++;
  }
  if (root_joint_->parent.body != "ground") {
    frame_ = root_joint_->parent.body;
    if (!body_nodes_.count(frame_))
      fail(src_, xpath(root_joint_->node) + "/socket_parent_frame", dq(frame_), "no such body in the BodySet");
  }
  for (const auto& [name, node] : body_nodes_)
    if (!in_subsystem(name)) report_.ignored["Body"]++;
}

// The subsystem's bodies, the rig that replaces the root's parent joint, the inverted root joint
// (if the root's parent body is kept as a frame) and the joints inside the subsystem, in that
// order.
void Importer::import_bodies_and_joints() {
  import_subsystem_bodies();
  add_static_test_rig();
  if (!frame_.empty()) import_inverted_root_joint();
  for (const Joint* jp : tree_joints_) import_subsystem_joint(*jp);
}

// A body of the BodySet as a model-format body (mass, centre of mass, inertia).
toml::table Importer::body_entry(const std::string& b) const {
  pugi::xml_node n = body_nodes_.at(b);
  const auto inertia = numbers_of(src_, require_child(src_, n, "inertia"), 6);
  return toml::table{{"name", b},
                     {"mass", child_number(src_, n, "mass")},
                     {"com", to_array(child_vec3(src_, n, "mass_center"))},
                     {"inertia", to_array(inertia)},
                     {"source", note_source(n)}};
}

void Importer::import_subsystem_bodies() {
  std::map<std::string, int> visuals;  // attached geometry of the subsystem, by type
  for (const std::string& b : body_order_) {
    pugi::xml_node n = body_nodes_.at(b);
    for (pugi::xml_node g : element_children(n.child("attached_geometry"))) visuals[g.name()]++;
    bodies_out_.push_back(body_entry(b));
  }
  if (!visuals.empty()) {
    std::string list;
    for (const auto& [type, n] : visuals) list += (list.empty() ? "" : ", ") + std::to_string(n) + " " + type;
    report_.notes.push_back("visual geometry of the subsystem bodies (attached_geometry) is not "
                            "imported: " + list);
  }
}

// The rig replaces the root's parent joint (D'Hondt et al. 2024 model; D'Hondt et al. 2024 static
// tests).
void Importer::add_static_test_rig() {
  const std::vector<std::string> rig = {"tibia_tilt", "tibia_list", "tibia_rotation",
                                        "tibia_tx",   "tibia_ty",   "tibia_tz"};
  toml::array rig_coords;
  for (const std::string& c : rig) rig_coords.push_back(c);
  joints_out_.push_back(toml::table{
      {"name", "ground_tibia"},
      {"type", "rig6"},
      {"parent", "ground"},
      {"child", root_},
      {"location_in_parent", to_array(V3{0, 0, 0})},
      {"location_in_child", to_array(V3{0, 0, 0})},
      {"coordinates", rig_coords},
      {"source", "static-test rig replacing " + std::string(root_joint_->node.name()) + " " +
                     root_joint_->name + " of " + src_.file_name +
                     " (tibia root as in 3D Foot_Fal_s1_mtjcf3_sc_cspx10_cg9_o1x10.osim @a94adb19, "
                     "D'Hondt et al. 2024 model; D'Hondt et al. 2024 static tests)"}});
  for (std::size_t i = 0; i < rig.size(); ++i) {
    const bool translation = i >= 3;
    const double r = translation ? 1.0 : kPi / 2;
    coords_out_.push_back(toml::table{
        {"name", rig[i]},
        {"default", 0.0},
        {"range", toml::array{-r, r}},
        {"clamped", false},
        {"locked", false},
        {"source", std::string("rig coordinate added by the importer (not in the .osim); importer "
                               "values: default 0, range +-") +
                       (translation ? "1 m" : "pi/2 rad")}});
    coordinate_names_.insert(rig[i]);
  }
}

void Importer::add_subsystem_coordinate(const Coord& c, const std::string& joint) {
  if (c.node.child("prescribed") && trim(c.node.child_value("prescribed")) == "true")
    report_.unsupported.push_back(unsupported_text(c.node, "prescribed coordinate (imported as free)"));
  coords_out_.push_back(toml::table{{"name", c.name},
                                    {"default", c.default_value},
                                    {"range", toml::array{c.range_min, c.range_max}},
                                    {"clamped", c.clamped},
                                    {"locked", c.locked},
                                    {"source", src_.file_name + " Coordinate " + c.name +
                                                   " of " + joint}});
  coordinate_names_.insert(c.name);
}

// The root's parent joint, inverted: the frame (femur) hangs on the root (tibia).
void Importer::import_inverted_root_joint() {
  Joint k = *root_joint_;
  k.parent = joint_frame(src_, k.node, "socket_parent_frame");
  k.child = joint_frame(src_, k.node, "socket_child_frame");
  if (k.type != "CustomJoint")
    fail(src_, xpath(k.node), "",
         unsupported_text(k.node, "the root's parent joint must be a pin-form CustomJoint"));
  parse_custom_joint_as_pin(src_, k);
  frames_out_.push_back(toml::table{
      {"name", frame_},
      {"source", note_source(body_nodes_.at(frame_)) +
                     " as a massless frame (carries the gastrocnemius origins, D'Hondt et al. 2024 model)"}});
  joints_out_.push_back(toml::table{
      {"name", k.name},
      {"type", "pin"},
      {"parent", root_},
      {"child", frame_},
      {"location_in_parent", to_array(k.child.translation)},
      {"location_in_child", to_array(k.parent.translation)},
      {"axis", to_array(V3{-k.axis[0], -k.axis[1], -k.axis[2]})},
      {"coordinates", toml::array{k.coord.name}},
      {"source", note_source(k.node) + " inverted (parent " + root_ + ", child " + frame_ +
                     ", axis negated, offsets swapped; docs/model-format.md)"}});
  add_subsystem_coordinate(k.coord, k.name);
}

// A joint inside the subsystem: a pin-form CustomJoint or a WeldJoint.
void Importer::import_subsystem_joint(const Joint& tree_joint) {
  Joint j = tree_joint;
  j.parent = joint_frame(src_, j.node, "socket_parent_frame");
  j.child = joint_frame(src_, j.node, "socket_child_frame");
  if (j.type == "CustomJoint") {
    parse_custom_joint_as_pin(src_, j);
    joints_out_.push_back(toml::table{{"name", j.name},
                                      {"type", "pin"},
                                      {"parent", j.parent.body},
                                      {"child", j.child.body},
                                      {"location_in_parent", to_array(j.parent.translation)},
                                      {"location_in_child", to_array(j.child.translation)},
                                      {"axis", to_array(j.axis)},
                                      {"coordinates", toml::array{j.coord.name}},
                                      {"source", note_source(j.node) + " (pin about rotation1)"}});
    add_subsystem_coordinate(j.coord, j.name);
  } else if (j.type == "WeldJoint") {
    joints_out_.push_back(toml::table{{"name", j.name},
                                      {"type", "weld"},
                                      {"parent", j.parent.body},
                                      {"child", j.child.body},
                                      {"location_in_parent", to_array(j.parent.translation)},
                                      {"location_in_child", to_array(j.child.translation)},
                                      {"source", note_source(j.node)}});
  } else {
    fail(src_, xpath(j.node), "",
         unsupported_text(j.node, "joint inside the subsystem; supported: CustomJoint (pin form), "
                                  "WeldJoint"));
  }
}

// ---- whole-body mode -------------------------------------------------------------------------

// Every body, in BodySet order; every joint; each body the child of exactly one joint, the tree
// rooted at ground.
void Importer::select_whole_body() {
  std::map<std::string, const Joint*> parent_joint;
  for (Joint& j : joints_) {
    j.parent.body = joint_frame_body_lenient(j.node, "socket_parent_frame");
    j.child.body = joint_frame_body_lenient(j.node, "socket_child_frame");
    if (!body_nodes_.count(j.child.body))
      fail(src_, xpath(j.node) + "/socket_child_frame", dq(j.child.body), "no body of that name");
    if (j.parent.body != "ground" && !body_nodes_.count(j.parent.body))
      fail(src_, xpath(j.node) + "/socket_parent_frame", dq(j.parent.body), "no body of that name");
    if (parent_joint.count(j.child.body))
      fail(src_, xpath(j.node), "",
           "body " + j.child.body + " is the child of two joints (closed loop)");
    parent_joint[j.child.body] = &j;
  }
  for (pugi::xml_node b : element_children(model_.child("BodySet").child("objects"))) {
    const std::string name = b.attribute("name").value();
    if (!parent_joint.count(name))
      fail(src_, xpath(b), "", "body " + name + " is the child of no joint");
    bodies_.insert(name);
    body_order_.push_back(name);
  }
  for (const Joint& j : joints_) tree_joints_.push_back(&j);
}

void Importer::add_whole_body_coordinate(const Coord& c, const std::string& joint,
                                         const std::string& defaults) {
  if (c.node.child("prescribed") && trim(c.node.child_value("prescribed")) == "true")
    report_.unsupported.push_back(unsupported_text(c.node, "prescribed coordinate (imported as free)"));
  std::string source = src_.file_name + " Coordinate " + c.name + " of " + joint;
  if (!defaults.empty()) source += "; absent in the .osim, OpenSim defaults (Coordinate.cpp): " + defaults;
  coords_out_.push_back(toml::table{{"name", c.name},
                                    {"default", c.default_value},
                                    {"range", toml::array{c.range_min, c.range_max}},
                                    {"clamped", c.clamped},
                                    {"locked", c.locked},
                                    {"source", source}});
  coordinate_names_.insert(c.name);
}

// The transform of a CustomJoint: rotation1-3 then translation1-3 in file order, each with its
// axis, coordinate (0 or 1) and function; axes that are constant 0 (a Constant 0 or a
// MultiplierFunction of one) move nothing and are left out (listed in `note`). `used` collects
// the coordinates the kept axes name.
toml::array Importer::custom_transform(const Joint& j, std::vector<std::string>& used,
                                       std::string& note) {
  pugi::xml_node st = require_child(src_, j.node, "SpatialTransform");
  toml::array out;
  std::string omitted;
  for (const char* an : {"rotation1", "rotation2", "rotation3", "translation1", "translation2",
                         "translation3"}) {
    pugi::xml_node ax = st.find_child_by_attribute("TransformAxis", "name", an);
    if (!ax) fail(src_, xpath(st) + "/TransformAxis[@name='" + an + "']", "", "missing element");
    pugi::xml_node fn = axis_function_node(ax);
    if (!fn) fail(src_, xpath(ax) + "/function", "", "missing element");
    const std::string context = "TransformAxis " + std::string(an) + " of CustomJoint " + j.name;
    toml::table f = osim_function(src_, fn, /*spline_ok=*/false, context);
    const std::vector<std::string> coords = split_ws(ax.child_value("coordinates"));
    if (coords.size() > 1)
      fail(src_, xpath(ax) + "/coordinates", dq(trim(ax.child_value("coordinates"))),
           context + ": a function of more than one coordinate is not supported");
    if (is_constant_zero(f)) {
      omitted += (omitted.empty() ? "" : ", ") + std::string(an);
      continue;
    }
    const bool rotation = std::string(an).rfind("rotation", 0) == 0;
    toml::table a{{"type", rotation ? "rotation" : "translation"},
                  {"axis", to_array(child_vec3(src_, ax, "axis"))}};
    const bool constant = f["type"].value_or(std::string()) == "constant";
    if (!constant) {
      if (coords.empty())
        fail(src_, xpath(ax) + "/coordinates", "",
             context + ": a " + std::string(fn.name()) + " needs a coordinate");
      a.insert("coordinate", coords[0]);
      if (std::find(used.begin(), used.end(), coords[0]) == used.end()) used.push_back(coords[0]);
    }
    a.insert("function", std::move(f));
    out.push_back(std::move(a));
  }
  if (!omitted.empty()) note = "constant-0 transform axes left out: " + omitted;
  return out;
}

toml::table Importer::whole_body_joint(const Joint& j, const JointFrame& parent,
                                       const JointFrame& child) {
  toml::table t{{"name", j.name},
                {"parent", parent.body},
                {"child", child.body},
                {"location_in_parent", to_array(parent.translation)},
                {"location_in_child", to_array(child.translation)}};
  auto nonzero = [](const V3& v) { return v[0] != 0 || v[1] != 0 || v[2] != 0; };
  if (nonzero(parent.orientation)) t.insert("orientation_in_parent", to_array(parent.orientation));
  if (nonzero(child.orientation)) t.insert("orientation_in_child", to_array(child.orientation));
  return t;
}

void Importer::import_whole_body_joints() {
  for (const std::string& b : body_order_) bodies_out_.push_back(body_entry(b));
  for (const Joint* jp : tree_joints_) {
    const Joint& j = *jp;
    const JointFrame parent = joint_frame(src_, j.node, "socket_parent_frame", true);
    const JointFrame child = joint_frame(src_, j.node, "socket_child_frame", true);
    toml::table t = whole_body_joint(j, parent, child);
    std::vector<Coord> coords;
    std::vector<std::string> defaults;
    for (pugi::xml_node c : element_children(j.node.child("coordinates"))) {
      defaults.emplace_back();
      coords.push_back(parse_coordinate_with_defaults(src_, c, defaults.back()));
    }
    std::string source = note_source(j.node);
    auto coordinate_list = [&] {
      toml::array a;
      for (const Coord& c : coords) a.push_back(c.name);
      return a;
    };
    auto require_count = [&](std::size_t n, const char* what) {
      if (coords.size() != n)
        fail(src_, xpath(j.node) + "/coordinates", std::to_string(coords.size()) + " coordinates",
             std::string(what) + " " + j.name + " needs exactly " + std::to_string(n));
    };
    if (j.type == "CustomJoint") {
      std::vector<std::string> used;
      std::string note;
      toml::array transform = custom_transform(j, used, note);
      for (const Coord& c : coords)
        if (std::find(used.begin(), used.end(), c.name) == used.end())
          fail(src_, xpath(c.node), "", "Coordinate " + c.name + " of CustomJoint " + j.name +
                                            " drives no TransformAxis");
      for (const std::string& u : used) {
        bool listed = false;
        for (const Coord& c : coords) listed = listed || c.name == u;
        if (!listed)
          fail(src_, xpath(j.node) + "/SpatialTransform", dq(u),
               "a TransformAxis of CustomJoint " + j.name + " names a coordinate the joint does not have");
      }
      if (transform.empty())
        fail(src_, xpath(j.node), "", "CustomJoint " + j.name + ": every TransformAxis is constant 0");
      t.insert("type", "custom");
      t.insert("transform", std::move(transform));
      if (!note.empty()) source += "; " + note;
    } else if (j.type == "PinJoint") {
      require_count(1, "PinJoint");
      t.insert("type", "pin");
      t.insert("axis", to_array(V3{0, 0, 1}));
      t.insert("coordinates", coordinate_list());
      source += " (rotation about z of the parent offset frame)";
    } else if (j.type == "PlanarJoint") {
      require_count(3, "PlanarJoint");
      t.insert("type", "planar");
      t.insert("coordinates", coordinate_list());
      source += " (coordinates rz, tx, ty)";
    } else if (j.type == "WeldJoint") {
      require_count(0, "WeldJoint");
      t.insert("type", "weld");
    } else {
      fail(src_, xpath(j.node), "",
           unsupported_text(j.node, "supported joints: CustomJoint, PinJoint, PlanarJoint, WeldJoint"));
    }
    t.insert("source", source);
    joints_out_.push_back(std::move(t));
    for (std::size_t k = 0; k < coords.size(); ++k)
      add_whole_body_coordinate(coords[k], j.name, defaults[k]);
  }
}

}  // namespace footbench::osim_import_detail
