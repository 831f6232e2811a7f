// Velocities, accelerations and the equations of motion of the body tree, templated on the scalar
// (double, ceres::Jet). Generalized speeds are the coordinate derivatives (u = qdot), as for
// Simbody's function-based mobilizer that OpenSim uses for a CustomJoint (OpenSim's CustomJoint,
// Seth et al. 2018).
//
// Spatial vectors are in ground, Pluecker form at the ground origin (kinematics.hpp SpatialAxis):
//   body velocity        V_b = (omega_b, v_b),  velocity of a body point p: v_b + omega_b x p
//   body acceleration    A_b = dV_b/dt = (alpha_b, a_b); acceleration of a body point p:
//                        a_p = a_b + alpha_b x p + omega_b x v_p
//   each transform axis k of a joint moves at rate r_k = (df_k/dq) qdot_c along its axis S_k,
//   which is fixed in the frame that carries it (the parent offset frame moved by the axes before
//   k), so dS_k/dt = V_carrier x S_k with the motion cross product
//   (w1, v1) x (w2, v2) = (w1 x w2, w1 x v2 + v1 x w2).
//   V_b = V_parent + sum_k S_k r_k,  A_b = A_parent + sum_k (V_carrier,k x S_k) r_k + S_k (df_k/dq) qddot_c.
// (Transform functions in joints are constant or linear, so d^2 f/dq^2 = 0.)
//
// Inverse dynamics (the inertial part): per body the force and the moment about the ground origin
// needed to move it as prescribed,
//   F_b = m_b a_com,   tau_b = I_com alpha_b + omega_b x (I_com omega_b) + c_b x F_b,
// mapped to generalized forces like any wrench: inertial_j = sum_b (w_j . tau_b + v_j . F_b) over
// the bodies that coordinate j moves. This is M(q) qddot + C(q, qdot) qdot. Gravity and every other
// applied force are generalized forces of their own (forces/); the equations of motion are
//   inertial(q, qdot, qddot) = Q_applied(q, qdot, ...)
// and the net generalized force a trajectory needs (OpenSim's inverse dynamics) is
//   tau_ID = inertial - Q_gravity - Q_contact.
// Mass matrix: M_ij = sum_b m_b (v_i + w_i x c_b) . (v_j + w_j x c_b) + w_i . I_com,b w_j.
// Units: kg, m, s, rad; generalized forces N m (rotations) or N (translations).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <span>
#include <vector>

#include "multibody/kinematics.hpp"

