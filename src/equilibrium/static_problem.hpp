// The static equilibrium of the tibia and foot under a vertical tibia load (D'Hondt et al. 2024
// static tests), written once over the scalar type so that Ceres differentiates it and plain
// evaluation reuses it.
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
// The generalized forces are the applied-force assembly (forces/applied_forces.hpp) at rest with
// the case's selection (static_force_selection): gravity, the contact spheres of the static tests,
// the present ligaments (or their lumped moment), the plantar fascia, the present muscles' tendon
// forces and the coordinate moments active in the static tests (Falisse et al. 2019, coordinate
// limit torques).
#pragma once

#include <cmath>
#include <span>
#include <string>
#include <vector>

#include <ceres/jet.h>

#include "equilibrium/static_case.hpp"
#include "forces/applied_forces.hpp"
#include "laws/monotone_table.hpp"
#include "multibody/kinematics.hpp"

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
  // The applied forces of the case (static_force_selection).
  ForceSelection forces;
};

// Which applied forces act in a static test (ForceSetting::kStaticTest): gravity, the spheres
// with in_static_tests, the case's present ligaments (none when `ligament_table` stands in for
// them), the fascia when present, the present muscles, the coordinate moments with
// in_static_tests, no actuators; conditional path points switch sharply (OpenSim).
ForceChoice static_force_choice(const StaticCase& c, const MonotoneCubicTable* ligament_table);
ForceSelection static_force_selection(const Model& m, const StaticCase& c,
                                      const MonotoneCubicTable* ligament_table);

// The layout; its force selection uses `ligament_table` (may be null: the individual bundles).
StaticLayout make_static_layout(const Model& m, const StaticCase& c,
                                const MonotoneCubicTable* ligament_table = nullptr);

// Scratch space of one residual evaluation (one per thread / scalar type).
template <typename T>
struct StaticWorkspace {
  ForceWorkspace<T> forces;  // the applied-force assembly (poses, element outputs, Q)
  std::vector<T> q;          // all model coordinates
  std::vector<T> tendon;     // per model muscle: tendon force [N] (0 for absent muscles)
  std::vector<T> lmt;        // per present muscle: muscle-tendon length [m]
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

// Pitch of the toes segment relative to the ground [rad] (positive: toes dorsiflexed, tip up).
template <typename T>
T toe_pitch(const Kinematics<T>& kin, int toes) {
  using std::atan2;
  const Mat3T<T>& R = kin.X_W[toes].R_W_B;
  return atan2(R(1, 0), R(0, 0));
}

// Generalized forces of everything but the rig load and the toe torque, at coordinates ws.q,
// with the present muscles' tendon forces in ws.tendon (per model muscle); also fills ws.lmt.
template <typename T>
void add_static_forces(const Model& m, const StaticLayout& L, StaticWorkspace<T>& ws) {
  calc_applied_forces(m, L.forces, std::span<const T>(ws.q), std::span<const T>(),
                      std::span<const T>(ws.tendon), std::span<const T>(), ws.forces);
  ws.lmt.resize(L.muscles.size());
  for (std::size_t k = 0; k < L.muscles.size(); ++k) ws.lmt[k] = ws.forces.muscles[L.muscles[k]].length;
}

// The residual vector r (size L.size) at unknowns x for a vertical load [N].
template <typename T>
void static_residuals(const Model& m, const StaticCase& c, const StaticLayout& L, double load,
                      const T* x, T* r, StaticWorkspace<T>& ws) {
  fill_coordinates(m, c, L, x, ws.q);
  const std::size_t nm = L.muscles.size();
  ws.tendon.assign(m.muscles.size(), T(0.0));
  for (std::size_t k = 0; k < nm; ++k)
    ws.tendon[L.muscles[k]] = x[L.first_muscle + k] * T(m.muscles[L.muscles[k]].hill.max_isometric_force);
  add_static_forces(m, L, ws);
  const std::vector<T>& lmt = ws.lmt;
  const std::vector<T>& Q = ws.forces.Q;
  // Generalized-force balance of the free coordinates; T_toe closes the MTP balance.
  for (std::size_t k = 0; k < L.balance_coordinates.size(); ++k) {
    const int j = L.balance_coordinates[k];
    T v = Q[j];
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
    const Kinematics<T>& kin = ws.forces.kin;
    const Vec3T<T>& p = kin.X_W[b].p_W_B;
    const Vec3T<T>& knee = kin.X_W[m.joints[m.bodies[L.c.talus].parent_joint].parent].p_W_B;
    r[L.horizontal_row] = (p.x() - knee.x()) * T(kHorizontalScale);
    r[L.horizontal_row + 1] = (p.z() - knee.z()) * T(kHorizontalScale);
  }
  if (L.toe_row >= 0)
    r[L.toe_row] = (toe_pitch(ws.forces.kin, L.c.toes) - T(c.toe_angle)) * T(kAngleScale);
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
