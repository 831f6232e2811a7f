// The static equilibrium of the tibia and foot under a vertical tibia load (experiments.md §1),
// written once over the scalar type so that Ceres differentiates it and plain evaluation reuses it.
//
// Unknowns x (layout in StaticLayout):
//   tibia_ty [m], tibia_tilt, tibia_list [rad],
//   ankle, subtalar, midtarsal [rad] (midtarsal absent when locked), q_mtp [rad] (only when the
//   toes are held at a fixed orientation), one normalised tendon force per present muscle,
//   and the external toe torque T_toe [N m].
// Residuals (one per unknown):
//   generalized-force balance of every free foot coordinate and of the MTP (with T_toe) [N m],
//   vertical tibia balance Q_ty - F_load = 0 [N],
//   static Hill equilibrium of every present muscle, times Fmax [N],
//   two horizontal conditions (x, z of the ankle / midtarsal centre = 0, or tilt = list = 0),
//   scaled by kHorizontalScale [N/m] so that they read in N,
//   the toe-orientation condition when the toes are held exactly (scaled by kAngleScale [N m/rad]).
// The generalized forces gather gravity, contact, ligaments, plantar fascia, muscle tendons and
// the coordinate moments active in the static tests (spec §8).
#pragma once

#include <cmath>
#include <span>
#include <string>
#include <vector>

#include <ceres/jet.h>

#include "equilibrium/static_case.hpp"
#include "multibody/kinematics.hpp"
#include "multibody/paths.hpp"
#include "laws/monotone_table.hpp"

