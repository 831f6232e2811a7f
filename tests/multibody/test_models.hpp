// Small models built in code for the kinematics tests, and derivative helpers.
#pragma once

#include <ceres/jet.h>

#include <functional>
#include <string>
#include <vector>

#include "multibody/kinematics.hpp"
#include "multibody/paths.hpp"
#include "model/model.hpp"

namespace footbench::testing {

// Builds a tree of pin-jointed bodies: ground first, then add_pin_body(), then finish().
class ModelBuilder {
 public:
  ModelBuilder() {
    Body ground;
    ground.name = "ground";
    ground.inertia_com.setZero();
    model_.bodies.push_back(ground);
    model_.name = "hand-built";
    model_.file = "<test>";
  }

  // A body of `mass` (CoM at com_B) attached to `parent` by a pin at `location_in_parent`
  // (child origin at the joint centre) about `axis` (parent frame), coordinate `coord`.
  int add_pin_body(const std::string& name, int parent, const Vec3& location_in_parent,
                   const Vec3& axis, const std::string& coord, double mass = 1.0,
                   const Vec3& com_B = Vec3::Zero()) {
    Coordinate c;
    c.name = coord;
    c.range_min = -3.14;
    c.range_max = 3.14;
    c.joint = static_cast<int>(model_.joints.size());
    model_.coordinates.push_back(c);

    Joint j;
    j.name = name + "_joint";
    j.type = JointType::kPin;
    j.parent = parent;
    j.child = static_cast<int>(model_.bodies.size());
    j.location_in_parent = location_in_parent;
    j.axis = axis.normalized();
    j.coordinates = {static_cast<int>(model_.coordinates.size()) - 1};
    j.transform = standard_joint_transform(j);
    model_.joints.push_back(j);

    Body b;
    b.name = name;
    b.mass = mass;
    b.com_B = com_B;
    b.inertia_com = Mat3::Identity() * 1e-3;
    b.parent_joint = static_cast<int>(model_.joints.size()) - 1;
    model_.bodies.push_back(b);
    return static_cast<int>(model_.bodies.size()) - 1;
  }

  int add_cylinder(int body, const Vec3& translation, const Mat3& R_B_C, double radius,
                   double length, WrapQuadrant quadrant) {
    WrapCylinder c;
    c.name = "cyl" + std::to_string(model_.cylinders.size());
    c.body = body;
    c.translation_B = translation;
    c.R_B_C = R_B_C;
    c.radius = radius;
    c.length = length;
    c.quadrant = quadrant;
    model_.cylinders.push_back(c);
    return static_cast<int>(model_.cylinders.size()) - 1;
  }

  Model finish() {
    Model& m = model_;
    m.body_coordinates.assign(m.bodies.size(), {});
    for (std::size_t b = 1; b < m.bodies.size(); ++b) {
      for (int body = static_cast<int>(b); body != kGround;) {
        const Joint& j = m.joints[m.bodies[body].parent_joint];
        for (int c : j.coordinates) m.body_coordinates[b].push_back(c);
        body = j.parent;
      }
    }
    return m;
  }

 private:
  Model model_;
};

inline PathPoint point(int body, const Vec3& p) {
  PathPoint pp;
  pp.body = body;
  pp.location_B = p;
  return pp;
}

inline constexpr WrapQuadrant kAll{-1, 0};
inline constexpr WrapQuadrant kMinusY{1, -1};

// Length of `path` at q (double).
inline double path_length(const Model& m, const Path& path, const std::vector<double>& q) {
  Kinematics<double> kin;
  calc_kinematics<double>(m, q, kin);
  PathGeometry<double> g;
  return calc_path(m, kin, path, g);
}

// Moment arms from the tension mapping (add_path_tension with F = 1).
inline std::vector<double> path_moment_arms(const Model& m, const Path& path,
                                            const std::vector<double>& q) {
  Kinematics<double> kin;
  calc_kinematics<double>(m, q, kin);
  PathGeometry<double> g;
  calc_path(m, kin, path, g);
  return moment_arms(m, kin, g);
}

// -dl/dq by central differences of the double length (step h, error O(h^2)).
inline std::vector<double> fd_moment_arms(const Model& m, const Path& path,
                                          const std::vector<double>& q, double h = 1e-6) {
  std::vector<double> r(q.size());
  for (std::size_t j = 0; j < q.size(); ++j) {
    std::vector<double> qp = q, qm = q;
    qp[j] += h;
    qm[j] -= h;
    r[j] = -(path_length(m, path, qp) - path_length(m, path, qm)) / (2 * h);
  }
  return r;
}

// Length and -dl/dq from forward-mode Jets (N >= number of coordinates).
template <int N>
std::pair<double, std::vector<double>> jet_length_and_moment_arms(const Model& m,
                                                                  const Path& path,
                                                                  const std::vector<double>& q) {
  using J = ceres::Jet<double, N>;
  std::vector<J> qj(q.size());
  for (std::size_t j = 0; j < q.size(); ++j) qj[j] = J(q[j], static_cast<int>(j));
  Kinematics<J> kin;
  calc_kinematics<J>(m, qj, kin);
  PathGeometry<J> g;
  const J l = calc_path(m, kin, path, g);
  std::vector<double> r(q.size());
  for (std::size_t j = 0; j < q.size(); ++j) r[j] = -l.v[static_cast<int>(j)];
  return {l.a, r};
}

}  // namespace footbench::testing
