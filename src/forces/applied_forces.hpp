// The one assembly of the applied forces on the body tree: gravity, foot-ground contact, the
// ligaments and plantar fasciae, the muscles' tendon forces, the coordinate moments (limit
// torques, springs, dampers, the insole) and the coordinate actuators. Used by the static
// problem (qdot = 0, equilibrium/), its reports (experiments/) and the gait module (dynamics/)
// alike; which elements act is a ForceSelection, built by select_forces (the one list of the
// kinds of element and of their gait / static-test flags). Templated on the scalar (double,
// ceres::Jet).
//
//   calc_applied_forces(model, selection, q, qdot, tendon_forces, activations, ws):
//     poses (and body velocities when contact acts) from (q, qdot), then every selected element's
//     own output (contact force and point, path length and lengthening speed, tension, moment) and
//     its generalized forces, summed in ws.Q (and per kind in ws.Q_part when ws.keep_parts is set).
//   subtract_applied_forces(...): the same elements in the same order, each subtracted in turn
//     from ws.Q as given: the balance inertial - Q_1 - Q_2 - ... of a caller that assembles it in
//     parts (the gait point's structured Jacobian, dynamics/gait_point.hpp, one coupling group of
//     Jet slots at a time).
//   With ws.keep_linear_gains also the gains of the inputs the outputs are linear in: dQ/d(tendon
//     force), dQ/d(activation) and d(muscle speed)/d(qdot) = dl/dq (values).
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

#include <algorithm>
#include <array>
#include <initializer_list>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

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

// Kinds of applied force, for the selections and the per-kind generalized forces (reports: joint
// moment parts).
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

// A set of kinds (default: every kind).
class ForceKindSet {
 public:
  ForceKindSet() = default;
  static ForceKindSet only(std::initializer_list<ForceKind> kinds) {
    ForceKindSet s;
    s.bits_ = 0;
    for (ForceKind k : kinds) s.bits_ |= bit(k);
    return s;
  }
  ForceKindSet without(std::initializer_list<ForceKind> kinds) const {
    ForceKindSet s = *this;
    for (ForceKind k : kinds) s.bits_ &= ~bit(k);
    return s;
  }
  bool has(ForceKind k) const { return (bits_ & bit(k)) != 0; }

 private:
  static unsigned bit(ForceKind k) { return 1u << static_cast<int>(k); }
  unsigned bits_ = (1u << kForceKinds) - 1;
};

// Where the forces act. In a gait simulation: every sphere, ligament, fascia, muscle, the
// coordinate moments marked in_gait, the actuators, the model's gait settings (conditional-point
// blend width, the coordinates without muscle moments). In a static test: the spheres and
// coordinate moments marked in_static_tests, the case's present ligaments (or their lumped moment),
// fascia and muscles, no actuators, OpenSim's sharp conditional points.
enum class ForceSetting { kGait, kStaticTest };

struct ForceChoice {
  ForceSetting setting = ForceSetting::kGait;
  ForceKindSet kinds;  // the kinds that act (default all)
  // Static tests: the case's present elements (per Model::ligaments / muscles; empty: all).
  std::vector<bool> ligaments_present, muscles_present;
  bool fascia_present = true;
  // Static tests: a lumped midtarsal moment table (owned by the caller) standing in for the
  // ligament bundles (on mtj_angle_r).
  const MonotoneCubicTable* ligament_table = nullptr;
  bool measure_inactive_paths = true;  // ForceSelection::measure_inactive_paths
};

// The one selection builder: which elements act for `choice`. Throws std::invalid_argument when
// a mask does not match the model.
ForceSelection select_forces(const Model& model, const ForceChoice& choice = {});

// Everything the gait module applies: select_forces(model) (ForceSetting::kGait, every kind).
ForceSelection gait_force_selection(const Model& model);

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
  BodyMotion<T> motion;  // velocities, when a contact sphere is selected or `qddot` is set
  // Set by a caller that needs the body accelerations too (its inertial forces,
  // multibody/dynamics.hpp): one per coordinate, read during the call; ws.motion then also holds
  // the accelerations, from the same velocity pass.
  std::span<const T> qddot;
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
  // The gains of the inputs that Q and the speeds are linear in, as values, when keep_linear_gains
  // (columns of the selected muscles; every actuator when the actuators are selected):
  bool keep_linear_gains = false;
  Eigen::MatrixXd dQ_dtendon_force;  // n x muscles: -dl/dq where the muscle's moment applies, else 0 [m or 1]
  Eigen::MatrixXd dl_dq;             // n x muscles: d speed / d qdot [m or 1]
  Eigen::MatrixXd dQ_dactivation;    // n x actuators: optimal force on its coordinate [N m or N]
  // Leave out a path element's term on a coordinate when it is 0 in value with derivatives within
  // 1e-12 (Eigen's isZero), judged for a muscle by its -dl/dq, for a ligament or fascia by its
  // generalized force. The gait point's path-group passes set it (dynamics/gait_point.cpp): it is
  // the rule of their earlier hand-written sum, kept so that the gait iterates stay the same to
  // the bit (it drops derivative terms of order 1e-13 relative).
  bool skip_negligible_path_terms = false;
  // Scratch.
  PathState<T> path;
  BlendScratch<T> blend;
  std::vector<T> zero_speeds;
};

