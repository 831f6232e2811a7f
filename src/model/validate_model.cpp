// The one place where the rules of docs/model-format.md are checked and the Model is built.
// Order of the checks: bodies and frames, coordinates, joints (and the tree they form), stations,
// wrap cylinders, contact spheres, path elements, muscles, coordinate moments, actuators, static
// test, gait; the first broken rule throws InputError(file, key, value, rule). Every number is
// also held to its plausible range (model/plausible_ranges.hpp).
#include "model/validate_model.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>
#include <stdexcept>

#include "io/toml_reader.hpp"
#include "model/plausible_ranges.hpp"

namespace footbench {
namespace {

constexpr double kInertiaTolerance = 1e-12;  // relative, docs/model-format.md [[bodies]]

std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

class Validator {
 public:
  explicit Validator(const ModelDocument& doc) : doc_(doc), file_(doc.file) {}

  Model run() {
    model_.name = doc_.name;
    model_.file = doc_.file;
    model_.file_sha256 = doc_.file_sha256;
    model_.law_overrides = doc_.law_overrides;
    plausible("gravity", doc_.gravity, plausible::kGravity);
    model_.gravity = doc_.gravity;
    check_bodies();
    check_coordinates();
    check_joints();
    check_rotational_coordinates();
    build_tree();
    check_stations();
    check_cylinders();
    if (doc_.floor_height) plausible("floor.height", *doc_.floor_height, plausible::kFloorHeight);
    model_.floor.height = doc_.floor_height.value_or(0.0);
    check_contact_spheres();
    check_path_elements();
    check_coordinate_moments();
    check_actuators();
    check_static_test();
    check_gait();
    return std::move(model_);
  }

 private:
  const ModelDocument& doc_;
  const std::string& file_;
  Model model_;
  std::vector<int> body_of_doc_;              // doc body index -> model body index
  std::vector<int> parent_joint_of_doc_;      // doc body index -> joint index (-1: none yet)
  std::vector<int> joint_of_coordinate_;      // coordinate index -> joint index (-1: none yet)

  [[noreturn]] void fail(const std::string& key, const std::string& value,
                         const std::string& rule) const {
    throw InputError(file_, key, value, rule);
  }

  // ---- names -------------------------------------------------------------------------------

  // A name must be usable in a key path, and unique within `seen` (name -> key of first user).
  void check_name(const std::string& entry_key, const std::string& name,
                  std::map<std::string, std::string>& seen) const {
    const std::string key = entry_key + ".name";
    if (!is_label_name(name))
      fail(key, quote(name), "must be a non-empty name without spaces or any of . [ ] = \"");
    auto [it, inserted] = seen.emplace(name, entry_key);
    if (!inserted) fail(key, quote(name), "duplicate name (also used by " + it->second + ")");
  }

  int doc_body_index(const std::string& name) const {
    for (std::size_t i = 0; i < doc_.bodies.size(); ++i)
      if (doc_.bodies[i].name == name) return static_cast<int>(i);
    return -1;
  }

  // A body or frame (or ground when `ground_ok`) named by `key`, as a model body index.
  int body_or_frame(const std::string& key, const std::string& name, bool ground_ok = true) const {
    if (ground_ok && name == "ground") return kGround;
    const int d = doc_body_index(name);
    if (d < 0) fail(key, quote(name), "no body or frame named " + quote(name));
    return body_of_doc_[d];
  }

  int coordinate(const std::string& key, const std::string& name) const {
    const int c = model_.coordinate_index(name);
    if (c < 0) fail(key, quote(name), "no coordinate named " + quote(name));
    return c;
  }

  void positive(const std::string& key, double v) const {
    if (!(v > 0)) fail(key, number_text(v), "must be > 0");
  }
  void non_negative(const std::string& key, double v) const {
    if (!(v >= 0)) fail(key, number_text(v), "must be >= 0");
  }
  // A value (or each component of a vector) within its plausible range.
  static std::string plausible_rule(const PlausibleRange& r) {
    return "outside the plausible range [" + short_number(r.min) + ", " + short_number(r.max) + "] " + r.unit +
           " (" + r.quantity + "; a unit slip?)";
  }
  void plausible(const std::string& key, double v, const PlausibleRange& r) const {
    if (!(v >= r.min && v <= r.max)) fail(key, number_text(v), plausible_rule(r));
  }
  void plausible(const std::string& key, const Vec3& v, const PlausibleRange& r) const {
    for (int i = 0; i < 3; ++i)
      if (!(v[i] >= r.min && v[i] <= r.max)) fail(key, vec3_text(v), plausible_rule(r));
  }
  void ordered_range(const std::string& key, double lo, double hi) const {
    const double v[2] = {lo, hi};
    if (!(lo <= hi)) fail(key, numbers_text(v, 2), "min must be <= max");
  }

  // A direction: non-zero and of a length whose square neither overflows nor underflows, so
  // that it normalises to a unit vector (1e308 or 1e-200 components do not).
  Vec3 unit_axis(const std::string& key, const Vec3& a) const {
    if (a.isZero(0.0)) fail(key, vec3_text(a), "axis must be non-zero");
    const double n = a.norm();
    const Vec3 u = a / n;
    if (!(n > 0) || !std::isfinite(n) || !u.allFinite() || std::abs(u.norm() - 1.0) > 1e-12)
      fail(key, vec3_text(a), "axis does not normalise to a unit vector (its length overflows or "
                              "underflows)");
    return u;
  }

