// Every bad-input rule of docs/model-format.md, each on a one-line edit of the valid test model
// (tests/model/test_model.hpp), with the exact message "FILE: KEY = VALUE: RULE".
#include <gtest/gtest.h>

#include "laws/registry.hpp"
#include "model/load_model.hpp"
#include "test_model.hpp"

namespace footbench {
namespace {

using test::edited_model;

// The message of the InputError that loading `text` throws.
std::string load_error(const std::string& text) {
  try {
    load_model_from_string(text, test::kTestModelFile);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(loaded without error)";
}

std::string edit_error(const std::string& from, const std::string& to) {
  return load_error(edited_model(from, to));
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// ---- reading: syntax, keys, types ----------------------------------------------------------

TEST(ModelReading, TomlSyntaxErrorGivesLineAndColumn) {
  // Line 8 of the test model is "mass = 1.0".
  EXPECT_EQ(edit_error("mass = 1.0", "mass = = 1.0"),
            "test.toml: line 8, column 8: invalid TOML: Error while parsing value: could not determine "
            "value type");
}

TEST(ModelReading, WrongFormatTag) {
  EXPECT_EQ(edit_error("\"footbench-model-1\"", "\"footbench-model-0\""),
            "test.toml: format = \"footbench-model-0\": must be \"footbench-model-1\"");
}

TEST(ModelReading, UnknownKey) {
  EXPECT_EQ(edit_error("mass = 1.0\n", "mass = 1.0\ncolour = \"red\"\n"),
            "test.toml: bodies[foot].colour: unknown key (allowed: name, mass, com, inertia, "
            "source)");
}

TEST(ModelReading, UnknownTopLevelKey) {
  EXPECT_EQ(edit_error("gravity = [0, -9.80665, 0]\n", "gravity = [0, -9.80665, 0]\nunits = 1\n"),
            "test.toml: units: unknown key (allowed: format, name, source, gravity, bodies, frames, "
            "joints, coordinates, stations, wrap_cylinders, floor, contact_spheres, plantar_fascia, "
            "ligaments, muscles, coordinate_moments, actuators, static_test, gait)");
}

TEST(ModelReading, UnknownKeyInInlinePathPoint) {
  EXPECT_EQ(edit_error("{body = \"foot\", location = [0.08, -0.02, 0.0]}",
                       "{body = \"foot\", location = [0.08, -0.02, 0.0], side = 1}"),
            "test.toml: ligaments[LP1].path[1].side: unknown key (allowed: body, location, "
            "condition, moving, source)");
}

TEST(ModelReading, MissingKey) {
  EXPECT_EQ(edit_error("com = [0.05, -0.02, 0]\n", ""), "test.toml: bodies[foot].com: missing key");
}

TEST(ModelReading, MissingRequiredTable) {
  EXPECT_EQ(edit_error("[floor]\nheight = -0.488\n", ""),
            "test.toml: floor: missing table (contact spheres need a [floor])");
}

TEST(ModelReading, StringWhereNumberExpected) {
  EXPECT_EQ(edit_error("mass = 1.0", "mass = \"heavy\""),
            "test.toml: bodies[foot].mass = \"heavy\": must be a number");
}

TEST(ModelReading, NumberWhereBoolExpected) {
  EXPECT_EQ(edit_error("in_static_tests = true\nlaw = \"Smooth", "in_static_tests = 1\nlaw = \"Smooth"),
            "test.toml: contact_spheres[heel].in_static_tests = 1: must be true or false");
}

TEST(ModelReading, WrongArrayLength) {
  EXPECT_EQ(edit_error("com = [0.05, -0.02, 0]", "com = [0.05, -0.02]"),
            "test.toml: bodies[foot].com = [0.05, -0.02]: must be an array of 3 numbers");
  EXPECT_EQ(edit_error("inertia = [0.0008, 0, 0.0008, 0, 0, 0]", "inertia = [0.0008, 0, 0.0008]"),
            "test.toml: bodies[foot].inertia = [0.0008, 0, 0.0008]: must be an array of 6 numbers");
}

TEST(ModelReading, StringInsideNumberArray) {
  EXPECT_EQ(edit_error("com = [0.05, -0.02, 0]", "com = [0.05, \"a\", 0]"),
            "test.toml: bodies[foot].com = [0.05, \"a\", 0]: must be an array of 3 numbers");
}

TEST(ModelReading, FloatWhereIntegerIndexExpected) {
  EXPECT_EQ(edit_error("range = [0, 1]}]", "range = [0, 1.0]}]"),
            "test.toml: ligaments[LP1].wraps[0].range = [0, 1.0]: must be an array of 2 integers");
}

TEST(ModelReading, NonFiniteNumbers) {
  EXPECT_EQ(edit_error("mass = 1.0", "mass = inf"),
            "test.toml: bodies[foot].mass = inf: must be a finite number");
  EXPECT_EQ(edit_error("mass = 1.0", "mass = nan"),
            "test.toml: bodies[foot].mass = nan: must be a finite number");
  EXPECT_EQ(edit_error("com = [0.05, -0.02, 0]", "com = [0.05, -inf, 0]"),
            "test.toml: bodies[foot].com[1] = -inf: must be a finite number");
  EXPECT_EQ(edit_error("parameters = {dissipation = 1.5,", "parameters = {dissipation = nan,"),
            "test.toml: contact_spheres[heel].parameters.dissipation = nan: must be a finite number");
}

TEST(ModelReading, EntryWithoutValidNameIsLabelledByIndex) {
  EXPECT_EQ(edit_error("name = \"foot\"\nmass", "name = 7\nmass"),
            "test.toml: bodies[0].name = 7: must be a string");
}

// ---- bodies and frames ----------------------------------------------------------------------

TEST(ModelBodies, MassMustBePositive) {
  EXPECT_EQ(edit_error("mass = 1.0", "mass = -1"), "test.toml: bodies[foot].mass = -1: must be > 0");
  EXPECT_EQ(edit_error("mass = 1.0", "mass = 0.0"), "test.toml: bodies[foot].mass = 0: must be > 0");
}

TEST(ModelBodies, DuplicateBodyName) {
  // The second "foot" is labelled by index so that the two entries can be told apart.
  EXPECT_EQ(edit_error("name = \"tibia\"\nmass", "name = \"foot\"\nmass"),
            "test.toml: bodies[1].name = \"foot\": duplicate name (also used by bodies[foot])");
}

TEST(ModelBodies, FrameNameClashesWithBody) {
  EXPECT_EQ(edit_error("name = \"femur\"", "name = \"foot\""),
            "test.toml: frames[foot].name = \"foot\": duplicate name (also used by bodies[foot])");
}

TEST(ModelBodies, GroundIsReserved) {
  EXPECT_EQ(edit_error("name = \"femur\"", "name = \"ground\""),
            "test.toml: frames[ground].name = \"ground\": is reserved for the ground");
}

TEST(ModelBodies, NameUnusableInKeyPath) {
  EXPECT_EQ(edit_error("name = \"femur\"", "name = \"fe.mur\""),
            "test.toml: frames[0].name = \"fe.mur\": must be a non-empty name without spaces or "
            "any of . [ ] = \"");
}

TEST(ModelBodies, InertiaNotPositiveSemiDefinite) {
  // [[1, 2, 0], [2, 1, 0], [0, 0, 1]] has principal moments -1, 1, 3.
  EXPECT_EQ(edit_error("inertia = [0.0008, 0, 0.0008, 0, 0, 0]", "inertia = [1, 1, 1, 2, 0, 0]"),
            "test.toml: bodies[foot].inertia = [1, 1, 1, 2, 0, 0]: must be positive "
            "semi-definite (principal moments (-1, 1, 3))");
}

TEST(ModelBodies, InertiaViolatesTriangleInequality) {
  EXPECT_EQ(edit_error("inertia = [0.0008, 0, 0.0008, 0, 0, 0]", "inertia = [1, 1, 3, 0, 0, 0]"),
            "test.toml: bodies[foot].inertia = [1, 1, 3, 0, 0, 0]: principal moments (1, 1, 3) "
            "violate the triangle inequality (each must be <= the sum of the other two)");
}

TEST(ModelBodies, TriangleEqualityWithinToleranceLoads) {
  // Ixx + Iyy = Izz exactly (a flat body, like calcn_r with Iyy = 0) is accepted; 1e-9 more
  // (far above the 1e-12 relative tolerance) is not.
  EXPECT_EQ(edit_error("inertia = [0.0008, 0, 0.0008, 0, 0, 0]", "inertia = [1, 2, 3, 0, 0, 0]"),
            "(loaded without error)");
  EXPECT_EQ(edit_error("inertia = [0.0008, 0, 0.0008, 0, 0, 0]",
                       "inertia = [1, 2, 3.000000001, 0, 0, 0]"),
            "test.toml: bodies[foot].inertia = [1, 2, 3.000000001, 0, 0, 0]: principal moments "
            "(1, 2, 3) violate the triangle inequality (each must be <= the sum of the other two)");
}

TEST(ModelBodies, BodyWithoutParentJoint) {
  EXPECT_EQ(edit_error("[[frames]]\nname = \"femur\"\n",
                       "[[frames]]\nname = \"femur\"\n\n[[frames]]\nname = \"pelvis\"\n"),
            "test.toml: frames[pelvis]: is the child of no joint (every body and frame needs "
            "exactly one parent joint)");
}

// ---- joints ----------------------------------------------------------------------------------

TEST(ModelJoints, UnknownParentBody) {
  EXPECT_EQ(edit_error("parent = \"tibia\"\nchild = \"foot\"", "parent = \"shank\"\nchild = \"foot\""),
            "test.toml: joints[ankle].parent = \"shank\": no body or frame named \"shank\"");
}

TEST(ModelJoints, UnknownChildBody) {
  EXPECT_EQ(edit_error("child = \"foot\"", "child = \"feet\""),
            "test.toml: joints[ankle].child = \"feet\": no body or frame named \"feet\"");
}

TEST(ModelJoints, BodyWithTwoParentJoints) {
  EXPECT_EQ(edit_error("child = \"foot\"", "child = \"femur\""),
            "test.toml: joints[ankle].child = \"femur\": is already the child of joints[knee]");
}

TEST(ModelJoints, CycleIsNotReachableFromGround) {
  // tibia's parent becomes foot, whose parent is tibia.
  EXPECT_EQ(edit_error("parent = \"ground\"", "parent = \"foot\""),
            "test.toml: joints[ground_tibia].parent = \"foot\": the joints form a cycle (tibia -> "
            "foot -> tibia, each the parent of the one before); every body must be reachable from "
            "ground");
}

TEST(ModelJoints, UnknownJointType) {
  EXPECT_EQ(edit_error("type = \"rig6\"", "type = \"ball\""),
            "test.toml: joints[ground_tibia].type = \"ball\": must be \"pin\", \"weld\", \"rig6\", "
            "\"planar\" or \"custom\"");
}

TEST(ModelJoints, ZeroAxis) {
  EXPECT_EQ(edit_error("axis = [0, 3, 4]", "axis = [0, 0, 0]"),
            "test.toml: joints[ankle].axis = [0, 0, 0]: axis must be non-zero");
}

TEST(ModelJoints, PinWithoutAxis) {
  EXPECT_EQ(edit_error("axis = [0, 3, 4]\n", ""),
            "test.toml: joints[ankle].axis: missing key (a pin joint needs an axis)");
}

TEST(ModelJoints, AxisOnlyForPin) {
  EXPECT_EQ(edit_error("coordinates = [\"tilt\"", "axis = [1, 0, 0]\ncoordinates = [\"tilt\""),
            "test.toml: joints[ground_tibia].axis = [1, 0, 0]: only a pin joint has an axis");
}

TEST(ModelJoints, PinCoordinateCount) {
  EXPECT_EQ(edit_error("coordinates = [\"ankle_angle\"]", "coordinates = [\"ankle_angle\", \"tz\"]"),
            "test.toml: joints[ankle].coordinates = [\"ankle_angle\", \"tz\"]: a pin joint has "
            "exactly 1 coordinate");
}

TEST(ModelJoints, Rig6CoordinateCount) {
  EXPECT_EQ(edit_error("\"ty\", \"tz\"]", "\"ty\"]"),
            "test.toml: joints[ground_tibia].coordinates = [\"tilt\", \"list\", \"rotation\", "
            "\"tx\", \"ty\"]: a rig6 joint has exactly 6 coordinates (tilt, list, rotation, tx, "
            "ty, tz)");
}

TEST(ModelJoints, WeldHasNoCoordinates) {
  EXPECT_EQ(edit_error("type = \"pin\"\nparent = \"tibia\"\nchild = \"foot\"",
                       "type = \"weld\"\nparent = \"tibia\"\nchild = \"foot\""),
            "test.toml: joints[ankle].axis = [0, 3, 4]: only a pin joint has an axis");
  const std::string no_axis = edited_model("axis = [0, 3, 4]\n", "");
  EXPECT_EQ(load_error(test::edited(no_axis, "type = \"pin\"\nparent = \"tibia\"\nchild = \"foot\"",
                                    "type = \"weld\"\nparent = \"tibia\"\nchild = \"foot\"")),
            "test.toml: joints[ankle].coordinates = [\"ankle_angle\"]: a weld joint has no "
            "coordinates");
}

TEST(ModelJoints, UnknownCoordinate) {
  EXPECT_EQ(edit_error("coordinates = [\"ankle_angle\"]", "coordinates = [\"ankle\"]"),
            "test.toml: joints[ankle].coordinates[0] = \"ankle\": no coordinate named \"ankle\"");
}

TEST(ModelJoints, CoordinateOfTwoJoints) {
  EXPECT_EQ(edit_error("coordinates = [\"ankle_angle\"]", "coordinates = [\"knee_angle\"]"),
            "test.toml: joints[ankle].coordinates[0] = \"knee_angle\": is already a coordinate of "
            "joints[knee]");
}

TEST(ModelJoints, CoordinateOfNoJoint) {
  EXPECT_EQ(edit_error("[[stations]]",
                       "[[coordinates]]\nname = \"spare\"\ndefault = 0\nrange = [0, 1]\n"
                       "clamped = false\nlocked = false\n\n[[stations]]"),
            "test.toml: coordinates[spare]: is named by no joint (every coordinate belongs to "
            "exactly one joint)");
}

// ---- coordinates -----------------------------------------------------------------------------

TEST(ModelCoordinates, RangeMinAboveMax) {
  EXPECT_EQ(edit_error("range = [-0.5236, 0.5236]", "range = [0.5236, -0.5236]"),
            "test.toml: coordinates[ankle_angle].range = [0.5236, -0.5236]: min must be <= max");
}

TEST(ModelCoordinates, DuplicateCoordinateName) {
  EXPECT_EQ(edit_error("name = \"tz\"", "name = \"tx\""),
            "test.toml: coordinates[5].name = \"tx\": duplicate name (also used by "
            "coordinates[tx])");
}

// ---- stations, cylinders, contact --------------------------------------------------------------

TEST(ModelStations, UnknownBody) {
  EXPECT_EQ(edit_error("body = \"foot\"\nlocation = [0.04", "body = \"calcn_r\"\nlocation = [0.04"),
            "test.toml: stations[navicular].body = \"calcn_r\": no body or frame named \"calcn_r\"");
}

TEST(ModelCylinders, RadiusMustBePositive) {
  EXPECT_EQ(edit_error("radius = 0.0095", "radius = -0.0095"),
            "test.toml: wrap_cylinders[MetatarsalHead].radius = -0.0095: must be > 0");
}

TEST(ModelCylinders, UnknownQuadrant) {
  EXPECT_EQ(edit_error("quadrant = \"-y\"", "quadrant = \"-z\""),
            "test.toml: wrap_cylinders[MetatarsalHead].quadrant = \"-z\": must be \"all\", \"+x\", "
            "\"-x\", \"+y\" or \"-y\"");
}

TEST(ModelContact, RadiusMustBePositive) {
  EXPECT_EQ(edit_error("radius = 0.035", "radius = 0"),
            "test.toml: contact_spheres[heel].radius = 0: must be > 0");
}

TEST(ModelContact, DissipationMustBePositive) {
  // The smooth Hunt-Crossley law divides by the dissipation (style.md); its ParamSpec rejects 0.
  EXPECT_EQ(edit_error("parameters = {dissipation = 1.5,", "parameters = {dissipation = 0,"),
            "test.toml: contact_spheres[heel].parameters.dissipation = 0: must be > 0");
}

TEST(ModelContact, UnknownLawParameter) {
  std::string names;
  for (const ParamSpec& p : contact_law_parameters("SmoothHuntCrossleyContact"))
    names += (names.empty() ? "" : ", ") + std::string(p.name);
  EXPECT_EQ(edit_error("parameters = {dissipation = 1.5,", "parameters = {stifness = 2,"),
            "test.toml: contact_spheres[heel].parameters.stifness = 2: law "
            "SmoothHuntCrossleyContact has no parameter 'stifness' (it has: " +
                names + ")");
}

TEST(ModelContact, UnknownLaw) {
  EXPECT_EQ(edit_error("law = \"SmoothHuntCrossleyContact\"", "law = \"Hertz\""),
            "test.toml: contact_spheres[heel].law = \"Hertz\": unknown contact law (known: " +
                joined(contact_law_names()) + ")");
}

TEST(ModelContact, SphereOnAFrame) {
  EXPECT_EQ(edit_error("body = \"foot\"\ncenter", "body = \"femur\"\ncenter"),
            "test.toml: contact_spheres[heel].body = \"femur\": is a massless frame; a contact "
            "sphere needs a body");
}

TEST(ModelContact, DuplicateSphereName) {
  EXPECT_EQ(edit_error("[plantar_fascia]",
                       "[[contact_spheres]]\nname = \"heel\"\nbody = \"foot\"\ncenter = [0, 0, 0]\n"
                       "radius = 0.02\nin_static_tests = false\nlaw = \"SmoothHuntCrossleyContact\"\n\n"
                       "[plantar_fascia]"),
            "test.toml: contact_spheres[1].name = \"heel\": duplicate name (also used by "
            "contact_spheres[heel])");
}

// ---- path elements ---------------------------------------------------------------------------

TEST(ModelPaths, UnknownPathPointBody) {
  EXPECT_EQ(edit_error("{body = \"tibia\", location = [0.0, -0.42, 0.0]}",
                       "{body = \"calcaneus\", location = [0.0, -0.42, 0.0]}"),
            "test.toml: ligaments[LP1].path[0].body = \"calcaneus\": no body or frame named "
            "\"calcaneus\"");
}

TEST(ModelPaths, UnknownConditionCoordinate) {
  EXPECT_EQ(edit_error("coordinate = \"knee_angle\", range", "coordinate = \"knee\", range"),
            "test.toml: muscles[gastroc].path[0].condition.coordinate = \"knee\": no coordinate "
            "named \"knee\"");
}

TEST(ModelPaths, UnknownWrapCylinder) {
  EXPECT_EQ(edit_error("cylinder = \"MetatarsalHead\"", "cylinder = \"Calcaneus\""),
            "test.toml: ligaments[LP1].wraps[0].cylinder = \"Calcaneus\": no wrap cylinder named "
            "\"Calcaneus\"");
}

TEST(ModelPaths, WrapRangeOutsidePath) {
  EXPECT_EQ(edit_error("range = [0, 1]}]", "range = [0, 2]}]"),
            "test.toml: ligaments[LP1].wraps[0].range = [0, 2]: must be 0-based path point "
            "indices i < j within [0, 1]");
  EXPECT_EQ(edit_error("range = [0, 1]}]", "range = [1, 1]}]"),
            "test.toml: ligaments[LP1].wraps[0].range = [1, 1]: must be 0-based path point "
            "indices i < j within [0, 1]");
}

TEST(ModelPaths, PathNeedsTwoPoints) {
  EXPECT_EQ(edit_error("  {body = \"foot\", location = [0.12, -0.03, 0.0]},\n", ""),
            "test.toml: plantar_fascia.path: needs at least 2 points (has 1)");
}

TEST(ModelPaths, SlackLengthMustBePositive) {
  EXPECT_EQ(edit_error("slack_length = 0.05", "slack_length = 0"),
            "test.toml: ligaments[LP1].slack_length = 0: must be > 0");
}

TEST(ModelPaths, AreaMustNotBeNegative) {
  EXPECT_EQ(edit_error("area = 7.0e-5", "area = -7.0e-5"),
            "test.toml: plantar_fascia.area = -7e-05: must be >= 0");
}

TEST(ModelPaths, UnknownLigamentGroup) {
  EXPECT_EQ(edit_error("group = \"long_plantar\"", "group = \"plantar\""),
            "test.toml: ligaments[LP1].group = \"plantar\": must be \"long_plantar\", "
            "\"short_plantar\", \"spring\" or \"other\"");
}

TEST(ModelPaths, FasciaGroupIsPlantarFascia) {
  EXPECT_EQ(edit_error("group = \"plantar_fascia\"", "group = \"other\""),
            "test.toml: plantar_fascia.group = \"other\": must be \"plantar_fascia\"");
}

TEST(ModelPaths, UnknownPathForceLaw) {
  EXPECT_EQ(edit_error("area = 2.0e-5\nlaw = \"PlantarFasciaNatali2010\"", "area = 2.0e-5\nlaw = \"Hooke\""),
            "test.toml: ligaments[LP1].law = \"Hooke\": unknown path-force law (known: " +
                joined(path_force_law_names()) + ")");
}

TEST(ModelPaths, LawParameterOfWrongType) {
  EXPECT_EQ(edit_error("parameters = {mu = 1.0e6,", "parameters = {mu = true,"),
            "test.toml: ligaments[LP1].parameters.mu = true: must be a number (or a string, for a "
            "text parameter of a table law)");
  // A string is a text parameter, which only table-based laws have.
  EXPECT_EQ(edit_error("parameters = {mu = 1.0e6,", "parameters = {mu = \"big\","),
            "test.toml: ligaments[LP1].parameters.mu = \"big\": law PlantarFasciaNatali2010 has "
            "no text parameter 'mu' (it has: none)");
}

TEST(ModelPaths, NamesAreUniqueAcrossPathElements) {
  EXPECT_EQ(edit_error("name = \"gastroc\"", "name = \"LP1\""),
            "test.toml: muscles[LP1].name = \"LP1\": duplicate name (also used by ligaments[LP1])");
}

TEST(ModelMuscles, PennationBelowRightAngle) {
  EXPECT_EQ(edit_error("pennation_at_optimal = 0.3", "pennation_at_optimal = 1.5707963267948966"),
            "test.toml: muscles[gastroc].pennation_at_optimal = 1.5707963267948966: must be in "
            "[0, pi/2)");
}

TEST(ModelMuscles, TendonSlackLengthMustBePositive) {
  EXPECT_EQ(edit_error("tendon_slack_length = 0.39", "tendon_slack_length = -0.39"),
            "test.toml: muscles[gastroc].tendon_slack_length = -0.39: must be > 0");
}

// ---- coordinate moments, static test ------------------------------------------------------------

TEST(ModelCoordinateMoments, UnknownCoordinate) {
  EXPECT_EQ(edit_error("coordinate = \"ankle_angle\"", "coordinate = \"ankle_angle_r\""),
            "test.toml: coordinate_moments[ankle_limit].coordinate = \"ankle_angle_r\": no "
            "coordinate named \"ankle_angle_r\"");
}

TEST(ModelCoordinateMoments, UnknownLaw) {
  EXPECT_EQ(edit_error("law = \"CoordinateLimitTorque\"", "law = \"Spring\""),
            "test.toml: coordinate_moments[ankle_limit].law = \"Spring\": unknown "
            "coordinate-moment law (known: " +
                joined(coordinate_moment_law_names()) + ")");
}

TEST(ModelStaticTest, UnknownBoundsCoordinate) {
  EXPECT_EQ(edit_error("bounds = {ankle_angle = [-0.8, 0.8]}", "bounds = {hip = [-0.8, 0.8]}"),
            "test.toml: static_test.bounds.hip = [-0.8, 0.8]: no coordinate named \"hip\"");
}

TEST(ModelStaticTest, BoundsMinAboveMax) {
  EXPECT_EQ(edit_error("bounds = {ankle_angle = [-0.8, 0.8]}", "bounds = {ankle_angle = [0.8, -0.8]}"),
            "test.toml: static_test.bounds.ankle_angle = [0.8, -0.8]: min must be <= max");
}

TEST(ModelStaticTest, BoundsNeedTwoNumbers) {
  EXPECT_EQ(edit_error("bounds = {ankle_angle = [-0.8, 0.8]}", "bounds = {ankle_angle = 0.8}"),
            "test.toml: static_test.bounds.ankle_angle = 0.8: must be an array of 2 numbers");
}

TEST(ModelStaticTest, UnknownMidtarsalLigamentMode) {
  EXPECT_EQ(edit_error("midtarsal_ligaments = \"individual\"", "midtarsal_ligaments = \"lumped\""),
            "test.toml: static_test.midtarsal_ligaments = \"lumped\": must be \"individual\" or "
            "\"table\"");
}

TEST(ModelStaticTest, BodyMassMustBePositive) {
  EXPECT_EQ(edit_error("body_mass = 62.0", "body_mass = 0"),
            "test.toml: static_test.body_mass = 0: must be > 0");
}

// ---- plausible magnitudes (model/plausible_ranges.hpp) and complete law parameters ---------------

// A unit slip in each kind of value: millimetres for metres, grams for kilograms, degrees for
// radians, a force off by 1e6, mm^2 for m^2, an absurd gravity. The message names the key, value and range.
TEST(ModelPlausibleRanges, UnitSlipsAreRefusedWithTheRange) {
  struct Slip {
    const char *from, *to, *key_value, *range;  // the message: "test.toml: KEY = VALUE: outside ... RANGE; ...)"
  };
  const Slip slips[] = {
      {"radius = 0.035", "radius = 35", "contact_spheres[heel].radius = 35", "[1e-05, 5] m (element length"},
      {"mass = 3\n", "mass = 3000\n", "bodies[tibia].mass = 3000", "[1e-06, 500] kg (body mass"},
      {"location_in_parent = [0, -0.4, 0]", "location_in_parent = [0, -400, 0]",
       "joints[ankle].location_in_parent = [0, -400, 0]", "[-5, 5] m (location component"},
      {"gravity = [0, -9.80665, 0]", "gravity = [0, -980.665, 0]", "gravity = [0, -980.665, 0]",
       "[-100, 100] m/s^2 (gravity component"},
      {"body_mass = 62.0", "body_mass = 62000", "static_test.body_mass = 62000", "[1, 500] kg (subject body mass"},
      {"knee_angle = -1.5707963267948966", "knee_angle = -90", "static_test.knee_angle = -90",
       "[-12.5664, 12.5664] rad (angle"},
      {"max_isometric_force = 1558.0", "max_isometric_force = 1558e6", "muscles[gastroc].max_isometric_force = 1.558e+09",
       "[0.001, 100000] N (maximal isometric force"},
      {"area = 7.0e-5", "area = 70", "plantar_fascia.area = 70", "[0, 0.01] m^2 (cross-sectional area"},
  };
  for (const Slip& s : slips)
    EXPECT_EQ(edit_error(s.from, s.to), std::string("test.toml: ") + s.key_value + ": outside the plausible range " +
                                            s.range + "; a unit slip?)");
}

// The edges of a range are inside it.
TEST(ModelPlausibleRanges, TheRangeIsInclusive) {
  EXPECT_NO_THROW(load_model_from_string(edited_model("radius = 0.035", "radius = 5"), "test.toml"));
  EXPECT_NO_THROW(load_model_from_string(edited_model("mass = 3\n", "mass = 500\n"), "test.toml"));
}

// A law parameter left out of a model file is an error naming the published value, not a default.
TEST(ModelLaws, AMissingLawParameterIsAnError) {
  EXPECT_EQ(edit_error(", hertz_smoothing = 300.0", ""),
            "test.toml: contact_spheres[heel].parameters.hertz_smoothing: missing key (a model file gives every "
            "parameter of law SmoothHuntCrossleyContact; its published value is 300 1/m)");
  EXPECT_EQ(edit_error("{K1 = -2.03, ", "{"),
            "test.toml: coordinate_moments[ankle_limit].parameters.K1: missing key (a model file gives every "
            "parameter of law CoordinateLimitTorque; its published value is -2.03 N m)");
}

}  // namespace
}  // namespace footbench