namespace footbench {

inline constexpr double kHorizontalScale = 1.0e4;  // N per m of horizontal offset
inline constexpr double kAngleScale = 100.0;       // N m per rad of toe orientation error

// Which model coordinates play which role in the static test.
struct StaticCoordinates {
  int tilt, list, rotation, tx, ty, tz;  // the rig
  int knee, ankle, subtalar, midtarsal, mtp;
  int talus, calcn, midfoot, toes;  // bodies whose origins are measured
};
StaticCoordinates find_static_coordinates(const Model& m);

// Layout of the unknown vector x and of the residual vector.
struct StaticLayout {
  StaticCoordinates c;
  std::vector<int> free_coordinates;  // model coordinate of each leading unknown, in x order
  std::vector<int> muscles;           // present muscles, in x order after the coordinates
  int first_muscle = 0;               // index in x of the first tendon force
  int toe_torque = 0;                 // index in x of T_toe
  int size = 0;                       // number of unknowns = number of residuals
  bool solve_mtp = false;             // q_mtp is an unknown (toes held at a fixed orientation)
  // Residual rows: [0, n_coord_eq) generalized forces of the free coordinates (incl. mtp);
  // then Hill per present muscle; then the two horizontal rows; then the toe row.
  std::vector<int> balance_coordinates;  // model coordinate of each generalized-force row
  int first_hill_row = 0, horizontal_row = 0, toe_row = -1;
  // Midtarsal ligament moment table (static_test.midtarsal_ligaments = "table").
  const MonotoneCubicTable* ligament_table = nullptr;
};

StaticLayout make_static_layout(const Model& m, const StaticCase& c);

// Scratch space of one residual evaluation (one per thread / scalar type).
template <typename T>
struct StaticWorkspace {
  Kinematics<T> kin;
  PathGeometry<T> geom;
  std::vector<T> q;  // all model coordinates
  std::vector<T> Q;  // generalized forces
  std::vector<T> tendon, lmt;  // per present muscle: tendon force [N], muscle-tendon length [m]
  // Per present muscle, when `keep_unit_tension` is set: the generalized forces of a unit tendon
  // tension (Q_k = -dl_k/dq, N m/N or N/N), and the muscle's contribution is F_k Q_k.
  bool keep_unit_tension = false;
  std::vector<std::vector<T>> unit_tension_Q;
  // Scratch of static_residuals_and_jacobian (unknowns and residuals as T, Jet slot per unknown).
  std::vector<T> x_scratch, r_scratch;
  std::vector<int> slot;
};

// Every model coordinate from the unknowns (locked and prescribed ones filled in).
template <typename T>
void fill_coordinates(const Model& m, const StaticCase& c, const StaticLayout& L, const T* x,
                      std::vector<T>& q) {
  q.resize(m.coordinates.size());
  for (std::size_t i = 0; i < m.coordinates.size(); ++i) q[i] = T(m.coordinates[i].default_value);
  q[L.c.tilt] = T(0.0);
  q[L.c.list] = T(0.0);
  q[L.c.rotation] = T(0.0);
  q[L.c.tx] = T(0.0);
  q[L.c.tz] = T(0.0);
  q[L.c.knee] = T(m.static_test.knee_angle);
  for (std::size_t k = 0; k < L.free_coordinates.size(); ++k) q[L.free_coordinates[k]] = x[k];
  if (!L.solve_mtp) {
    const T q_mtj = L.c.midtarsal >= 0 ? q[L.c.midtarsal] : T(0.0);
    q[L.c.mtp] = T(c.toe_angle) - T(m.static_test.mtp_coupling) * q_mtj;
  }
}

// Sphere indentation [m] (> 0 when penetrating the floor) and the contact point on the floor.
template <typename T>
T sphere_indentation(const Model& m, const Kinematics<T>& kin, const ContactSphere& s,
                     Vec3T<T>* contact_point = nullptr) {
  const Vec3T<T> C = point_in_ground(kin, s.body, s.center_B);
  const T d = T(s.radius) - (C.y() - T(m.floor.height));
  if (contact_point) *contact_point = Vec3T<T>(C.x(), T(m.floor.height) - d / T(2.0), C.z());
  return d;
}

// Pitch of the toes segment relative to the ground [rad] (positive: toes dorsiflexed, tip up).
template <typename T>
T toe_pitch(const Kinematics<T>& kin, int toes) {
  using std::atan2;
  const Mat3T<T>& R = kin.X_W[toes].R_W_B;
  return atan2(R(1, 0), R(0, 0));
}

// Generalized forces of everything but the rig load and the toe torque, at coordinates ws.q,
// with tendon forces F_T [N] of the present muscles. Also returns the muscle-tendon lengths.
template <typename T>
void add_static_forces(const Model& m, const StaticCase& c, const StaticLayout& L,
                       const T* tendon_forces, StaticWorkspace<T>& ws, T* muscle_lengths) {
  calc_kinematics(m, std::span<const T>(ws.q), ws.kin);
  ws.Q.assign(m.coordinates.size(), T(0.0));
  std::span<T> Q(ws.Q);
  add_gravity(m, ws.kin, Q);
  // Contact: only the spheres of the static tests; zero velocity, so no friction (spec §4.2).
  for (const ContactSphere& s : m.contact_spheres) {
    if (!s.in_static_tests) continue;
    Vec3T<T> P;
    const T d = sphere_indentation(m, ws.kin, s, &P);
    const T f = contact_normal_force(s.law, d, T(0.0), s.radius);
    add_point_force(m, ws.kin, s.body, P, Vec3T<T>(T(0.0), f, T(0.0)), Q);
  }
  // Midtarsal ligaments: each bundle, or their tabulated lumped moment.
  if (L.ligament_table) {
    Q[L.c.midtarsal] += (*L.ligament_table)(ws.q[L.c.midtarsal]);
  } else {
    for (std::size_t i = 0; i < m.ligaments.size(); ++i)
      if (c.ligament_present[i]) add_path_force_element(m, ws.kin, m.ligaments[i], Q, ws.geom);
  }
  if (c.fascia_present && m.plantar_fascia())
    add_path_force_element(m, ws.kin, *m.plantar_fascia(), Q, ws.geom);
  // Muscles: tendon force along the path.
  if (ws.keep_unit_tension) ws.unit_tension_Q.resize(L.muscles.size());
  for (std::size_t k = 0; k < L.muscles.size(); ++k) {
    const Muscle& mu = m.muscles[L.muscles[k]];
    muscle_lengths[k] = calc_path(m, ws.kin, mu.path, ws.geom);
    if (ws.keep_unit_tension) {
      std::vector<T>& Qk = ws.unit_tension_Q[k];
      Qk.assign(m.coordinates.size(), T(0.0));
      add_path_tension(m, ws.kin, ws.geom, T(1.0), std::span<T>(Qk));
      for (std::size_t j = 0; j < Qk.size(); ++j) Q[j] += tendon_forces[k] * Qk[j];
    } else {
      add_path_tension(m, ws.kin, ws.geom, tendon_forces[k], Q);
    }
  }
  // Coordinate moments of the static tests (limit torques; spec §8).
  for (const CoordinateMoment& cm : m.coordinate_moments)
    if (cm.in_static_tests) Q[cm.coordinate] += coordinate_moment(cm.law, ws.q[cm.coordinate]);
}

// The residual vector r (size L.size) at unknowns x for a vertical load [N].
template <typename T>
void static_residuals(const Model& m, const StaticCase& c, const StaticLayout& L, double load,
                      const T* x, T* r, StaticWorkspace<T>& ws) {
  fill_coordinates(m, c, L, x, ws.q);
  const std::size_t nm = L.muscles.size();
  ws.tendon.resize(nm);
  ws.lmt.resize(nm);
  for (std::size_t k = 0; k < nm; ++k)
    ws.tendon[k] = x[L.first_muscle + k] * T(m.muscles[L.muscles[k]].hill.max_isometric_force);
  add_static_forces(m, c, L, ws.tendon.data(), ws, ws.lmt.data());
  const std::vector<T>& lmt = ws.lmt;
  // Generalized-force balance of the free coordinates; T_toe closes the MTP balance.
  for (std::size_t k = 0; k < L.balance_coordinates.size(); ++k) {
    const int j = L.balance_coordinates[k];
    T v = ws.Q[j];
    if (j == L.c.ty) v -= T(load);  // the rig pushes the tibia down with the load
    if (j == L.c.mtp) v += x[L.toe_torque];
    r[k] = v;
  }
  // Static fibre-tendon equilibrium at the case's activation.
  for (std::size_t k = 0; k < nm; ++k) {
    const Muscle& mu = m.muscles[L.muscles[k]];
    r[L.first_hill_row + k] =
        hill::static_equilibrium_residual(mu.hill, lmt[k], x[L.first_muscle + k], c.activation) *
        T(mu.hill.max_isometric_force);
  }
  // Horizontal conditions.
  const HorizontalCondition h = c.horizontal == HorizontalCondition::kPaper
                                    ? (c.activation > 0 ? HorizontalCondition::kMidtarsalBelowKnee
                                                        : HorizontalCondition::kAnkleBelowKnee)
                                    : c.horizontal;
  if (h == HorizontalCondition::kTibiaVertical) {
    r[L.horizontal_row] = ws.q[L.c.tilt] * T(kHorizontalScale);
    r[L.horizontal_row + 1] = ws.q[L.c.list] * T(kHorizontalScale);
  } else {
    const int b = h == HorizontalCondition::kAnkleBelowKnee ? L.c.talus : L.c.midfoot;
    const Vec3T<T>& p = ws.kin.X_W[b].p_W_B;
    const Vec3T<T>& knee = ws.kin.X_W[m.joints[m.bodies[L.c.talus].parent_joint].parent].p_W_B;
    r[L.horizontal_row] = (p.x() - knee.x()) * T(kHorizontalScale);
    r[L.horizontal_row + 1] = (p.z() - knee.z()) * T(kHorizontalScale);
  }
  if (L.toe_row >= 0) r[L.toe_row] = (toe_pitch(ws.kin, L.c.toes) - T(c.toe_angle)) * T(kAngleScale);
}

// Width of the Jets of static_residuals_and_jacobian: every unknown but the tendon forces (at
// most ty, tilt, list, ankle, subtalar, midtarsal, mtp and T_toe).
inline constexpr int kPoseJetSize = 8;
using PoseJet = ceres::Jet<double, kPoseJetSize>;

// The residuals r and their Jacobian J = dr/dx (row-major, L.size x L.size) at x, exactly the
// derivative of static_residuals, computed with the problem's structure instead of one Jet slot
// per unknown:
//   * the pose unknowns (all but the tendon forces; their index in x -> Jet slot in order) by
//     forward-mode Jets of width kPoseJetSize through the same templated code;
//   * the normalised tendon forces F~_k analytically: they enter the generalized forces linearly,
//     dQ_j/dF~_k = Fmax_k Q_kj with Q_k the generalized forces of a unit tension (the negative
//     moment arms), enter only their own Hill row (d/dF~_k by a one-slot Jet), and no horizontal
//     or toe row.
// About 10x cheaper than a Jet over every unknown for the nominal model (20 unknowns). Checked
// against full autodiff in tests/equilibrium/structured_jacobian_test.cpp.
void static_residuals_and_jacobian(const Model& m, const StaticCase& c, const StaticLayout& L,
                                   double load, const double* x, double* r, double* J,
                                   StaticWorkspace<PoseJet>& ws);

}  // namespace footbench
