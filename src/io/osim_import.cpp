// OpenSim 4.x -> footbench model importer; see osim_import.hpp and docs/opensim-import.md.
#include "io/osim_import.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <iostream>
#include <set>
#include <sstream>
#include <string_view>

#include <pugixml.hpp>

#include "io/input_error.hpp"
#include "io/input_file.hpp"
#include "io/model_writer.hpp"
#include "io/sha256.hpp"

namespace footbench {

namespace {

namespace fs = std::filesystem;
using V3 = std::array<double, 3>;

constexpr double kPi = 3.14159265358979323846;

// SHA-256 of an input file, for the header (io/sha256.hpp); unreadable: InputError naming it.
std::string sha256_of_file(const std::string& path) {
  if (!std::ifstream(path, std::ios::binary)) throw InputError(path, "", "", "cannot read file");
  return sha256_file(path);
}

// ---------------------------------------------------------------------------------------------
// XML helpers: every failure names the file, the element path and the value.

struct Source {
  std::string file;       // as given (for messages)
  std::string file_name;  // base name (for `source` notes)
};

std::string xpath(pugi::xml_node n) {
  std::vector<std::string> parts;
  for (; n && n.type() == pugi::node_element; n = n.parent()) {
    std::string p = n.name();
    if (pugi::xml_attribute a = n.attribute("name")) p += "[@name='" + std::string(a.value()) + "']";
    parts.push_back(p);
  }
  std::string out;
  for (auto it = parts.rbegin(); it != parts.rend(); ++it) out += "/" + *it;
  return out;
}

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(b, e - b + 1));
}