  // OpenSim frame orientation: X-Y-Z body-fixed Euler angles, R = Rx(e1) Ry(e2) Rz(e3).
  static Mat3 body_fixed_xyz(const Vec3& e) {
    return (Eigen::AngleAxisd(e.x(), Vec3::UnitX()) * Eigen::AngleAxisd(e.y(), Vec3::UnitY()) *
            Eigen::AngleAxisd(e.z(), Vec3::UnitZ()))
        .toRotationMatrix();
  }

  // A function as read -> ScalarFunction (a spline's knots checked here). Its values are of the
  // kind `output` (an angle, a location); its argument is a coordinate value.
  ScalarFunction make_function(const DocFunction& f, const PlausibleRange& output) const {
    const double scale = f.scale.value_or(1.0);
    if (f.scale) plausible(f.key + ".scale", scale, plausible::kFunctionScale);
    if (f.type == "constant") plausible(f.key + ".value", f.value, output);
    if (f.type == "linear") {
      plausible(f.key + ".slope", f.slope, plausible::kFunctionSlope);
      plausible(f.key + ".intercept", f.intercept, output);
    }
    for (std::size_t i = 0; i < f.x.size(); ++i) plausible(index_key(f.key + ".x", i), f.x[i], plausible::kCoordinateValue);
    for (std::size_t i = 0; i < f.y.size(); ++i) plausible(index_key(f.key + ".y", i), f.y[i], output);
    if (f.type == "constant") return ScalarFunction::constant(f.value, scale);
    if (f.type == "linear") return ScalarFunction::linear(f.slope, f.intercept, scale);
    try {
      return ScalarFunction::simm_spline(f.x, f.y, scale);
    } catch (const std::invalid_argument& e) {
      fail(f.key, "", e.what());
    }
  }

  // ---- bodies ------------------------------------------------------------------------------

  void check_inertia(const DocBody& b) const {
    const auto& I = b.inertia;
    Mat3 M;
    M << I[0], I[3], I[4],  //
        I[3], I[1], I[5],   //
        I[4], I[5], I[2];
    const Eigen::SelfAdjointEigenSolver<Mat3> es(M, Eigen::EigenvaluesOnly);
    const Vec3 p = es.eigenvalues();  // ascending
    const double tol = kInertiaTolerance * p.cwiseAbs().maxCoeff();
    std::string moments = "(";
    moments += short_number(p[0]) + ", " + short_number(p[1]) + ", " + short_number(p[2]) + ")";
    const std::string key = b.key + ".inertia", value = numbers_text(I.data(), 6);
    if (p[0] < -tol)
      fail(key, value, "must be positive semi-definite (principal moments " + moments + ")");
    if (p[0] + p[1] < p[2] - tol)
      fail(key, value,
           "principal moments " + moments +
               " violate the triangle inequality (each must be <= the sum of the other two)");
  }

  void check_bodies() {
    std::map<std::string, std::string> names;
    for (const DocBody& b : doc_.bodies) {
      if (b.name == "ground") fail(b.key + ".name", quote(b.name), "is reserved for the ground");
      check_name(b.key, b.name, names);
      if (b.is_frame) continue;
      positive(b.key + ".mass", b.mass);
      plausible(b.key + ".mass", b.mass, plausible::kMass);
      plausible(b.key + ".com", b.com, plausible::kLocation);
      for (std::size_t i = 0; i < b.inertia.size(); ++i)
        if (!(b.inertia[i] >= plausible::kInertia.min && b.inertia[i] <= plausible::kInertia.max))
          fail(b.key + ".inertia", numbers_text(b.inertia.data(), 6), plausible_rule(plausible::kInertia));
      check_inertia(b);
    }
  }

  // ---- coordinates and joints --------------------------------------------------------------

  void check_coordinates() {
    std::map<std::string, std::string> names;
    for (const DocCoordinate& c : doc_.coordinates) {
      check_name(c.key, c.name, names);
      ordered_range(c.key + ".range", c.range_min, c.range_max);
      Coordinate out;
      out.name = c.name;
      out.default_value = c.default_value;
      out.range_min = c.range_min;
      out.range_max = c.range_max;
      out.clamped = c.clamped;
      out.locked = c.locked;
      model_.coordinates.push_back(out);
    }
    joint_of_coordinate_.assign(model_.coordinates.size(), -1);
  }

  // Once the joints say which coordinates rotate: their values are angles.
  void check_rotational_coordinates() const {
    for (std::size_t i = 0; i < doc_.coordinates.size(); ++i) {
      const DocCoordinate& c = doc_.coordinates[i];
      const PlausibleRange& r = model_.coordinates[i].is_translation ? plausible::kTranslation : plausible::kAngle;
      plausible(c.key + ".default", c.default_value, r);
      plausible(c.key + ".range", c.range_min, r);
      plausible(c.key + ".range", c.range_max, r);
    }
  }

  static std::string strings_text(const std::vector<std::string>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + quote(v[i]);
    return s + "]";
  }

  // Coordinate `name` (at `key`) becomes a coordinate of joint ji; a coordinate belongs to one
  // joint only.
  int claim_coordinate(const std::string& key, const std::string& name, int ji) {
    const int c = coordinate(key, name);
    if (joint_of_coordinate_[c] >= 0 && joint_of_coordinate_[c] != ji)
      fail(key, quote(name), "is already a coordinate of " + doc_.joints[joint_of_coordinate_[c]].key);
    joint_of_coordinate_[c] = ji;
    model_.coordinates[c].joint = ji;
    return c;
  }

