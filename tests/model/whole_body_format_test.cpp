// The whole-body elements of the model format (docs/model-format.md) on a small hand-written
// model (tests/model/whole_body_model.hpp): custom and planar joints, offset-frame orientations,
// functions, moving path points, one plantar fascia per foot, actuators, the damper law, [gait],
// no [static_test]. What validation derives is checked against values worked out by hand, the
// poses against a hand composition of the joint transforms, every new rule by its exact message,
// the writer by a round trip, --set on the new keys and the summary.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <vector>

#include <toml++/toml.h>

#include "io/model_writer.hpp"
#include "model/load_model.hpp"
#include "model/summary.hpp"
#include "multibody/kinematics.hpp"
#include "test_model.hpp"
#include "whole_body_model.hpp"

namespace footbench {
namespace {

using test::kWholeBodyFile;
using test::kWholeBodyModel;

Model load_whole(const std::vector<std::string>& overrides = {}) {
  return load_model_from_string(kWholeBodyModel, kWholeBodyFile, overrides);
}

std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    load_model_from_string(text, kWholeBodyFile, overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(loaded without error)";
}

std::string edit_error(const std::string& from, const std::string& to) {
  return error_of(test::edited(kWholeBodyModel, from, to));
}

Mat3 rot(const Vec3& axis, double angle) { return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix(); }

// ---- what validation builds -----------------------------------------------------------------

TEST(WholeBodyModel, CustomJointsCompileTranslationsFirstThenRotations) {
  const Model m = load_whole();
  const Joint& floating = m.joints[0];
  EXPECT_EQ(floating.type, JointType::kCustom);
  ASSERT_EQ(floating.transform.size(), 6u);
  // Compiled order: the translations tx, ty, tz, then the rotations tilt, list, rotation.
  const char* order[] = {"tx", "ty", "tz", "tilt", "list", "rotation"};
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(floating.transform[k].is_rotation, k >= 3);
    EXPECT_EQ(floating.transform[k].coordinate, m.coordinate_index(order[k])) << k;
  }
  // The joint's coordinates in the order the file names them (rotations first).
  std::vector<std::string> names;
  for (int c : floating.coordinates) names.push_back(m.coordinates[c].name);
  EXPECT_EQ(names, (std::vector<std::string>{"tilt", "list", "rotation", "tx", "ty", "tz"}));
  for (const char* t : {"tx", "ty", "tz"}) EXPECT_TRUE(m.coordinates[m.coordinate_index(t)].is_translation) << t;
  for (const char* r : {"tilt", "list", "rotation", "hip_flexion", "hip_adduction"})
    EXPECT_FALSE(m.coordinates[m.coordinate_index(r)].is_translation) << r;

