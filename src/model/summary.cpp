#include "model/summary.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>
#include <numbers>
#include <sstream>

namespace footbench {
namespace {

std::string num(double v, int digits = 6) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

// Concatenation by appending (GCC 12 warns falsely, -Werror=restrict, on "literal" + string).
template <typename... A>
std::string cat(const A&... parts) {
  std::string s;
  ((s += parts), ...);
  return s;
}

std::string vec(const Vec3& v) {
  return cat("(", num(v.x()), ", ", num(v.y()), ", ", num(v.z()), ")");
}

std::string deg(double rad) { return num(rad * 180.0 / std::numbers::pi, 4); }

std::string yes_no(bool b) { return b ? "yes" : "no"; }

std::string law_text(const LawSpec& spec) {
  std::string s = spec.name + "(";
  bool first = true;
  for (const auto& [name, value] : spec.parameters) {
    s += (first ? "" : ", ") + name + "=" + num(value);
    first = false;
  }
  for (const auto& [name, value] : spec.text_parameters) {
    s += (first ? "" : ", ") + name + "=\"" + value + "\"";
    first = false;
  }
  return s + ")";
}

// Columns padded to their widest cell, two spaces apart, indented by two.
class Table {
 public:
  explicit Table(std::vector<std::string> header) { rows_.push_back(std::move(header)); }
  void add(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
  void print(std::ostringstream& out) const {
    std::vector<std::size_t> width;
    for (const auto& r : rows_)
      for (std::size_t c = 0; c < r.size(); ++c) {
        if (width.size() <= c) width.push_back(0);
        width[c] = std::max(width[c], r[c].size());
      }
    for (const auto& r : rows_) {
      std::string line = " ";
      for (std::size_t c = 0; c < r.size(); ++c) {
        line += " " + r[c];
        if (c + 1 < r.size()) line += std::string(width[c] - r[c].size() + 1, ' ');
      }
      while (!line.empty() && line.back() == ' ') line.pop_back();
      out << line << "\n";
    }
  }

 private:
  std::vector<std::vector<std::string>> rows_;
};

// f(q) as text: "q" for the identity, "2*q + 0.1", "0.5", "spline(q, 17 knots)", "0.96*(...)".
std::string function_text(const ScalarFunction& f, const std::string& q) {
  std::string inner;
  switch (f.kind) {
    case ScalarFunction::Kind::kConstant: inner = num(f.value); break;
    case ScalarFunction::Kind::kLinear:
      inner = f.slope == 1.0 ? q : cat(num(f.slope), "*", q);
      if (f.intercept != 0.0) inner = cat(inner, " + ", num(f.intercept));
      break;
    case ScalarFunction::Kind::kSimmSpline:
      inner = cat("spline(", q, ", ", std::to_string(f.x.size()), " knots)");
      break;
  }
  return f.scale == 1.0 ? inner : cat(num(f.scale), "*(", inner, ")");
}

std::string rotation_text(const Mat3& R) {
  const Eigen::AngleAxisd aa(R);
  return cat(deg(aa.angle()), " deg about ", vec(aa.axis()));
}

std::string path_text(const Model& m, const Path& p) {
  std::string s = std::to_string(p.points.size()) + " points (";
  for (std::size_t i = 0; i < p.points.size(); ++i) {
    s += (i ? ", " : "") + m.bodies[p.points[i].body].name;
    if (p.points[i].is_moving()) {
      for (int c : p.points[i].moving_coordinate)
        if (c >= 0) {
          s += " moving with " + m.coordinates[c].name;
          break;
        }
    }
    if (p.points[i].condition_coordinate >= 0)
      s += cat(" if ", m.coordinates[p.points[i].condition_coordinate].name, " in [",
               num(p.points[i].condition_min), ", ", num(p.points[i].condition_max), "]");
  }
  s += ")";
  for (const PathWrap& w : p.wraps)
    s += cat(", wraps ", m.cylinders[w.cylinder].name, " [", std::to_string(w.first_point), ", ",
             std::to_string(w.last_point), "]");
  return s;
}

const char* joint_type(JointType t) {
  switch (t) {
    case JointType::kPin: return "pin";
    case JointType::kWeld: return "weld";
    case JointType::kRig6: return "rig6";
    case JointType::kCustom: return "custom";
    case JointType::kPlanar: return "planar";
  }
  return "?";
}

// Law parameters once per distinct set (most bundles and spheres share one).
void distinct_laws(std::ostringstream& out, const std::vector<const LawSpec*>& laws) {
  std::vector<std::string> printed;
  for (const LawSpec* spec : laws) {
    const std::string law = law_text(*spec);
    if (std::find(printed.begin(), printed.end(), law) != printed.end()) continue;
    printed.push_back(law);
    out << "  law " << law << "\n";
  }
}

void path_forces(std::ostringstream& out, const Model& m,
                 const std::vector<const PathForceElement*>& elements) {
  Table t({"name", "group", "slack length [m]", "area [m^2]", "law", "path"});
  for (const PathForceElement* e : elements)
    t.add({e->name, e->group, num(e->slack_length), num(e->area), e->law_spec.name,
           path_text(m, e->path)});
  t.print(out);
  std::vector<const LawSpec*> laws;
  for (const PathForceElement* e : elements) laws.push_back(&e->law_spec);
  distinct_laws(out, laws);
}

}  // namespace

double total_body_mass(const Model& model) {
  double total = 0;
  for (const Body& b : model.bodies) total += b.mass;
  return total;
}

namespace {

// Name, gravity, floor and the bodies.
void write_bodies(std::ostringstream& out, const Model& m) {
  out << "Model " << m.name << " (" << m.file << ")\n";
  out << "gravity " << vec(m.gravity) << " m/s^2; floor: y < " << num(m.floor.height) << " m\n";

  std::size_t n_bodies = 0, n_frames = 0;
  for (std::size_t b = 1; b < m.bodies.size(); ++b) (m.bodies[b].is_frame ? n_frames : n_bodies)++;
  out << "\nBodies: " << n_bodies << " (+ " << n_frames << " massless frame"
      << (n_frames == 1 ? "" : "s") << "), total mass "
      << num(total_body_mass(m), 10) << " kg\n";
  {
    Table t({"name", "mass [kg]", "com [m]", "inertia diag [kg m^2]", "parent joint"});
    for (std::size_t b = 1; b < m.bodies.size(); ++b) {
      const Body& body = m.bodies[b];
      const std::string joint = m.joints[body.parent_joint].name;
      if (body.is_frame)
        t.add({body.name, "frame", "", "", joint});
      else
        t.add({body.name, num(body.mass, 10), vec(body.com_B), vec(body.inertia_com.diagonal()),
               joint});
    }
    t.print(out);
  }
}

// The joints, custom transforms and rotated joint frames.
void write_joints(std::ostringstream& out, const Model& m) {
  out << "\nJoints: " << m.joints.size() << "\n";
  {
    Table t({"name", "type", "parent -> child", "axis (parent frame)", "in parent [m]",
             "in child [m]", "coordinates"});
    for (const Joint& j : m.joints) {
      std::string q;
      for (int c : j.coordinates) q += (q.empty() ? "" : ", ") + m.coordinates[c].name;
      t.add({j.name, joint_type(j.type), m.bodies[j.parent].name + " -> " + m.bodies[j.child].name,
             j.type == JointType::kPin ? vec(j.axis) : "", vec(j.location_in_parent),
             vec(j.location_in_child), q});
    }
    t.print(out);
  }
  // Custom joints' transforms and rotated joint frames.
  for (const Joint& j : m.joints) {
    std::string line;
    if (j.type == JointType::kCustom) {
      for (const TransformAxis& a : j.transform) {
        const std::string q = a.coordinate >= 0 ? m.coordinates[a.coordinate].name : "";
        line += cat(line.empty() ? "" : "; ", a.is_rotation ? "rotate " : "translate ",
                    function_text(a.function, q), a.is_rotation ? " rad about " : " m along ",
                    vec(a.axis));
      }
    }
    if (!j.R_parent_F.isIdentity(0.0))
      line += cat(line.empty() ? "" : "; ", "frame in parent rotated ", rotation_text(j.R_parent_F));
    if (!j.R_child_B.isIdentity(0.0))
      line += cat(line.empty() ? "" : "; ", "frame in child rotated ", rotation_text(j.R_child_B));
    if (!line.empty()) out << "  " << j.name << ": " << line << "\n";
  }
}

// Coordinates, stations and wrap cylinders.
void write_coordinates_and_geometry(std::ostringstream& out, const Model& m) {
  out << "\nCoordinates: " << m.coordinates.size() << "\n";
  {
    Table t({"name", "joint", "kind", "default", "range", "range [deg]", "clamped", "locked"});
    for (const Coordinate& c : m.coordinates) {
      const bool rot = !c.is_translation;
      t.add({c.name, m.joints[c.joint].name, rot ? "rotation [rad]" : "translation [m]",
             num(c.default_value), cat("[", num(c.range_min), ", ", num(c.range_max), "]"),
             rot ? cat("[", deg(c.range_min), ", ", deg(c.range_max), "]") : "",
             yes_no(c.clamped), c.locked ? cat("locked at ", num(c.default_value)) : "no"});
    }
    t.print(out);
  }

  out << "\nStations: " << m.stations.size() << "\n";
  if (!m.stations.empty()) {
    Table t({"name", "body", "location [m]", "description"});
    for (const Station& s : m.stations)
      t.add({s.name, m.bodies[s.body].name, vec(s.location_B), s.description});
    t.print(out);
  }

  out << "\nWrap cylinders: " << m.cylinders.size() << "\n";
  if (!m.cylinders.empty()) {
    Table t({"name", "body", "translation [m]", "axis (body frame)", "radius [m]", "length [m]",
             "quadrant"});
    for (const WrapCylinder& c : m.cylinders) {
      const std::string quadrant =
          c.quadrant.axis < 0 ? "all"
                              : std::string(c.quadrant.sign > 0 ? "+" : "-") +
                                    (c.quadrant.axis == 0 ? "x" : "y");
      t.add({c.name, m.bodies[c.body].name, vec(c.translation_B), vec(c.R_B_C.col(2)),
             num(c.radius), num(c.length), quadrant});
    }
    t.print(out);
  }
}

// Contact spheres, the plantar fascia and the ligaments.
void write_passive_elements(std::ostringstream& out, const Model& m) {
  out << "\nContact spheres: " << m.contact_spheres.size() << "\n";
  if (!m.contact_spheres.empty()) {
    Table t({"name", "body", "center [m]", "radius [m]", "static tests", "law"});
    std::vector<const LawSpec*> laws;
    for (const ContactSphere& s : m.contact_spheres) {
      t.add({s.name, m.bodies[s.body].name, vec(s.center_B), num(s.radius),
             yes_no(s.in_static_tests), s.law_spec.name});
      laws.push_back(&s.law_spec);
    }
    t.print(out);
    distinct_laws(out, laws);
  }

  if (m.plantar_fasciae.size() <= 1) {
    out << "\nPlantar fascia: " << (m.plantar_fascia() ? m.plantar_fascia()->name : "none") << "\n";
    if (m.plantar_fascia()) path_forces(out, m, {m.plantar_fascia()});
  } else {
    out << "\nPlantar fasciae: " << m.plantar_fasciae.size() << "\n";
    std::vector<const PathForceElement*> f;
    for (const PathForceElement& e : m.plantar_fasciae) f.push_back(&e);
    path_forces(out, m, f);
  }

  out << "\nLigaments: " << m.ligaments.size() << "\n";
  if (!m.ligaments.empty()) {
    std::vector<const PathForceElement*> l;
    for (const PathForceElement& e : m.ligaments) l.push_back(&e);
    path_forces(out, m, l);
  }
}

// Muscles, coordinate moments and actuators.
void write_actuation(std::ostringstream& out, const Model& m) {
  double muscle_mass = 0;
  for (const Muscle& mu : m.muscles) muscle_mass += mu.mass();
  out << "\nMuscles: " << m.muscles.size() << " (De Groote 2016 Hill model), total mass "
      << num(muscle_mass) << " kg\n";
  if (!m.muscles.empty()) {
    Table t({"name", "Fmax [N]", "l_opt [m]", "l_ts [m]", "alpha0 [rad]", "v_max [m/s]", "kT",
             "shift", "strength", "tau_act/deact [s]", "sigma [Pa]", "slow twitch", "mass [kg]",
             "path"});
    for (const Muscle& mu : m.muscles) {
      const HillParameters& h = mu.hill;
      t.add({mu.name, num(h.max_isometric_force), num(h.optimal_fiber_length),
             num(h.tendon_slack_length), num(h.pennation_at_optimal),
             num(h.max_contraction_velocity), num(h.tendon_stiffness), num(h.passive_shift),
             num(h.strength), cat(num(mu.activation.activation), "/", num(mu.activation.deactivation)),
             num(mu.metabolics.specific_tension), num(mu.metabolics.slow_twitch_ratio),
             num(mu.mass(), 4), path_text(m, mu.path)});
    }
    t.print(out);
  }

  out << "\nCoordinate moments: " << m.coordinate_moments.size() << "\n";
  if (!m.coordinate_moments.empty()) {
    Table t({"name", "coordinate", "static tests", "gait", "law"});
    for (const CoordinateMoment& c : m.coordinate_moments)
      t.add({c.name, m.coordinates[c.coordinate].name, yes_no(c.in_static_tests),
             yes_no(c.in_gait), law_text(c.law_spec)});
    t.print(out);
  }

  out << "\nActuators: " << m.actuators.size() << "\n";
  if (!m.actuators.empty()) {
    Table t({"name", "coordinate", "optimal force [N m or N]", "activation time [s]", "controls"});
    for (const CoordinateActuator& a : m.actuators)
      t.add({a.name, m.coordinates[a.coordinate].name, num(a.optimal_force), num(a.activation_time),
             cat("[", num(a.min_control), ", ", num(a.max_control), "]")});
    t.print(out);
  }
}

// The [gait] and [static_test] settings.
void write_settings(std::ostringstream& out, const Model& m) {
  const GaitSettings& g = m.gait;
  out << "\nGait:\n";
  std::string no_moment;
  for (int c : g.no_muscle_moment_coordinates)
    no_moment += (no_moment.empty() ? "" : ", ") + m.coordinates[c].name;
  out << "  muscle moments not applied on: " << (no_moment.empty() ? "none" : no_moment) << "\n";
  out << "  midtarsal ligaments: " << g.midtarsal_ligaments << "\n";
  out << "  conditional path point blend width: " << num(g.conditional_point_blend_width) << "\n";

  if (!m.has_static_test) {
    out << "\nStatic test: none (no [static_test]: the static experiments cannot run this model)\n";
    return;
  }
  const StaticTestSettings& s = m.static_test;
  out << "\nStatic test:\n";
  out << "  knee angle " << num(s.knee_angle) << " rad (" << deg(s.knee_angle) << " deg)\n";
  out << "  mtp coupling c = " << num(s.mtp_coupling) << " (q_mtp = theta_toe - c q_mtj)\n";
  out << "  body weight BW = " << num(s.body_mass) << " kg * " << num(s.body_weight_gravity)
      << " m/s^2 = " << num(s.body_weight()) << " N\n";
  out << "  midtarsal ligaments: " << s.midtarsal_ligaments << "\n";
  out << "  bounds:";
  if (s.bounds.empty()) out << " none (coordinate ranges)";
  out << "\n";
  for (const auto& [c, b] : s.bounds)
    out << "    " << m.coordinates[c].name << " [" << num(b.first) << ", " << num(b.second)
        << "]\n";
}

}  // namespace

std::string model_summary(const Model& m) {
  std::ostringstream out;
  write_bodies(out, m);
  write_joints(out, m);
  write_coordinates_and_geometry(out, m);
  write_passive_elements(out, m);
  write_actuation(out, m);
  write_settings(out, m);
  return out.str();
}

}  // namespace footbench