  // A custom joint's transform: up to 3 rotations, then up to 3 translations, each a constant or a
  // constant/linear function of one coordinate (a spline is refused by name). The compiled
  // Joint::transform holds the translations first, then the rotations in their order
  // (model.hpp); the joint's coordinates are those named, in the order they first appear; a
  // coordinate is a translation when it drives no rotation.
  void check_transform(const DocJoint& j, int ji, Joint& out) {
    const std::string tkey = j.key + ".transform";
    if (!j.transform) fail(tkey, "", "missing key (a custom joint needs a transform)");
    if (j.transform->empty())
      fail(tkey, "[]", "a custom joint needs at least one transform axis (a rigid joint is a weld)");
    std::vector<TransformAxis> rotations, translations;
    std::vector<bool> drives_rotation(model_.coordinates.size(), false);
    for (const DocTransformAxis& a : *j.transform) {
      TransformAxis t;
      if (a.type == "rotation") {
        if (!translations.empty())
          fail(a.key + ".type", quote(a.type), "the rotations come first, then the translations");
        if (rotations.size() == 3) fail(a.key + ".type", quote(a.type), "a joint has at most 3 rotations");
      } else if (a.type == "translation") {
        if (translations.size() == 3)
          fail(a.key + ".type", quote(a.type), "a joint has at most 3 translations");
        t.is_rotation = false;
      } else {
        fail(a.key + ".type", quote(a.type), "must be \"rotation\" or \"translation\"");
      }
      t.axis = unit_axis(a.key + ".axis", a.axis);
      if (a.function.type == "simm_spline")
        fail(a.function.key + ".type", quote(a.function.type),
             "a simm_spline is not supported in a joint transform (supported: constant, linear)");
      t.function = make_function(a.function, t.is_rotation ? plausible::kAngle : plausible::kLocation);
      if (a.function.type == "constant") {
        if (a.coordinate)
          fail(a.key + ".coordinate", quote(*a.coordinate),
               "a constant axis has no coordinate (its value does not change)");
      } else {
        if (!a.coordinate)
          fail(a.key + ".coordinate", "", "missing key (a " + a.function.type + " axis needs a coordinate)");
        t.coordinate = claim_coordinate(a.key + ".coordinate", *a.coordinate, ji);
        if (std::find(out.coordinates.begin(), out.coordinates.end(), t.coordinate) ==
            out.coordinates.end())
          out.coordinates.push_back(t.coordinate);
        if (t.is_rotation) drives_rotation[t.coordinate] = true;
      }
      (t.is_rotation ? rotations : translations).push_back(t);
    }
    for (int c : out.coordinates) model_.coordinates[c].is_translation = !drives_rotation[c];
    out.transform = translations;
    out.transform.insert(out.transform.end(), rotations.begin(), rotations.end());
  }

  // Joints are checked against the doc bodies; indices become model indices in build_tree().
  // The joint's type into `out`; returns the number of coordinates the type has (a custom
  // joint's come from its transform).
  std::size_t check_joint_type(const DocJoint& j, Joint& out) {
    std::size_t n_coordinates = 0;
    if (j.type == "pin") {
      out.type = JointType::kPin;
      n_coordinates = 1;
    } else if (j.type == "weld") {
      out.type = JointType::kWeld;
    } else if (j.type == "rig6") {
      out.type = JointType::kRig6;
      n_coordinates = 6;
    } else if (j.type == "planar") {
      out.type = JointType::kPlanar;
      n_coordinates = 3;
    } else if (j.type == "custom") {
      out.type = JointType::kCustom;
    } else {
      fail(j.key + ".type", quote(j.type),
           "must be \"pin\", \"weld\", \"rig6\", \"planar\" or \"custom\"");
    }
    return n_coordinates;
  }

  // A standard joint's coordinates: the count of the type, each existing and owned by this joint
  // only (joint index `ji`), translations marked.
  void check_joint_coordinates(const DocJoint& j, int ji, std::size_t n_coordinates, Joint& out) {
    const std::vector<std::string> none;
    const std::vector<std::string>& names_q = j.coordinates ? *j.coordinates : none;
    const char* counts = out.type == JointType::kPin  ? "a pin joint has exactly 1 coordinate"
                         : out.type == JointType::kRig6 ? "a rig6 joint has exactly 6 coordinates "
                                                          "(tilt, list, rotation, tx, ty, tz)"
                         : out.type == JointType::kPlanar
                             ? "a planar joint has exactly 3 coordinates (rz, tx, ty)"
                             : "a weld joint has no coordinates";
    if (!j.coordinates && n_coordinates > 0)
      fail(j.key + ".coordinates", "", std::string("missing key (") + counts + ")");
    if (names_q.size() != n_coordinates)
      fail(j.key + ".coordinates", strings_text(names_q), counts);
    for (std::size_t k = 0; k < names_q.size(); ++k) {
      const std::string key = index_key(j.key + ".coordinates", k);
      const int c = claim_coordinate(key, names_q[k], ji);
      if (std::find(out.coordinates.begin(), out.coordinates.end(), c) != out.coordinates.end())
        fail(key, quote(names_q[k]), "is named twice by this joint");
      model_.coordinates[c].is_translation =
          (out.type == JointType::kRig6 && k >= 3) || (out.type == JointType::kPlanar && k >= 1);
      out.coordinates.push_back(c);
    }
  }