// Does a muscle's tendon force have a moment on coordinate j under `sel` (not on
// ForceSelection::no_muscle_moment_coordinates)? The assembly's one rule, for the structure of
// callers' Jacobians too.
inline bool muscle_moment_applies(const ForceSelection& sel, std::size_t j) {
  for (int e : sel.no_muscle_moment_coordinates)
    if (e == static_cast<int>(j)) return false;
  return true;
}

namespace forces_detail {
inline bool is_zero(double x) { return x == 0.0; }
template <typename J>
bool is_zero(const J& x) {  // a ceres::Jet: value and derivatives exactly 0
  return x.a == 0.0 && (x.v.array() == 0.0).all();
}
inline double value_of(double x) { return x; }
template <typename J>
double value_of(const J& x) {
  return x.a;
}
// Q_j += value (calc_applied_forces) or Q_j -= value (subtract_applied_forces).
template <bool kSubtract, typename T>
void add(ForceWorkspace<T>& ws, ForceKind kind, std::size_t j, const T& value) {
  if constexpr (kSubtract) {
    ws.Q[j] -= value;
  } else {
    ws.Q[j] += value;
    if (ws.keep_parts) ws.Q_part[static_cast<int>(kind)][j] += value;
  }
}
// 0 in value with derivatives within Eigen's isZero() (1e-12): ForceWorkspace::
// skip_negligible_path_terms.
inline bool is_negligible(double x) { return x == 0.0; }
template <typename J>
bool is_negligible(const J& x) {
  return x.a == 0.0 && x.v.isZero();
}
// Adds tension * unit_Q to the generalized forces, except on the coordinates without muscle
// moments for a muscle. Exactly zero terms are skipped (Q is unchanged by them); with
// ws.skip_negligible_path_terms the negligible ones instead (see there).
template <bool kSubtract, typename T>
void add_tension(ForceWorkspace<T>& ws, const ForceSelection& sel, ForceKind kind,
                 const std::vector<T>& unit_Q, const T& tension) {
  const bool muscle = kind == ForceKind::kMuscle;
  for (std::size_t j = 0; j < unit_Q.size(); ++j) {
    if (muscle && !muscle_moment_applies(sel, j)) continue;
    if (ws.skip_negligible_path_terms && muscle && is_negligible(unit_Q[j])) continue;
    const T f = tension * unit_Q[j];
    if (ws.skip_negligible_path_terms ? !muscle && is_negligible(f) : is_zero(f)) continue;
    add<kSubtract>(ws, kind, j, f);
  }
}
// a . b, exactly zero terms of a skipped.
template <typename T>
T dot(const std::vector<T>& a, std::span<const T> b) {
  T s = T(0.0);
  for (std::size_t j = 0; j < a.size(); ++j)
    if (!is_zero(a[j])) s += a[j] * b[j];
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

namespace forces_detail {
// The assembly (see the header), adding to or subtracting from ws.Q as given.
template <bool kSubtract, typename T>
void assemble(const Model& model, const ForceSelection& sel, std::span<const T> q,
              std::span<const T> qdot, std::span<const T> tendon_forces,
              std::span<const T> activations, ForceWorkspace<T>& ws) {
  const std::size_t n = model.coordinates.size();
  calc_kinematics(model, q, ws.kin);
  if (qdot.empty()) {
    ws.zero_speeds.assign(n, T(0.0));
    qdot = std::span<const T>(ws.zero_speeds);
  }
  if (!ws.qddot.empty() || std::find(sel.spheres.begin(), sel.spheres.end(), 1) != sel.spheres.end())
    calc_body_motion(model, ws.kin, qdot, ws.qddot, ws.motion);
  auto apply_wrench = [&](ForceKind kind, int body, const Vec3T<T>& tau, const Vec3T<T>& f) {
    for (int j : model.body_coordinates[body])
      add<kSubtract>(ws, kind, static_cast<std::size_t>(j),
                     T(ws.kin.S[j].w.dot(tau) + ws.kin.S[j].v.dot(f)));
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
    out.speed = -dot(ws.path.unit_Q, qdot);
    out.tension = on ? path_force(e.law, out.length, e.slack_length, e.area) : T(0.0);
    if (on) add_tension<kSubtract>(ws, sel, kind, ws.path.unit_Q, out.tension);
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
    add<kSubtract>(ws, ForceKind::kLigament, static_cast<std::size_t>(c),
                   ws.lumped_ligament_moments[k]);
  }

  const std::size_t nm = model.muscles.size();
  ws.muscles.assign(nm, PathElementOutput<T>{});
  if (ws.keep_muscle_moment_arms) ws.muscle_moment_arms.resize(nm);
  if (ws.keep_linear_gains) {
    ws.dQ_dtendon_force.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(nm));
    ws.dl_dq.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(nm));
  }
  for (std::size_t i = 0; i < nm; ++i) {
    if (!sel.muscles[i]) continue;
    calc_path_state(model, ws.kin, model.muscles[i].path, w, ws.path, ws.blend);
    PathElementOutput<T>& out = ws.muscles[i];
    out.length = ws.path.length;
    out.speed = -dot(ws.path.unit_Q, qdot);
    out.tension = tendon_forces.empty() ? T(0.0) : tendon_forces[i];
    if (!tendon_forces.empty())
      add_tension<kSubtract>(ws, sel, ForceKind::kMuscle, ws.path.unit_Q, out.tension);
    if (ws.keep_muscle_moment_arms) ws.muscle_moment_arms[i] = ws.path.unit_Q;
    if (ws.keep_linear_gains)
      for (std::size_t j = 0; j < n; ++j) {
        const double u = value_of(ws.path.unit_Q[j]);
        const auto r = static_cast<Eigen::Index>(j), col = static_cast<Eigen::Index>(i);
        ws.dQ_dtendon_force(r, col) = muscle_moment_applies(sel, j) ? u : 0.0;
        ws.dl_dq(r, col) = -u;
      }
  }

  ws.coordinate_moments.assign(model.coordinate_moments.size(), T(0.0));
  for (std::size_t i = 0; i < model.coordinate_moments.size(); ++i) {
    if (!sel.coordinate_moments[i]) continue;
    const CoordinateMoment& cm = model.coordinate_moments[i];
    const std::size_t c = static_cast<std::size_t>(cm.coordinate);
    ws.coordinate_moments[i] = coordinate_moment(cm.law, q[c], qdot[c]);
    add<kSubtract>(ws, ForceKind::kCoordinateMoment, c, ws.coordinate_moments[i]);
  }

  if (sel.actuators && ws.keep_linear_gains) {
    ws.dQ_dactivation.setZero(static_cast<Eigen::Index>(n),
                              static_cast<Eigen::Index>(model.actuators.size()));
    for (std::size_t i = 0; i < model.actuators.size(); ++i)
      ws.dQ_dactivation(model.actuators[i].coordinate, static_cast<Eigen::Index>(i)) =
          model.actuators[i].optimal_force;
  }
  if (sel.actuators && !activations.empty())
    for (std::size_t i = 0; i < model.actuators.size(); ++i) {
      const CoordinateActuator& a = model.actuators[i];
      add<kSubtract>(ws, ForceKind::kActuator, static_cast<std::size_t>(a.coordinate),
                     T(T(a.optimal_force) * activations[i]));
    }
}
}  // namespace forces_detail

