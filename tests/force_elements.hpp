// Test-only shortcuts to single force elements' generalized forces, outside the one assembly
// (forces/applied_forces.hpp), for tests that check the assembly or a file against them.
//   add_gravity(model, kin, Q): Q += the generalized forces of gravity on every body.
//   add_path_force_element(model, kin, element, Q, geom): the tension [N] of a ligament / plantar
//     fascia from its law (laws/registry.hpp path_force); Q += its generalized forces -F dl/dq.
#pragma once

#include <span>

#include "laws/registry.hpp"
#include "model/model.hpp"
#include "multibody/kinematics.hpp"
#include "multibody/paths.hpp"

namespace footbench {

template <typename T>
void add_gravity(const Model& model, const Kinematics<T>& kin, std::span<T> Q) {
  for (std::size_t b = 1; b < model.bodies.size(); ++b) {
    const Body& body = model.bodies[b];
    if (body.is_frame) continue;
    const Vec3T<T> f = to_T<T>(model.gravity * body.mass);
    add_point_force(model, kin, static_cast<int>(b), point_in_ground(kin, b, body.com_B), f, Q);
  }
}

template <typename T>
T add_path_force_element(const Model& model, const Kinematics<T>& kin,
                         const PathForceElement& element, std::span<T> Q,
                         PathGeometry<T>& geom) {
  const T l = calc_path(model, kin, element.path, geom);
  const T tension = path_force(element.law, l, element.slack_length, element.area);
  add_path_tension(model, kin, geom, tension, Q);
  return tension;
}

}  // namespace footbench