std::vector<std::string> split_ws(std::string_view s) {
  std::vector<std::string> out;
  std::istringstream in{std::string(s)};
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

std::string dq(const std::string& s) { return "\"" + s + "\""; }

[[noreturn]] void fail(const Source& src, const std::string& where, const std::string& value,
                       const std::string& rule) {
  throw InputError(src.file, where, value, rule);
}

std::string element_label(pugi::xml_node n) {
  std::string s = "<" + std::string(n.name());
  if (pugi::xml_attribute a = n.attribute("name")) s += " name=\"" + std::string(a.value()) + "\"";
  return s + ">";
}

std::string unsupported_text(pugi::xml_node n, const std::string& why) {
  return "unsupported OpenSim element " + element_label(n) + " at " + xpath(n) +
         (why.empty() ? "" : ": " + why);
}

pugi::xml_node require_child(const Source& src, pugi::xml_node n, const char* name) {
  pugi::xml_node c = n.child(name);
  if (!c) fail(src, xpath(n) + "/" + name, "", "missing element");
  return c;
}

double parse_number_text(const Source& src, const std::string& where, const std::string& t) {
  double v = 0;
  const char* b = t.data();
  const char* e = t.data() + t.size();
  if (!t.empty() && *b == '+') ++b;
  auto [p, ec] = std::from_chars(b, e, v);
  if (t.empty() || ec != std::errc() || p != e || !std::isfinite(v))
    fail(src, where, dq(t), "not a finite number");
  return v;
}

std::vector<double> numbers_of(const Source& src, pugi::xml_node el, std::size_t count) {
  const std::string text = trim(el.text().get());
  const std::vector<std::string> words = split_ws(text);
  if (words.size() != count)
    fail(src, xpath(el), dq(text), "expected " + std::to_string(count) + " numbers");
  std::vector<double> out;
  for (const std::string& w : words) out.push_back(parse_number_text(src, xpath(el), w));
  return out;
}

double child_number(const Source& src, pugi::xml_node n, const char* name) {
  return numbers_of(src, require_child(src, n, name), 1)[0];
}

V3 child_vec3(const Source& src, pugi::xml_node n, const char* name) {
  const auto v = numbers_of(src, require_child(src, n, name), 3);
  return {v[0], v[1], v[2]};
}

bool child_bool(const Source& src, pugi::xml_node n, const char* name) {
  pugi::xml_node c = require_child(src, n, name);
  const std::string t = trim(c.text().get());
  if (t == "true") return true;
  if (t == "false") return false;
  fail(src, xpath(c), dq(t), "expected true or false");
}

std::string child_text(const Source& src, pugi::xml_node n, const char* name) {
  return trim(require_child(src, n, name).text().get());
}

std::string last_component(const std::string& path) {
  const auto p = path.find_last_of('/');
  return p == std::string::npos ? path : path.substr(p + 1);
}

// "/bodyset/X" -> X, "/ground" -> "ground"; anything else is not supported.
std::string body_of_frame_path(const Source& src, pugi::xml_node socket) {
  const std::string t = trim(socket.text().get());
  if (t == "/ground" || t == "ground") return "ground";
  if (t.rfind("/bodyset/", 0) == 0 && t.find('/', 9) == std::string::npos) return t.substr(9);
  fail(src, xpath(socket), dq(t),
       "unsupported frame path (expected /bodyset/NAME or /ground)");
}

std::vector<pugi::xml_node> element_children(pugi::xml_node n) {
  std::vector<pugi::xml_node> out;
  for (pugi::xml_node c : n.children())
    if (c.type() == pugi::node_element) out.push_back(c);
  return out;
}

toml::array to_array(const V3& v) { return toml::array{v[0], v[1], v[2]}; }
toml::array to_array(const std::vector<double>& v) {
  toml::array a;
  for (double x : v) a.push_back(x);
  return a;
}

// ---------------------------------------------------------------------------------------------
// Parsed OpenSim pieces.

struct Coord {
  std::string name;
  double default_value = 0;
  double range_min = 0, range_max = 0;
  bool clamped = false, locked = false;
  pugi::xml_node node;
};

struct JointFrame {
  std::string body;
  V3 translation{0, 0, 0};
  V3 orientation{0, 0, 0};  // X-Y-Z body-fixed, rad (whole-body import only)
};

struct Joint {
  std::string name, type;
  pugi::xml_node node;
  JointFrame parent, child;
  // Pin form (CustomJoint):
  bool is_pin = false;
  V3 axis{0, 0, 1};
  Coord coord;
};

// Resolve a joint's socket frame: a PhysicalOffsetFrame of the joint (translation; orientation
// must be 0 0 0 unless `orientation_ok`) or a body path.
JointFrame joint_frame(const Source& src, pugi::xml_node joint, const char* socket_name,
                       bool orientation_ok = false) {
  pugi::xml_node socket = require_child(src, joint, socket_name);
  const std::string ref = trim(socket.text().get());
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
  const std::string ref = trim(joint.child_value(socket_name));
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
    what += "> of [" + trim(ax.child_value("coordinates")) + "]";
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

// ---------------------------------------------------------------------------------------------
// Whole-body pieces: functions, transforms, coordinates with OpenSim defaults.

// An OpenSim Function element as a model-format function table ({type, value | slope, intercept
// | x, y, scale}); a MultiplierFunction's scale multiplies (nested ones too). `context` names the
// user of the function in messages; a SimmSpline is refused unless `spline_ok`.
toml::table osim_function(const Source& src, pugi::xml_node f, bool spline_ok,
                          const std::string& context) {
  const std::string type = f.name();
  if (type == "MultiplierFunction") {
    const double scale = child_number(src, f, "scale");
    const auto inner = element_children(require_child(src, f, "function"));
    if (inner.size() != 1)
      fail(src, xpath(f) + "/function", "", "a MultiplierFunction holds exactly one function");
    toml::table t = osim_function(src, inner[0], spline_ok, context);
    t.insert_or_assign("scale", t["scale"].value_or(1.0) * scale);
    return t;
  }
  if (type == "Constant") return toml::table{{"type", "constant"}, {"value", child_number(src, f, "value")}};
  if (type == "LinearFunction") {
    const auto c = numbers_of(src, require_child(src, f, "coefficients"), 2);
    return toml::table{{"type", "linear"}, {"slope", c[0]}, {"intercept", c[1]}};
  }
  if (type == "SimmSpline" && spline_ok) {
    const std::string xs = trim(require_child(src, f, "x").text().get());
    const std::size_t n = split_ws(xs).size();
    if (n < 2) fail(src, xpath(f.child("x")), dq(xs), "a SimmSpline needs at least 2 knots");
    return toml::table{{"type", "simm_spline"},
                       {"x", to_array(numbers_of(src, f.child("x"), n))},
                       {"y", to_array(numbers_of(src, require_child(src, f, "y"), n))}};
  }
  fail(src, xpath(f), "",
       unsupported_text(f, context + std::string(": supported functions are Constant, "
                                                 "LinearFunction") +
                               (spline_ok ? ", SimmSpline" : "") +
                               " and a MultiplierFunction of those"));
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

// ---------------------------------------------------------------------------------------------
// Names of the expected D'Hondt subsystem (D'Hondt et al. 2024 contact spheres; D'Hondt et al. 2024
// midtarsal ligaments; D'Hondt et al. 2024 model), for the checks.

const std::vector<std::string> kExpectedMuscles = {
    "med_gas", "lat_gas",  "soleus",   "tib_post", "flex_dig", "flex_hal", "tib_ant",
    "per_brev", "per_long", "per_tert", "ext_dig",  "ext_hal",  "FDB"};
const std::vector<std::string> kExpectedLigaments = {
    "LongPlantar1",         "LongPlantar2",
    "LongPlantar3",         "LongPlantar4",
    "CalcaneoCuboidPlantar1Mus", "CalcaneoCuboidPlantar2Mus",
    "CalcaneoNavicularPlantar1Mus", "CalcaneoNavicularPlantar2Mus",
    "CalcaneoNavicularPlantar3Mus", "CalcaneoCuboidDorsalMus",
    "CalcaneoNavicularBifurcateMus", "CalcaneoCuboidBifurcateMus"};
const std::vector<std::string> kExpectedSpheres = {"heel", "hindfoot_lat", "forefoot_lat",
                                                   "forefoot_med", "hallux"};

// Ligament group from the bundle name (3D FootModel/fitPlantarLigamentMoment.m, D'Hondt et al. 2024
// midtarsal ligaments).
std::string ligament_group(const std::string& name) {
  auto starts = [&](const char* p) { return name.rfind(p, 0) == 0; };
  if (starts("LongPlantar")) return "long_plantar";
  if (starts("CalcaneoCuboidPlantar")) return "short_plantar";
  if (starts("CalcaneoNavicularPlantar")) return "spring";
  return "other";
}

void check_names(ImportReport& r, const std::string& what, const std::vector<std::string>& expected,
                 const std::vector<std::string>& got, const std::string& side,
                 const std::string& ref) {
  std::set<std::string> want, have(got.begin(), got.end());
  for (const std::string& e : expected) want.insert(e + "_" + side);
  std::string missing, extra;
  for (const std::string& w : want)
    if (!have.count(w)) missing += (missing.empty() ? "" : ", ") + w;
  for (const std::string& h : have)
    if (!want.count(h)) extra += (extra.empty() ? "" : ", ") + h;
  if (missing.empty() && extra.empty())
    r.checks.push_back("ok: " + std::to_string(got.size()) + " " + what + ", as " + ref);
  else
    r.checks.push_back("MISMATCH: " + std::to_string(got.size()) + " " + what + " instead of the " +
                       std::to_string(want.size()) + " of " + ref +
                       (missing.empty() ? "" : "; missing: " + missing) +
                       (extra.empty() ? "" : "; extra: " + extra));
}

// ---------------------------------------------------------------------------------------------
// The importer.

class Importer {
 public:
  Importer(const std::string& path, const OsimImportOptions& opt, bool whole_body)
      : opt_(opt), whole_body_(whole_body) {
    src_.file = path;
    src_.file_name = fs::path(path).filename().string();
    root_ = opt.root.empty() ? "tibia_" + opt.side : opt.root;
  }

  ImportResult run();

 private:
  ImportResult run_whole_body();
  void insert_sections(toml::table& d) const;
  void load();
  void read_joints();
  void select_subsystem();
  void import_bodies_and_joints();
  void select_whole_body();
  void import_whole_body_joints();
  toml::table whole_body_joint(const Joint& j, const JointFrame& parent, const JointFrame& child);
  toml::array custom_transform(const Joint& j, std::vector<std::string>& used, std::string& note);
  void add_whole_body_coordinate(const Coord& c, const std::string& joint, const std::string& defaults);
  void import_actuator(pugi::xml_node force);
  toml::table moving_point(pugi::xml_node p, const std::string& body, pugi::xml_node force);
  void import_wrap_objects();
  void import_forces();
  bool import_path(pugi::xml_node force, toml::table& out);
  void import_muscle(pugi::xml_node force);
  void import_ligament(pugi::xml_node force);
  void import_contact(pugi::xml_node force);
  void scan_other_sets();
  bool touches_subsystem(pugi::xml_node n) const;
  bool is_foot_body(const std::string& b) const { return bodies_.count(b) && b != root_; }
  bool in_subsystem(const std::string& b) const {
    return bodies_.count(b) || (!frame_.empty() && b == frame_);
  }
  std::string note_source(pugi::xml_node n) const {
    return src_.file_name + " " + std::string(n.name()) + " " + n.attribute("name").value();
  }

  OsimImportOptions opt_;
  bool whole_body_ = false;  // the whole model (docs/opensim-import.md "Whole-body models")
  Source src_;
  std::string root_;
  pugi::xml_document xml_;
  pugi::xml_node model_;
  std::map<std::string, pugi::xml_node> body_nodes_;
  std::vector<Joint> joints_;
  std::set<std::string> bodies_;          // root and descendants
  std::vector<std::string> body_order_;   // topological
  std::vector<const Joint*> tree_joints_;  // joints inside the subsystem, topological
  const Joint* root_joint_ = nullptr;     // the root's parent joint (replaced by the rig)
  std::string frame_;                     // the root's parent body, kept as a massless frame
  std::set<std::string> coordinate_names_;
  std::set<std::string> cylinders_;
  std::map<std::string, pugi::xml_node> contact_geometry_;
  std::set<std::string> used_geometry_;
  std::optional<double> floor_height_;
  std::string floor_name_;

  toml::array bodies_out_, frames_out_, joints_out_, coords_out_, cylinders_out_, spheres_out_,
      ligaments_out_, muscles_out_, fasciae_out_, actuators_out_;
  std::optional<toml::table> fascia_out_;
  int moving_locations_ignored_ = 0;
  std::set<std::string> unknown_contact_properties_;  // of SmoothSphereHalfSpaceForce  // <location> of MovingPathPoints (OpenSim overwrites it)
  std::set<std::string> moving_coordinates_;  // coordinates moving path points depend on
  std::vector<std::string> muscle_names_, ligament_names_, sphere_names_;
  ImportReport report_;
};

void Importer::load() {
  if (!fs::exists(src_.file)) fail(src_, "", "", "cannot read file: no such file");
  // Only a regular file of bounded size (io/input_file.hpp), parsed from memory.
  const std::string text = read_input_file(src_.file, src_.file);
  const pugi::xml_parse_result ok = xml_.load_buffer(text.data(), text.size());
  if (!ok)
    fail(src_, "", "", std::string("XML parse error: ") + ok.description() + " at byte offset " +
                           std::to_string(ok.offset));
  pugi::xml_node doc = xml_.child("OpenSimDocument");
  if (!doc) fail(src_, "/OpenSimDocument", "", "missing element (not an OpenSim model file)");
  const std::string version = doc.attribute("Version").value();
  long v = 0;
  std::from_chars(version.data(), version.data() + version.size(), v);
  if (v < 40000)
    fail(src_, "/OpenSimDocument/@Version", dq(version),
         "an OpenSim 4.x model (Version >= 40000) is required");
  model_ = require_child(src_, doc, "Model");
  for (pugi::xml_node b : element_children(require_child(src_, require_child(src_, model_, "BodySet"),
                                                          "objects"))) {
    if (std::string(b.name()) != "Body")
      fail(src_, xpath(b), "", "unsupported element in BodySet (expected Body)");
    body_nodes_[b.attribute("name").value()] = b;
  }
}

void Importer::read_joints() {
  pugi::xml_node objs = require_child(src_, require_child(src_, model_, "JointSet"), "objects");
  for (pugi::xml_node jn : element_children(objs)) {
    Joint j;
    j.name = jn.attribute("name").value();
    j.type = jn.name();
    j.node = jn;
    joints_.push_back(j);
  }
}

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

void Importer::import_bodies_and_joints() {
  std::map<std::string, int> visuals;  // attached geometry of the subsystem, by type
  for (const std::string& b : body_order_) {
    pugi::xml_node n = body_nodes_.at(b);
    for (pugi::xml_node g : element_children(n.child("attached_geometry"))) visuals[g.name()]++;
    const auto inertia = numbers_of(src_, require_child(src_, n, "inertia"), 6);
    bodies_out_.push_back(toml::table{{"name", b},
                                      {"mass", child_number(src_, n, "mass")},
                                      {"com", to_array(child_vec3(src_, n, "mass_center"))},
                                      {"inertia", to_array(inertia)},
                                      {"source", note_source(n)}});
  }
  if (!visuals.empty()) {
    std::string list;
    for (const auto& [type, n] : visuals) list += (list.empty() ? "" : ", ") + std::to_string(n) + " " + type;
    report_.notes.push_back("visual geometry of the subsystem bodies (attached_geometry) is not "
                            "imported: " + list);
  }
  // The rig replaces the root's parent joint (D'Hondt et al. 2024 model; D'Hondt et al. 2024 static
  // tests).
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
  auto add_coordinate = [&](const Coord& c, const std::string& joint) {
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
  };
  // The root's parent joint, inverted: the frame (femur) hangs on the root (tibia).
  if (!frame_.empty()) {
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
    add_coordinate(k.coord, k.name);
  }
  for (const Joint* jp : tree_joints_) {
    Joint j = *jp;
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
      add_coordinate(j.coord, j.name);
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
  for (const std::string& b : body_order_) {
    pugi::xml_node n = body_nodes_.at(b);
    const auto inertia = numbers_of(src_, require_child(src_, n, "inertia"), 6);
    bodies_out_.push_back(toml::table{{"name", b},
                                      {"mass", child_number(src_, n, "mass")},
                                      {"com", to_array(child_vec3(src_, n, "mass_center"))},
                                      {"inertia", to_array(inertia)},
                                      {"source", note_source(n)}});
  }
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

// ActivationCoordinateActuator: coordinate, optimal_force, activation_time_constant, controls.
void Importer::import_actuator(pugi::xml_node f) {
  const std::string name = f.attribute("name").value();
  const std::string coord = last_component(child_text(src_, f, "coordinate"));
  if (!coordinate_names_.count(coord))
    fail(src_, xpath(f.child("coordinate")), dq(coord), "no coordinate of that name");
  actuators_out_.push_back(toml::table{
      {"name", name},
      {"coordinate", coord},
      {"optimal_force", child_number(src_, f, "optimal_force")},
      {"activation_time", child_number(src_, f, "activation_time_constant")},
      {"min_control", child_number(src_, f, "min_control")},
      {"max_control", child_number(src_, f, "max_control")},
      {"source", note_source(f) + " (default_activation not imported)"}});
}

// A MovingPathPoint: x, y, z functions (absent: OpenSim's Constant 0) of one coordinate
// (OpenSim requires the same coordinate for the three; a component without a coordinate
// socket is evaluated at 0, so it must be a constant).
toml::table Importer::moving_point(pugi::xml_node p, const std::string& body, pugi::xml_node force) {
  const std::string label = element_label(p) + " of " + element_label(force);
  toml::table moving;
  std::string coord;
  for (const char* axis : {"x", "y", "z"}) {
    const std::string fkey = std::string(axis) + "_location";
    pugi::xml_node holder = p.child(fkey.c_str());
    toml::table f{{"type", "constant"}, {"value", 0.0}};
    if (holder) {
      const auto fn = element_children(holder);
      if (fn.size() != 1) fail(src_, xpath(holder), "", "expected exactly one function");
      f = osim_function(src_, fn[0], /*spline_ok=*/true, fkey + " of " + label);
    }
    const std::string socket = "socket_" + std::string(axis) + "_coordinate";
    const std::string c = last_component(trim(p.child_value(socket.c_str())));
    if (c.empty()) {
      if (f["type"].value_or(std::string()) != "constant")
        fail(src_, xpath(p), "", label + ": " + fkey + " is not a constant but has no " + socket);
    } else {
      if (!coordinate_names_.count(c))
        fail(src_, xpath(p.child(socket.c_str())), dq(c), "no coordinate of that name");
      if (!coord.empty() && c != coord)
        fail(src_, xpath(p), "", label + ": x, y and z depend on different coordinates (" + coord +
                                     ", " + c + "); OpenSim requires one");
      coord = c;
    }
    moving.insert(axis, std::move(f));
  }
  if (p.child("location")) ++moving_locations_ignored_;
  toml::table pt{{"body", body}};
  if (coord.empty()) {  // three constants: a fixed point
    V3 loc{};
    for (int i = 0; i < 3; ++i) {
      const toml::table& f = *moving[std::string(1, "xyz"[i])].as_table();
      loc[i] = f["value"].value_or(0.0) * f["scale"].value_or(1.0);
    }
    pt.insert("location", to_array(loc));
    return pt;
  }
  moving_coordinates_.insert(coord);
  moving.insert("coordinate", coord);
  pt.insert("moving", std::move(moving));
  return pt;
}

void Importer::import_wrap_objects() {
  std::vector<std::string> owners = body_order_;
  if (!frame_.empty()) owners.push_back(frame_);
  for (const std::string& b : owners) {
    pugi::xml_node set = body_nodes_.at(b).child("WrapObjectSet").child("objects");
    for (pugi::xml_node w : element_children(set)) {
      if (std::string(w.name()) != "WrapCylinder") {
        report_.unsupported.push_back(unsupported_text(w, "only WrapCylinder is supported"));
        continue;
      }
      std::string q = child_text(src_, w, "quadrant");
      if (q == "x" || q == "y") q = "+" + q;
      if (q != "all" && q != "+x" && q != "-x" && q != "+y" && q != "-y")
        fail(src_, xpath(w.child("quadrant")), dq(q),
             "quadrant must be all, +x, -x, +y or -y for a cylinder");
      const std::string name = w.attribute("name").value();
      V3 rot = child_vec3(src_, w, "xyz_body_rotation");
      for (double& x : rot) x = x == 0.0 ? 0.0 : x;  // "-0" -> 0
      cylinders_out_.push_back(toml::table{{"name", name},
                                           {"body", b},
                                           {"translation", to_array(child_vec3(src_, w, "translation"))},
                                           {"rotation", to_array(rot)},
                                           {"radius", child_number(src_, w, "radius")},
                                           {"length", child_number(src_, w, "length")},
                                           {"quadrant", q},
                                           {"source", note_source(w) + " on " + b}});
      cylinders_.insert(name);
    }
  }
}

// Path points and wraps of a GeometryPath. Returns false (and reports) if the path cannot be
// represented; then the element is not imported.
bool Importer::import_path(pugi::xml_node force, toml::table& out) {
  pugi::xml_node gp = force.child("GeometryPath");
  pugi::xml_node pts = require_child(src_, require_child(src_, gp, "PathPointSet"), "objects");
  toml::array path;
  bool ok = true;
  const auto points = element_children(pts);
  for (pugi::xml_node p : points) {
    const std::string type = p.name();
    const bool moving = type == "MovingPathPoint" && whole_body_;  // tibia-foot: unsupported
    if (type != "PathPoint" && type != "ConditionalPathPoint" && !moving) {
      report_.unsupported.push_back(unsupported_text(
          p, "on the path of " + element_label(force) + " (not imported)"));
      ok = false;
      continue;
    }
    const std::string body = body_of_frame_path(src_, require_child(src_, p, "socket_parent_frame"));
    if (!in_subsystem(body)) {
      report_.unsupported.push_back(unsupported_text(
          p, "on body " + body + " outside the subsystem, on the path of " + element_label(force) +
                 " (not imported)"));
      ok = false;
      continue;
    }
    if (moving) {
      path.push_back(moving_point(p, body, force));
      continue;
    }
    toml::table pt{{"body", body}, {"location", to_array(child_vec3(src_, p, "location"))}};
    if (type == "ConditionalPathPoint") {
      std::string coord;
      if (pugi::xml_node sc = p.child("socket_coordinate"))
        coord = last_component(trim(sc.text().get()));
      else
        coord = child_text(src_, p, "coordinate");
      if (!coordinate_names_.count(coord))
        fail(src_, xpath(p), dq(coord), "condition coordinate is not in the subsystem");
      const auto r = numbers_of(src_, require_child(src_, p, "range"), 2);
      pt.insert("condition", toml::table{{"coordinate", coord}, {"range", toml::array{r[0], r[1]}}});
    }
    path.push_back(std::move(pt));
  }
  toml::array wraps;
  for (pugi::xml_node w : element_children(gp.child("PathWrapSet").child("objects"))) {
    if (std::string(w.name()) != "PathWrap") {
      report_.unsupported.push_back(unsupported_text(w, "on the path of " + element_label(force)));
      ok = false;
      continue;
    }
    const std::string obj = child_text(src_, w, "wrap_object");
    if (!cylinders_.count(obj)) {
      report_.unsupported.push_back(unsupported_text(
          w, "wrap object " + obj + " is not an imported WrapCylinder, on the path of " +
                 element_label(force) + " (not imported)"));
      ok = false;
      continue;
    }
    const auto r = numbers_of(src_, require_child(src_, w, "range"), 2);
    const std::string rtext = trim(w.child_value("range"));
    if (r[0] != std::floor(r[0]) || r[1] != std::floor(r[1]))
      fail(src_, xpath(w.child("range")), dq(rtext), "range must be two integers");
    std::int64_t first = static_cast<std::int64_t>(r[0]), last = static_cast<std::int64_t>(r[1]);
    const auto n = static_cast<std::int64_t>(points.size());
    if (first == -1 && last == -1) {  // OpenSim: the whole path
      first = 1;
      last = n;
    }
    if (first < 1 || last > n || first >= last)
      fail(src_, xpath(w.child("range")), dq(rtext),
           "range must be 1-based path point indices i < j <= " + std::to_string(n));
    wraps.push_back(toml::table{{"cylinder", obj}, {"range", toml::array{first - 1, last - 1}}});
  }
  if (!ok) return false;
  if (path.size() < 2) fail(src_, xpath(pts), "", "a path needs at least 2 points");
  out.insert("path", std::move(path));
  if (!wraps.empty()) out.insert("wraps", std::move(wraps));
  return true;
}

void Importer::import_muscle(pugi::xml_node f) {
  const std::string name = f.attribute("name").value();
  const double lopt = child_number(src_, f, "optimal_fiber_length");
  double vmax_norm = 10.0;
  std::string vnote = "max_contraction_velocity absent: OpenSim default 10 l_opt/s";
  if (f.child("max_contraction_velocity")) {
    vmax_norm = child_number(src_, f, "max_contraction_velocity");
    vnote = "max_contraction_velocity " + format_float(vmax_norm) + " l_opt/s";
  }
  toml::table m{{"name", name},
                {"max_isometric_force", child_number(src_, f, "max_isometric_force")},
                {"optimal_fiber_length", lopt},
                {"tendon_slack_length", child_number(src_, f, "tendon_slack_length")},
                {"pennation_at_optimal", child_number(src_, f, "pennation_angle_at_optimal")},
                {"max_contraction_velocity", vmax_norm * lopt},
                {"tendon_stiffness", 35.0},
                {"passive_shift", 1.0},
                {"passive_scale", 1.0},
                {"strength", 1.0}};
  if (!import_path(f, m)) return;
  std::string source = note_source(f) + "; " + vnote +
                       "; not in the .osim, importer values: tendon_stiffness 35, passive_shift "
                       "1, passive_scale 1, strength 1 (De Groote et al. 2016 without shifts)";
  if (whole_body_)
    source += "; read as the De Groote et al. (2016) model, the other " + std::string(f.name()) +
              " properties (curve parameters, time constants) are not used (De Groote et al. 2016; docs/gait.md)";
  m.insert("source", source);
  muscles_out_.push_back(std::move(m));
  muscle_names_.push_back(name);
}

void Importer::import_ligament(pugi::xml_node f) {
  const std::string name = f.attribute("name").value();
  const bool fascia = name.rfind("PlantarFascia", 0) == 0;
  const double pcsa = child_number(src_, f, "pcsa_force");
  toml::table l{{"name", name},
                {"group", fascia ? "plantar_fascia" : ligament_group(name)},
                {"slack_length", child_number(src_, f, "resting_length")},
                {"area", pcsa / 1e6},
                {"law", fascia ? "PlantarFasciaNatali2010" : "LigamentGefen2002Exponential"}};
  if (!import_path(f, l)) return;
  l.insert("source",
           note_source(f) + "; D'Hondt convention: pcsa_force " + format_float(pcsa) +
               " = cross-section in mm^2 -> area in m^2 (/1e6), resting_length = slack length; "
               "force_length_curve not imported, the law is chosen by name (importer: PredSim "
               "default " +
               (fascia ? "plantarFasciaNatali2010" : "ligamentGefen2002") +
               ", PS DefaultSettings/getDefaultSettings.m)");
  if (fascia && whole_body_) {
    fasciae_out_.push_back(std::move(l));
  } else if (fascia) {
    if (fascia_out_) {
      report_.unsupported.push_back(unsupported_text(f, "a second plantar fascia (not imported)"));
      return;
    }
    fascia_out_ = std::move(l);
  } else {
    ligaments_out_.push_back(std::move(l));
  }
  ligament_names_.push_back(name);
}

void Importer::import_contact(pugi::xml_node f) {
  const std::string sphere = last_component(child_text(src_, f, "socket_sphere"));
  const std::string half = last_component(child_text(src_, f, "socket_half_space"));
  if (!contact_geometry_.count(sphere))
    fail(src_, xpath(f.child("socket_sphere")), dq(sphere), "no such contact geometry");
  if (!contact_geometry_.count(half))
    fail(src_, xpath(f.child("socket_half_space")), dq(half), "no such contact geometry");
  pugi::xml_node s = contact_geometry_.at(sphere), h = contact_geometry_.at(half);
  const std::string body = body_of_frame_path(src_, require_child(src_, s, "socket_frame"));
  if (!bodies_.count(body)) {
    report_.ignored[f.name()]++;
    return;
  }
  if (std::string(s.name()) != "ContactSphere" || std::string(h.name()) != "ContactHalfSpace") {
    report_.unsupported.push_back(unsupported_text(
        f, "needs a ContactSphere and a ContactHalfSpace, has " + element_label(s) + " and " +
               element_label(h)));
    return;
  }
  // The floor: a half-space on ground whose x axis is ground -y (orientation 0 0 -pi/2).
  if (body_of_frame_path(src_, require_child(src_, h, "socket_frame")) != "ground")
    fail(src_, xpath(h.child("socket_frame")), dq(trim(h.child_value("socket_frame"))),
         "only a half-space fixed to ground is supported");
  const V3 o = child_vec3(src_, h, "orientation");
  constexpr double kTol = 1e-6;  // the file writes -pi/2 rounded to 9 digits
  if (std::abs(o[0]) > kTol || std::abs(o[1]) > kTol || std::abs(o[2] + kPi / 2) > kTol)
    fail(src_, xpath(h.child("orientation")), dq(trim(h.child_value("orientation"))),
         "only the floor y < height (orientation 0 0 -pi/2, to 1e-6 rad) is supported");
  // Whole body: an absent location is OpenSim's default (0, 0, 0) (gait1018.osim has none).
  const double height =
      whole_body_ && !h.child("location") ? 0.0 : child_vec3(src_, h, "location")[1];
  if (whole_body_ && !h.child("location") && !floor_height_)
    report_.notes.push_back("ContactHalfSpace " + std::string(h.attribute("name").value()) +
                            ": no location, OpenSim default (0, 0, 0)");
  if (floor_height_ && *floor_height_ != height)
    fail(src_, xpath(h), "", "two different floors (half-spaces) on the subsystem");
  if (!floor_height_)
    report_.notes.push_back("ContactHalfSpace " + std::string(h.attribute("name").value()) +
                            ": orientation z = " + format_float(o[2]) +
                            " rad taken as -pi/2 (difference " + format_float(o[2] + kPi / 2) +
                            " rad); height = location y");
  floor_height_ = height;
  floor_name_ = h.attribute("name").value();
  used_geometry_.insert(sphere);
  used_geometry_.insert(half);

  toml::table params;
  const char* required[] = {"stiffness",        "dissipation",         "static_friction",
                            "dynamic_friction", "viscous_friction", "transition_velocity"};
  for (const char* p : required) params.insert(p, child_number(src_, f, p));
  struct Default {
    const char* name;
    double value;
  };
  // OpenSim SmoothSphereHalfSpaceForce::constructProperties (OpenSim's defaults).
  const Default defaults[] = {
      {"constant_contact_force", 1e-5}, {"hertz_smoothing", 300.0}, {"hunt_crossley_smoothing", 50.0}};
  std::string absent;
  for (const Default& d : defaults) {
    if (f.child(d.name)) {
      params.insert(d.name, child_number(src_, f, d.name));
    } else {
      params.insert(d.name, d.value);
      absent += (absent.empty() ? "" : ", ") + std::string(d.name) + " " + format_float(d.value);
    }
  }
  std::string src = note_source(f) + " with " + std::string(s.name()) + " " + sphere + " and " +
                    std::string(h.name()) + " " + half;
  // Elements that are no property of OpenSim 4's SmoothSphereHalfSpaceForce (OpenSim ignores
  // them with a warning), e.g. gait1018's derivative_smoothing.
  if (whole_body_) {
    static const std::set<std::string> kKnown = {
        "socket_sphere",    "socket_half_space",   "stiffness",          "dissipation",
        "static_friction",  "dynamic_friction",    "viscous_friction",   "transition_velocity",
        "constant_contact_force", "hertz_smoothing", "hunt_crossley_smoothing", "appliesForce",
        "Appearance",       "force_visualization_radius", "force_visualization_scale_factor"};
    std::string unknown;
    for (pugi::xml_node c : element_children(f))
      if (!kKnown.count(c.name())) unknown += (unknown.empty() ? "" : ", ") + std::string(c.name());
    if (!unknown.empty()) {
      src += "; not OpenSim 4 properties, ignored as OpenSim ignores them: " + unknown;
      unknown_contact_properties_.insert(unknown);
    }
  }
  if (!absent.empty())
    src += "; absent in the .osim, OpenSim defaults (opensim-core "
           "SmoothSphereHalfSpaceForce.cpp constructProperties): " + absent;
  spheres_out_.push_back(toml::table{{"name", sphere},
                                     {"body", body},
                                     {"center", to_array(child_vec3(src_, s, "location"))},
                                     {"radius", child_number(src_, s, "radius")},
                                     {"in_static_tests", true},
                                     {"law", "SmoothHuntCrossleyContact"},
                                     {"parameters", std::move(params)},
                                     {"source", src}});
  sphere_names_.push_back(sphere);
}

// Does an element refer to a subsystem body or coordinate (by name or by a path ending in it)?
bool Importer::touches_subsystem(pugi::xml_node n) const {
  bool hit = false;
  std::function<void(pugi::xml_node)> walk = [&](pugi::xml_node x) {
    for (pugi::xml_node c : x.children()) {
      if (hit) return;
      if (c.type() == pugi::node_pcdata) {
        for (const std::string& w : split_ws(c.value())) {
          const std::string last = last_component(w);
          if (bodies_.count(last) || coordinate_names_.count(last))
            hit = true;
        }
      } else if (c.type() == pugi::node_element) {
        walk(c);
      }
    }
  };
  walk(n);
  return hit;
}

void Importer::import_forces() {
  // Contact geometry by name.
  if (pugi::xml_node cg = model_.child("ContactGeometrySet"))
    for (pugi::xml_node g : element_children(cg.child("objects")))
      contact_geometry_[g.attribute("name").value()] = g;

  pugi::xml_node objs = require_child(src_, require_child(src_, model_, "ForceSet"), "objects");
  const std::set<std::string> muscle_types = {"Thelen2003Muscle", "Millard2012EquilibriumMuscle",
                                              "DeGrooteFregly2016Muscle"};
  for (pugi::xml_node f : element_children(objs)) {
    const std::string type = f.name();
    if (whole_body_) {
      if (f.child("GeometryPath") && muscle_types.count(type))
        import_muscle(f);
      else if (f.child("GeometryPath") && type == "Ligament")
        import_ligament(f);
      else if (type == "SmoothSphereHalfSpaceForce")
        import_contact(f);
      else if (type == "ActivationCoordinateActuator")
        import_actuator(f);
      else
        report_.unsupported.push_back(unsupported_text(f, "force (not imported)"));
      continue;
    }
    if (pugi::xml_node gp = f.child("GeometryPath")) {
      bool on_foot = false;
      for (pugi::xml_node p : element_children(gp.child("PathPointSet").child("objects")))
        if (pugi::xml_node s = p.child("socket_parent_frame"))
          on_foot = on_foot || is_foot_body(last_component(trim(s.text().get())));
      if (!on_foot) {
        report_.ignored[type]++;
      } else if (muscle_types.count(type)) {
        import_muscle(f);
      } else if (type == "Ligament") {
        import_ligament(f);
      } else {
        report_.unsupported.push_back(unsupported_text(f, "path force on the foot (not imported)"));
      }
    } else if (type == "SmoothSphereHalfSpaceForce") {
      import_contact(f);
    } else if (touches_subsystem(f)) {
      report_.unsupported.push_back(unsupported_text(f, "force on the subsystem (not imported)"));
    } else {
      report_.ignored[type]++;
    }
  }
  // Contact geometry on the subsystem that no imported force uses.
  for (const auto& [name, g] : contact_geometry_) {
    if (used_geometry_.count(name)) continue;
    pugi::xml_node sf = g.child("socket_frame");
    const std::string body = sf ? last_component(trim(sf.text().get())) : "";
    if (bodies_.count(body))
      report_.not_imported.push_back(element_label(g) + " at " + xpath(g) +
                                     ": contact geometry without an imported contact force");
    else
      report_.ignored[g.name()]++;
  }
}

void Importer::scan_other_sets() {
  if (pugi::xml_node ms = model_.child("MarkerSet")) {
    std::string names;
    int count = 0;
    for (pugi::xml_node m : element_children(ms.child("objects"))) {
      pugi::xml_node s = m.child("socket_parent_frame");
      const std::string body = s ? last_component(trim(s.text().get())) : "";
      if (in_subsystem(body)) {
        names += (names.empty() ? "" : ", ") + std::string(m.attribute("name").value()) + " (" +
                 body + ")";
        ++count;
      } else {
        report_.ignored[m.name()]++;
      }
    }
    if (count)
      report_.not_imported.push_back(
          std::to_string(count) +
          (whole_body_ ? " MarkerSet markers (no counterpart in footbench-model-1): "
                       : " MarkerSet markers on the subsystem (no counterpart in footbench-model-1; "
                         "stations come from the settings): ") +
          names);
  }
  if (pugi::xml_node cs = model_.child("ConstraintSet"))
    for (pugi::xml_node c : element_children(cs.child("objects"))) {
      if (touches_subsystem(c))
        report_.unsupported.push_back(unsupported_text(c, "constraint on the subsystem"));
      else
        report_.ignored[c.name()]++;
    }
  if (pugi::xml_node cs = model_.child("ControllerSet"))
    for (pugi::xml_node c : element_children(cs.child("objects"))) report_.ignored[c.name()]++;
  if (pugi::xml_node ps = model_.child("ProbeSet"))
    for (pugi::xml_node c : element_children(ps.child("objects"))) report_.ignored[c.name()]++;
  for (pugi::xml_node c : element_children(model_.child("ComponentSet").child("objects")))
    report_.unsupported.push_back(unsupported_text(c, "components are not imported"));
}

ImportResult Importer::run() {
  load();
  read_joints();
  if (whole_body_) return run_whole_body();
  select_subsystem();
  import_bodies_and_joints();
  import_wrap_objects();
  import_forces();
  scan_other_sets();

  const std::string& side = opt_.side;
  check_names(report_, "muscles with a path point on a foot body", kExpectedMuscles, muscle_names_,
              side, "the published D'Hondt et al. 2024 model");
  std::vector<std::string> ligs = kExpectedLigaments;
  ligs.push_back("PlantarFascia");
  check_names(report_, "ligaments (12 midtarsal bundles and the plantar fascia)", ligs,
              ligament_names_, side, "the published D'Hondt et al. 2024 model");
  check_names(report_, "contact spheres", kExpectedSpheres, sphere_names_, side,
              "the published D'Hondt et al. 2024 model");

  ImportResult r;
  toml::table& d = r.document;
  const std::string model_name = model_.attribute("name").value();
  d.insert("format", "footbench-model-1");
  d.insert("name", model_name + ": " + root_ + " subsystem");
  d.insert("source", "OpenSim model " + model_name + " (" + src_.file_name + "): " + root_ +
                         " and its descendants, imported by footbench import-osim "
                         "(docs/opensim-import.md)");
  d.insert("gravity", to_array(child_vec3(src_, model_, "gravity")));
  insert_sections(d);
  r.report = report_;
  return r;
}

// The imported sections of the document (the writer orders them as the format does).
void Importer::insert_sections(toml::table& d) const {
  d.insert("bodies", bodies_out_);
  if (!frames_out_.empty()) d.insert("frames", frames_out_);
  d.insert("joints", joints_out_);
  d.insert("coordinates", coords_out_);
  if (!cylinders_out_.empty()) d.insert("wrap_cylinders", cylinders_out_);
  if (floor_height_)
    d.insert("floor", toml::table{{"height", *floor_height_},
                                  {"source", src_.file_name + " ContactHalfSpace " + floor_name_ +
                                                 " on ground (solid y < height)"}});
  if (!spheres_out_.empty()) d.insert("contact_spheres", spheres_out_);
  if (fascia_out_) d.insert("plantar_fascia", *fascia_out_);        // tibia-foot: one table
  if (!fasciae_out_.empty()) d.insert("plantar_fascia", fasciae_out_);  // whole body: one per foot
  if (!ligaments_out_.empty()) d.insert("ligaments", ligaments_out_);
  if (!muscles_out_.empty()) d.insert("muscles", muscles_out_);
  if (!actuators_out_.empty()) d.insert("actuators", actuators_out_);
}

ImportResult Importer::run_whole_body() {
  select_whole_body();
  import_whole_body_joints();
  import_wrap_objects();
  import_forces();
  scan_other_sets();

  std::map<std::string, int> visuals;  // attached geometry, by type
  for (const std::string& b : body_order_)
    for (pugi::xml_node g : element_children(body_nodes_.at(b).child("attached_geometry")))
      visuals[g.name()]++;
  if (!visuals.empty()) {
    std::string list;
    for (const auto& [type, n] : visuals) list += (list.empty() ? "" : ", ") + std::to_string(n) + " " + type;
    report_.notes.push_back("visual geometry (attached_geometry) is not imported: " + list);
  }
  if (moving_locations_ignored_ > 0)
    report_.notes.push_back(std::to_string(moving_locations_ignored_) +
                            " MovingPathPoint <location> elements ignored (OpenSim overwrites them: "
                            "the point is its x, y, z functions)");
  if (!moving_coordinates_.empty()) {
    std::string list;
    for (const std::string& c : moving_coordinates_) list += (list.empty() ? "" : ", ") + c;
    report_.notes.push_back("MovingPathPoint functions are evaluated at the coordinate value; OpenSim "
                            "4 clamps it to the coordinate range first (MovingPathPoint::getLocation), "
                            "so the two differ outside the range of " + list);
  }
  for (const std::string& u : unknown_contact_properties_)
    report_.notes.push_back("SmoothSphereHalfSpaceForce elements that are no OpenSim 4 property, "
                            "ignored (as OpenSim ignores them): " + u);
  std::ostringstream counts;
  counts << "imported: " << bodies_out_.size() << " bodies, " << joints_out_.size() << " joints, "
         << coords_out_.size() << " coordinates, " << muscles_out_.size() << " muscles, "
         << fasciae_out_.size() << " plantar fasciae, " << ligaments_out_.size() << " ligaments, "
         << spheres_out_.size() << " contact spheres, " << actuators_out_.size() << " actuators, "
         << cylinders_out_.size() << " wrap cylinders";
  report_.notes.insert(report_.notes.begin(), counts.str());

  ImportResult r;
  toml::table& d = r.document;
  const std::string model_name = model_.attribute("name").value();
  d.insert("format", "footbench-model-1");
  d.insert("name", model_name + ": whole body");
  d.insert("source", "OpenSim model " + model_name + " (" + src_.file_name +
                         "): the whole model, imported by footbench import-osim "
                         "(docs/opensim-import.md)");
  if (model_.child("gravity")) {
    d.insert("gravity", to_array(child_vec3(src_, model_, "gravity")));
  } else {
    d.insert("gravity", to_array(V3{0, -9.80665, 0}));
    report_.notes.push_back("no <gravity>: OpenSim default (0, -9.80665, 0) m/s^2");
  }
  insert_sections(d);
  r.report = report_;
  return r;
}

// ---------------------------------------------------------------------------------------------
// Settings overlay.

std::string node_text(const toml::node& v) {
  if (auto s = v.as_string()) return dq(s->get());
  std::ostringstream o;
  v.visit([&](const auto& x) { o << x; });
  return o.str();
}

std::string entry_name_label(const std::string& section, const toml::table& t, std::size_t i) {
  if (auto n = t["name"].value<std::string>()) return section + "[" + *n + "]";
  return section + "[" + std::to_string(i) + "]";
}

void merge_source(toml::table& into, const toml::node& v, const std::string& file,
                  const std::string& key) {
  if (!v.is_string()) throw InputError(file, key, node_text(v), "source must be a string");
  const std::string add = v.as_string()->get();
  if (auto old = into["source"].value<std::string>())
    into.insert_or_assign("source", *old + " | settings: " + add);
  else
    into.insert_or_assign("source", add);
}

std::set<std::string> document_coordinates(const toml::table& doc) {
  std::set<std::string> out;
  if (const toml::array* a = doc["coordinates"].as_array())
    for (const toml::node& c : *a)
      if (auto n = (*c.as_table())["name"].value<std::string>()) out.insert(*n);
  return out;
}

void merge_table(toml::table& into, const toml::table& from, const ModelSectionSpec& s,
                 const std::string& label, const std::string& file, const toml::table& doc) {
  for (auto&& [k, v] : from) {
    const std::string key(k.str());
    if (key == "name" && s.is_array) continue;
    if (!find_model_key(s, key))
      throw InputError(file, label + "." + key, node_text(v),
                       "unknown key (allowed: " + allowed_keys_text(s) + ")");
    if (key == "source") {
      merge_source(into, v, file, label + ".source");
    } else if (v.is_table() && (key == "parameters" || key == "bounds")) {
      if (!into[key].is_table()) into.insert_or_assign(key, toml::table{});
      toml::table& sub = *into[key].as_table();
      for (auto&& [kk, vv] : *v.as_table()) {
        if (key == "bounds" && !document_coordinates(doc).count(std::string(kk.str())))
          throw InputError(file, label + ".bounds." + std::string(kk.str()), node_text(vv),
                           "no coordinate of that name in the model");
        sub.insert_or_assign(kk.str(), vv);
      }
    } else {
      into.insert_or_assign(key, v);
    }
  }
}

void require_complete(const toml::table& t, const ModelSectionSpec& s, const std::string& label,
                      const std::string& file) {
  std::string missing;
  for (const ModelKeySpec& k : s.keys)
    if (k.required && !t.get(k.key)) missing += (missing.empty() ? "" : ", ") + std::string(k.key);
  if (!missing.empty())
    throw InputError(file, label, "",
                     std::string("matches no ") + s.name + " entry of the import and is not a "
                     "complete new entry (missing: " + missing + ")");
}

}  // namespace

bool ImportReport::has_mismatch() const {
  for (const std::string& c : checks)
    if (c.rfind("MISMATCH", 0) == 0) return true;
  return false;
}

void apply_settings(toml::table& doc, const toml::table& settings, const std::string& file) {
  for (auto&& [k, v] : settings) {
    const std::string key(k.str());
    if (key == "source") {
      merge_source(doc, v, file, "source");
    } else if (key == "name" || key == "gravity") {
      doc.insert_or_assign(key, v);
    } else if (const ModelSectionSpec* s = find_model_section(key)) {
      // A table-or-array section ([plantar_fascia]) follows the form of the import.
      const bool as_array =
          s->is_array || (s->table_or_array && (doc.contains(key) ? doc[key].is_array() : v.is_array()));
      if (s->table_or_array && doc.contains(key) && as_array != v.is_array())
        throw InputError(file, key, "",
                         as_array ? "the import has [[" + key + "]] entries: give [[" + key +
                                        "]] entries matched by name"
                                  : "the import has one [" + key + "] table: give a [" + key +
                                        "] table");
      if (as_array) {
        const toml::array* entries = v.as_array();
        if (!entries || !entries->is_array_of_tables())
          throw InputError(file, key, "", "must be an array of tables ([[" + key + "]])");
        if (!doc[key].is_array()) doc.insert_or_assign(key, toml::array{});
        toml::array& target = *doc[key].as_array();
        for (std::size_t i = 0; i < entries->size(); ++i) {
          const toml::table& e = *entries->get(i)->as_table();
          const std::string label = entry_name_label(key, e, i);
          auto name = e["name"].value<std::string>();
          if (!name)
            throw InputError(file, label + ".name", "", "missing (settings entries match by name)");
          toml::table* match = nullptr;
          for (toml::node& t : target)
            if ((*t.as_table())["name"].value<std::string>() == name) match = t.as_table();
          if (match) {
            merge_table(*match, e, *s, label, file, doc);
          } else {
            toml::table added{{"name", *name}};
            merge_table(added, e, *s, label, file, doc);
            require_complete(added, *s, label, file);
            target.push_back(std::move(added));
          }
        }
      } else {
        const toml::table* t = v.as_table();
        if (!t) throw InputError(file, key, node_text(v), "must be a table ([" + key + "])");
        if (doc[key].is_table()) {
          merge_table(*doc[key].as_table(), *t, *s, key, file, doc);
        } else {
          toml::table added;
          merge_table(added, *t, *s, key, file, doc);
          require_complete(added, *s, key, file);
          doc.insert_or_assign(key, std::move(added));
        }
      }
    } else {
      std::string allowed = "source, name, gravity, import";
      for (const ModelSectionSpec& sec : model_sections()) allowed += ", " + std::string(sec.name);
      throw InputError(file, key, "", "unknown key (allowed: " + allowed + ")");
    }
  }
}

namespace {

// The [import] table of a settings file: how to import (not part of the model).
struct ImportSettings {
  bool whole_body = false;
  toml::array muscle_rules;
};

ImportSettings read_import_settings(const toml::table& settings, const std::string& file) {
  ImportSettings out;
  const toml::node* n = settings.get("import");
  if (!n) return out;
  const toml::table* t = n->as_table();
  if (!t) throw InputError(file, "import", node_text(*n), "must be a table ([import])");
  for (auto&& [k, v] : *t) {
    const std::string key(k.str());
    if (key == "subsystem") {
      const auto s = v.value<std::string>();
      if (!s || (*s != "tibia_foot" && *s != "whole_body"))
        throw InputError(file, "import.subsystem", node_text(v),
                         "must be \"tibia_foot\" (the default) or \"whole_body\"");
      out.whole_body = *s == "whole_body";
    } else if (key == "muscle_rules") {
      const toml::array* a = v.as_array();
      if (!a || !a->is_array_of_tables())
        throw InputError(file, "import.muscle_rules", "", "must be an array of tables ([[import.muscle_rules]])");
      out.muscle_rules = *a;
    } else if (key != "source") {
      throw InputError(file, "import." + key, node_text(v),
                       "unknown key (allowed: subsystem, muscle_rules, source)");
    }
  }
  return out;
}

// [[import.muscle_rules]]: each sets muscle keys of the model format on every imported muscle
// whose name contains one of `name_contains` (PredSim matches muscle names by substring), or on
// all muscles with `all = true`; rules apply in order, before the [[muscles]] entries. A rule that
// matches no muscle is an error. The report lists what each rule set, with its source.
void apply_muscle_rules(toml::table& doc, const toml::array& rules, const std::string& file,
                        ImportReport& report) {
  const ModelSectionSpec& spec = *find_model_section("muscles");
  toml::array* muscles = doc["muscles"].as_array();
  for (std::size_t i = 0; i < rules.size(); ++i) {
    const toml::table& rule = *rules.get(i)->as_table();
    const std::string label = "import.muscle_rules[" + std::to_string(i) + "]";
    std::vector<std::string> contains;
    bool all = false;
    std::string source, settings_text;
    toml::table values;
    for (auto&& [k, v] : rule) {
      const std::string key(k.str());
      if (key == "name_contains") {
        const toml::array* a = v.as_array();
        if (!a || a->empty())
          throw InputError(file, label + ".name_contains", node_text(v), "must be a non-empty array of strings");
        for (const toml::node& e : *a) {
          const auto str = e.value<std::string>();
          if (!str || str->empty())
            throw InputError(file, label + ".name_contains", node_text(v), "must be an array of non-empty strings");
          contains.push_back(*str);
        }
      } else if (key == "all") {
        if (!v.is_boolean() || !v.as_boolean()->get())
          throw InputError(file, label + ".all", node_text(v), "must be true (or leave it out and give name_contains)");
        all = true;
      } else if (key == "source") {
        if (!v.is_string()) throw InputError(file, label + ".source", node_text(v), "must be a string");
        source = v.as_string()->get();
      } else if (key == "name" || key == "path" || key == "wraps" || !find_model_key(spec, key)) {
        throw InputError(file, label + "." + key, node_text(v),
                         "unknown key (allowed: name_contains or all, source, and the muscle keys "
                         "of the model format except name, path, wraps)");
      } else {
        values.insert(key, v);
        const std::string shown = v.is_floating_point() ? format_float(v.as_floating_point()->get())
                                                        : node_text(v);
        settings_text += (settings_text.empty() ? "" : ", ") + key + " = " + shown;
      }
    }
    if (all == !contains.empty())
      throw InputError(file, label, "", "needs exactly one of name_contains and all = true");
    if (values.empty()) throw InputError(file, label, "", "sets no muscle key");
    std::string matched;
    int count = 0;
    if (muscles)
      for (toml::node& m : *muscles) {
        toml::table& t = *m.as_table();
        const std::string name = t["name"].value_or(std::string());
        bool hit = all;
        for (const std::string& c : contains) hit = hit || name.find(c) != std::string::npos;
        if (!hit) continue;
        for (auto&& [k, v] : values) t.insert_or_assign(k, v);
        t.insert_or_assign("source", t["source"].value_or(std::string()) + " | settings: " + label +
                                         ": " + settings_text);
        matched += (matched.empty() ? "" : ", ") + name;
        ++count;
      }
    if (count == 0) throw InputError(file, label, "", "matches no imported muscle");
    report.notes.push_back(label + " (" + (source.empty() ? "no source" : source) + "): " +
                           settings_text + " on " + std::to_string(count) + " muscles" +
                           (all ? "" : ": " + matched));
  }
}

// Every element with a law lists every numeric parameter of it (docs/model-format.md): those the
// .osim and the settings do not give are the law's published values, written out.
void complete_law_parameters(toml::table& doc, const LawDefaults& defaults) {
  for (const char* section : {"plantar_fascia", "ligaments", "contact_spheres", "coordinate_moments"}) {
    toml::node* node = doc.get(section);
    if (!node) continue;
    auto complete = [&](toml::table& element) {
      const std::optional<std::string> law = element["law"].value<std::string>();
      if (!law) return;
      const auto parameters = defaults(section, *law);
      if (parameters.empty()) return;
      if (!element.contains("parameters")) element.insert("parameters", toml::table{});
      toml::table* given = element["parameters"].as_table();
      if (!given) return;  // the validator names a parameters key that is not a table
      for (const auto& [name, value] : parameters)
        if (!given->contains(name)) given->insert(name, value);
    };
    if (toml::table* t = node->as_table()) complete(*t);
    if (toml::array* a = node->as_array())
      for (toml::node& entry : *a)
        if (toml::table* t = entry.as_table()) complete(*t);
  }
}

}  // namespace

ImportResult import_osim(const std::string& osim_path, const OsimImportOptions& options) {
  if (options.side != "r" && options.side != "l")
    throw InputError("", "--side", dq(options.side), "must be r or l");
  toml::table settings;
  if (!options.settings_path.empty()) {
    if (!fs::exists(options.settings_path))
      throw InputError(options.settings_path, "", "", "cannot read file: no such file");
    try {
      settings = toml::parse(read_input_file(options.settings_path, options.settings_path),
                             options.settings_path);
    } catch (const toml::parse_error& e) {
      std::ostringstream where;
      where << "line " << e.source().begin.line << ", column " << e.source().begin.column;
      throw InputError(options.settings_path, where.str(), "", std::string(e.description()));
    }
  }
  const ImportSettings how = read_import_settings(settings, options.settings_path);
  if (how.whole_body && (options.side != "r" || !options.root.empty()))
    throw InputError(options.settings_path, "import.subsystem", "\"whole_body\"",
                     "--side and --root select a tibia-foot subsystem; leave them out");
  Importer imp(osim_path, options, how.whole_body);
  ImportResult r = imp.run();
  if (!options.settings_path.empty()) {
    apply_muscle_rules(r.document, how.muscle_rules, options.settings_path, r.report);
    settings.erase("import");
    apply_settings(r.document, settings, options.settings_path);
  }
  if (options.law_defaults) complete_law_parameters(r.document, options.law_defaults);

  // Header: how the file was made, from what, and the import report.
  auto shown = [](const std::string& p) {
    // Lexical, not canonical: a shared/ folder reached through a symbolic link keeps its name.
    const fs::path base = fs::absolute(FOOTBENCH_SOURCE_DIR).lexically_normal();
    const fs::path abs = fs::absolute(p).lexically_normal();
    const fs::path rel = abs.lexically_relative(base);
    return rel.empty() ? p : rel.generic_string();
  };
  auto file_line = [&](const std::string& what, const std::string& p) {
    std::error_code ec;
    const auto size = fs::file_size(p, ec);
    return what + ": " + shown(p) + " (" + std::to_string(size) + " bytes, SHA-256 " +
           sha256_of_file(p) + ")";
  };
  std::string cmd = "footbench import-osim " + shown(osim_path);
  if (!options.settings_path.empty()) cmd += " --settings " + shown(options.settings_path);
  if (options.side != "r") cmd += " --side " + options.side;
  if (!options.root.empty()) cmd += " --root " + options.root;
  cmd += " --out " + (options.out_path.empty() ? std::string("-") : shown(options.out_path));
  auto& h = r.header;
  h.push_back("GENERATED FILE - do not edit by hand. Made by the footbench OpenSim importer");
  h.push_back("(src/io/osim_import.cpp, docs/opensim-import.md) with, from the repository root:");
  h.push_back("  " + cmd);
  h.push_back(file_line("OpenSim model", osim_path));
  if (!options.settings_path.empty()) h.push_back(file_line("settings", options.settings_path));
  h.push_back("");
  h.push_back("Import report");
  for (const std::string& c : r.report.checks) h.push_back("  check " + c);
  if (r.report.unsupported.empty())
    h.push_back(how.whole_body ? "  unsupported elements: none"
                               : "  unsupported elements on the subsystem: none");
  for (const std::string& u : r.report.unsupported) h.push_back("  " + u);
  for (const std::string& n : r.report.not_imported) h.push_back("  not imported: " + n);
  for (const std::string& n : r.report.notes) h.push_back("  note: " + n);
  std::string ignored;
  int total = 0;
  for (const auto& [type, n] : r.report.ignored) {
    ignored += (ignored.empty() ? "" : ", ") + std::to_string(n) + " " + type;
    total += n;
  }
  if (!how.whole_body)
    h.push_back("  outside the subsystem, ignored: " + std::to_string(total) + " elements (" +
                ignored + ")");
  else if (total > 0)
    h.push_back("  ignored: " + std::to_string(total) + " elements (" + ignored + ")");
  return r;
}

std::string import_osim_to_text(const std::string& osim_path, const OsimImportOptions& options,
                                ImportReport* report) {
  ImportResult r = import_osim(osim_path, options);
  if (report) *report = r.report;
  return write_model_toml(r.document, r.header);
}

}  // namespace footbench