  void check_joints() {
    std::map<std::string, std::string> names;
    parent_joint_of_doc_.assign(doc_.bodies.size(), -1);
    for (std::size_t ji = 0; ji < doc_.joints.size(); ++ji) {
      const DocJoint& j = doc_.joints[ji];
      check_name(j.key, j.name, names);
      Joint out;
      out.name = j.name;
      const std::size_t n_coordinates = check_joint_type(j, out);
      // Parent and child, as doc body indices (-1 = ground) for now.
      if (j.parent != "ground" && doc_body_index(j.parent) < 0)
        fail(j.key + ".parent", quote(j.parent), "no body or frame named " + quote(j.parent));
      if (j.child == "ground")
        fail(j.key + ".child", quote(j.child), "ground cannot be the child of a joint");
      const int child = doc_body_index(j.child);
      if (child < 0)
        fail(j.key + ".child", quote(j.child), "no body or frame named " + quote(j.child));
      if (parent_joint_of_doc_[child] >= 0)
        fail(j.key + ".child", quote(j.child),
             "is already the child of " + doc_.joints[parent_joint_of_doc_[child]].key);
      parent_joint_of_doc_[child] = static_cast<int>(ji);
      plausible(j.key + ".location_in_parent", j.location_in_parent, plausible::kLocation);
      plausible(j.key + ".location_in_child", j.location_in_child, plausible::kLocation);
      out.location_in_parent = j.location_in_parent;
      out.location_in_child = j.location_in_child;
      if (j.orientation_in_parent) {
        plausible(j.key + ".orientation_in_parent", *j.orientation_in_parent, plausible::kAngle);
        out.R_parent_F = body_fixed_xyz(*j.orientation_in_parent);
      }
      if (j.orientation_in_child) {
        plausible(j.key + ".orientation_in_child", *j.orientation_in_child, plausible::kAngle);
        out.R_child_B = body_fixed_xyz(*j.orientation_in_child);
      }
      // Axis: pin only, non-zero, normalised.
      if (out.type == JointType::kPin) {
        if (!j.axis) fail(j.key + ".axis", "", "missing key (a pin joint needs an axis)");
        out.axis = unit_axis(j.key + ".axis", *j.axis);
      } else if (j.axis) {
        fail(j.key + ".axis", vec3_text(*j.axis), "only a pin joint has an axis");
      }
      if (out.type == JointType::kCustom) {
        if (j.coordinates)
          fail(j.key + ".coordinates", strings_text(*j.coordinates),
               "a custom joint has no coordinates key (its coordinates are those its transform "
               "names)");
        check_transform(j, static_cast<int>(ji), out);
        model_.joints.push_back(out);
        continue;
      }
      if (j.transform)
        fail(j.key + ".transform", "", "only a custom joint has a transform");
      check_joint_coordinates(j, static_cast<int>(ji), n_coordinates, out);
      out.transform = standard_joint_transform(out);
      model_.joints.push_back(out);
    }
    for (std::size_t d = 0; d < doc_.bodies.size(); ++d)
      if (parent_joint_of_doc_[d] < 0)
        fail(doc_.bodies[d].key, "",
             "is the child of no joint (every body and frame needs exactly one parent joint)");
    for (std::size_t c = 0; c < model_.coordinates.size(); ++c)
      if (joint_of_coordinate_[c] < 0)
        fail(doc_.coordinates[c].key, "",
             "is named by no joint (every coordinate belongs to exactly one joint)");
  }

