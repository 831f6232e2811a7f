// Forward kinematics of the body tree and the mapping of forces to generalized forces,
// templated on the scalar type (double, ceres::Jet, ...).
//   calc_kinematics(model, q, ws): body poses X_W_B and every coordinate's motion axis in ground,
//     in Pluecker form S_j = (w_j, v_j) at the ground origin (SpatialAxis below).
//   point Jacobian of coordinate j for a point p on a body B that j moves: dp/dq_j = v_j + w_j x p
//     (rotation about unit axis a through o: w = a, v = o x a, so dp/dq = a x (p - o);
//     translation along e: w = 0, v = e).
//   generalized force of a force f at p on body B: Q_j += f . dp/dq_j for every coordinate j that
//   moves B (virtual work). A tension F along a path gives Q_j = -F dl/dq_j (moment arm
//   r_j = -dl/dq_j, OpenSim sign convention).
//   In Pluecker form f . (v_j + w_j x p) = w_j . (p x f) + v_j . f, so a force costs one cross
//   product however many coordinates move its body, and forces on one body can be summed into a
//   wrench first (add_wrench).
// Units: m, rad, N, N m.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <span>
#include <stdexcept>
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

// A motion axis in ground, Pluecker form at the ground origin: a body moved by q_c with speed
// qdot_c has angular velocity w qdot_c and the velocity of its point p is (v + w x p) qdot_c.
// Rotation about unit axis a through point o: w = a, v = o x a; translation along e: w = 0, v = e.
template <typename T>
struct SpatialAxis {
  Vec3T<T> w = Vec3T<T>::Zero();
  Vec3T<T> v = Vec3T<T>::Zero();
};

