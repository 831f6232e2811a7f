// The model: an immutable, validated description of a tree of rigid bodies with joints,
// stations, contact spheres, path elements (ligaments, plantar fascia, muscles) and coordinate
// moments. Built only by load_model() (model/load_model.hpp), which validates it once, right
// after reading. Computed values live in a separate workspace (multibody/kinematics.hpp, multibody/dynamics.hpp).
//
// Units: SI everywhere. Lengths m, masses kg, inertias kg m^2, angles rad, forces N,
// stresses Pa, areas m^2, moments N m. Frames: ground y up; body frames as in OpenSim.
// Naming: p_B = position in the frame of body B; R_W_B = orientation of B in world (ground).
#pragma once

#include <Eigen/Core>
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "laws/muscle_degroote2016.hpp"
#include "laws/registry.hpp"
#include "model/scalar_function.hpp"

namespace footbench {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

inline constexpr int kGround = 0;  // body index of ground

struct Body {
  std::string name;
  double mass = 0;      // kg
  Vec3 com_B{0, 0, 0};  // m, centre of mass in the body frame
  Mat3 inertia_com;     // kg m^2, about the CoM, body axes
  int parent_joint = -1;  // index into Model::joints; -1 for ground
  bool is_frame = false;  // a massless reference frame (e.g. femur_r for the gastrocnemius origins)
  std::string source;     // provenance note from the file (optional)
};

enum class JointType {
  kPin,     // rotation about `axis` (parent joint frame) by one coordinate
  kWeld,    // rigid
  kRig6,    // ground-tibia rig: R = Rz(tilt) Rx(list) Ry(rotation); origin at (tx, ty, tz)
  kCustom,  // OpenSim CustomJoint: up to 3 rotations and 3 translations (`transform`)
  kPlanar,  // OpenSim PlanarJoint: coordinates (rz, tx, ty): R = Rz(rz), p = (tx, ty, 0)
};

// One axis of a joint's spatial transform (OpenSim TransformAxis). Its value is a function of
// one coordinate (or a constant): an angle [rad] for a rotation, a distance [m] for a
// translation.
struct TransformAxis {
  bool is_rotation = true;
  Vec3 axis{0, 0, 1};   // unit; translations: in the parent offset frame F; rotations: in the
                        // frame turned by the preceding rotations of the same joint
  int coordinate = -1;  // -1: a constant axis
  ScalarFunction function;  // value = function(q_coordinate); constant when coordinate < 0
};

// Pose of the child body (OpenSim joint semantics, OpenSim's CustomJoint, Seth et al. 2018):
//   X_W_child = X_W_parent * X_parent_F * X_FB(q) * inverse(X_child_B),
//   X_parent_F = (R_parent_F, location_in_parent), X_child_B = (R_child_B, location_in_child),
//   X_FB(q) = (R1 R2 R3, p), R_k = Rot(axis_k, f_k(q)) for the rotation axes in order (a
//   body-fixed sequence), p = sum over the translation axes of f_k(q) axis_k, in F.
// Every joint type is compiled into `transform` when the model is validated (translations first,
// then rotations in sequence), so the kinematics has one code path:
//   pin: one rotation about `axis`; rig6: translations x, y, z, rotations z, x, y;
//   planar: translations x, y, rotation z; weld: none; custom: as in the file.
struct Joint {
  std::string name;
  JointType type = JointType::kWeld;
  int parent = kGround;  // body index
  int child = kGround;   // body index
  Vec3 location_in_parent{0, 0, 0};  // m, parent body frame
  Vec3 location_in_child{0, 0, 0};   // m, child body frame
  Mat3 R_parent_F = Mat3::Identity();  // orientation of the parent offset frame in the parent
  Mat3 R_child_B = Mat3::Identity();   // orientation of the child offset frame in the child
  Vec3 axis{0, 0, 1};                // unit, parent frame (pin only)
  std::vector<int> coordinates;      // pin: 1; rig6: tilt, list, rotation, tx, ty, tz; planar:
                                     // rz, tx, ty; custom: in the order they first appear; weld: 0
  std::vector<TransformAxis> transform;  // the compiled transform (see above)
};

// The transform of a pin, rig6, planar or weld joint from its type, axis and coordinates
// (a custom joint's transform comes from the file and is returned unchanged).
std::vector<TransformAxis> standard_joint_transform(const Joint& joint);

struct Coordinate {
  std::string name;
  int joint = -1;
  bool is_translation = false;
  double default_value = 0;  // rad or m
  double range_min = 0, range_max = 0;
  bool clamped = false;
  bool locked = false;  // held at default_value (e.g. the midtarsal in the 3-segment variant)
};

struct Station {
  std::string name;
  int body = kGround;
  Vec3 location_B{0, 0, 0};  // m
  std::string description;
};

// A path point fixed in a body; a conditional one is active only while `coordinate` lies in
// [range_min, range_max] (OpenSim ConditionalPathPoint).
// A moving one (OpenSim MovingPathPoint) has its location components given by functions of
// coordinates: location_B[i] = moving[i](q[moving_coordinate[i]]) where moving_coordinate[i] >= 0.
struct PathPoint {
  int body = kGround;
  Vec3 location_B{0, 0, 0};  // m (the fixed components of a moving point)
  int condition_coordinate = -1;
  double condition_min = 0, condition_max = 0;
  std::array<int, 3> moving_coordinate{-1, -1, -1};
  std::array<ScalarFunction, 3> moving;
  bool is_moving() const {
    return moving_coordinate[0] >= 0 || moving_coordinate[1] >= 0 || moving_coordinate[2] >= 0;
  }
};

// Quadrant restriction of a wrap cylinder: wrapping only on the side of `axis` with `sign`.
struct WrapQuadrant {
  int axis = -1;  // 0 = x, 1 = y, -1 = unrestricted (OpenSim "all")
  int sign = 0;   // +1 or -1
};

struct WrapCylinder {
  std::string name;
  int body = kGround;
  Vec3 translation_B{0, 0, 0};    // m
  Mat3 R_B_C = Mat3::Identity();  // cylinder frame in body frame (from xyz_body_rotation)
  double radius = 0;              // m
  double length = 0;              // m (along the cylinder z axis)
  WrapQuadrant quadrant;
};

// The wrap of a path over a cylinder between path points first..last (0-based, inclusive).
struct PathWrap {
  int cylinder = -1;
  int first_point = 0, last_point = 1;
};

struct Path {
  std::vector<PathPoint> points;
  std::vector<PathWrap> wraps;
};

// A passive path element: a ligament bundle or the plantar fascia.
struct PathForceElement {
  std::string name;
  std::string group;  // "plantar_fascia", "long_plantar", "short_plantar", "spring", "other"
  Path path;
  double slack_length = 0;  // m
  double area = 0;          // m^2, unstretched cross-section
  LawSpec law_spec;
  PathForceLaw law;
};

// Activation dynamics of De Groote et al. (2016) (De Groote et al. 2016, activation dynamics).
struct ActivationTimes {
  double activation = 0.015;    // s, tau_act
  double deactivation = 0.060;  // s, tau_deact
};

// Inputs of the Bhargava et al. (2004) metabolic model (Bhargava et al. 2004).
struct MuscleMetabolics {
  double specific_tension = 0.25e6;  // Pa; muscle mass m = density Fmax l_opt / sigma
  double slow_twitch_ratio = 0.5;    // 1, fraction of slow-twitch fibres
  double density = 1059.7;           // kg/m^3 (PredSim GetMuscleMass.m)
};

struct Muscle {
  std::string name;
  Path path;
  HillParameters hill;  // Fmax, l_opt, l_ts, alpha0, v_max, k_T, shifts (laws/muscle_degroote2016)
  ActivationTimes activation;
  MuscleMetabolics metabolics;
  // Muscle mass [kg]: density * Fmax * l_opt / specific tension (PredSim GetMuscleMass.m; it
  // follows a change of Fmax, Falisse et al. 2019, muscle mass).
  double mass() const {
    return metabolics.density * hill.max_isometric_force * hill.optimal_fiber_length /
           metabolics.specific_tension;
  }
};

// OpenSim ActivationCoordinateActuator: torque (or force) optimal_force * a on one coordinate,
// activation a with da/dt = (e - a) / activation_time, e and a within [min_control, max_control].
struct CoordinateActuator {
  std::string name;
  int coordinate = -1;
  double optimal_force = 0;      // N m (N for a translation) per unit activation
  double activation_time = 0.035;  // s
  double min_control = -1, max_control = 1;
};

struct ContactSphere {
  std::string name;
  int body = kGround;
  Vec3 center_B{0, 0, 0};  // m
  double radius = 0;       // m
  bool in_static_tests = true;  // the static tests leave out the hallux sphere (D'Hondt et al. 2024 static tests)
  LawSpec law_spec;
  ContactLaw law;
};

// The floor: the half-space y < height, normal +y (OpenSim ContactHalfSpace on ground).
struct Floor {
  double height = 0;  // m
};

// A moment on one coordinate as a function of that coordinate and its speed (limit torques,
// springs, dampers, the insole).
struct CoordinateMoment {
  std::string name;
  int coordinate = -1;
  bool in_static_tests = true;  // false: gait only (e.g. the MTP spring, Falisse et al. 2019, coordinate limit torques)
  bool in_gait = true;
  LawSpec law_spec;
  CoordinateMomentLaw law;
};

// Settings of the paper's static tests that are not in the .osim (D'Hondt et al. 2024 static tests;
// docs/decisions.md).
struct StaticTestSettings {
  double knee_angle = -1.5707963267948966;  // rad, knee held flexed 90 deg for gastrocnemius paths
  double mtp_coupling = 0.4751;             // q_mtp = theta_toe - c * q_mtj
  double body_mass = 62.0;                  // kg, for BW = body_mass * 9.81 (the paper's BW)
  double body_weight_gravity = 9.81;        // m/s^2 used for BW normalisation only
  // "individual": every midtarsal bundle acts as a path force; "table": their lumped moment about
  // q_mtj, tabulated like the paper's lookup table (D'Hondt et al. 2024, lumped midtarsal moment).
  std::string midtarsal_ligaments = "individual";
  // Solver bounds per coordinate index (rad or m); coordinates without an entry use their range.
  std::map<int, std::pair<double, double>> bounds;