  // Every body reachable from ground (no cycle); bodies in topological order, ground first and
  // file order otherwise; parent/child indices, body_coordinates.
  void build_tree() {
    const std::size_t n = doc_.bodies.size();
    auto parent_of = [&](std::size_t d) {  // doc index of the parent, -1 = ground
      return doc_body_index(doc_.joints[parent_joint_of_doc_[d]].parent);
    };
    // Follow the parents of each body: n steps without reaching ground means a cycle.
    for (std::size_t d = 0; d < n; ++d) {
      std::vector<int> chain{static_cast<int>(d)};
      int p = parent_of(d);
      while (p >= 0 && chain.size() <= n) {
        chain.push_back(p);
        p = parent_of(static_cast<std::size_t>(p));
      }
      if (p >= 0) {
        // The cycle is the tail of the chain; name its bodies from its first repeated entry.
        const int repeated = chain.back();
        std::size_t k = 0;
        while (chain[k] != repeated) ++k;
        std::string cycle = doc_.bodies[repeated].name;
        for (std::size_t m = k + 1; m < chain.size(); ++m) {
          cycle += " -> " + doc_.bodies[chain[m]].name;
          if (chain[m] == repeated) break;
        }
        const DocJoint& j = doc_.joints[parent_joint_of_doc_[repeated]];
        fail(j.key + ".parent", quote(j.parent),
             "the joints form a cycle (" + cycle +
                 ", each the parent of the one before); every body must be reachable from ground");
      }
    }
    // Topological order: repeatedly take the first body in file order whose parent is placed.
    Body ground;
    ground.name = "ground";
    ground.inertia_com.setZero();
    model_.bodies.push_back(ground);
    body_of_doc_.assign(n, -1);
    while (model_.bodies.size() < n + 1) {
      for (std::size_t d = 0; d < n; ++d) {
        if (body_of_doc_[d] >= 0) continue;
        const int p = parent_of(d);
        if (p >= 0 && body_of_doc_[p] < 0) continue;
        const DocBody& b = doc_.bodies[d];
        Body out;
        out.name = b.name;
        out.is_frame = b.is_frame;
        out.mass = b.is_frame ? 0.0 : b.mass;
        out.com_B = b.is_frame ? Vec3::Zero() : b.com;
        const auto& I = b.inertia;
        if (b.is_frame)
          out.inertia_com.setZero();
        else
          out.inertia_com << I[0], I[3], I[4], I[3], I[1], I[5], I[4], I[5], I[2];
        out.parent_joint = parent_joint_of_doc_[d];
        out.source = b.source;
        body_of_doc_[d] = static_cast<int>(model_.bodies.size());
        model_.bodies.push_back(out);
        break;
      }
    }
    for (std::size_t ji = 0; ji < doc_.joints.size(); ++ji) {
      const DocJoint& j = doc_.joints[ji];
      const int p = doc_body_index(j.parent);
      model_.joints[ji].parent = p < 0 ? kGround : body_of_doc_[p];
      model_.joints[ji].child = body_of_doc_[doc_body_index(j.child)];
    }
    // Coordinates moving each body: those of its ancestors' joints (root first), then its own.
    model_.body_coordinates.assign(model_.bodies.size(), {});
    for (std::size_t b = 1; b < model_.bodies.size(); ++b) {
      const Joint& j = model_.joints[model_.bodies[b].parent_joint];
      std::vector<int> q = model_.body_coordinates[j.parent];
      q.insert(q.end(), j.coordinates.begin(), j.coordinates.end());
      model_.body_coordinates[b] = std::move(q);
    }
  }

  // ---- stations, cylinders, contact --------------------------------------------------------

  void check_stations() {
    std::map<std::string, std::string> names;
    for (const DocStation& s : doc_.stations) {
      check_name(s.key, s.name, names);
      Station out;
      out.name = s.name;
      out.body = body_or_frame(s.key + ".body", s.body);
      plausible(s.key + ".location", s.location, plausible::kLocation);
      out.location_B = s.location;
      out.description = s.description;
      model_.stations.push_back(out);
    }
  }

  void check_cylinders() {
    std::map<std::string, std::string> names;
    for (const DocCylinder& c : doc_.cylinders) {
      check_name(c.key, c.name, names);
      WrapCylinder out;
      out.name = c.name;
      out.body = body_or_frame(c.key + ".body", c.body);
      plausible(c.key + ".translation", c.translation, plausible::kLocation);
      plausible(c.key + ".rotation", c.rotation, plausible::kAngle);
      out.translation_B = c.translation;
      // OpenSim xyz_body_rotation: body-fixed X, then Y, then Z.
      out.R_B_C = (Eigen::AngleAxisd(c.rotation.x(), Vec3::UnitX()) *
                   Eigen::AngleAxisd(c.rotation.y(), Vec3::UnitY()) *
                   Eigen::AngleAxisd(c.rotation.z(), Vec3::UnitZ()))
                      .toRotationMatrix();
      positive(c.key + ".radius", c.radius);
      positive(c.key + ".length", c.length);
      plausible(c.key + ".radius", c.radius, plausible::kElementLength);
      plausible(c.key + ".length", c.length, plausible::kElementLength);
      if (c.quadrant == "all") {
        out.quadrant = {-1, 0};
      } else if (c.quadrant.size() == 2 && (c.quadrant[0] == '+' || c.quadrant[0] == '-') &&
                 (c.quadrant[1] == 'x' || c.quadrant[1] == 'y')) {
        out.quadrant = {c.quadrant[1] == 'x' ? 0 : 1, c.quadrant[0] == '+' ? 1 : -1};
      } else {
        fail(c.key + ".quadrant", quote(c.quadrant),
             "must be \"all\", \"+x\", \"-x\", \"+y\" or \"-y\"");
      }
      out.radius = c.radius;
      out.length = c.length;
      model_.cylinders.push_back(out);
    }
  }

  // Name and parameters of a law: the name is checked by the registry (key.law), the
  // parameters by the law's ParamSpec (key.parameters.NAME); every value is kept in the spec.
  // `kind` gives the registry functions of one law family (PathForceKind, ...).
  template <typename Kind>
  typename Kind::Law resolve_law(const std::string& key, const DocLaw& law, LawSpec& spec) const {
    const std::span<const ParamSpec> specs = Kind::parameters(law.name, file_, key + ".law");
    const std::span<const TextParamSpec> text_specs =
        Kind::text_parameters(law.name, file_, key + ".law");
    const std::string pkey = key + ".parameters";
    const ParamValues values = resolve_parameters(specs, law.parameters, law.name, file_, pkey);
    spec.name = law.name;
    spec.parameters.clear();
    for (std::size_t i = 0; i < specs.size(); ++i) spec.parameters[specs[i].name] = values[i];
    spec.text_parameters =
        resolve_text_parameters(text_specs, law.text_parameters, law.name, file_, pkey);
    // The file is complete: every numeric parameter of the law is given (no silent default).
    for (const ParamSpec& s : specs)
      if (!law.parameters.count(s.name))
        fail(pkey + "." + s.name, "",
             "missing key (a model file gives every parameter of law " + law.name + "; its published value is " +
                 shortest_text(s.default_value) + " " + s.unit + ")");
    return Kind::make(law.name, spec.parameters, spec.text_parameters, file_, key);
  }