  const Joint& hip = m.joints[1];
  ASSERT_EQ(hip.transform.size(), 3u);
  const TransformAxis& offset = hip.transform[0];  // the constant translation first
  EXPECT_FALSE(offset.is_rotation);
  EXPECT_EQ(offset.coordinate, -1);
  EXPECT_EQ(offset.function(0.3), 0.01);
  EXPECT_EQ(hip.transform[1].axis, Vec3(0, 0, 1));  // [0, 0, 2] normalised
  // hip_adduction: scale 2 * (0.5 q + 0.1).
  EXPECT_DOUBLE_EQ(hip.transform[2].function(0.4), 2.0 * (0.5 * 0.4 + 0.1));
  EXPECT_EQ(hip.coordinates.size(), 2u);
}

TEST(WholeBodyModel, PlanarJointAndRotatedWeldFrame) {
  const Model m = load_whole();
  const Joint& knee = m.joints[2];
  EXPECT_EQ(knee.type, JointType::kPlanar);
  EXPECT_FALSE(m.coordinates[m.coordinate_index("knee_angle")].is_translation);
  EXPECT_TRUE(m.coordinates[m.coordinate_index("knee_tx")].is_translation);
  EXPECT_TRUE(m.coordinates[m.coordinate_index("knee_ty")].is_translation);
  ASSERT_EQ(knee.transform.size(), 3u);  // standard_joint_transform: tx, ty, then rz
  EXPECT_TRUE(knee.transform[2].is_rotation);
  const Joint& ankle = m.joints[3];
  EXPECT_EQ(ankle.type, JointType::kWeld);
  // X-Y-Z body-fixed (0, pi/2, 0): a quarter turn about y.
  EXPECT_TRUE(ankle.R_parent_F.isApprox(rot(Vec3::UnitY(), std::numbers::pi / 2), 1e-15));
  EXPECT_EQ(ankle.R_child_B, Mat3::Identity());
}

TEST(WholeBodyModel, MovingPointFunctionsAndFixedComponents) {
  const Model m = load_whole();
  const Muscle& rf = m.muscles[m.muscle_index("rect_fem")];
  const PathPoint& p = rf.path.points[1];
  ASSERT_TRUE(p.is_moving());
  const int knee = m.coordinate_index("knee_angle");
  EXPECT_EQ(p.moving_coordinate[0], knee);
  EXPECT_EQ(p.moving_coordinate[1], knee);
  EXPECT_EQ(p.moving_coordinate[2], -1);  // a constant component is a fixed coordinate
  EXPECT_EQ(p.location_B.z(), 0.0014);
  EXPECT_EQ(p.moving[0].kind, ScalarFunction::Kind::kSimmSpline);
  EXPECT_DOUBLE_EQ(p.moving[0](0.0), 0.95 * 0.0618);  // a knot
  EXPECT_DOUBLE_EQ(p.moving[1](-1.0), 0.01 * -1.0 + 0.02);
  EXPECT_FALSE(rf.path.points[0].is_moving());
}

TEST(WholeBodyModel, MuscleMetabolicsActuatorsFasciaeGaitAndNoStaticTest) {
  const Model m = load_whole();
  const Muscle& rf = m.muscles[m.muscle_index("rect_fem")];
  EXPECT_EQ(rf.activation.activation, 0.015);
  EXPECT_EQ(rf.activation.deactivation, 0.06);
  EXPECT_EQ(rf.metabolics.specific_tension, 749360.0);
  EXPECT_EQ(rf.metabolics.slow_twitch_ratio, 0.3865);
  EXPECT_DOUBLE_EQ(rf.mass(), 1059.7 * 1169.0 * 0.114 / 749360.0);
  // vasti leaves them out: the documented defaults.
  const Muscle& va = m.muscles[m.muscle_index("vasti")];
  EXPECT_EQ(va.activation.activation, 0.015);
  EXPECT_EQ(va.activation.deactivation, 0.060);
  EXPECT_EQ(va.metabolics.specific_tension, 0.25e6);
  EXPECT_EQ(va.metabolics.slow_twitch_ratio, 0.5);

  ASSERT_EQ(m.actuators.size(), 1u);
  const CoordinateActuator& a = m.actuators[0];
  EXPECT_EQ(a.name, "hip_actuator");
  EXPECT_EQ(a.coordinate, m.coordinate_index("hip_flexion"));
  EXPECT_EQ(a.optimal_force, 150.0);
  EXPECT_EQ(a.activation_time, 0.035);
  EXPECT_EQ(a.min_control, -1.0);
  EXPECT_EQ(a.max_control, 1.0);
  EXPECT_EQ(m.actuator_index("hip_actuator"), 0);

  ASSERT_EQ(m.plantar_fasciae.size(), 2u);
  EXPECT_EQ(m.plantar_fascia()->name, "PlantarFascia_r");
  EXPECT_EQ(m.plantar_fasciae[1].name, "PlantarFascia_l");

  EXPECT_EQ(m.gait.no_muscle_moment_coordinates, std::vector<int>{m.coordinate_index("knee_angle")});
  EXPECT_EQ(m.gait.midtarsal_ligaments, "table");
  EXPECT_EQ(m.gait.conditional_point_blend_width, 0.02);
  EXPECT_FALSE(m.has_static_test);
  EXPECT_TRUE(load_model_from_string(test::kTestModel, test::kTestModelFile).has_static_test);

  const CoordinateMoment& d = m.coordinate_moments[0];
  EXPECT_EQ(d.law_spec.name, "LinearRotationalDamper");
  EXPECT_DOUBLE_EQ(coordinate_moment(d.law, 0.3, 2.0), -0.2);
}

TEST(WholeBodyModel, StaticModelDefaultsForTheGaitKeys) {
  // The static test model has no [gait] and no muscle metabolic keys: the documented defaults.
  const Model m = load_model_from_string(test::kTestModel, test::kTestModelFile);
  EXPECT_TRUE(m.gait.no_muscle_moment_coordinates.empty());
  EXPECT_EQ(m.gait.midtarsal_ligaments, "individual");
  EXPECT_EQ(m.gait.conditional_point_blend_width, 0.01);
  EXPECT_EQ(m.plantar_fasciae.size(), 1u);
  EXPECT_TRUE(m.actuators.empty());
}

// ---- poses: the compiled transforms composed by calc_kinematics against a hand composition ---

TEST(WholeBodyModel, PosesEqualTheHandComposedJointTransforms) {
  const Model m = load_whole();
  std::vector<double> q(m.coordinates.size(), 0.0);
  auto set = [&](const char* n, double v) { q[m.coordinate_index(n)] = v; };
  for (const auto& [name, value] : std::vector<std::pair<const char*, double>>{
           {"tilt", 0.3}, {"list", -0.2}, {"rotation", 0.1}, {"tx", 0.5}, {"ty", 0.9},
           {"tz", -0.2}, {"hip_flexion", 0.4}, {"hip_adduction", -0.3}, {"knee_angle", -0.7},
           {"knee_tx", 0.01}, {"knee_ty", -0.02}})
    set(name, value);
  Kinematics<double> ws;
  calc_kinematics<double>(m, q, ws);

  const Mat3 R_pelvis = rot(Vec3::UnitZ(), 0.3) * rot(Vec3::UnitX(), -0.2) * rot(Vec3::UnitY(), 0.1);
  const Vec3 p_pelvis(0.5, 0.9, -0.2);
  // Hip: rotations about z then the turned x by 2 (0.5 q + 0.1); the constant translation 0.01
  // along the pelvis-fixed y axis of F.
  const Mat3 R_thigh = R_pelvis * rot(Vec3::UnitZ(), 0.4) * rot(Vec3::UnitX(), 2.0 * (0.5 * -0.3 + 0.1));
  const Vec3 p_thigh = p_pelvis + R_pelvis * (Vec3(-0.07, -0.06, 0.08) + Vec3(0, 0.01, 0));
  const Mat3 R_shank = R_thigh * rot(Vec3::UnitZ(), -0.7);
  const Vec3 p_shank = p_thigh + R_thigh * (Vec3(0, -0.4, 0) + Vec3(0.01, -0.02, 0));
  const Mat3 R_foot = R_shank * rot(Vec3::UnitY(), std::numbers::pi / 2);
  const Vec3 p_foot = p_shank + R_shank * Vec3(0, -0.4, 0);
  const struct {
    const char* body;
    Mat3 R;
    Vec3 p;
  } expected[] = {{"pelvis", R_pelvis, p_pelvis},
                  {"thigh", R_thigh, p_thigh},
                  {"shank", R_shank, p_shank},
                  {"foot", R_foot, p_foot}};
  for (const auto& e : expected) {
    const int b = m.body_index(e.body);
    EXPECT_LT((ws.X_W[b].R_W_B - e.R).norm(), 1e-14) << e.body;
    EXPECT_LT((ws.X_W[b].p_W_B - e.p).norm(), 1e-14) << e.body;
  }
}

// The compiled axes give the right point Jacobians (central differences, h = 1e-6: truncation
// h^2 |p'''| / 6 < 1e-12 m, round-off 1e-16 / h = 1e-10), including the scaled hip axis.
TEST(WholeBodyModel, PointJacobiansMatchFiniteDifferences) {
  const Model m = load_whole();
  std::vector<double> q(m.coordinates.size(), 0.1);
  Kinematics<double> ws;
  calc_kinematics<double>(m, q, ws);
  const int foot = m.body_index("foot");
  const Vec3 p_B(0.05, -0.02, 0.01);
  const Vec3 p = point_in_ground(ws, foot, p_B);
  for (int j : m.body_coordinates[foot]) {
    const double h = 1e-6;
    std::vector<double> qp = q, qm = q;
    qp[j] += h;
    qm[j] -= h;
    Kinematics<double> wp, wm;
    calc_kinematics<double>(m, qp, wp);
    calc_kinematics<double>(m, qm, wm);
    const Vec3 fd = (point_in_ground(wp, foot, p_B) - point_in_ground(wm, foot, p_B)) / (2 * h);
    EXPECT_LT((point_jacobian(ws, j, p) - fd).norm(), 1e-9) << m.coordinates[j].name;
  }
}

// ---- rules: each new rule by its message ----------------------------------------------------

const std::string kHipAxis0 =
    R"({ type = "rotation", coordinate = "hip_flexion", axis = [0, 0, 2], function = { type = "linear", slope = 1.0, intercept = 0.0 } },)";

std::string hip_axis0(const std::string& replacement) { return edit_error(kHipAxis0, replacement); }

TEST(WholeBodyRules, JointTypesAndTheirKeys) {
  EXPECT_EQ(edit_error("type = \"planar\"", "type = \"ball\""),
            "whole.toml: joints[knee].type = \"ball\": must be \"pin\", \"weld\", \"rig6\", "
            "\"planar\" or \"custom\"");
  EXPECT_EQ(edit_error("coordinates = [\"knee_angle\", \"knee_tx\", \"knee_ty\"]",
                       "coordinates = [\"knee_angle\", \"knee_tx\"]"),
            "whole.toml: joints[knee].coordinates = [\"knee_angle\", \"knee_tx\"]: a planar joint "
            "has exactly 3 coordinates (rz, tx, ty)");
  EXPECT_EQ(edit_error("name = \"hip\"\ntype = \"custom\"", "name = \"hip\"\ntype = \"custom\"\ncoordinates = [\"hip_flexion\"]"),
            "whole.toml: joints[hip].coordinates = [\"hip_flexion\"]: a custom joint has no "
            "coordinates key (its coordinates are those its transform names)");
  EXPECT_EQ(edit_error("orientation_in_parent = [0, 1.5707963267948966, 0]",
                       "orientation_in_parent = [0, 1.5707963267948966]"),
            "whole.toml: joints[ankle].orientation_in_parent = [0, 1.5707963267948966]: must be an "
            "array of 3 numbers");
  EXPECT_EQ(edit_error("type = \"weld\"", "type = \"weld\"\ntransform = []"),
            "whole.toml: joints[ankle].transform: only a custom joint has a transform");
}

TEST(WholeBodyRules, TransformAxisCountsAndOrder) {
  const std::string rotation =
      R"({ type = "rotation", coordinate = "hip_flexion", axis = [0, 1, 0], function = { type = "linear", slope = 1.0, intercept = 0.0 } },)";
  EXPECT_EQ(error_of(test::edited(kWholeBodyModel,
                                  R"(  { type = "rotation", coordinate = "tilt",)",
                                  "  " + rotation + "\n  { type = \"rotation\", coordinate = \"tilt\",")),
            "whole.toml: joints[ground_pelvis].transform[3].type = \"rotation\": a joint has at most "
            "3 rotations");
  EXPECT_EQ(hip_axis0(R"({ type = "translation", axis = [0, 0, 1], function = { type = "constant", value = 0.0 } },)" +
                      std::string("\n  ") + kHipAxis0),
            "whole.toml: joints[hip].transform[1].type = \"rotation\": the rotations come first, "
            "then the translations");
  EXPECT_EQ(hip_axis0(R"({ type = "twist", coordinate = "hip_flexion", axis = [0, 0, 2], function = { type = "linear", slope = 1.0, intercept = 0.0 } },)"),
            "whole.toml: joints[hip].transform[0].type = \"twist\": must be \"rotation\" or "
            "\"translation\"");
  EXPECT_EQ(edit_error("transform = [\n  { type = \"rotation\", coordinate = \"hip_flexion\"",
                       "transform = []\nxtransform = [\n  { type = \"rotation\", coordinate = \"hip_flexion\""),
            "whole.toml: joints[hip].xtransform: unknown key (allowed: name, type, parent, child, "
            "location_in_parent, orientation_in_parent, location_in_child, orientation_in_child, "
            "axis, coordinates, transform, source)");
  const std::string four_translations =
      R"({ type = "translation", axis = [1, 0, 0], function = { type = "constant", value = 0.0 } },)";
  EXPECT_EQ(error_of(test::edited(kWholeBodyModel,
                                  R"(  { type = "translation", coordinate = "tx",)",
                                  "  " + four_translations + "\n  { type = \"translation\", coordinate = \"tx\",")),
            "whole.toml: joints[ground_pelvis].transform[6].type = \"translation\": a joint has at "
            "most 3 translations");
}

TEST(WholeBodyRules, TransformAxesMustNormalise) {
  EXPECT_EQ(hip_axis0(R"({ type = "rotation", coordinate = "hip_flexion", axis = [0, 0, 0], function = { type = "linear", slope = 1.0, intercept = 0.0 } },)"),
            "whole.toml: joints[hip].transform[0].axis = [0, 0, 0]: axis must be non-zero");
  EXPECT_EQ(hip_axis0(R"({ type = "rotation", coordinate = "hip_flexion", axis = [1e308, 0, 0], function = { type = "linear", slope = 1.0, intercept = 0.0 } },)"),
            "whole.toml: joints[hip].transform[0].axis = [1e+308, 0, 0]: axis does not normalise "
            "to a unit vector (its length overflows or underflows)");
  EXPECT_EQ(hip_axis0(R"({ type = "rotation", coordinate = "hip_flexion", axis = [1e-200, 0, 0], function = { type = "linear", slope = 1.0, intercept = 0.0 } },)"),
            "whole.toml: joints[hip].transform[0].axis = [1e-200, 0, 0]: axis does not normalise "
            "to a unit vector (its length overflows or underflows)");
}

TEST(WholeBodyRules, TransformFunctionsAndCoordinates) {
  EXPECT_EQ(hip_axis0(R"({ type = "rotation", coordinate = "hip_flexion", axis = [0, 0, 2], function = { type = "simm_spline", x = [0, 1], y = [0, 1] } },)"),
            "whole.toml: joints[hip].transform[0].function.type = \"simm_spline\": a simm_spline is "
            "not supported in a joint transform (supported: constant, linear)");
  EXPECT_EQ(hip_axis0(R"({ type = "rotation", coordinate = "hip_flexion", axis = [0, 0, 2], function = { type = "constant", value = 0.1 } },)"),
            "whole.toml: joints[hip].transform[0].coordinate = \"hip_flexion\": a constant axis has "
            "no coordinate (its value does not change)");
  EXPECT_EQ(hip_axis0(R"({ type = "rotation", axis = [0, 0, 2], function = { type = "linear", slope = 1.0, intercept = 0.0 } },)"),
            "whole.toml: joints[hip].transform[0].coordinate: missing key (a linear axis needs a "
            "coordinate)");
  EXPECT_EQ(hip_axis0(R"({ type = "rotation", coordinate = "knee_angle", axis = [0, 0, 2], function = { type = "linear", slope = 1.0, intercept = 0.0 } },)"),
            "whole.toml: joints[knee].coordinates[0] = \"knee_angle\": is already a coordinate of "
            "joints[hip]");
  EXPECT_EQ(hip_axis0(R"({ type = "rotation", coordinate = "hip", axis = [0, 0, 2], function = { type = "linear", slope = 1.0, intercept = 0.0 } },)"),
            "whole.toml: joints[hip].transform[0].coordinate = \"hip\": no coordinate named \"hip\"");
  EXPECT_EQ(hip_axis0(R"({ type = "rotation", coordinate = "hip_flexion", axis = [0, 0, 2], function = { type = "cubic", slope = 1.0 } },)"),
            "whole.toml: joints[hip].transform[0].function.type = \"cubic\": must be \"constant\", "
            "\"linear\" or \"simm_spline\"");
  EXPECT_EQ(hip_axis0(R"({ type = "rotation", coordinate = "hip_flexion", axis = [0, 0, 2], function = { type = "linear", slope = 1.0, intercept = 0.0, value = 2.0 } },)"),
            "whole.toml: joints[hip].transform[0].function.value: unknown key (allowed: type, "
            "scale, slope, intercept, source)");
  EXPECT_EQ(hip_axis0(R"({ type = "rotation", coordinate = "hip_flexion", axis = [0, 0, 2], function = { type = "linear", slope = 1.0 } },)"),
            "whole.toml: joints[hip].transform[0].function.intercept: missing key");
  // A coordinate named by no joint.
  EXPECT_EQ(edit_error(R"({ type = "rotation", coordinate = "hip_adduction", axis = [1, 0, 0], function = { type = "linear", slope = 0.5, intercept = 0.1, scale = 2.0 } },)", ""),
            "whole.toml: coordinates[hip_adduction]: is named by no joint (every coordinate "
            "belongs to exactly one joint)");
}

const std::string kSpline =
    R"(x = {type = "simm_spline", x = [-2.0944, -1.0472, 0.0, 0.174533], y = [0.0155, 0.0366, 0.0618, 0.0733], scale = 0.95})";

TEST(WholeBodyRules, SplineKnots) {
  EXPECT_EQ(edit_error(kSpline, R"(x = {type = "simm_spline", x = [-2.0944, -1.0472, -1.0472, 0.174533], y = [0.0155, 0.0366, 0.0618, 0.0733]})"),
            "whole.toml: muscles[rect_fem].path[1].moving.x: SimmSpline knots must increase "
            "strictly (x[1] = -1.047200, x[2] = -1.047200)");
  EXPECT_EQ(edit_error(kSpline, R"(x = {type = "simm_spline", x = [-2.0944, -1.0472, 0.0], y = [0.0155, 0.0366, 0.0618, 0.0733]})"),
            "whole.toml: muscles[rect_fem].path[1].moving.x: a SimmSpline needs as many y as x "
            "values (3 x, 4 y)");
  EXPECT_EQ(edit_error(kSpline, R"(x = {type = "simm_spline", x = [0.0], y = [0.0155]})"),
            "whole.toml: muscles[rect_fem].path[1].moving.x: a SimmSpline needs at least 2 knots, "
            "got 1");
  EXPECT_EQ(edit_error(kSpline, R"(x = {type = "simm_spline", x = [0.0, 1.0], y = [0.0155, "a"]})"),
            "whole.toml: muscles[rect_fem].path[1].moving.x.y = [0.0155, \"a\"]: must be an array "
            "of numbers");
}

TEST(WholeBodyRules, MovingPoints) {
  const std::string moving = R"({body = "shank", moving = {coordinate = "knee_angle",)";
  EXPECT_EQ(edit_error(moving, R"({body = "shank", location = [0, 0, 0], moving = {coordinate = "knee_angle",)"),
            "whole.toml: muscles[rect_fem].path[1].location = [0, 0, 0]: a moving point has no "
            "location (its x, y and z are functions)");
  EXPECT_EQ(edit_error(moving, R"({body = "shank", condition = {coordinate = "knee_angle", range = [-1, 0]}, moving = {coordinate = "knee_angle",)"),
            "whole.toml: muscles[rect_fem].path[1].condition = {coordinate = \"knee_angle\", range "
            "= [-1, 0]}: a path point is either conditional or moving, not both");
  EXPECT_EQ(edit_error(moving, R"({body = "shank", moving = {coordinate = "knee",)"),
            "whole.toml: muscles[rect_fem].path[1].moving.coordinate = \"knee\": no coordinate "
            "named \"knee\"");
  EXPECT_EQ(edit_error(R"(, z = {type = "constant", value = 0.0014})", ""),
            "whole.toml: muscles[rect_fem].path[1].moving.z: missing key");
}

TEST(WholeBodyRules, MuscleGaitKeys) {
  EXPECT_EQ(edit_error("slow_twitch_ratio = 0.3865", "slow_twitch_ratio = 1.5"),
            "whole.toml: muscles[rect_fem].slow_twitch_ratio = 1.5: must be in [0, 1]");
  EXPECT_EQ(edit_error("specific_tension = 749360.0", "specific_tension = 0.0"),
            "whole.toml: muscles[rect_fem].specific_tension = 0: must be > 0");
  EXPECT_EQ(edit_error("activation_time = 0.015", "activation_time = -0.015"),
            "whole.toml: muscles[rect_fem].activation_time = -0.015: must be > 0");
  EXPECT_EQ(edit_error("deactivation_time = 0.06", "deactivation_time = \"slow\""),
            "whole.toml: muscles[rect_fem].deactivation_time = \"slow\": must be a number");
}

TEST(WholeBodyRules, Actuators) {
  EXPECT_EQ(edit_error("coordinate = \"hip_flexion\"\noptimal_force", "coordinate = \"hip\"\noptimal_force"),
            "whole.toml: actuators[hip_actuator].coordinate = \"hip\": no coordinate named \"hip\"");
  EXPECT_EQ(edit_error("optimal_force = 150.0", "optimal_force = 0.0"),
            "whole.toml: actuators[hip_actuator].optimal_force = 0: must be > 0");
  EXPECT_EQ(edit_error("activation_time = 0.035", "activation_time = 0"),
            "whole.toml: actuators[hip_actuator].activation_time = 0: must be > 0");
  EXPECT_EQ(edit_error("min_control = -1.0", "min_control = 1.0"),
            "whole.toml: actuators[hip_actuator].min_control = [1, 1]: min_control must be < "
            "max_control (here [min_control, max_control])");
  EXPECT_EQ(edit_error("max_control = 1.0\n", "max_control = 1.0\ngain = 2\n"),
            "whole.toml: actuators[hip_actuator].gain: unknown key (allowed: name, coordinate, "
            "optimal_force, activation_time, min_control, max_control, source)");
  const std::string actuator =
      "[[actuators]]\nname = \"hip_actuator\"\ncoordinate = \"hip_flexion\"\noptimal_force = "
      "150.0\nactivation_time = 0.035\nmin_control = -1.0\nmax_control = 1.0\n";
  EXPECT_EQ(edit_error("[gait]", actuator + "\n[gait]"),
            "whole.toml: actuators[1].name = \"hip_actuator\": duplicate name (also used by "
            "actuators[hip_actuator])");
}

TEST(WholeBodyRules, GaitSection) {
  EXPECT_EQ(edit_error("no_muscle_moment_coordinates = [\"knee_angle\"]",
                       "no_muscle_moment_coordinates = [\"knee_angle\", \"mtp\"]"),
            "whole.toml: gait.no_muscle_moment_coordinates[1] = \"mtp\": no coordinate named \"mtp\"");
  EXPECT_EQ(edit_error("no_muscle_moment_coordinates = [\"knee_angle\"]",
                       "no_muscle_moment_coordinates = [\"knee_angle\", \"knee_angle\"]"),
            "whole.toml: gait.no_muscle_moment_coordinates[1] = \"knee_angle\": is listed twice");
  EXPECT_EQ(edit_error("midtarsal_ligaments = \"table\"", "midtarsal_ligaments = \"lumped\""),
            "whole.toml: gait.midtarsal_ligaments = \"lumped\": must be \"individual\" or \"table\"");
  EXPECT_EQ(edit_error("conditional_point_blend_width = 0.02", "conditional_point_blend_width = -0.02"),
            "whole.toml: gait.conditional_point_blend_width = -0.02: must be >= 0");
  EXPECT_EQ(edit_error("conditional_point_blend_width = 0.02", ""),
            "whole.toml: gait.conditional_point_blend_width: missing key");
}

TEST(WholeBodyRules, PlantarFasciaArray) {
  EXPECT_EQ(edit_error("name = \"PlantarFascia_l\"\ngroup = \"plantar_fascia\"",
                       "name = \"PlantarFascia_l\"\ngroup = \"spring\""),
            "whole.toml: plantar_fascia[PlantarFascia_l].group = \"spring\": must be "
            "\"plantar_fascia\"");
  EXPECT_EQ(edit_error("name = \"PlantarFascia_l\"", "name = \"PlantarFascia_r\""),
            "whole.toml: plantar_fascia[1].name = \"PlantarFascia_r\": duplicate name (also used by "
            "plantar_fascia[PlantarFascia_r])");
  // A fascia and a muscle share one namespace of path elements.
  EXPECT_EQ(edit_error("name = \"vasti\"", "name = \"PlantarFascia_l\""),
            "whole.toml: muscles[PlantarFascia_l].name = \"PlantarFascia_l\": duplicate name (also "
            "used by plantar_fascia[PlantarFascia_l])");
}

TEST(WholeBodyRules, DamperParameters) {
  EXPECT_EQ(edit_error("parameters = {damping = 0.1}", "parameters = {damping = -0.5}"),
            "whole.toml: coordinate_moments[knee_damping].parameters.damping = -0.5: must be >= 0");
}

// ---- writer: the model document written and read back is the same document ------------------

TEST(WholeBodyWriter, RoundTripKeepsEveryValueAndUsesTablesForMovingPaths) {
  const toml::table doc = toml::parse(kWholeBodyModel);
  const std::string text = write_model_toml(doc, {"written by the test"});
  const toml::table back = toml::parse(text);
  EXPECT_EQ(back, doc);
  // The path with the moving point is written as tables; the others stay inline.
  EXPECT_NE(text.find("[[muscles.path]]\nbody = \"shank\"\n\n[muscles.path.moving]\ncoordinate = "
                      "\"knee_angle\"\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("[muscles.path.moving.x]  # m, body frame, as a function of the coordinate\n"
                      "type = \"simm_spline\"\nx = [-2.0944, -1.0472, 0.0, 0.174533]\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("path = [  # location: m, in the body frame; condition range: rad\n  { body = "
                      "\"thigh\""),
            std::string::npos);
  // A custom joint's transform: one inline axis per line; [[plantar_fascia]] kept as an array.
  EXPECT_NE(text.find("  { type = \"rotation\", coordinate = \"hip_adduction\", axis = [1, 0, 0], "
                      "function = { type = \"linear\", slope = 0.5, intercept = 0.1, scale = 2.0 } },\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("[[plantar_fascia]]\nname = \"PlantarFascia_l\""), std::string::npos);
  EXPECT_NE(text.find("orientation_in_parent = [0, 1.5707963267948966, 0]  # rad, X-Y-Z body-fixed"),
            std::string::npos);
  // Translational coordinates get metres, rotational radians.
  EXPECT_NE(text.find("name = \"knee_tx\"\ndefault = 0  # m\n"), std::string::npos) << text;
  EXPECT_NE(text.find("name = \"tx\"\ndefault = 0  # m\n"), std::string::npos);
  EXPECT_NE(text.find("name = \"tilt\"\ndefault = 0  # rad\n"), std::string::npos);
  // And the text loads to the same model.
  const Model a = load_whole(), b = load_model_from_string(text, kWholeBodyFile);
  EXPECT_EQ(model_summary(a), model_summary(b));
}

TEST(WholeBodyWriter, LongKnotArraysAreWrapped) {
  toml::array x, y;
  for (int i = 0; i < 17; ++i) {
    x.push_back(-2.0944 + 0.26180 * i);
    y.push_back(0.0155805 + 0.001 * i);
  }
  toml::table doc = toml::parse(kWholeBodyModel);
  toml::table& fx = *doc["muscles"][0]["path"][1]["moving"]["x"].as_table();
  fx.insert_or_assign("x", x);
  fx.insert_or_assign("y", y);
  const std::string text = write_model_toml(doc, {});
  std::size_t longest = 0, start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    const std::string line = text.substr(start, end - start);
    if (line.rfind("x = [", 0) == 0 || line.rfind("     ", 0) == 0) longest = std::max(longest, line.size());
    start = end + 1;
  }
  EXPECT_LE(longest, 100u);
  EXPECT_EQ(toml::parse(text), doc);
}

// ---- --set on the new keys --------------------------------------------------------------------

TEST(WholeBodyOverrides, NewKeysCanBeSet) {
  const Model m = load_whole({"joints[hip].transform[0].axis=[1, 0, 0]",
                              "muscles[rect_fem].path[1].moving.x.scale=1.0",
                              "plantar_fascia[PlantarFascia_l].area=2e-5",
                              "actuators[hip_actuator].optimal_force=100",
                              "gait.conditional_point_blend_width=0",
                              "joints[ankle].orientation_in_parent=[0, 0, 0]",
                              "muscles[rect_fem].slow_twitch_ratio=0.6",
                              "coordinate_moments[knee_damping].parameters.damping=2"});
  EXPECT_EQ(m.joints[1].transform[1].axis, Vec3(1, 0, 0));
  EXPECT_DOUBLE_EQ(m.muscles[0].path.points[1].moving[0](0.0), 0.0618);
  EXPECT_EQ(m.plantar_fasciae[1].area, 2e-5);
  EXPECT_EQ(m.actuators[0].optimal_force, 100.0);
  EXPECT_EQ(m.gait.conditional_point_blend_width, 0.0);
  EXPECT_EQ(m.joints[3].R_parent_F, Mat3::Identity());
  EXPECT_EQ(m.muscles[0].metabolics.slow_twitch_ratio, 0.6);
  EXPECT_DOUBLE_EQ(coordinate_moment(m.coordinate_moments[0].law, 0.0, 1.0), -2.0);
}

TEST(WholeBodyOverrides, OptionalFormatKeysMayBeAddedAndAreValidated) {
  // vasti has no activation_time in the file; an optional key of the format may be added.
  const Model m = load_whole({"muscles[vasti].activation_time=0.02",
                              "joints[knee].orientation_in_child=[0, 0, 0.5]"});
  EXPECT_EQ(m.muscles[m.muscle_index("vasti")].activation.activation, 0.02);
  EXPECT_TRUE(m.joints[2].R_child_B.isApprox(rot(Vec3::UnitZ(), 0.5), 1e-15));
  EXPECT_EQ(error_of(kWholeBodyModel, {"muscles[vasti].activation_time=-1"}),
            "whole.toml: muscles[vasti].activation_time = -1: must be > 0");
  // A key the format does not have is still an error.
  EXPECT_EQ(error_of(kWholeBodyModel, {"muscles[vasti].colour=red"}),
            "whole.toml: muscles[vasti].colour = red: --set: muscles[vasti] has no key 'colour'");
  // A fascia array is addressed by entry.
  EXPECT_EQ(error_of(kWholeBodyModel, {"plantar_fascia.area=2e-5"}),
            "whole.toml: plantar_fascia.area = 2e-5: --set: plantar_fascia is not a table");
}

// ---- summary --------------------------------------------------------------------------------

TEST(WholeBodySummary, ShowsTheNewElements) {
  const std::string s = model_summary(load_whole());
  auto has = [&](const std::string& part) { return s.find(part) != std::string::npos; };
  EXPECT_TRUE(has("ground_pelvis: translate tx m along (1, 0, 0); translate ty m along (0, 1, 0)")) << s;
  EXPECT_TRUE(has("rotate 2*(0.5*hip_adduction + 0.1) rad about (1, 0, 0)")) << s;
  EXPECT_TRUE(has("translate 0.01 m along (0, 1, 0)")) << s;
  EXPECT_TRUE(has("ankle: frame in parent rotated 90 deg about (")) << s;
  EXPECT_TRUE(has("planar")) << s;
  EXPECT_TRUE(has("shank moving with knee_angle")) << s;
  EXPECT_TRUE(has("Plantar fasciae: 2")) << s;
  EXPECT_TRUE(has("Actuators: 1")) << s;
  EXPECT_TRUE(has("hip_actuator  hip_flexion")) << s;
  EXPECT_TRUE(has("LinearRotationalDamper(damping=0.1)")) << s;
  EXPECT_TRUE(has("muscle moments not applied on: knee_angle")) << s;
  EXPECT_TRUE(has("midtarsal ligaments: table")) << s;
  EXPECT_TRUE(has("Static test: none")) << s;
  EXPECT_TRUE(has("0.015/0.06")) << s;
}

}  // namespace
}  // namespace footbench