  double body_weight() const { return body_mass * body_weight_gravity; }  // N
};

// Settings of the gait module that are not in the .osim (D'Hondt et al. 2024 model).
struct GaitSettings {
  // Coordinates on which muscle moments are not applied although their angle enters the muscle
  // lengths (3-segment model: the MTPs, De Groote et al. 2016; docs/gait.md).
  std::vector<int> no_muscle_moment_coordinates;
  // "individual" (the 12 bundles of each foot as path forces) or "table" (their lumped moment).
  std::string midtarsal_ligaments = "individual";
  // Width [rad or m] of the blend of a conditional path point in and out of its range
  // (De Groote et al. 2016; docs/gait.md); 0 switches sharply as OpenSim does.
  double conditional_point_blend_width = 0.01;
};

struct Model {
  std::string name;
  std::string file;  // where it was read from (for messages)
  // What it was made from, for manifests: the SHA-256 of the bytes parsed (not of the file as it
  // is later), and the law choices installed at load (model/law_choice.hpp) as the `--set` edits
  // that make the same model from those bytes.
  std::string file_sha256;
  std::vector<std::string> law_overrides;
  Vec3 gravity{0, -9.80665, 0};  // m/s^2

  std::vector<Body> bodies;  // bodies[0] is ground; topological order (parents first)
  std::vector<Joint> joints;
  std::vector<Coordinate> coordinates;
  std::vector<Station> stations;
  std::vector<WrapCylinder> cylinders;
  std::vector<PathForceElement> ligaments;  // midtarsal ligament bundles (both feet in gait models)
  // The plantar fascia of each modelled foot ([plantar_fascia] for one, [[plantar_fascia]] for
  // several): one in the static models, right and left in the gait models.
  std::vector<PathForceElement> plantar_fasciae;
  std::vector<Muscle> muscles;
  std::vector<ContactSphere> contact_spheres;
  Floor floor;
  std::vector<CoordinateMoment> coordinate_moments;
  std::vector<CoordinateActuator> actuators;
  StaticTestSettings static_test;  // meaningful when has_static_test
  bool has_static_test = false;    // [static_test] given (the static models; whole-body models have
                                   // none and cannot run the static experiments)
  GaitSettings gait;               // [gait] or, absent, these defaults

  // Derived once at load (validation): the coordinates that move each body (its own joint and
  // every ancestor joint), used by the point Jacobians.
  std::vector<std::vector<int>> body_coordinates;

  // Lookups by name; -1 when absent.
  int body_index(const std::string& name) const;
  int coordinate_index(const std::string& name) const;
  int station_index(const std::string& name) const;
  int muscle_index(const std::string& name) const;
  int cylinder_index(const std::string& name) const;
  int actuator_index(const std::string& name) const;
  // The first plantar fascia (the static models have exactly one); nullptr when there is none.
  const PathForceElement* plantar_fascia() const {
    return plantar_fasciae.empty() ? nullptr : &plantar_fasciae.front();
  }
  // Lookups that must succeed: throw std::out_of_range naming what is missing.
  int require_body(const std::string& name) const;
  int require_coordinate(const std::string& name) const;
  int require_station(const std::string& name) const;
};

}  // namespace footbench
