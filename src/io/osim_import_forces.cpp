// Forces of the OpenSim importer (osim_import_detail.hpp): the walk over the ForceSet, and the
// path forces' pieces (wrap cylinders, path points, moving points, path wraps), ligaments and the
// plantar fascia, and ActivationCoordinateActuators. Muscles: osim_import_muscles.cpp; contact:
// osim_import_contact.cpp.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "io/model_writer.hpp"
#include "io/osim_import_detail.hpp"

namespace footbench::osim_import_detail {

namespace {

// Ligament group from the bundle name (3D FootModel/fitPlantarLigamentMoment.m, D'Hondt et al. 2024
// midtarsal ligaments).
std::string ligament_group(const std::string& name) {
  auto starts = [&](const char* p) { return name.rfind(p, 0) == 0; };
  if (starts("LongPlantar")) return "long_plantar";
  if (starts("CalcaneoCuboidPlantar")) return "short_plantar";
  if (starts("CalcaneoNavicularPlantar")) return "spring";
  return "other";
}

}  // namespace

void Importer::import_forces() {
  read_contact_geometry();
  pugi::xml_node objs = require_child(src_, require_child(src_, model_, "ForceSet"), "objects");
  for (pugi::xml_node f : element_children(objs)) {
    if (whole_body_)
      import_whole_body_force(f);
    else
      import_subsystem_force(f);
  }
  report_unused_contact_geometry();
}

// Whole body: every muscle, ligament, contact force and coordinate actuator.
void Importer::import_whole_body_force(pugi::xml_node f) {
  const std::string type = f.name();
  if (f.child("GeometryPath") && is_muscle_type(type))
    import_muscle(f);
  else if (f.child("GeometryPath") && type == "Ligament")
    import_ligament(f);
  else if (type == "SmoothSphereHalfSpaceForce")
    import_contact(f);
  else if (type == "ActivationCoordinateActuator")
    import_actuator(f);
  else
    report_.unsupported.push_back(unsupported_text(f, "force (not imported)"));
}

// Tibia-foot: the path forces with a point on a foot body, and the contact forces; any other
// force that names a subsystem body or coordinate is reported.
void Importer::import_subsystem_force(pugi::xml_node f) {
  const std::string type = f.name();
  if (pugi::xml_node gp = f.child("GeometryPath")) {
    bool on_foot = false;
    for (pugi::xml_node p : element_children(gp.child("PathPointSet").child("objects")))
      if (pugi::xml_node s = p.child("socket_parent_frame"))
        on_foot = on_foot || is_foot_body(last_component(trim(s.text().get())));
    if (!on_foot) {
      report_.ignored[type]++;
    } else if (is_muscle_type(type)) {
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
    const std::string rtext(trim(w.child_value("range")));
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

}  // namespace footbench::osim_import_detail
