// The one assembly of the applied forces on the body tree: gravity, foot-ground contact, the
// ligaments and plantar fasciae, the muscles' tendon forces, the coordinate moments (limit
// torques, springs, dampers, the insole) and the coordinate actuators. Used by the static
// problem (qdot = 0, equilibrium/), its reports (experiments/) and the gait module (dynamics/)
// alike; which elements act is a ForceSelection. Templated on the scalar (double, ceres::Jet).
//
//   calc_applied_forces(model, selection, q, qdot, tendon_forces, activations, ws):
//     poses and body velocities from (q, qdot), then every selected element's own output (contact
//     force and point, path length and lengthening speed, tension, moment) and its generalized
//     forces, summed in ws.Q (and per kind in ws.Q_part when ws.keep_parts is set).
//
// Contact (Hunt & Crossley 1975; Serrancolí et al. 2019): indentation d of the sphere into the
// floor half-space, contact point P midway through the overlap, v = velocity of P as a point of the
// sphere's body, v_n = -v_y (positive into the floor), v_t = (v_x, 0, v_z); normal force f_HC(d,
// v_n) and friction magnitude f_f(f_HC, |v_t|^2) from the sphere's contact law; the foot receives
// (0, f_HC, 0) - f_f v_t / v_s at P, v_s = sqrt(|v_t|^2 + cf). Deformation power
// P = v_y(sphere centre) * F_y. With qdot = 0 the friction is exactly 0 (statics).
// Path elements: l(q) and -dl/dq from the path geometry (multibody/paths.hpp, conditional points
// blended over selection.conditional_point_blend_width), lengthening speed v = dl/dq . qdot; a
// ligament or fascia tension F(l) from its law, a muscle's tendon force given; generalized force
// F * (-dl/dq). Muscle moments are not applied on selection.no_muscle_moment_coordinates (the
// 3-segment model's MTPs), though those angles enter the lengths.
// Units: N, N m, m, m/s, W.
#pragma once

#include <array>
#include <span>
#include <utility>
#include <vector>

#include "laws/monotone_table.hpp"
#include "laws/registry.hpp"
#include "model/model.hpp"
#include "multibody/dynamics.hpp"
#include "multibody/kinematics.hpp"
#include "multibody/paths.hpp"