namespace footbench {

// Motion cross product (w1, v1) x (w2, v2) = (w1 x w2, w1 x v2 + v1 x w2).
template <typename T>
SpatialAxis<T> cross_motion(const SpatialAxis<T>& a, const SpatialAxis<T>& b) {
  return {a.w.cross(b.w), a.w.cross(b.v) + a.v.cross(b.w)};
}

// Workspace of the velocity and acceleration passes (one per thread).
template <typename T>
struct BodyMotion {
  std::vector<SpatialAxis<T>> V;  // per body: (omega [rad/s], v [m/s] at the ground origin)
  std::vector<SpatialAxis<T>> A;  // per body: (alpha [rad/s^2], a [m/s^2]); empty after velocities only
};

namespace dynamics_detail {
template <typename T>
void add_scaled(SpatialAxis<T>& to, const SpatialAxis<T>& s, const T& k) {
  to.w += s.w * k;
  to.v += s.v * k;
}
}  // namespace dynamics_detail

// Body velocities from qdot at the pose in `kin` (calc_kinematics); with `qddot` non-empty also the
// accelerations.
template <typename T>
void calc_body_motion(const Model& model, const Kinematics<T>& kin, std::span<const T> qdot,
                      std::span<const T> qddot, BodyMotion<T>& out) {
  const std::size_t nb = model.bodies.size();
  const bool acc = !qddot.empty();
  out.V.assign(nb, SpatialAxis<T>{});
  out.A.assign(acc ? nb : 0, SpatialAxis<T>{});
  for (std::size_t b = 1; b < nb; ++b) {
    const int ji = model.bodies[b].parent_joint;
    const Joint& j = model.joints[ji];
    SpatialAxis<T> V = out.V[j.parent];
    SpatialAxis<T> A = acc ? out.A[j.parent] : SpatialAxis<T>{};
    int a = kin.joint_axis_begin[ji];
    // Axes in storage order (translations, then rotations in sequence): each carried by the frame
    // moved by the ones before it.
    for (int pass = 0; pass < 2; ++pass)
      for (const TransformAxis& t : j.transform) {
        if (t.is_rotation != (pass == 1)) continue;
        if (t.coordinate >= 0) {
          const SpatialAxis<T>& S = kin.axis_S[a];
          const T rate = kin.axis_rate[a] * qdot[t.coordinate];
          if (acc) {
            dynamics_detail::add_scaled(A, cross_motion(V, S), rate);
            dynamics_detail::add_scaled(A, S, T(kin.axis_rate[a] * qddot[t.coordinate]));
          }
          dynamics_detail::add_scaled(V, S, rate);
        }
        ++a;
      }
    out.V[b] = V;
    if (acc) out.A[b] = A;
  }
}

// Velocity [m/s] in ground of the body point at ground position p_W.
template <typename T>
Vec3T<T> point_velocity(const BodyMotion<T>& motion, int body, const Vec3T<T>& p_W) {
  const SpatialAxis<T>& V = motion.V[body];
  return V.v + V.w.cross(p_W);
}

// Acceleration [m/s^2] in ground of the body point at ground position p_W.
template <typename T>
Vec3T<T> point_acceleration(const BodyMotion<T>& motion, int body, const Vec3T<T>& p_W) {
  const SpatialAxis<T>& V = motion.V[body];
  const SpatialAxis<T>& A = motion.A[body];
  return A.v + A.w.cross(p_W) + V.w.cross(Vec3T<T>(V.v + V.w.cross(p_W)));
}

// Centre of mass [m] and rotational inertia about it [kg m^2] of body b, in ground.
template <typename T>
Vec3T<T> com_in_ground(const Model& model, const Kinematics<T>& kin, int b) {
  return point_in_ground(kin, b, model.bodies[b].com_B);
}
template <typename T>
Mat3T<T> inertia_in_ground(const Model& model, const Kinematics<T>& kin, int b) {
  const Mat3T<T>& R = kin.X_W[b].R_W_B;
  return R * model.bodies[b].inertia_com.template cast<T>() * R.transpose();
}

// The inertial generalized forces M(q) qddot + C(q, qdot) qdot (size n_coordinates), from the
// accelerations in `motion` (calc_body_motion with qddot). Added to `out` (not cleared).
template <typename T>
void add_inertial_forces(const Model& model, const Kinematics<T>& kin, const BodyMotion<T>& motion,
                         std::span<T> out) {
  for (std::size_t bi = 1; bi < model.bodies.size(); ++bi) {
    const Body& body = model.bodies[bi];
    if (body.is_frame || body.mass == 0.0) continue;
    const int b = static_cast<int>(bi);
    const Vec3T<T> c = com_in_ground(model, kin, b);
    const SpatialAxis<T>& V = motion.V[b];
    const SpatialAxis<T>& A = motion.A[b];
    const Vec3T<T> v_c = V.v + V.w.cross(c);
    const Vec3T<T> a_c = A.v + A.w.cross(c) + V.w.cross(v_c);
    const Vec3T<T> F = a_c * T(body.mass);
    const Mat3T<T> I = inertia_in_ground(model, kin, b);
    const Vec3T<T> tau = I * A.w + V.w.cross(Vec3T<T>(I * V.w)) + c.cross(F);
    add_wrench(model, kin, b, tau, F, out);
  }
}

// Mass matrix M(q) (n_coordinates square, symmetric) at the pose in `kin`.
template <typename T>
Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> mass_matrix(const Model& model,
                                                              const Kinematics<T>& kin) {
  const int n = static_cast<int>(model.coordinates.size());
  Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> M =
      Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>::Zero(n, n);
  std::vector<Vec3T<T>> vc, Iw;
  for (std::size_t bi = 1; bi < model.bodies.size(); ++bi) {
    const Body& body = model.bodies[bi];
    if (body.is_frame || body.mass == 0.0) continue;
    const int b = static_cast<int>(bi);
    const std::vector<int>& cs = model.body_coordinates[b];
    const Vec3T<T> c = com_in_ground(model, kin, b);
    const Mat3T<T> I = inertia_in_ground(model, kin, b);
    vc.resize(cs.size());
    Iw.resize(cs.size());
    for (std::size_t k = 0; k < cs.size(); ++k) {
      const SpatialAxis<T>& S = kin.S[cs[k]];
      vc[k] = S.v + S.w.cross(c);  // velocity of the CoM per unit speed
      Iw[k] = I * S.w;
    }
    for (std::size_t k = 0; k < cs.size(); ++k)
      for (std::size_t l = 0; l <= k; ++l) {
        const T mij = T(body.mass) * vc[k].dot(vc[l]) + kin.S[cs[k]].w.dot(Iw[l]);
        M(cs[k], cs[l]) += mij;
        if (k != l) M(cs[l], cs[k]) += mij;
      }
  }
  return M;
}

// Forward dynamics: qddot with M(q) qddot = Q_applied - C(q, qdot) qdot over the unlocked
// coordinates (locked ones get qddot = 0; their rows are carried by the lock). `kin` at q; qdot
// and Q_applied per coordinate. Double only (Eigen's LDLT of the mass matrix).
inline std::vector<double> forward_dynamics(const Model& model, const Kinematics<double>& kin,
                                            std::span<const double> qdot,
                                            std::span<const double> Q_applied) {
  const std::size_t n = model.coordinates.size();
  BodyMotion<double> motion;
  const std::vector<double> zero(n, 0.0);
  calc_body_motion(model, kin, qdot, std::span<const double>(zero), motion);
  std::vector<double> bias(n, 0.0);
  add_inertial_forces(model, kin, motion, std::span<double>(bias));
  const Eigen::MatrixXd M = mass_matrix(model, kin);
  std::vector<int> free;
  for (std::size_t j = 0; j < n; ++j)
    if (!model.coordinates[j].locked) free.push_back(static_cast<int>(j));
  const int nf = static_cast<int>(free.size());
  Eigen::MatrixXd Mf(nf, nf);
  Eigen::VectorXd rhs(nf);
  for (int a = 0; a < nf; ++a) {
    rhs[a] = Q_applied[free[a]] - bias[free[a]];
    for (int b = 0; b < nf; ++b) Mf(a, b) = M(free[a], free[b]);
  }
  const Eigen::VectorXd x = Mf.ldlt().solve(rhs);
  std::vector<double> qddot(n, 0.0);
  for (int a = 0; a < nf; ++a) qddot[free[a]] = x[a];
  return qddot;
}

// Kinetic energy [J] 1/2 qdot^T M qdot, from the body velocities.
template <typename T>
T kinetic_energy(const Model& model, const Kinematics<T>& kin, const BodyMotion<T>& motion) {
  T e = T(0.0);
  for (std::size_t bi = 1; bi < model.bodies.size(); ++bi) {
    const Body& body = model.bodies[bi];
    if (body.is_frame || body.mass == 0.0) continue;
    const int b = static_cast<int>(bi);
    const Vec3T<T> c = com_in_ground(model, kin, b);
    const SpatialAxis<T>& V = motion.V[b];
    const Vec3T<T> v_c = V.v + V.w.cross(c);
    e += T(0.5 * body.mass) * v_c.squaredNorm() +
         T(0.5) * V.w.dot(inertia_in_ground(model, kin, b) * V.w);
  }
  return e;
}

// Gravitational potential energy [J] -sum_b m_b g . c_b.
template <typename T>
T potential_energy(const Model& model, const Kinematics<T>& kin) {
  T e = T(0.0);
  for (std::size_t bi = 1; bi < model.bodies.size(); ++bi) {
    const Body& body = model.bodies[bi];
    if (body.is_frame) continue;
    e -= T(body.mass) * to_T<T>(model.gravity).dot(com_in_ground(model, kin, static_cast<int>(bi)));
  }
  return e;
}

}  // namespace footbench
