// Contact of the OpenSim importer (osim_import_detail.hpp): SmoothSphereHalfSpaceForce with its
// ContactSphere (a contact sphere of the model format) and its ContactHalfSpace (the floor), and
// the contact geometry no imported force uses.
#include <cmath>
#include <set>
#include <string>

#include "io/model_writer.hpp"
#include "io/osim_import_detail.hpp"

namespace footbench::osim_import_detail {

// Contact geometry by name.
void Importer::read_contact_geometry() {
  if (pugi::xml_node cg = model_.child("ContactGeometrySet"))
    for (pugi::xml_node g : element_children(cg.child("objects")))
      contact_geometry_[g.attribute("name").value()] = g;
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
  read_floor(h);
  used_geometry_.insert(sphere);
  used_geometry_.insert(half);

  std::string absent;
  toml::table params = contact_parameters(f, absent);
  std::string src = note_source(f) + " with " + std::string(s.name()) + " " + sphere + " and " +
                    std::string(h.name()) + " " + half;
  if (whole_body_) {
    const std::string unknown = unknown_contact_elements(f);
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

// The floor: a half-space on ground whose x axis is ground -y (orientation 0 0 -pi/2); every
// contact force of the subsystem must name the same floor height.
void Importer::read_floor(pugi::xml_node h) {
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
}

// The contact law's parameters: the six the file must give, and three with OpenSim's defaults
// when absent (listed in `absent`).
toml::table Importer::contact_parameters(pugi::xml_node f, std::string& absent) const {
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
  for (const Default& d : defaults) {
    if (f.child(d.name)) {
      params.insert(d.name, child_number(src_, f, d.name));
    } else {
      params.insert(d.name, d.value);
      absent += (absent.empty() ? "" : ", ") + std::string(d.name) + " " + format_float(d.value);
    }
  }
  return params;
}

// Elements that are no property of OpenSim 4's SmoothSphereHalfSpaceForce (OpenSim ignores
// them with a warning), e.g. gait1018's derivative_smoothing: their names, or "".
std::string Importer::unknown_contact_elements(pugi::xml_node f) const {
  static const std::set<std::string> kKnown = {
      "socket_sphere",    "socket_half_space",   "stiffness",          "dissipation",
      "static_friction",  "dynamic_friction",    "viscous_friction",   "transition_velocity",
      "constant_contact_force", "hertz_smoothing", "hunt_crossley_smoothing", "appliesForce",
      "Appearance",       "force_visualization_radius", "force_visualization_scale_factor"};
  std::string unknown;
  for (pugi::xml_node c : element_children(f))
    if (!kKnown.count(c.name())) unknown += (unknown.empty() ? "" : ", ") + std::string(c.name());
  return unknown;
}

// Contact geometry on the subsystem that no imported force uses.
void Importer::report_unused_contact_geometry() {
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

}  // namespace footbench::osim_import_detail