// Workspace of the kinematics: one per thread / sweep; the model is shared and immutable.
template <typename T>
struct Kinematics {
  std::vector<BodyPose<T>> X_W;  // per body (X_W[0] = ground = identity)
  std::vector<SpatialAxis<T>> S;  // per coordinate: its motion axis in ground (sum over the
                                  // transform axes it drives, each times df/dq)
  // Per transform axis of every joint (Joint::transform, joints in order; joint_axis_begin[j]
  // is the first of joint j): the axis in ground (unit, not yet times df/dq) and df/dq.
  std::vector<SpatialAxis<T>> axis_S;
  std::vector<T> axis_rate;  // df/dq of the axis function at q (0 for a constant axis)
  std::vector<int> joint_axis_begin;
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

namespace kinematics_detail {
// df/dq of a transform-axis function at q (exact for constant and linear functions; a spline in
// a joint is refused when the model is read).
template <typename T>
T axis_function_rate(const ScalarFunction& f) {
  switch (f.kind) {
    case ScalarFunction::Kind::kConstant: return T(0.0);
    case ScalarFunction::Kind::kLinear: return T(f.scale * f.slope);
    case ScalarFunction::Kind::kSimmSpline: break;
  }
  throw std::logic_error("a spline transform axis reached the kinematics");
}
}  // namespace kinematics_detail

// Body poses and coordinate axes from the full coordinate vector q (size model.coordinates).
// Every joint is its compiled transform (model.hpp Joint): translations along the axes of the
// parent offset frame F, then rotations in a body-fixed sequence about the child-side origin.
template <typename T>
void calc_kinematics(const Model& model, std::span<const T> q, Kinematics<T>& ws) {
  const std::size_t nb = model.bodies.size();
  ws.q.assign(q.begin(), q.end());
  ws.X_W.resize(nb);
  ws.S.assign(model.coordinates.size(), SpatialAxis<T>{});
  ws.X_W[kGround] = {Mat3T<T>::Identity(), Vec3T<T>::Zero()};
  if (ws.joint_axis_begin.size() != model.joints.size() + 1) {
    ws.joint_axis_begin.assign(model.joints.size() + 1, 0);
    for (std::size_t j = 0; j < model.joints.size(); ++j)
      ws.joint_axis_begin[j + 1] = ws.joint_axis_begin[j] + static_cast<int>(model.joints[j].transform.size());
  }
  ws.axis_S.resize(ws.joint_axis_begin.back());
  ws.axis_rate.resize(ws.joint_axis_begin.back());
  // Bodies are in topological order, so each parent is done before its children.
  for (std::size_t b = 1; b < nb; ++b) {
    const int ji = model.bodies[b].parent_joint;
    const Joint& j = model.joints[ji];
    const BodyPose<T>& P = ws.X_W[j.parent];
    BodyPose<T>& C = ws.X_W[b];
    // Parent offset frame F in ground.
    const Mat3T<T> R_W_F = P.R_W_B * j.R_parent_F.template cast<T>();
    Vec3T<T> o_W = P.p_W_B + P.R_W_B * to_T<T>(j.location_in_parent);
    int a = ws.joint_axis_begin[ji];
    // Translations: along the F axes.
    for (const TransformAxis& t : j.transform) {
      if (t.is_rotation) continue;
      const Vec3T<T> e = R_W_F * to_T<T>(t.axis);
      const T value = t.coordinate >= 0 ? t.function(q[t.coordinate]) : t.function(T(0.0));
      o_W += e * value;
      ws.axis_S[a] = {Vec3T<T>::Zero(), e};
      ws.axis_rate[a] = t.coordinate >= 0 ? kinematics_detail::axis_function_rate<T>(t.function) : T(0.0);
      ++a;
    }
    // Rotations: each about its axis turned by the preceding ones, through o_W.
    Mat3T<T> R = R_W_F;
    for (const TransformAxis& t : j.transform) {
      if (!t.is_rotation) continue;
      const Vec3T<T> u = R * to_T<T>(t.axis);
      const T angle = t.coordinate >= 0 ? t.function(q[t.coordinate]) : t.function(T(0.0));
      ws.axis_S[a] = {u, o_W.cross(u)};
      ws.axis_rate[a] = t.coordinate >= 0 ? kinematics_detail::axis_function_rate<T>(t.function) : T(0.0);
      R = R * axis_angle(t.axis, angle);
      ++a;
    }
    // Coordinate axes: translations were stored first, so walk the axes in storage order.
    a = ws.joint_axis_begin[ji];
    for (int pass = 0; pass < 2; ++pass)
      for (const TransformAxis& t : j.transform) {
        if (t.is_rotation != (pass == 1)) continue;
        if (t.coordinate >= 0) {
          SpatialAxis<T>& Sc = ws.S[t.coordinate];
          Sc.w += ws.axis_S[a].w * ws.axis_rate[a];
          Sc.v += ws.axis_S[a].v * ws.axis_rate[a];
        }
        ++a;
      }
    C.R_W_B = R * j.R_child_B.transpose().template cast<T>();
    C.p_W_B = o_W - C.R_W_B * to_T<T>(j.location_in_child);
  }
}

// Position in ground of a point fixed in body b (p_B: a double or T vector in the body frame).
template <typename T, typename V>
Vec3T<T> point_in_ground(const Kinematics<T>& ws, int b, const Eigen::MatrixBase<V>& p_B) {
  return ws.X_W[b].p_W_B + ws.X_W[b].R_W_B * p_B.template cast<T>();
}

// dp/dq_j of a point p (ground) attached to a body moved by coordinate j.
template <typename T>
Vec3T<T> point_jacobian(const Kinematics<T>& ws, int j, const Vec3T<T>& p_W) {
  return ws.S[j].v + ws.S[j].w.cross(p_W);
}

// Q += generalized forces of a wrench on body b: force f_W [N] and its moment about the ground
// origin tau_W [N m] (for a force f at p: tau = p x f). Q_j = w_j . tau + v_j . f.
template <typename T>
void add_wrench(const Model& model, const Kinematics<T>& ws, int b, const Vec3T<T>& tau_W,
                const Vec3T<T>& f_W, std::span<T> Q) {
  for (int j : model.body_coordinates[b]) Q[j] += ws.S[j].w.dot(tau_W) + ws.S[j].v.dot(f_W);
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
  for (int j : model.body_coordinates[b]) Q[j] += m_W.dot(ws.S[j].w);
}

}  // namespace footbench