  struct PathForceKind {
    using Law = PathForceLaw;
    static std::span<const ParamSpec> parameters(const std::string& n, const std::string& f,
                                                 const std::string& k) {
      return path_force_law_parameters(n, f, k);
    }
    static std::span<const TextParamSpec> text_parameters(const std::string& n,
                                                          const std::string& f,
                                                          const std::string& k) {
      return path_force_law_text_parameters(n, f, k);
    }
    static Law make(const std::string& n, const std::map<std::string, double>& p,
                    const TextValues& t, const std::string& f, const std::string& k) {
      return make_path_force_law(n, p, t, f, k);
    }
  };
  struct ContactKind {
    using Law = ContactLaw;
    static std::span<const ParamSpec> parameters(const std::string& n, const std::string& f,
                                                 const std::string& k) {
      return contact_law_parameters(n, f, k);
    }
    static std::span<const TextParamSpec> text_parameters(const std::string& n, const std::string& f,
                                                          const std::string& k) {
      return contact_law_text_parameters(n, f, k);
    }
    static Law make(const std::string& n, const std::map<std::string, double>& p,
                    const TextValues& t, const std::string& f, const std::string& k) {
      return make_contact_law(n, p, t, f, k);
    }
  };
  struct CoordinateMomentKind {
    using Law = CoordinateMomentLaw;
    static std::span<const ParamSpec> parameters(const std::string& n, const std::string& f,
                                                 const std::string& k) {
      return coordinate_moment_law_parameters(n, f, k);
    }
    static std::span<const TextParamSpec> text_parameters(const std::string& n,
                                                          const std::string& f,
                                                          const std::string& k) {
      return coordinate_moment_law_text_parameters(n, f, k);
    }
    static Law make(const std::string& n, const std::map<std::string, double>& p,
                    const TextValues& t, const std::string& f, const std::string& k) {
      return make_coordinate_moment_law(n, p, t, f, k);
    }
  };

  void check_contact_spheres() {
    if (!doc_.contact_spheres.empty() && !doc_.floor_height)
      fail("floor", "", "missing table (contact spheres need a [floor])");
    std::map<std::string, std::string> names;
    for (const DocContactSphere& s : doc_.contact_spheres) {
      check_name(s.key, s.name, names);
      const int d = doc_body_index(s.body);
      if (d < 0) fail(s.key + ".body", quote(s.body), "no body named " + quote(s.body));
      if (doc_.bodies[d].is_frame)
        fail(s.key + ".body", quote(s.body), "is a massless frame; a contact sphere needs a body");
      positive(s.key + ".radius", s.radius);
      plausible(s.key + ".radius", s.radius, plausible::kElementLength);
      plausible(s.key + ".center", s.center, plausible::kLocation);
      LawSpec spec;
      ContactLaw law = resolve_law<ContactKind>(s.key, s.law, spec);
      // (The law variants have no default constructor: the element is built in one piece.)
      const ContactSphere out{.name = s.name,
                              .body = body_of_doc_[d],
                              .center_B = s.center,
                              .radius = s.radius,
                              .in_static_tests = s.in_static_tests,
                              .law_spec = std::move(spec),
                              .law = std::move(law)};
      model_.contact_spheres.push_back(out);
    }
  }

  // ---- path elements -----------------------------------------------------------------------

  Path check_path(const DocPath& p) const {
    Path out;
    if (p.points.size() < 2)
      fail(p.key, "", "needs at least 2 points (has " + std::to_string(p.points.size()) + ")");
    for (const DocPathPoint& d : p.points) {
      PathPoint point;
      point.body = body_or_frame(d.key + ".body", d.body);
      plausible(d.key + ".location", d.location, plausible::kLocation);
      point.location_B = d.location;
      if (d.is_moving) {
        // Each component a function of the coordinate; a constant one is a fixed component.
        const int c = coordinate(d.moving_key + ".coordinate", d.moving_coordinate);
        for (int i = 0; i < 3; ++i) {
          const ScalarFunction f = make_function(d.moving[i], plausible::kLocation);
          if (d.moving[i].type == "constant") {
            point.location_B[i] = f(0.0);
          } else {
            point.location_B[i] = 0.0;
            point.moving_coordinate[i] = c;
            point.moving[i] = f;
          }
        }
      }
      if (d.has_condition) {
        point.condition_coordinate = coordinate(d.key + ".condition.coordinate",
                                                d.condition_coordinate);
        plausible(d.key + ".condition.range", d.condition_min, plausible::kCoordinateValue);
        plausible(d.key + ".condition.range", d.condition_max, plausible::kCoordinateValue);
        ordered_range(d.key + ".condition.range", d.condition_min, d.condition_max);
        point.condition_min = d.condition_min;
        point.condition_max = d.condition_max;
      }
      out.points.push_back(point);
    }
    const auto last_index = static_cast<std::int64_t>(p.points.size()) - 1;
    for (const DocWrap& w : p.wraps) {
      PathWrap wrap;
      wrap.cylinder = model_.cylinder_index(w.cylinder);
      if (wrap.cylinder < 0)
        fail(w.key + ".cylinder", quote(w.cylinder), "no wrap cylinder named " + quote(w.cylinder));
      if (!(0 <= w.first && w.first < w.last && w.last <= last_index))
        fail(w.key + ".range", "[" + std::to_string(w.first) + ", " + std::to_string(w.last) + "]",
             "must be 0-based path point indices i < j within [0, " + std::to_string(last_index) +
                 "]");
      wrap.first_point = static_cast<int>(w.first);
      wrap.last_point = static_cast<int>(w.last);
      out.wraps.push_back(wrap);
    }
    return out;
  }

