// Analysis of a walking trajectory with the whole-body model (footbench gait analyze): at every
// sample, the foot-ground contact from the pose and velocities, the net generalized force each
// coordinate needs (inverse dynamics), the plantar fascia, ligament and coordinate-moment loads,
// and the gait phases.
//
//   tau_ID = M(q) qddot + C(q, qdot) qdot - Q_gravity(q) - Q_contact(q, qdot)
// per coordinate (N m, or N for translations): what joint moments (and, on the six pelvis
// coordinates, residual "hand of God" forces) must supply (Falisse et al. 2019, inverse dynamics).
// For a measured trajectory, which is not dynamically consistent, the pelvis rows are its
// residuals.
// Ground reaction per foot (the spheres on that foot's bodies, by the `_r`/`_l` suffix of their
// body): force, moment about the ground origin, centre of pressure and free moment as OpenSim's
// external loads (docs/gait.md): where F_y > F_thr, x_cop = M_z / F_y, z_cop = -M_x / F_y,
// y_cop = floor height, T_y = M_y - z_cop F_x + x_cop F_z; else COP = 0 and T = 0.
// Stance: F_y > F_thr; F_thr = body mass / 3 in newtons (PredSim's rule, 20.67 N for 62 kg),
// raised by 1 N while no sample of either foot is below it (at most 200 N above the start).
// Muscles are not part of it (their forces are unknown here).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "gait/trajectory.hpp"
#include "model/model.hpp"
#include "multibody/kinematics.hpp"

namespace footbench {

struct FootLoad {
  Vec3 force{0, 0, 0};          // N, on the foot, ground frame
  Vec3 moment{0, 0, 0};         // N m, about the ground origin
  Vec3 cop{0, 0, 0};            // m, centre of pressure (0 when not in stance)
  Vec3 free_torque{0, 0, 0};    // N m, about the COP (only y is non-zero)
};

struct GaitSample {
  double time = 0;
  std::array<FootLoad, 2> feet;            // right, left
  std::vector<Vec3> sphere_force;          // per model contact sphere, N, on the foot
  std::vector<Vec3> sphere_point;          // where it acts (ground frame, m)
  std::vector<double> sphere_indentation;  // m
  std::vector<double> tau_id;              // per coordinate
  std::vector<double> fascia_force, fascia_strain;      // per Model::plantar_fasciae (N, 1)
  std::vector<double> ligament_force, ligament_strain;  // per Model::ligaments
  std::vector<double> coordinate_moment;                // per Model::coordinate_moments (N m)
};

struct GaitAnalysis {
  std::vector<GaitSample> samples;
  std::array<std::vector<int>, 2> foot_spheres;  // sphere indices of the right and left foot
  double body_mass_kg = 0, body_weight_N = 0;
  double stance_threshold_N = 0;
  bool threshold_capped = false;  // raised 200 N without finding a swing sample
  double mean_vertical_grf_N = 0;  // both feet, mean over the samples
  std::array<double, 2> stance_percent{0, 0};
  double pelvis_residual_rms_N = 0;   // RMS over samples of |(tau_tx, tau_ty, tau_tz)|
  double pelvis_residual_moment_rms_Nm = 0;  // the same for the three pelvis rotations
  double peak_plantar_fascia_force_N = 0;
  std::vector<int> pelvis_translations, pelvis_rotations;  // coordinate indices (floating base)
};

// Requires the model to have contact spheres on both feet (an InputError naming the model file
// otherwise) and `trajectory` to be differentiated.
GaitAnalysis analyze_gait(const Model& model, const CoordinateTrajectory& trajectory);

}  // namespace footbench
