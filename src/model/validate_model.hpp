// The model file as read (docs/model-format.md): every key present and of the right type, names
// not yet resolved and no value rule checked. validate_model() is the one place where the rules
// are checked and the immutable Model is built (indices resolved, derived fields filled in).
// Each Doc* entry keeps its key path ("bodies[calcn_r]") so that messages name the key.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "model/model.hpp"

namespace footbench {

// A law by name with the entries of its `parameters` table: numbers, and strings for the text
// parameters of table-based laws (the table file, extrapolation rules).
struct DocLaw {
  std::string name;
  std::map<std::string, double> parameters;
  std::map<std::string, std::string> text_parameters;
};

struct DocBody {
  std::string key, name;
  bool is_frame = false;  // from [[frames]]: no mass, com, inertia
  double mass = 0;
  Vec3 com{0, 0, 0};
  std::array<double, 6> inertia{};  // Ixx, Iyy, Izz, Ixy, Ixz, Iyz
  std::string source;
};

// A function of one coordinate (model/scalar_function.hpp) as read: `type` "constant" (value),
// "linear" (slope, intercept) or "simm_spline" (knots x, y), optional MultiplierFunction scale.
struct DocFunction {
  std::string key, type;
  double value = 0, slope = 0, intercept = 0;
  std::vector<double> x, y;
  std::optional<double> scale;
};

// One axis of a custom joint's transform.
struct DocTransformAxis {
  std::string key, type;  // "rotation" or "translation"
  Vec3 axis{0, 0, 0};
  std::optional<std::string> coordinate;  // absent for a constant axis
  DocFunction function;
};

struct DocJoint {
  std::string key, name, type, parent, child;
  Vec3 location_in_parent{0, 0, 0}, location_in_child{0, 0, 0};
  std::optional<Vec3> orientation_in_parent, orientation_in_child;  // X-Y-Z body-fixed, rad
  std::optional<Vec3> axis;                              // pin only
  std::optional<std::vector<std::string>> coordinates;  // may be omitted for a weld
  std::optional<std::vector<DocTransformAxis>> transform;  // custom only
};

struct DocCoordinate {
  std::string key, name;
  double default_value = 0, range_min = 0, range_max = 0;
  bool clamped = false, locked = false;
};

struct DocStation {
  std::string key, name, body, description;
  Vec3 location{0, 0, 0};
};

struct DocCylinder {
  std::string key, name, body, quadrant;
  Vec3 translation{0, 0, 0}, rotation{0, 0, 0};
  double radius = 0, length = 0;
};

struct DocPathPoint {
  std::string key, body;
  Vec3 location{0, 0, 0};  // fixed points (a moving point has none)
  bool has_condition = false;
  std::string condition_coordinate;
  double condition_min = 0, condition_max = 0;
  bool is_moving = false;  // OpenSim MovingPathPoint: x, y, z functions of one coordinate
  std::string moving_key, moving_coordinate;
  std::array<DocFunction, 3> moving;
};

struct DocWrap {
  std::string key, cylinder;
  std::int64_t first = 0, last = 0;
};

struct DocPath {
  std::string key;  // of the `path` array
  std::vector<DocPathPoint> points;
  std::vector<DocWrap> wraps;
};

struct DocPathForce {
  std::string key, name, group;
  double slack_length = 0, area = 0;
  DocLaw law;
  DocPath path;
};

struct DocMuscle {
  std::string key, name;
  HillParameters hill;
  // Optional keys (absent: the Model defaults, docs/model-format.md).
  std::optional<double> activation_time, deactivation_time, specific_tension, slow_twitch_ratio;
  DocPath path;
};

struct DocActuator {
  std::string key, name, coordinate;
  double optimal_force = 0, activation_time = 0, min_control = 0, max_control = 0;
};

struct DocContactSphere {
  std::string key, name, body;
  Vec3 center{0, 0, 0};
  double radius = 0;
  bool in_static_tests = true;
  DocLaw law;
};

struct DocCoordinateMoment {
  std::string key, name, coordinate;
  bool in_static_tests = true, in_gait = true;
  DocLaw law;
};

struct DocBound {
  std::string key, coordinate;
  double min = 0, max = 0;
};

struct DocStaticTest {
  std::string key = "static_test";
  double knee_angle = 0, mtp_coupling = 0, body_mass = 0, body_weight_gravity = 0;
  std::string midtarsal_ligaments;
  std::vector<DocBound> bounds;
};

struct DocGait {
  std::string key = "gait";
  std::vector<std::string> no_muscle_moment_coordinates;
  std::string midtarsal_ligaments;
  double conditional_point_blend_width = 0;
};

struct ModelDocument {
  std::string file, name, source;
  std::string file_sha256;                 // of the bytes parsed (Model::file_sha256)
  std::vector<std::string> law_overrides;  // the law choices installed (Model::law_overrides)
  Vec3 gravity{0, 0, 0};
  std::vector<DocBody> bodies;  // [[bodies]] in file order, then [[frames]] in file order
  std::vector<DocJoint> joints;
  std::vector<DocCoordinate> coordinates;
  std::vector<DocStation> stations;
  std::vector<DocCylinder> cylinders;
  std::optional<double> floor_height;  // [floor], required with contact spheres
  std::vector<DocContactSphere> contact_spheres;
  std::vector<DocPathForce> plantar_fasciae;  // [plantar_fascia] (one) or [[plantar_fascia]]
  std::vector<DocPathForce> ligaments;
  std::vector<DocMuscle> muscles;
  std::vector<DocCoordinateMoment> coordinate_moments;
  std::vector<DocActuator> actuators;
  std::optional<DocStaticTest> static_test;  // the static models; whole-body models have none
  std::optional<DocGait> gait;
};

// Read a parsed (and already overridden) document: unknown and missing keys, types, lengths.
ModelDocument read_model_document(const toml::table& root, const std::string& file);

// Check every rule and build the Model: bodies in topological order (ground first, file order
// otherwise), unit axes, coordinate joints and kinds, body_coordinates, wrap-cylinder rotations,
// resolved laws. Throws InputError at the first broken rule.
Model validate_model(const ModelDocument& doc);

}  // namespace footbench
