// Whole-body-like trees built in code for the dynamics tests: a floating base (a custom joint with
// three rotations and three translations, as OpenSim's ground_pelvis), children on custom joints
// with up to three oblique rotations, welds, offset frames with orientations, full inertias.
#pragma once

#include <Eigen/Geometry>
#include <random>
#include <string>
#include <vector>

#include "model/model.hpp"

namespace footbench::testing {

class TreeBuilder {
 public:
  explicit TreeBuilder(unsigned seed) : rng_(seed) {
    Body ground;
    ground.name = "ground";
    ground.inertia_com.setZero();
    m_.bodies.push_back(ground);
    m_.name = "tree";
    m_.file = "<test tree>";
  }

  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  Vec3 random_vec(double a) { return Vec3(uniform(-a, a), uniform(-a, a), uniform(-a, a)); }
  Vec3 random_unit() {
    Vec3 v;
    do v = random_vec(1.0);
    while (v.norm() < 0.2);
    return v.normalized();
  }
  Mat3 random_rotation() {
    return Eigen::AngleAxisd(uniform(-3, 3), random_unit()).toRotationMatrix();
  }
  // A physically valid inertia about the CoM: R diag(a, b, c) R^T with a + b >= c etc.
  Mat3 random_inertia(double scale) {
    const double a = uniform(0.3, 1.0) * scale, b = uniform(0.3, 1.0) * scale;
    const double c = uniform(std::abs(a - b), a + b);
    const Mat3 R = random_rotation();
    return R * Vec3(a, b, c).asDiagonal() * R.transpose();
  }

  int add_coordinate(const std::string& name, bool translation) {
    Coordinate c;
    c.name = name;
    c.is_translation = translation;
    c.range_min = translation ? -1.0 : -1.5;
    c.range_max = translation ? 1.0 : 1.5;
    c.joint = static_cast<int>(m_.joints.size());
    m_.coordinates.push_back(c);
    return static_cast<int>(m_.coordinates.size()) - 1;
  }

  // A body on a custom joint. rotation_axes: unit axes of the rotations (0..3), each with its own
  // coordinate; translation_axes likewise (0..3). With `random_frames` the offset frames get random
  // orientations and locations.
  int add_body(const std::string& name, int parent, const std::vector<Vec3>& rotation_axes,
               const std::vector<Vec3>& translation_axes, bool random_frames = true,
               double mass = -1) {
    Joint j;
    j.name = name + "_joint";
    j.type = rotation_axes.empty() && translation_axes.empty() ? JointType::kWeld : JointType::kCustom;
    j.parent = parent;
    j.child = static_cast<int>(m_.bodies.size());
    if (random_frames) {
      j.location_in_parent = random_vec(0.3);
      j.location_in_child = random_vec(0.1);
      j.R_parent_F = random_rotation();
      j.R_child_B = random_rotation();
    }
    for (std::size_t k = 0; k < translation_axes.size(); ++k) {
      TransformAxis t;
      t.is_rotation = false;
      t.axis = translation_axes[k].normalized();
      t.coordinate = add_coordinate(name + "_t" + std::to_string(k), true);
      t.function = ScalarFunction::linear(1.0, 0.0);
      j.coordinates.push_back(t.coordinate);
      j.transform.push_back(t);
    }
    for (std::size_t k = 0; k < rotation_axes.size(); ++k) {
      TransformAxis t;
      t.is_rotation = true;
      t.axis = rotation_axes[k].normalized();
      t.coordinate = add_coordinate(name + "_r" + std::to_string(k), false);
      t.function = ScalarFunction::linear(1.0, 0.0);
      j.coordinates.push_back(t.coordinate);
      j.transform.push_back(t);
    }
    m_.joints.push_back(j);
    Body b;
    b.name = name;
    b.mass = mass > 0 ? mass : uniform(0.5, 10.0);
    b.com_B = random_vec(0.2);
    b.inertia_com = random_inertia(0.05 * b.mass);
    b.parent_joint = static_cast<int>(m_.joints.size()) - 1;
    m_.bodies.push_back(b);
    return static_cast<int>(m_.bodies.size()) - 1;
  }

  Model finish() {
    Model& m = m_;
    m.body_coordinates.assign(m.bodies.size(), {});
    for (std::size_t b = 1; b < m.bodies.size(); ++b) {
      const Joint& j = m.joints[m.bodies[b].parent_joint];
      std::vector<int> q = m.body_coordinates[j.parent];
      q.insert(q.end(), j.coordinates.begin(), j.coordinates.end());
      m.body_coordinates[b] = q;
    }
    return m;
  }

 private:
  std::mt19937 rng_;
  Model m_;
};

// A floating base with a 3-rotation hip, a knee, a 2-rotation ankle, a welded child with an
// oblique frame, and an arm: 6 + 3 + 1 + 2 + 0 + 3 + 1 = 16 coordinates.
inline Model random_body_tree(unsigned seed) {
  TreeBuilder t(seed);
  const int pelvis = t.add_body("pelvis", kGround, {Vec3::UnitZ(), Vec3::UnitX(), Vec3::UnitY()},
                                {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()}, false, 11.0);
  const int femur = t.add_body("femur", pelvis, {t.random_unit(), t.random_unit(), t.random_unit()}, {});
  const int tibia = t.add_body("tibia", femur, {t.random_unit()}, {});
  const int foot = t.add_body("foot", tibia, {t.random_unit(), t.random_unit()}, {});
  t.add_body("toes_weld", foot, {}, {});
  const int arm = t.add_body("arm", pelvis, {t.random_unit(), t.random_unit(), t.random_unit()}, {});
  t.add_body("forearm", arm, {t.random_unit()}, {});
  return t.finish();
}

}  // namespace footbench::testing