  PathForceElement check_path_force(const DocPathForce& f, bool is_fascia,
                                    std::map<std::string, std::string>& names) const {
    check_name(f.key, f.name, names);
    if (is_fascia ? f.group != "plantar_fascia"
                  : !(f.group == "long_plantar" || f.group == "short_plantar" ||
                      f.group == "spring" || f.group == "other"))
      fail(f.key + ".group", quote(f.group),
           is_fascia ? "must be \"plantar_fascia\""
                     : "must be \"long_plantar\", \"short_plantar\", \"spring\" or \"other\"");
    positive(f.key + ".slack_length", f.slack_length);
    plausible(f.key + ".slack_length", f.slack_length, plausible::kElementLength);
    non_negative(f.key + ".area", f.area);
    plausible(f.key + ".area", f.area, plausible::kArea);
    LawSpec spec;
    PathForceLaw law = resolve_law<PathForceKind>(f.key, f.law, spec);
    PathForceElement out{.name = f.name,
                         .group = f.group,
                         .path = check_path(f.path),
                         .slack_length = f.slack_length,
                         .area = f.area,
                         .law_spec = std::move(spec),
                         .law = std::move(law)};
    return out;
  }

  void check_path_elements() {
    std::map<std::string, std::string> names;  // one namespace: fascia, ligaments, muscles
    for (const DocPathForce& f : doc_.plantar_fasciae)
      model_.plantar_fasciae.push_back(check_path_force(f, true, names));
    for (const DocPathForce& f : doc_.ligaments)
      model_.ligaments.push_back(check_path_force(f, false, names));
    for (const DocMuscle& m : doc_.muscles) {
      check_name(m.key, m.name, names);
      const HillParameters& h = m.hill;
      positive(m.key + ".max_isometric_force", h.max_isometric_force);
      positive(m.key + ".optimal_fiber_length", h.optimal_fiber_length);
      positive(m.key + ".tendon_slack_length", h.tendon_slack_length);
      if (!(h.pennation_at_optimal >= 0 && h.pennation_at_optimal < std::numbers::pi / 2))
        fail(m.key + ".pennation_at_optimal", number_text(h.pennation_at_optimal),
             "must be in [0, pi/2)");
      positive(m.key + ".max_contraction_velocity", h.max_contraction_velocity);
      positive(m.key + ".tendon_stiffness", h.tendon_stiffness);
      positive(m.key + ".passive_shift", h.passive_shift);
      positive(m.key + ".passive_scale", h.passive_scale);
      non_negative(m.key + ".strength", h.strength);
      plausible(m.key + ".max_isometric_force", h.max_isometric_force, plausible::kMuscleForce);
      plausible(m.key + ".optimal_fiber_length", h.optimal_fiber_length, plausible::kElementLength);
      plausible(m.key + ".tendon_slack_length", h.tendon_slack_length, plausible::kElementLength);
      plausible(m.key + ".max_contraction_velocity", h.max_contraction_velocity, plausible::kContractionVelocity);
      plausible(m.key + ".tendon_stiffness", h.tendon_stiffness, plausible::kTendonStiffness);
      plausible(m.key + ".passive_shift", h.passive_shift, plausible::kPassiveFactor);
      plausible(m.key + ".passive_scale", h.passive_scale, plausible::kPassiveFactor);
      plausible(m.key + ".strength", h.strength, plausible::kStrength);
      Muscle out;
      out.name = m.name;
      out.hill = h;
      if (m.activation_time) positive(m.key + ".activation_time", *m.activation_time);
      if (m.deactivation_time) positive(m.key + ".deactivation_time", *m.deactivation_time);
      if (m.activation_time) plausible(m.key + ".activation_time", *m.activation_time, plausible::kTimeConstant);
      if (m.deactivation_time)
        plausible(m.key + ".deactivation_time", *m.deactivation_time, plausible::kTimeConstant);
      if (m.specific_tension) positive(m.key + ".specific_tension", *m.specific_tension);
      if (m.specific_tension)
        plausible(m.key + ".specific_tension", *m.specific_tension, plausible::kSpecificTension);
      if (m.slow_twitch_ratio && !(*m.slow_twitch_ratio >= 0 && *m.slow_twitch_ratio <= 1))
        fail(m.key + ".slow_twitch_ratio", number_text(*m.slow_twitch_ratio), "must be in [0, 1]");
      out.activation.activation = m.activation_time.value_or(out.activation.activation);
      out.activation.deactivation = m.deactivation_time.value_or(out.activation.deactivation);
      out.metabolics.specific_tension =
          m.specific_tension.value_or(out.metabolics.specific_tension);
      out.metabolics.slow_twitch_ratio =
          m.slow_twitch_ratio.value_or(out.metabolics.slow_twitch_ratio);
      out.path = check_path(m.path);
      model_.muscles.push_back(out);
    }
  }

