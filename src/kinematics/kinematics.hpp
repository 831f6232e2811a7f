// Forward kinematics of the body tree and the mapping of forces to generalized forces,
// templated on the scalar type (double, ceres::Jet, ...).
//   calc_kinematics(model, q, ws): body poses X_W_B and every coordinate's motion axis in ground.
//   point Jacobian of coordinate j for a point p on body B:
//     rotation:    dp/dq_j = a_W,j x (p - o_W,j)      (a: unit axis, o: a point on the axis)
//     translation: dp/dq_j = e_W,j
//   generalized force of a force f at p on body B: Q_j += f . dp/dq_j for every coordinate j that
//   moves B (virtual work). A tension F along a path gives Q_j = -F dl/dq_j (moment arm
//   r_j = -dl/dq_j, OpenSim sign convention).
//   Evaluated in Pluecker form: with m_j = o_j x a_j (the axis moment, computed once per pose),
//   f . (a_j x (p - o_j)) = a_j . (p x f) + m_j . f, so a force costs one cross product however
//   many coordinates move its body, and forces on one body can be summed into a wrench first
//   (add_wrench).
// Units: m, rad, N, N m.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <span>
#include <vector>

#include "model/model.hpp"

namespace footbench {

template <typename T>
using Vec3T = Eigen::Matrix<T, 3, 1>;
template <typename T>
using Mat3T = Eigen::Matrix<T, 3, 3>;

template <typename T>
struct BodyPose {
  Mat3T<T> R_W_B;  // orientation of the body in ground
  Vec3T<T> p_W_B;  // position of the body origin in ground [m]
};

// Workspace of the kinematics: one per thread / sweep; the model is shared and immutable.
template <typename T>
struct Kinematics {
  std::vector<BodyPose<T>> X_W;  // per body (X_W[0] = ground = identity)
  std::vector<Vec3T<T>> axis_W;  // per coordinate: rotation axis or translation direction
  std::vector<Vec3T<T>> origin_W;  // per coordinate: a point on the rotation axis
  std::vector<Vec3T<T>> moment_W;  // per rotation coordinate: origin_W x axis_W (0 for translations)
  std::vector<T> q;  // the coordinates the poses were computed from (conditional path points)
};

// Rotation by angle q about unit axis a (Rodrigues).
template <typename T>
Mat3T<T> axis_angle(const Vec3& a, const T& q) {
  using std::cos;
  using std::sin;
  const T c = cos(q), s = sin(q), v = T(1.0) - c;
  Mat3T<T> R;
  R << c + T(a.x() * a.x()) * v, T(a.x() * a.y()) * v - T(a.z()) * s,
      T(a.x() * a.z()) * v + T(a.y()) * s,  //
      T(a.y() * a.x()) * v + T(a.z()) * s, c + T(a.y() * a.y()) * v,
      T(a.y() * a.z()) * v - T(a.x()) * s,  //
      T(a.z() * a.x()) * v - T(a.y()) * s, T(a.z() * a.y()) * v + T(a.x()) * s,
      c + T(a.z() * a.z()) * v;
  return R;
}

template <typename T>
Vec3T<T> to_T(const Vec3& v) {
  return Vec3T<T>(T(v.x()), T(v.y()), T(v.z()));
}

// Body poses and coordinate axes from the full coordinate vector q (size model.coordinates).
template <typename T>
void calc_kinematics(const Model& model, std::span<const T> q, Kinematics<T>& ws) {
  const std::size_t nb = model.bodies.size();
  ws.q.assign(q.begin(), q.end());
  ws.X_W.resize(nb);
  ws.axis_W.assign(model.coordinates.size(), Vec3T<T>::Zero());
  ws.origin_W.assign(model.coordinates.size(), Vec3T<T>::Zero());
  ws.X_W[kGround] = {Mat3T<T>::Identity(), Vec3T<T>::Zero()};
  // Bodies are in topological order, so each parent is done before its children.
  for (std::size_t b = 1; b < nb; ++b) {
    const Joint& j = model.joints[model.bodies[b].parent_joint];
    const BodyPose<T>& P = ws.X_W[j.parent];
    BodyPose<T>& C = ws.X_W[b];
    const Vec3T<T> o_W = P.p_W_B + P.R_W_B * to_T<T>(j.location_in_parent);
    switch (j.type) {
      case JointType::kWeld:
        C.R_W_B = P.R_W_B;
        break;
      case JointType::kPin: {
        const int c = j.coordinates[0];
        C.R_W_B = P.R_W_B * axis_angle(j.axis, q[c]);
        ws.axis_W[c] = P.R_W_B * to_T<T>(j.axis);
        ws.origin_W[c] = o_W;
        break;
      }
      case JointType::kRig6: {
        // R = Rz(tilt) Rx(list) Ry(rotation); translations along the parent (ground) axes.
        const auto& k = j.coordinates;
        const Mat3T<T> Rz = axis_angle(Vec3::UnitZ(), q[k[0]]);
        const Mat3T<T> Rzx = Rz * axis_angle(Vec3::UnitX(), q[k[1]]);
        const Vec3T<T> t(q[k[3]], q[k[4]], q[k[5]]);
        const Vec3T<T> origin = o_W + P.R_W_B * t;
        C.R_W_B = P.R_W_B * Rzx * axis_angle(Vec3::UnitY(), q[k[2]]);
        ws.axis_W[k[0]] = P.R_W_B.col(2);
        ws.axis_W[k[1]] = P.R_W_B * Rz.col(0);
        ws.axis_W[k[2]] = P.R_W_B * Rzx.col(1);
        for (int i = 0; i < 3; ++i) {
          ws.origin_W[k[i]] = origin;
          ws.axis_W[k[3 + i]] = P.R_W_B.col(i);
        }
        C.p_W_B = origin - C.R_W_B * to_T<T>(j.location_in_child);
        continue;
      }
    }
    C.p_W_B = o_W - C.R_W_B * to_T<T>(j.location_in_child);
  }
  ws.moment_W.resize(model.coordinates.size());
  for (std::size_t c = 0; c < model.coordinates.size(); ++c)
    ws.moment_W[c] = model.coordinates[c].is_translation ? Vec3T<T>::Zero().eval()
                                                         : ws.origin_W[c].cross(ws.axis_W[c]).eval();
}

// Position in ground of a point fixed in body b (p_B: a double or T vector in the body frame).
template <typename T, typename V>
Vec3T<T> point_in_ground(const Kinematics<T>& ws, int b, const Eigen::MatrixBase<V>& p_B) {
  return ws.X_W[b].p_W_B + ws.X_W[b].R_W_B * p_B.template cast<T>();
}

// dp/dq_j of a point p (ground) attached to a body moved by coordinate j.
template <typename T>
Vec3T<T> point_jacobian(const Model& model, const Kinematics<T>& ws, int j, const Vec3T<T>& p_W) {
  if (model.coordinates[j].is_translation) return ws.axis_W[j];
  return ws.axis_W[j].cross(p_W - ws.origin_W[j]);
}

// Q += generalized forces of a wrench on body b: force f_W [N] and its moment about the ground
// origin tau_W [N m] (for a force f at p: tau = p x f). Q_j = a_j . tau + m_j . f (rotation),
// a_j . f (translation).
template <typename T>
void add_wrench(const Model& model, const Kinematics<T>& ws, int b, const Vec3T<T>& tau_W,
                const Vec3T<T>& f_W, std::span<T> Q) {
  for (int j : model.body_coordinates[b])
    Q[j] += model.coordinates[j].is_translation ? ws.axis_W[j].dot(f_W)
                                                : ws.axis_W[j].dot(tau_W) + ws.moment_W[j].dot(f_W);
}

// Q += generalized force of force f_W applied at ground point p_W on body b.
template <typename T>
void add_point_force(const Model& model, const Kinematics<T>& ws, int b, const Vec3T<T>& p_W,
                     const Vec3T<T>& f_W, std::span<T> Q) {
  add_wrench(model, ws, b, Vec3T<T>(p_W.cross(f_W)), f_W, Q);
}

// Q += generalized force of a pure torque m_W acting on body b.
template <typename T>
void add_body_torque(const Model& model, const Kinematics<T>& ws, int b, const Vec3T<T>& m_W,
                     std::span<T> Q) {
  for (int j : model.body_coordinates[b])
    if (!model.coordinates[j].is_translation) Q[j] += m_W.dot(ws.axis_W[j]);
}

// Q += generalized forces of gravity on every body.
template <typename T>
void add_gravity(const Model& model, const Kinematics<T>& ws, std::span<T> Q) {
  for (std::size_t b = 1; b < model.bodies.size(); ++b) {
    const Body& body = model.bodies[b];
    if (body.is_frame) continue;
    const Vec3T<T> f = to_T<T>(model.gravity * body.mass);
    add_point_force(model, ws, static_cast<int>(b), point_in_ground(ws, b, body.com_B), f, Q);
  }
}

}  // namespace footbench