// The assembly (see the header). `qdot` empty: at rest. `tendon_forces` per Model::muscles [N]
// (empty: 0); `activations` per Model::actuators (empty: 0).
template <typename T>
void calc_applied_forces(const Model& model, const ForceSelection& sel, std::span<const T> q,
                         std::span<const T> qdot, std::span<const T> tendon_forces,
                         std::span<const T> activations, ForceWorkspace<T>& ws) {
  const std::size_t n = model.coordinates.size();
  ws.Q.assign(n, T(0.0));
  if (ws.keep_parts)
    for (auto& part : ws.Q_part) part.assign(n, T(0.0));
  forces_detail::assemble<false>(model, sel, q, qdot, tendon_forces, activations, ws);
}

// The same elements in the same order, each one's generalized forces subtracted in turn from ws.Q
// as given (one per coordinate); ws.Q_part is not used.
template <typename T>
void subtract_applied_forces(const Model& model, const ForceSelection& sel, std::span<const T> q,
                             std::span<const T> qdot, std::span<const T> tendon_forces,
                             std::span<const T> activations, ForceWorkspace<T>& ws) {
  if (ws.Q.size() != model.coordinates.size())
    throw std::invalid_argument("subtract_applied_forces: ws.Q has " + std::to_string(ws.Q.size()) +
                                " entries for " + std::to_string(model.coordinates.size()) +
                                " coordinates");
  forces_detail::assemble<true>(model, sel, q, qdot, tendon_forces, activations, ws);
}

}  // namespace footbench