  // ---- coordinate moments, static test -----------------------------------------------------

  void check_coordinate_moments() {
    std::map<std::string, std::string> names;
    for (const DocCoordinateMoment& m : doc_.coordinate_moments) {
      check_name(m.key, m.name, names);
      const int c = coordinate(m.key + ".coordinate", m.coordinate);
      LawSpec spec;
      CoordinateMomentLaw law = resolve_law<CoordinateMomentKind>(m.key, m.law, spec);
      const CoordinateMoment out{.name = m.name,
                                 .coordinate = c,
                                 .in_static_tests = m.in_static_tests,
                                 .in_gait = m.in_gait,
                                 .law_spec = std::move(spec),
                                 .law = std::move(law)};
      model_.coordinate_moments.push_back(out);
    }
  }

  void check_actuators() {
    std::map<std::string, std::string> names;
    for (const DocActuator& a : doc_.actuators) {
      check_name(a.key, a.name, names);
      CoordinateActuator out;
      out.name = a.name;
      out.coordinate = coordinate(a.key + ".coordinate", a.coordinate);
      positive(a.key + ".optimal_force", a.optimal_force);
      positive(a.key + ".activation_time", a.activation_time);
      plausible(a.key + ".optimal_force", a.optimal_force, plausible::kActuatorForce);
      plausible(a.key + ".activation_time", a.activation_time, plausible::kTimeConstant);
      plausible(a.key + ".min_control", a.min_control, plausible::kControl);
      plausible(a.key + ".max_control", a.max_control, plausible::kControl);
      const double controls[2] = {a.min_control, a.max_control};
      if (!(a.min_control < a.max_control))
        fail(a.key + ".min_control", numbers_text(controls, 2),
             "min_control must be < max_control (here [min_control, max_control])");
      out.optimal_force = a.optimal_force;
      out.activation_time = a.activation_time;
      out.min_control = a.min_control;
      out.max_control = a.max_control;
      model_.actuators.push_back(out);
    }
  }

  void check_gait() {
    if (!doc_.gait) return;
    const DocGait& g = *doc_.gait;
    GaitSettings& out = model_.gait;
    const std::string list_key = g.key + ".no_muscle_moment_coordinates";
    for (std::size_t i = 0; i < g.no_muscle_moment_coordinates.size(); ++i) {
      const std::string key = index_key(list_key, i);
      const int c = coordinate(key, g.no_muscle_moment_coordinates[i]);
      if (std::find(out.no_muscle_moment_coordinates.begin(), out.no_muscle_moment_coordinates.end(),
                    c) != out.no_muscle_moment_coordinates.end())
        fail(key, quote(g.no_muscle_moment_coordinates[i]), "is listed twice");
      out.no_muscle_moment_coordinates.push_back(c);
    }
    if (g.midtarsal_ligaments != "individual" && g.midtarsal_ligaments != "table")
      fail(g.key + ".midtarsal_ligaments", quote(g.midtarsal_ligaments),
           "must be \"individual\" or \"table\"");
    out.midtarsal_ligaments = g.midtarsal_ligaments;
    non_negative(g.key + ".conditional_point_blend_width", g.conditional_point_blend_width);
    plausible(g.key + ".conditional_point_blend_width", g.conditional_point_blend_width, plausible::kBlendWidth);
    out.conditional_point_blend_width = g.conditional_point_blend_width;
  }

  void check_static_test() {
    model_.has_static_test = doc_.static_test.has_value();
    if (!doc_.static_test) return;
    const DocStaticTest& s = *doc_.static_test;
    StaticTestSettings& out = model_.static_test;
    out.knee_angle = s.knee_angle;
    out.mtp_coupling = s.mtp_coupling;
    positive("static_test.body_mass", s.body_mass);
    positive("static_test.body_weight_gravity", s.body_weight_gravity);
    plausible("static_test.knee_angle", s.knee_angle, plausible::kAngle);
    plausible("static_test.mtp_coupling", s.mtp_coupling, plausible::kCoupling);
    plausible("static_test.body_mass", s.body_mass, plausible::kSubjectMass);
    plausible("static_test.body_weight_gravity", s.body_weight_gravity, plausible::kGravityMagnitude);
    out.body_mass = s.body_mass;
    out.body_weight_gravity = s.body_weight_gravity;
    if (s.midtarsal_ligaments != "individual" && s.midtarsal_ligaments != "table")
      fail("static_test.midtarsal_ligaments", quote(s.midtarsal_ligaments),
           "must be \"individual\" or \"table\"");
    out.midtarsal_ligaments = s.midtarsal_ligaments;
    out.bounds.clear();
    for (const DocBound& b : s.bounds) {
      const double v[2] = {b.min, b.max};
      const int c = model_.coordinate_index(b.coordinate);
      if (c < 0) fail(b.key, numbers_text(v, 2), "no coordinate named " + quote(b.coordinate));
      const PlausibleRange& r = model_.coordinates[c].is_translation ? plausible::kTranslation : plausible::kAngle;
      plausible(b.key, b.min, r);
      plausible(b.key, b.max, r);
      ordered_range(b.key, b.min, b.max);
      out.bounds[c] = {b.min, b.max};
    }
  }
};

}  // namespace

Model validate_model(const ModelDocument& doc) { return Validator(doc).run(); }

}  // namespace footbench