namespace footbench {

// Which applied forces act. Masks are per model element (1 = acts).
struct ForceSelection {
  bool gravity = true;
  std::vector<char> spheres;             // per Model::contact_spheres
  std::vector<char> ligaments;           // per Model::ligaments
  std::vector<char> fasciae;             // per Model::plantar_fasciae
  std::vector<char> muscles;             // per Model::muscles
  std::vector<char> coordinate_moments;  // per Model::coordinate_moments
  bool actuators = false;
  // Lumped midtarsal ligament moments standing in for the bundles of a foot (whose `ligaments`
  // entries are then 0): the coordinate and the moment table (owned by the caller).
  std::vector<std::pair<int, const MonotoneCubicTable*>> lumped_ligament_moments;
  double conditional_point_blend_width = 0;  // rad or m; 0: OpenSim's sharp switch
  std::vector<int> no_muscle_moment_coordinates;
  // Also compute the length and speed of the ligaments and fasciae that do not act (reports show
  // their strain); false skips them.
  bool measure_inactive_paths = true;
};

// Everything the gait module applies: every sphere, ligament, fascia, muscle, the coordinate
// moments marked in_gait, the actuators; the model's gait settings (blend width, MTP exception).
ForceSelection gait_force_selection(const Model& model);

// Kinds of applied force, for the per-kind generalized forces (reports: joint moment parts).
enum class ForceKind {
  kGravity,
  kContact,
  kLigament,         // midtarsal ligaments (bundles or lumped)
  kPlantarFascia,
  kMuscle,
  kCoordinateMoment,  // limit torques, springs, dampers, insole
  kActuator,
};
inline constexpr int kForceKinds = 7;

template <typename T>
struct SphereContact {
  T indentation = T(0.0);              // m, > 0 into the floor
  Vec3T<T> point = Vec3T<T>::Zero();   // contact point P in ground [m]
  Vec3T<T> force = Vec3T<T>::Zero();   // on the foot, at P [N]
  T normal_force = T(0.0);             // f_HC [N]
  T deformation_power = T(0.0);        // v_y(centre) F_y [W]
};

template <typename T>
struct PathElementOutput {
  T length = T(0.0);   // m
  T speed = T(0.0);    // m/s, + lengthening
  T tension = T(0.0);  // N (0 when not selected)
};

// Workspace and outputs of one evaluation (one per thread and scalar type).
template <typename T>
struct ForceWorkspace {
  Kinematics<T> kin;
  BodyMotion<T> motion;  // velocities only
  std::vector<T> Q;      // total generalized force per coordinate [N m or N]
  bool keep_parts = false;
  std::array<std::vector<T>, kForceKinds> Q_part;  // per kind, when keep_parts
  std::vector<SphereContact<T>> contact;           // per Model::contact_spheres
  std::vector<PathElementOutput<T>> ligaments;     // per Model::ligaments
  std::vector<PathElementOutput<T>> fasciae;       // per Model::plantar_fasciae
  std::vector<PathElementOutput<T>> muscles;       // per Model::muscles (tension = tendon force)
  // Per muscle: -dl/dq (the moment arms r = -dl/dq, OpenSim's sign), when keep_muscle_moment_arms.
  bool keep_muscle_moment_arms = false;
  std::vector<std::vector<T>> muscle_moment_arms;
  std::vector<T> coordinate_moments;  // per Model::coordinate_moments [N m or N]
  std::vector<T> lumped_ligament_moments;  // per ForceSelection::lumped_ligament_moments [N m]
  // Scratch.
  PathState<T> path;
  BlendScratch<T> blend;
  std::vector<T> zero_speeds;
};

namespace forces_detail {
template <typename T>
void add(ForceWorkspace<T>& ws, ForceKind kind, std::size_t j, const T& value) {
  ws.Q[j] += value;
  if (ws.keep_parts) ws.Q_part[static_cast<int>(kind)][j] += value;
}
// Adds tension * unit_Q to the generalized forces, except on the excluded coordinates.
template <typename T>
void add_tension(ForceWorkspace<T>& ws, ForceKind kind, const std::vector<T>& unit_Q,
                 const T& tension, const std::vector<int>* excluded = nullptr) {
  for (std::size_t j = 0; j < unit_Q.size(); ++j) {
    if (excluded && !excluded->empty()) {
      bool skip = false;
      for (int e : *excluded) skip |= e == static_cast<int>(j);
      if (skip) continue;
    }
    add(ws, kind, j, T(tension * unit_Q[j]));
  }
}
template <typename T>
T dot(const std::vector<T>& a, std::span<const T> b) {
  T s = T(0.0);
  for (std::size_t j = 0; j < a.size(); ++j) s += a[j] * b[j];
  return s;
}
}  // namespace forces_detail

// Contact of one sphere at the pose and velocities in `ws` (see the header).
template <typename T>
SphereContact<T> sphere_contact(const Model& model, const ContactSphere& s, const Kinematics<T>& kin,
                                const BodyMotion<T>& motion) {
  SphereContact<T> c;
  const Vec3T<T> C = point_in_ground(kin, s.body, s.center_B);
  const T floor = T(model.floor.height);
  c.indentation = T(s.radius) - (C.y() - floor);
  c.point = Vec3T<T>(C.x(), floor - c.indentation / T(2.0), C.z());
  const Vec3T<T> v = point_velocity(motion, s.body, c.point);
  const T v_n = -v.y();
  c.normal_force = contact_normal_force(s.law, c.indentation, v_n, s.radius);
  const T vt2 = v.x() * v.x() + v.z() * v.z();
  const T f_f = contact_friction_force(s.law, c.normal_force, vt2);
  const T per_slip = f_f / contact_slip_speed(s.law, vt2);
  c.force = Vec3T<T>(-per_slip * v.x(), c.normal_force, -per_slip * v.z());
  c.deformation_power = point_velocity(motion, s.body, C).y() * c.force.y();
  return c;
}

// The assembly (see the header). `qdot` empty: at rest. `tendon_forces` per Model::muscles [N]
// (empty: 0); `activations` per Model::actuators (empty: 0).
template <typename T>
void calc_applied_forces(const Model& model, const ForceSelection& sel, std::span<const T> q,
                         std::span<const T> qdot, std::span<const T> tendon_forces,
                         std::span<const T> activations, ForceWorkspace<T>& ws) {
  using forces_detail::add;
  const std::size_t n = model.coordinates.size();
  calc_kinematics(model, q, ws.kin);
  if (qdot.empty()) {
    ws.zero_speeds.assign(n, T(0.0));
    qdot = std::span<const T>(ws.zero_speeds);
  }
  calc_body_motion(model, ws.kin, qdot, std::span<const T>(), ws.motion);
  ws.Q.assign(n, T(0.0));
  if (ws.keep_parts)
    for (auto& part : ws.Q_part) part.assign(n, T(0.0));
  auto apply_wrench = [&](ForceKind kind, int body, const Vec3T<T>& tau, const Vec3T<T>& f) {
    for (int j : model.body_coordinates[body])
      add(ws, kind, static_cast<std::size_t>(j), T(ws.kin.S[j].w.dot(tau) + ws.kin.S[j].v.dot(f)));
  };

  if (sel.gravity)
    for (std::size_t b = 1; b < model.bodies.size(); ++b) {
      const Body& body = model.bodies[b];
      if (body.is_frame) continue;
      const Vec3T<T> f = to_T<T>(model.gravity * body.mass);
      const Vec3T<T> c = point_in_ground(ws.kin, static_cast<int>(b), body.com_B);
      apply_wrench(ForceKind::kGravity, static_cast<int>(b), c.cross(f), f);
    }

  ws.contact.assign(model.contact_spheres.size(), SphereContact<T>{});
  for (std::size_t i = 0; i < model.contact_spheres.size(); ++i) {
    if (!sel.spheres[i]) continue;
    const ContactSphere& s = model.contact_spheres[i];
    ws.contact[i] = sphere_contact(model, s, ws.kin, ws.motion);
    apply_wrench(ForceKind::kContact, s.body, ws.contact[i].point.cross(ws.contact[i].force),
                 ws.contact[i].force);
  }

  const double w = sel.conditional_point_blend_width;
  auto path_element = [&](const PathForceElement& e, bool on, ForceKind kind,
                          PathElementOutput<T>& out) {
    if (!on && !sel.measure_inactive_paths) return;
    calc_path_state(model, ws.kin, e.path, w, ws.path, ws.blend);
    out.length = ws.path.length;
    out.speed = -forces_detail::dot(ws.path.unit_Q, qdot);
    out.tension = on ? path_force(e.law, out.length, e.slack_length, e.area) : T(0.0);
    if (on) forces_detail::add_tension(ws, kind, ws.path.unit_Q, out.tension);
  };
  ws.ligaments.assign(model.ligaments.size(), PathElementOutput<T>{});
  for (std::size_t i = 0; i < model.ligaments.size(); ++i)
    path_element(model.ligaments[i], sel.ligaments[i] != 0, ForceKind::kLigament, ws.ligaments[i]);
  ws.fasciae.assign(model.plantar_fasciae.size(), PathElementOutput<T>{});
  for (std::size_t i = 0; i < model.plantar_fasciae.size(); ++i)
    path_element(model.plantar_fasciae[i], sel.fasciae[i] != 0, ForceKind::kPlantarFascia,
                 ws.fasciae[i]);
  ws.lumped_ligament_moments.assign(sel.lumped_ligament_moments.size(), T(0.0));
  for (std::size_t k = 0; k < sel.lumped_ligament_moments.size(); ++k) {
    const auto& [c, table] = sel.lumped_ligament_moments[k];
    ws.lumped_ligament_moments[k] = (*table)(q[static_cast<std::size_t>(c)]);
    add(ws, ForceKind::kLigament, static_cast<std::size_t>(c), ws.lumped_ligament_moments[k]);
  }

  ws.muscles.assign(model.muscles.size(), PathElementOutput<T>{});
  if (ws.keep_muscle_moment_arms) ws.muscle_moment_arms.resize(model.muscles.size());
  for (std::size_t i = 0; i < model.muscles.size(); ++i) {
    if (!sel.muscles[i]) continue;
    calc_path_state(model, ws.kin, model.muscles[i].path, w, ws.path, ws.blend);
    PathElementOutput<T>& out = ws.muscles[i];
    out.length = ws.path.length;
    out.speed = -forces_detail::dot(ws.path.unit_Q, qdot);
    out.tension = tendon_forces.empty() ? T(0.0) : tendon_forces[i];
    if (!tendon_forces.empty())
      forces_detail::add_tension(ws, ForceKind::kMuscle, ws.path.unit_Q, out.tension,
                                 &sel.no_muscle_moment_coordinates);
    if (ws.keep_muscle_moment_arms) ws.muscle_moment_arms[i] = ws.path.unit_Q;
  }

  ws.coordinate_moments.assign(model.coordinate_moments.size(), T(0.0));
  for (std::size_t i = 0; i < model.coordinate_moments.size(); ++i) {
    if (!sel.coordinate_moments[i]) continue;
    const CoordinateMoment& cm = model.coordinate_moments[i];
    const std::size_t c = static_cast<std::size_t>(cm.coordinate);
    ws.coordinate_moments[i] = coordinate_moment(cm.law, q[c], qdot[c]);
    add(ws, ForceKind::kCoordinateMoment, c, ws.coordinate_moments[i]);
  }

  if (sel.actuators && !activations.empty())
    for (std::size_t i = 0; i < model.actuators.size(); ++i) {
      const CoordinateActuator& a = model.actuators[i];
      add(ws, ForceKind::kActuator, static_cast<std::size_t>(a.coordinate),
          T(T(a.optimal_force) * activations[i]));
    }
}

}  // namespace footbench
