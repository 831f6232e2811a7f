// Private to the OpenSim importer (io/osim_import*.cpp): the XML helpers every part uses, the
// parsed OpenSim pieces, and the Importer whose steps live in the file of what they import:
//   osim_import.cpp           entry (import_osim), the run of both modes, the header, other sets
//   osim_import_xml.cpp       XML helpers, OpenSim functions
//   osim_import_bodies.cpp    bodies, joints, coordinates (tibia-foot subsystem and whole body)
//   osim_import_forces.cpp    the ForceSet walk, wrap cylinders, paths, ligaments, actuators
//   osim_import_muscles.cpp   muscles and [[import.muscle_rules]]
//   osim_import_contact.cpp   contact spheres and the floor
//   osim_import_settings.cpp  the settings overlay, [import], law parameters
#pragma once

#include <array>
#include <cstddef>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <pugixml.hpp>
#include <toml++/toml.h>

#include "io/osim_import.hpp"
#include "util/trim.hpp"

namespace footbench::osim_import_detail {

using V3 = std::array<double, 3>;

constexpr double kPi = 3.14159265358979323846;

// ---------------------------------------------------------------------------------------------
// XML helpers (osim_import_xml.cpp): every failure names the file, the element path and the value.

struct Source {
  std::string file;       // as given (for messages)
  std::string file_name;  // base name (for `source` notes)
};

std::string xpath(pugi::xml_node n);
std::vector<std::string> split_ws(std::string_view s);
std::string dq(std::string_view s);  // "s", quoted for messages
[[noreturn]] void fail(const Source& src, const std::string& where, const std::string& value,
                       const std::string& rule);
std::string element_label(pugi::xml_node n);
std::string unsupported_text(pugi::xml_node n, const std::string& why);
pugi::xml_node require_child(const Source& src, pugi::xml_node n, const char* name);
std::vector<double> numbers_of(const Source& src, pugi::xml_node el, std::size_t count);
double child_number(const Source& src, pugi::xml_node n, const char* name);
V3 child_vec3(const Source& src, pugi::xml_node n, const char* name);
bool child_bool(const Source& src, pugi::xml_node n, const char* name);
std::string child_text(const Source& src, pugi::xml_node n, const char* name);
std::string last_component(std::string_view path);
// "/bodyset/X" -> X, "/ground" -> "ground"; anything else is not supported.
std::string body_of_frame_path(const Source& src, pugi::xml_node socket);
std::vector<pugi::xml_node> element_children(pugi::xml_node n);
toml::array to_array(const V3& v);
toml::array to_array(const std::vector<double>& v);

// An OpenSim Function element as a model-format function table ({type, value | slope, intercept
// | x, y, scale}); a MultiplierFunction's scale multiplies (nested ones too). `context` names the
// user of the function in messages; a SimmSpline is refused unless `spline_ok`.
toml::table osim_function(const Source& src, pugi::xml_node f, bool spline_ok,
                          const std::string& context);

// ---------------------------------------------------------------------------------------------
// Settings (osim_import_settings.cpp, osim_import_muscles.cpp).

// A settings value as text for messages (strings quoted).
std::string node_text(const toml::node& v);

// The [import] table of a settings file: how to import (not part of the model).
struct ImportSettings {
  bool whole_body = false;
  toml::array muscle_rules;
};

ImportSettings read_import_settings(const toml::table& settings, const std::string& file);

// [[import.muscle_rules]] on the imported muscles (osim_import_muscles.cpp).
void apply_muscle_rules(toml::table& doc, const toml::array& rules, const std::string& file,
                        ImportReport& report);

// Every element with a law lists every numeric parameter of it (docs/model-format.md).
void complete_law_parameters(toml::table& doc, const LawDefaults& defaults);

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

// ---------------------------------------------------------------------------------------------
// The importer: one per import; run() reads the file and builds the document's sections.

class Importer {
 public:
  Importer(const std::string& path, const OsimImportOptions& opt, bool whole_body);

  ImportResult run();

 private:
  // osim_import.cpp: the run of each mode.
  ImportResult run_whole_body();
  void check_subsystem_names();
  void report_whole_body_notes();
  void insert_sections(toml::table& d) const;
  void load();
  void read_joints();
  void scan_other_sets();
  bool touches_subsystem(pugi::xml_node n) const;

  // osim_import_bodies.cpp: bodies, joints and coordinates.
  void select_subsystem();
  void import_bodies_and_joints();
  toml::table body_entry(const std::string& b) const;
  void import_subsystem_bodies();
  void add_static_test_rig();
  void add_subsystem_coordinate(const Coord& c, const std::string& joint);
  void import_inverted_root_joint();
  void import_subsystem_joint(const Joint& tree_joint);
  void select_whole_body();
  void import_whole_body_joints();
  toml::table whole_body_joint(const Joint& j, const JointFrame& parent, const JointFrame& child);
  toml::array custom_transform(const Joint& j, std::vector<std::string>& used, std::string& note);
  void add_whole_body_coordinate(const Coord& c, const std::string& joint, const std::string& defaults);

  // osim_import_forces.cpp: the ForceSet, paths, ligaments and actuators.
  void import_forces();
  void import_whole_body_force(pugi::xml_node f);
  void import_subsystem_force(pugi::xml_node f);
  void import_actuator(pugi::xml_node force);
  toml::table moving_point(pugi::xml_node p, const std::string& body, pugi::xml_node force);
  void import_wrap_objects();
  bool import_path(pugi::xml_node force, toml::table& out);
  void import_ligament(pugi::xml_node force);

  // osim_import_muscles.cpp
  static bool is_muscle_type(const std::string& type);
  void import_muscle(pugi::xml_node force);

  // osim_import_contact.cpp: contact spheres on the floor.
  void read_contact_geometry();
  void import_contact(pugi::xml_node force);
  void read_floor(pugi::xml_node half_space);
  toml::table contact_parameters(pugi::xml_node force, std::string& absent) const;
  std::string unknown_contact_elements(pugi::xml_node force) const;
  void report_unused_contact_geometry();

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
  int moving_locations_ignored_ = 0;  // <location> of MovingPathPoints (OpenSim overwrites it)
  std::set<std::string> unknown_contact_properties_;  // of SmoothSphereHalfSpaceForce
  std::set<std::string> moving_coordinates_;  // coordinates moving path points depend on
  std::vector<std::string> muscle_names_, ligament_names_, sphere_names_;
  ImportReport report_;
};

}  // namespace footbench::osim_import_detail
