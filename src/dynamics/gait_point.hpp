// Everything one time point of a gait simulation evaluates (a collocation point of the optimal
// control problem, Falisse et al. 2019, generalised-force balance; De Groote et al. 2016; Bhargava
// et al. 2004), and its exact Jacobian.
//
// Inputs at the point: coordinates q, speeds qdot, accelerations qddot (n each), normalised
// tendon forces fT, their rates dfT/dt and activations a (one per muscle), actuator activations
// a_act (one per actuator).
// Outputs:
//   dynamics_i = inertial_i(q, qdot, qddot) - Q_i(q, qdot, fT, a_act)  [N m or N], one per
//     coordinate: the generalized-force balance (Falisse et al. 2019, generalised-force balance)
//     with every applied force of the gait selection (forces/applied_forces.hpp): gravity, contact,
//     ligaments, fasciae, muscles F_T = fT Fmax along their paths, coordinate moments, actuators
//     T_max a_act;
//   hill_m = Hill residual (laws/muscle_degroote2016_dynamics.hpp) at (a, fT, dfT, l_MT, v_MT);
//   metabolic_m = Bhargava 2004 rate [W] as PredSim smooths it (excitation = a).
//
// The Jacobian is computed with the problem's structure rather than one Jet slot per input, and
// from the one assembly of the applied forces (forces/applied_forces.hpp) run on each part's
// scalars, the parts taken off the balance in turn (skeleton, actuators, each path group):
//   * the skeleton (kinematics, body motion, inertial forces, gravity, contact, coordinate
//     moments) by forward-mode Jets over the free coordinates' q and qdot (kSkeletonJet slots):
//     calc_applied_forces; qddot enters linearly, d dynamics / d qddot = M(q);
//   * the actuators in double (subtract_applied_forces), linear in a_act (the assembly's gain
//     dQ/d activation);
//   * the paths (muscles, ligaments, fasciae) by Jets over the coordinates of their "group": the
//     coordinates their lengths depend on, partitioned into independent groups (one leg, the
//     trunk, ...), kGroupJet slots each; subtract_applied_forces with the group's elements takes
//     their generalized forces and their q-derivatives off the balance so far. The tendon forces
//     F_T = fT Fmax enter linearly (the assembly's gain dQ/dF_T), and v_MT = dl/dq . qdot linearly
//     in qdot (its gain dl/dq);
//   * the Hill residual and the metabolic rate by Jets over (a, fT, dfT, l_MT, v_MT), chained
//     with the path derivatives.
// Checked against finite differences of the double evaluation in tests/dynamics/.
#pragma once

#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "forces/applied_forces.hpp"
#include "laws/metabolics_bhargava2004.hpp"
#include "model/model.hpp"

namespace footbench {

inline constexpr int kSkeletonJet = 66;  // 2 x the free coordinates (33 for the 4-segment model)
inline constexpr int kGroupJet = 8;      // coordinates of one path group (a leg: hip 3, knee,
                                         // ankle, subtalar, midtarsal, MTP)

// What the point evaluation derives once from the model.
struct GaitPointModel {
  const Model* model = nullptr;
  ForceSelection all;        // the gait selection
  ForceSelection skeleton;   // without paths and actuators
  ForceSelection actuators;  // the actuators alone
  std::vector<int> free;    // unlocked coordinates (Jet slots of the skeleton: q then qdot)
  std::vector<int> slot_of;  // per coordinate: index in `free`, -1 if locked
  // Path groups: coordinates (<= kGroupJet) and the path elements depending on them.
  struct Group {
    std::vector<int> coordinates;
    std::vector<int> slot;     // per coordinate: its Jet slot in the group, -1 if not in it
    ForceSelection forces;     // the group's path elements of the gait selection
    std::vector<int> muscles;  // the group's muscles (those of `forces`)
  };
  std::vector<Group> groups;
  std::vector<int> muscle_group;  // per muscle: its group, -1 if its length depends on nothing
  std::vector<std::vector<int>> muscle_span;  // per muscle: the coordinates its length depends on
  std::vector<Bhargava2004Muscle> metabolics;  // per muscle
  double metabolic_smoothing = 100;  // tanh_b of Bhargava et al. 2004 (100 for the D'Hondt models, 10 gait1018)
};

// Groups and spans from the path geometry: a path depends on the coordinates that move some but
// not all of its bodies (those moving all of them move it rigidly), plus those of its moving and
// conditional points. Throws std::invalid_argument naming the group if one exceeds kGroupJet.
GaitPointModel make_gait_point_model(const Model& model, double metabolic_smoothing);

struct GaitPointInput {
  std::span<const double> q, qdot, qddot;  // per coordinate
  std::span<const double> fT, dfT, a;      // per muscle
  std::span<const double> a_act;           // per actuator
};

struct GaitPointValues {
  std::vector<double> dynamics;   // per coordinate [N m or N]
  std::vector<double> hill;       // per muscle [1]
  std::vector<double> metabolic;  // per muscle [W]
  std::vector<double> muscle_length, muscle_speed;  // per muscle [m, m/s]
  // The assembly's coordinate moments (limit torques, springs, dampers), per
  // Model::coordinate_moments [N m or N]; 0 for those not in the gait selection.
  std::vector<double> coordinate_moment;
};

// The Jacobian of one point. Dynamics rows: dense over (q, qdot, qddot) of every coordinate, fT of
// every muscle and a_act of every actuator. Muscle rows (Hill, metabolic): over the muscle's span
// (q, qdot) and its own (fT, dfT, a).
struct GaitPointJacobian {
  Eigen::MatrixXd dyn_q, dyn_qdot, dyn_qddot;  // n x n
  Eigen::MatrixXd dyn_fT;                      // n x n_muscles
  Eigen::MatrixXd dyn_act;                     // n x n_actuators
  struct MuscleRow {
    std::vector<double> d_q, d_qdot;  // per span coordinate
    double d_fT = 0, d_dfT = 0, d_a = 0;
  };
  std::vector<MuscleRow> hill, metabolic;  // per muscle
  // Per Model::coordinate_moments: d moment / d q of its own coordinate (0 when that is locked).
  std::vector<double> coordinate_moment_dq;
};

// Scratch of the evaluations (one per thread).
struct GaitPointWorkspace;
struct GaitPointWorkspaceDeleter {
  void operator()(GaitPointWorkspace*) const;
};
std::unique_ptr<GaitPointWorkspace, GaitPointWorkspaceDeleter> make_gait_point_workspace();

// Values only (plain double evaluation of the same code).
void evaluate_gait_point(const GaitPointModel& gm, const GaitPointInput& in, GaitPointValues& out,
                         GaitPointWorkspace& ws);
// Values and the Jacobian.
void evaluate_gait_point_jacobian(const GaitPointModel& gm, const GaitPointInput& in,
                                  GaitPointValues& out, GaitPointJacobian& J, GaitPointWorkspace& ws);

}  // namespace footbench
