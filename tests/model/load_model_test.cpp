// The reader on a small valid model: every field that validation derives is checked against a
// value worked out by hand from tests/model/test_model.hpp.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "model/load_model.hpp"
#include "test_model.hpp"

namespace footbench {
namespace {

using test::kTestModel;
using test::kTestModelFile;

class SmallModel : public ::testing::Test {
 protected:
  void SetUp() override { model = load_model_from_string(kTestModel, kTestModelFile); }
  Model model;
};

TEST_F(SmallModel, BodiesInTopologicalOrderGroundFirst) {
  // File order is foot, tibia, then the femur frame; foot's parent (tibia) must come first.
  ASSERT_EQ(model.bodies.size(), 4u);
  EXPECT_EQ(model.bodies[0].name, "ground");
  EXPECT_EQ(model.bodies[1].name, "tibia");
  EXPECT_EQ(model.bodies[2].name, "foot");
  EXPECT_EQ(model.bodies[3].name, "femur");
  EXPECT_EQ(model.bodies[0].parent_joint, -1);
  EXPECT_EQ(model.joints[model.bodies[1].parent_joint].name, "ground_tibia");
  EXPECT_EQ(model.joints[model.bodies[2].parent_joint].name, "ankle");
  EXPECT_EQ(model.joints[model.bodies[3].parent_joint].name, "knee");
  EXPECT_EQ(model.name, "two_segment_test");
  EXPECT_EQ(model.file, "test.toml");
  EXPECT_EQ(model.gravity, Vec3(0, -9.80665, 0));
}

TEST_F(SmallModel, MassesInertiaAndFrames) {
  const Body& tibia = model.bodies[1];
  EXPECT_EQ(tibia.mass, 3.0);  // an integer in the file is accepted as a float
  EXPECT_EQ(tibia.com_B, Vec3(0, -0.2, 0));
  // Ixx Iyy Izz Ixy Ixz Iyz = 8e-4, 2e-4, 8e-4, 1e-4, 0, 0 as a symmetric matrix.
  Mat3 I;
  I << 0.0008, 0.0001, 0, 0.0001, 0.0002, 0, 0, 0, 0.0008;
  EXPECT_EQ(tibia.inertia_com, I);
  // The foot has Iyy = 0 (like calcn_r): a zero principal moment is accepted.
  EXPECT_EQ(model.bodies[2].inertia_com(1, 1), 0.0);
  EXPECT_EQ(model.bodies[2].source, "Iyy = 0 like calcn_r in the published model");
  const Body& femur = model.bodies[3];
  EXPECT_TRUE(femur.is_frame);
  EXPECT_EQ(femur.mass, 0.0);
  EXPECT_EQ(femur.inertia_com, Mat3::Zero());
  EXPECT_FALSE(tibia.is_frame);
}

TEST_F(SmallModel, JointsResolvedAndAxesNormalised) {
  ASSERT_EQ(model.joints.size(), 3u);
  const Joint& rig = model.joints[0];
  EXPECT_EQ(rig.type, JointType::kRig6);
  EXPECT_EQ(rig.parent, kGround);
  EXPECT_EQ(rig.child, 1);
  EXPECT_EQ(rig.coordinates, (std::vector<int>{0, 1, 2, 3, 4, 5}));
  const Joint& knee = model.joints[1];
  EXPECT_EQ(knee.type, JointType::kPin);
  EXPECT_EQ(knee.parent, 1);
  EXPECT_EQ(knee.child, 3);
  EXPECT_EQ(knee.axis, Vec3(0, 0, -1));  // (0, 0, -2) normalised
  EXPECT_EQ(knee.location_in_child, Vec3(-0.005, -0.4, 0));
  const Joint& ankle = model.joints[2];
  EXPECT_EQ(ankle.parent, 1);
  EXPECT_EQ(ankle.child, 2);
  // (0, 3, 4) / 5; one rounding per component.
  EXPECT_NEAR(ankle.axis.y(), 0.6, 1e-16);
  EXPECT_NEAR(ankle.axis.z(), 0.8, 1e-16);
  EXPECT_EQ(ankle.axis.x(), 0.0);
  EXPECT_EQ(ankle.location_in_parent, Vec3(0, -0.4, 0));
}

TEST_F(SmallModel, CoordinatesKnowTheirJointAndKind) {
  ASSERT_EQ(model.coordinates.size(), 8u);
  for (int c = 0; c < 6; ++c) {
    EXPECT_EQ(model.coordinates[c].joint, 0);
    EXPECT_EQ(model.coordinates[c].is_translation, c >= 3) << model.coordinates[c].name;
  }
  const Coordinate& knee = model.coordinates[6];
  EXPECT_EQ(knee.name, "knee_angle");
  EXPECT_EQ(knee.joint, 1);
  EXPECT_FALSE(knee.is_translation);
  EXPECT_TRUE(knee.locked);
  EXPECT_TRUE(knee.clamped);
  EXPECT_EQ(knee.default_value, -1.5707963267948966);
  EXPECT_EQ(knee.range_min, -2.0943951);
  EXPECT_EQ(knee.range_max, 0.17453293);
  EXPECT_EQ(model.coordinates[7].joint, 2);
  EXPECT_FALSE(model.coordinates[7].locked);
  EXPECT_EQ(model.coordinates[4].default_value, 0.49);
}

TEST_F(SmallModel, BodyCoordinatesIncludeEveryAncestorJoint) {
  ASSERT_EQ(model.body_coordinates.size(), 4u);
  EXPECT_TRUE(model.body_coordinates[0].empty());
  EXPECT_EQ(model.body_coordinates[1], (std::vector<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(model.body_coordinates[2], (std::vector<int>{0, 1, 2, 3, 4, 5, 7}));  // foot
  EXPECT_EQ(model.body_coordinates[3], (std::vector<int>{0, 1, 2, 3, 4, 5, 6}));  // femur
}

TEST_F(SmallModel, WrapCylinderRotationIsBodyFixedXYZ) {
  ASSERT_EQ(model.cylinders.size(), 1u);
  const WrapCylinder& c = model.cylinders[0];
  EXPECT_EQ(c.body, 2);
  EXPECT_EQ(c.translation_B, Vec3(0.065, -0.015, -0.02));
  EXPECT_EQ(c.radius, 0.0095);
  EXPECT_EQ(c.length, 0.05);
  EXPECT_EQ(c.quadrant.axis, 1);  // "-y"
  EXPECT_EQ(c.quadrant.sign, -1);
  // R = Rx(a) Ry(b) Rz(g) with (a, b, g) = (0.3, 0.2, 0.1), closed form of the product:
  const double a = 0.3, b = 0.2, g = 0.1;
  Mat3 R;
  R << std::cos(b) * std::cos(g), -std::cos(b) * std::sin(g), std::sin(b),
      std::cos(a) * std::sin(g) + std::sin(a) * std::sin(b) * std::cos(g),
      std::cos(a) * std::cos(g) - std::sin(a) * std::sin(b) * std::sin(g),
      -std::sin(a) * std::cos(b),
      std::sin(a) * std::sin(g) - std::cos(a) * std::sin(b) * std::cos(g),
      std::sin(a) * std::cos(g) + std::cos(a) * std::sin(b) * std::sin(g),
      std::cos(a) * std::cos(b);
  // A few roundings in each product of cosines and sines.
  EXPECT_LT((c.R_B_C - R).cwiseAbs().maxCoeff(), 1e-15);
}

TEST_F(SmallModel, StationsAndContactSpheres) {
  ASSERT_EQ(model.stations.size(), 1u);
  EXPECT_EQ(model.stations[0].body, 2);
  EXPECT_EQ(model.stations[0].location_B, Vec3(0.04, 0.01, -0.05));
  EXPECT_EQ(model.stations[0].description, "navicular tuberosity");
  EXPECT_EQ(model.floor.height, -0.488);
  ASSERT_EQ(model.contact_spheres.size(), 1u);
  const ContactSphere& s = model.contact_spheres[0];
  EXPECT_EQ(s.body, 2);
  EXPECT_EQ(s.center_B, Vec3(0.01, -0.02, 0));
  EXPECT_EQ(s.radius, 0.035);
  EXPECT_TRUE(s.in_static_tests);
  // The spec holds every parameter: the one given and the law's defaults.
  EXPECT_EQ(s.law_spec.name, "SmoothHuntCrossleyContact");
  EXPECT_EQ(s.law_spec.parameters.size(), std::size(SmoothHuntCrossleyContact::kParams));
  EXPECT_EQ(s.law_spec.parameters.at("dissipation"), 1.5);
  EXPECT_EQ(s.law_spec.parameters.at("stiffness"), 1.0e7);
  EXPECT_EQ(std::get<SmoothHuntCrossleyContact>(s.law).dissipation, 1.5);
}

TEST_F(SmallModel, PathElementsWithWrapAndLaw) {
  ASSERT_TRUE((model.plantar_fascia() != nullptr));
  const PathForceElement& pf = *model.plantar_fascia();
  EXPECT_EQ(pf.group, "plantar_fascia");
  EXPECT_EQ(pf.slack_length, 0.146);
  EXPECT_EQ(pf.area, 7.0e-5);
  EXPECT_EQ(pf.law_spec.parameters.at("mu"), 14.449e6);  // Natali 2010 default
  ASSERT_EQ(model.ligaments.size(), 1u);
  const PathForceElement& lp = model.ligaments[0];
  EXPECT_EQ(lp.name, "LP1");
  EXPECT_EQ(lp.group, "long_plantar");
  EXPECT_EQ(lp.law_spec.name, "PlantarFasciaNatali2010");
  EXPECT_EQ(lp.law_spec.parameters.at("mu"), 1.0e6);
  EXPECT_EQ(lp.law_spec.parameters.at("k"), 254.02e6);
  ASSERT_EQ(lp.path.points.size(), 2u);
  EXPECT_EQ(lp.path.points[0].body, 1);
  EXPECT_EQ(lp.path.points[1].body, 2);
  EXPECT_EQ(lp.path.points[1].location_B, Vec3(0.08, -0.02, 0));
  EXPECT_EQ(lp.path.points[0].condition_coordinate, -1);
  ASSERT_EQ(lp.path.wraps.size(), 1u);
  EXPECT_EQ(lp.path.wraps[0].cylinder, 0);
  EXPECT_EQ(lp.path.wraps[0].first_point, 0);
  EXPECT_EQ(lp.path.wraps[0].last_point, 1);
}

TEST_F(SmallModel, MuscleHillParametersAndConditionalPoint) {
  ASSERT_EQ(model.muscles.size(), 1u);
  const Muscle& m = model.muscles[0];
  EXPECT_EQ(m.hill.max_isometric_force, 1558.0);
  EXPECT_EQ(m.hill.optimal_fiber_length, 0.06);
  EXPECT_EQ(m.hill.tendon_slack_length, 0.39);
  EXPECT_EQ(m.hill.pennation_at_optimal, 0.3);
  EXPECT_EQ(m.hill.max_contraction_velocity, 0.6);
  EXPECT_EQ(m.hill.tendon_stiffness, 17.5);
  EXPECT_EQ(m.hill.passive_shift, 0.9);
  EXPECT_EQ(m.hill.passive_scale, 1.0);
  EXPECT_EQ(m.hill.strength, 1.0);
  ASSERT_EQ(m.path.points.size(), 3u);
  EXPECT_EQ(m.path.points[0].body, 3);  // femur frame
  EXPECT_EQ(m.path.points[0].condition_coordinate, 6);
  EXPECT_EQ(m.path.points[0].condition_min, -2.0);
  EXPECT_EQ(m.path.points[0].condition_max, -0.8);
  EXPECT_EQ(m.path.points[1].condition_coordinate, -1);
  EXPECT_TRUE(m.path.wraps.empty());
}

TEST_F(SmallModel, CoordinateMomentWithDefaultParameters) {
  ASSERT_EQ(model.coordinate_moments.size(), 1u);
  const CoordinateMoment& cm = model.coordinate_moments[0];
  EXPECT_EQ(cm.coordinate, 7);
  EXPECT_TRUE(cm.in_static_tests);
  EXPECT_TRUE(cm.in_gait);
  EXPECT_EQ(cm.law_spec.name, "CoordinateLimitTorque");
  EXPECT_EQ(cm.law_spec.parameters.size(), 6u);
  EXPECT_EQ(cm.law_spec.parameters.at("K1"), -2.03);
  EXPECT_EQ(cm.law_spec.parameters.at("theta2"), 0.52);
  // tau(0) = K1 exp(-K2 theta2) + K3 exp(-K4 theta1) with the Falisse et al. 2019, coordinate limit
  // torques ankle values.
  const double expected = -2.03 * std::exp(-38.11 * 0.52) + 0.18 * std::exp(-12.12 * 0.74);
  EXPECT_NEAR(coordinate_moment(cm.law, 0.0), expected, 1e-15);
}

TEST_F(SmallModel, StaticTestSettingsAndBounds) {
  const StaticTestSettings& s = model.static_test;
  EXPECT_EQ(s.knee_angle, -1.5707963267948966);
  EXPECT_EQ(s.mtp_coupling, 0.4751);
  EXPECT_EQ(s.body_mass, 62.0);
  EXPECT_EQ(s.body_weight_gravity, 9.81);
  EXPECT_NEAR(s.body_weight(), 608.22, 1e-12);
  EXPECT_EQ(s.midtarsal_ligaments, "individual");
  ASSERT_EQ(s.bounds.size(), 1u);
  EXPECT_EQ(s.bounds.at(7), std::make_pair(-0.8, 0.8));  // ankle_angle
}

TEST(ModelFile, LoadsFromDiskWithThePathAsLabel) {
  const std::filesystem::path file =
      std::filesystem::path(::testing::TempDir()) / "footbench_model_test.toml";
  {
    std::ofstream out(file);
    out << test::kTestModel;
  }
  const Model m = load_model(file);
  EXPECT_EQ(m.file, file.string());
  EXPECT_EQ(m.bodies.size(), 4u);
  std::filesystem::remove(file);
}

TEST(ModelFile, MissingFileNamesTheFile) {
  try {
    load_model("/nonexistent/dir/model.toml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/dir/model.toml: file: no such file");
  }
}

TEST(ModelFile, DefaultPathIsTheNominalModelInTheSourceTree) {
  EXPECT_EQ(default_model_path(),
            std::filesystem::path(FOOTBENCH_SOURCE_DIR) / "models" / "dhondt2024_4seg.toml");
}

}  // namespace
}  // namespace footbench
