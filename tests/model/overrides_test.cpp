// Command-line overrides (--set KEY=VALUE) on the test model: each edit is applied before
// validation, so the edited model meets the same rules as the file.
#include <gtest/gtest.h>

#include "io/toml_reader.hpp"
#include "model/load_model.hpp"
#include "model/toml_overrides.hpp"
#include "test_model.hpp"

namespace footbench {
namespace {

Model load_with(const std::vector<std::string>& overrides) {
  return load_model_from_string(test::kTestModel, test::kTestModelFile, overrides);
}

std::string override_error(const std::vector<std::string>& overrides) {
  try {
    load_with(overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(loaded without error)";
}

TEST(ModelOverrides, SetANumber) {
  const Model m = load_with({"bodies[foot].mass=2.5", "plantar_fascia.area = 2.4e-5"});
  EXPECT_EQ(m.bodies[m.body_index("foot")].mass, 2.5);
  EXPECT_EQ(m.plantar_fascia()->area, 2.4e-5);
}

TEST(ModelOverrides, LaterEditOfTheSameKeyWins) {
  const Model m = load_with({"static_test.mtp_coupling=0.896", "static_test.mtp_coupling=0.5"});
  EXPECT_EQ(m.static_test.mtp_coupling, 0.5);
}

TEST(ModelOverrides, SetALawByBareName) {
  // A bare word is a string; the new law gets its own defaults (stiffness 1 N m/rad, q0 = 0).
  const Model m = load_with({"coordinate_moments[ankle_limit].law=LinearRotationalSpring"});
  const CoordinateMoment& cm = m.coordinate_moments[0];
  EXPECT_EQ(cm.law_spec.name, "LinearRotationalSpring");
  EXPECT_EQ(cm.law_spec.parameters, (std::map<std::string, double>{{"rest_angle", 0.0},
                                                                    {"stiffness", 1.0}}));
  EXPECT_EQ(coordinate_moment(cm.law, 0.5), -0.5);  // tau = -k (q - q0)
}

TEST(ModelOverrides, LockACoordinate) {
  const Model m = load_with({"coordinates[ankle_angle].locked=true"});
  EXPECT_TRUE(m.coordinates[m.coordinate_index("ankle_angle")].locked);
  EXPECT_FALSE(load_with({}).coordinates[m.coordinate_index("ankle_angle")].locked);
}

// A law switched by --set starts from the new law's published parameters, written out; edits of
// its parameters after the switch apply; the old law's edited values do not follow it.
TEST(ModelOverrides, ASwitchedLawGetsItsPublishedParameters) {
  const Model m = load_with({"ligaments[LP1].parameters.mu=2e6", "ligaments[LP1].law=LigamentGefen2002Exponential",
                             "ligaments[LP1].parameters.c2=9.0"});
  const PathForceElement& lp1 = m.ligaments[0];
  EXPECT_EQ(lp1.law_spec.name, "LigamentGefen2002Exponential");
  EXPECT_EQ(lp1.law_spec.parameters, (std::map<std::string, double>{{"c1", 7.9884e6}, {"c2", 9.0}, {"c3", 1.0018}}));
  // Setting the law an element already has keeps its parameters (LP1's mu is 1e6 in the file).
  const Model same = load_with({"ligaments[LP1].law=PlantarFasciaNatali2010"});
  EXPECT_EQ(same.ligaments[0].law_spec.parameters.at("mu"), 1.0e6);
}

TEST(ModelOverrides, AddALawParameterWithoutParametersTable) {
  // The fascia's `parameters` table is edited in place (it is created when an element has none).
  const Model m = load_with({"plantar_fascia.parameters.mu=2e6"});
  EXPECT_EQ(m.plantar_fascia()->law_spec.parameters.at("mu"), 2e6);
  EXPECT_EQ(std::get<PlantarFasciaNatali2010>(m.plantar_fascia()->law).mu, 2e6);
}

TEST(ModelOverrides, ChangeAnExistingLawParameter) {
  const Model m = load_with({"ligaments[LP1].parameters.mu=3e6",
                             "contact_spheres[heel].parameters.stiffness=2e7"});
  EXPECT_EQ(m.ligaments[0].law_spec.parameters.at("mu"), 3e6);
  EXPECT_EQ(m.contact_spheres[0].law_spec.parameters.at("stiffness"), 2e7);
  EXPECT_EQ(m.contact_spheres[0].law_spec.parameters.at("dissipation"), 1.5);  // kept
}

TEST(ModelOverrides, UnknownLawParameterIsCheckedByTheLaw) {
  std::string names;
  for (const ParamSpec& p : path_force_law_parameters("PlantarFasciaNatali2010"))
    names += (names.empty() ? "" : ", ") + std::string(p.name);
  EXPECT_EQ(override_error({"plantar_fascia.parameters.c1=8"}),
            "test.toml: plantar_fascia.parameters.c1 = 8: law PlantarFasciaNatali2010 has "
            "no parameter 'c1' (it has: " + names + ")");
}

TEST(ModelOverrides, ArrayElementsByIndex) {
  const Model m = load_with({"bodies[foot].com[0]=0.06", "ligaments[LP1].path[1].body=tibia",
                             "bodies[1].mass=4"});
  EXPECT_EQ(m.bodies[m.body_index("foot")].com_B, Vec3(0.06, -0.02, 0));
  EXPECT_EQ(m.ligaments[0].path.points[1].body, m.body_index("tibia"));
  EXPECT_EQ(m.bodies[m.body_index("tibia")].mass, 4.0);  // bodies[1] is the tibia in the file
}

TEST(ModelOverrides, WholeArraysAndQuotedStrings) {
  const Model m = load_with({"joints[ankle].axis=[1, 0, 0]", "name=\"edited model\""});
  EXPECT_EQ(m.joints[2].axis, Vec3(1, 0, 0));
  EXPECT_EQ(m.name, "edited model");
}

TEST(ModelOverrides, EditedValueMeetsTheSameRules) {
  EXPECT_EQ(override_error({"bodies[foot].mass=-1"}),
            "test.toml: bodies[foot].mass = -1: must be > 0");
  EXPECT_EQ(override_error({"coordinates[ankle_angle].locked=yes"}),
            "test.toml: coordinates[ankle_angle].locked = \"yes\": must be true or false");
}

TEST(ModelOverrides, UnknownKey) {
  EXPECT_EQ(override_error({"bodies[foot].colour=red"}),
            "test.toml: bodies[foot].colour = red: --set: bodies[foot] has no key 'colour'");
  EXPECT_EQ(override_error({"plantar_fascia.are=2.4e-5"}),
            "test.toml: plantar_fascia.are = 2.4e-5: --set: plantar_fascia has no key 'are'");
  EXPECT_EQ(override_error({"units=SI"}), "test.toml: units = SI: --set: the file has no key 'units'");
}

TEST(ModelOverrides, UnknownEntry) {
  EXPECT_EQ(override_error({"bodies[hand].mass=1"}),
            "test.toml: bodies[hand].mass = 1: --set: bodies has no entry named or numbered 'hand'");
  EXPECT_EQ(override_error({"ligaments[LP1].path[2].body=foot"}),
            "test.toml: ligaments[LP1].path[2].body = foot: --set: ligaments[LP1].path has no "
            "entry named or numbered '2'");
}

TEST(ModelOverrides, SelectorOnANonArray) {
  EXPECT_EQ(override_error({"floor[0].height=1"}),
            "test.toml: floor[0].height = 1: --set: floor is not an array");
}

TEST(ModelOverrides, MalformedAssignment) {
  EXPECT_EQ(override_error({"bodies"}), "test.toml: --set = bodies: must be KEY=VALUE");
  EXPECT_EQ(override_error({"bodies[foot.mass=1"}),
            "test.toml: bodies[foot.mass = 1: --set: malformed key (missing ']')");
  EXPECT_EQ(override_error({"=1"}), "test.toml: --set = 1: --set: malformed key (empty key name)");
}

TEST(ModelOverrides, MalformedValue) {
  const std::string e = override_error({"gravity=[0, -9.81"});
  EXPECT_EQ(e.rfind("test.toml: gravity = [0, -9.81: --set: not a TOML value (", 0), 0u) << e;
}

TEST(TomlOverrides, WorkOnAnyDocument) {
  // Format-agnostic: an experiment-like document with an array of named cases.
  toml::table doc = parse_toml("[[cases]]\nname = \"a\"\nload = 1.0\n[[cases]]\nname = \"b\"\n"
                               "load = 2.0\n",
                               "exp.toml");
  apply_overrides(doc, {"cases[b].load=5", "cases[0].load=-1.5"}, "exp.toml");
  EXPECT_EQ(doc["cases"][1]["load"].value<double>(), 5.0);
  EXPECT_EQ(doc["cases"][0]["load"].value<double>(), -1.5);
  EXPECT_TRUE(doc["cases"][1]["load"].is_integer());  // "5" is a TOML integer
}

}  // namespace
}  // namespace footbench
