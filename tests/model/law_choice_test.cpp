// Law choices installed in the model document at load (model/law_choice.hpp): the oracle is the
// `--set` path (model/toml_overrides.hpp), which installs the same law through the TOML document;
// the two must make the same laws, and a bad choice the same named error. And Model::file_sha256,
// which the manifests record, is the SHA-256 of the bytes the model was loaded from.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "io/input_error.hpp"
#include "io/sha256.hpp"
#include "model/law_choice.hpp"
#include "model/load_model.hpp"
#include "test_model.hpp"

namespace footbench {
namespace {

template <typename F>
std::string error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

void expect_same_law(const LawSpec& a, const LawSpec& b, const std::string& what) {
  EXPECT_EQ(a.name, b.name) << what;
  EXPECT_EQ(a.parameters, b.parameters) << what;
  EXPECT_EQ(a.text_parameters, b.text_parameters) << what;
}

void expect_same_laws(const Model& a, const Model& b) {
  ASSERT_EQ(a.ligaments.size(), b.ligaments.size());
  ASSERT_EQ(a.plantar_fasciae.size(), b.plantar_fasciae.size());
  ASSERT_EQ(a.contact_spheres.size(), b.contact_spheres.size());
  for (std::size_t i = 0; i < a.ligaments.size(); ++i)
    expect_same_law(a.ligaments[i].law_spec, b.ligaments[i].law_spec, a.ligaments[i].name);
  for (std::size_t i = 0; i < a.plantar_fasciae.size(); ++i)
    expect_same_law(a.plantar_fasciae[i].law_spec, b.plantar_fasciae[i].law_spec, a.plantar_fasciae[i].name);
  for (std::size_t i = 0; i < a.contact_spheres.size(); ++i)
    expect_same_law(a.contact_spheres[i].law_spec, b.contact_spheres[i].law_spec, a.contact_spheres[i].name);
}

TEST(ModelLawChoice, InstalledChoicesMakeTheModelOfTheirSetEdits) {
  for (const std::vector<std::string>& texts : std::vector<std::vector<std::string>>{
           {"contact=SmoothHuntCrossleyContact:stiffness=5e6"},
           {"long_plantar=LigamentGefen2002Exponential:c1=9e6", "plantar_fascia=PlantarFasciaLinear"},
           {"ligaments=LigamentGefen2002Polynomial"},
           {"plantar_fascia=PlantarFasciaNatali2010:k=3e8"}}) {
    std::vector<LawChoice> laws;
    for (const std::string& t : texts) laws.push_back(parse_law_choice(t));
    const Model installed = load_model(default_model_path(), {}, laws);
    ASSERT_FALSE(installed.law_overrides.empty()) << texts[0];
    const Model by_set = load_model(default_model_path(), installed.law_overrides);
    EXPECT_TRUE(by_set.law_overrides.empty());
    expect_same_laws(installed, by_set);
  }
}

TEST(ModelLawChoice, TheEditsNameEveryElementOfThePart) {
  const Model m =
      load_model(default_model_path(), {}, {parse_law_choice("long_plantar=LigamentGefen2002Exponential:c1=9e6")});
  // The nominal model has four long plantar bundles (LongPlantar1_r .. LongPlantar4_r): law, c1.
  ASSERT_EQ(m.law_overrides.size(), 8u);
  EXPECT_EQ(m.law_overrides[0], "ligaments[LongPlantar1_r].law=\"LigamentGefen2002Exponential\"");
  EXPECT_EQ(m.law_overrides[1], "ligaments[LongPlantar1_r].parameters.c1=9e+06");
  EXPECT_EQ(m.law_overrides[7], "ligaments[LongPlantar4_r].parameters.c1=9e+06");
  for (const PathForceElement& e : m.ligaments)
    if (e.group == "long_plantar") {
      EXPECT_EQ(e.law_spec.name, "LigamentGefen2002Exponential") << e.name;
      EXPECT_EQ(e.law_spec.parameters.at("c1"), 9e6) << e.name;
    }
}

TEST(ModelLawChoice, TheSameLawKeepsTheParametersNotGiven) {
  const Model nominal = load_model(default_model_path());
  const Model m = load_model(default_model_path(), {}, {parse_law_choice("plantar_fascia=PlantarFasciaNatali2010:k=3e8")});
  const LawSpec& before = nominal.plantar_fascia()->law_spec;
  const LawSpec& after = m.plantar_fascia()->law_spec;
  EXPECT_EQ(after.parameters.at("k"), 3e8);
  for (const auto& [name, v] : before.parameters) {
    if (name == "k") continue;
    EXPECT_EQ(after.parameters.at(name), v) << name;
  }
}

TEST(ModelLawChoice, APartWithoutElementsIsNamed) {
  const std::filesystem::path gait1018 = std::filesystem::path(FOOTBENCH_SOURCE_DIR) / "models" / "gait1018.toml";
  EXPECT_EQ(error_of([&] { load_model(gait1018, {}, {parse_law_choice("plantar_fascia=PlantarFasciaGefen2002")}); }),
            "command line: --law = \"plantar_fascia=PlantarFasciaGefen2002\": part plantar_fascia has no element "
            "in model " + gait1018.string());
}

TEST(ModelLawChoice, OverlappingPartsAreNamed) {
  EXPECT_EQ(error_of([] {
              load_model(default_model_path(), {},
                         {parse_law_choice("ligaments=LigamentGefen2002Exponential"),
                          parse_law_choice("spring=LigamentGefen2002Polynomial")});
            }),
            "command line: --law = \"spring=LigamentGefen2002Polynomial\": part spring overlaps part "
            "ligaments of --law ligaments=LigamentGefen2002Exponential: give each element one law");
}

// A value the law does not admit: validation names the model file, the element's key and the
// value, as for the same edit given with --set.
TEST(ModelLawChoice, AnInadmissibleValueIsNamedAsItsSetEditIs) {
  const LawChoice c = parse_law_choice("contact=SmoothHuntCrossleyContact:stiffness=-5");
  const std::string installed = error_of([&] { load_model(default_model_path(), {}, {c}); });
  const std::string by_set = error_of([&] {
    load_model(default_model_path(), law_choice_overrides("contact_spheres[heel_r]", c));
  });
  EXPECT_EQ(installed, by_set);
  EXPECT_EQ(installed.rfind(default_model_path().string() + ": contact_spheres[heel_r].parameters.stiffness = -5", 0),
            0u)
      << installed;
}

TEST(ModelFileSha256, IsOfTheBytesLoaded) {
  // From a string, no file: the hash of that text.
  const Model small = load_model_from_string(test::kTestModel, test::kTestModelFile);
  EXPECT_EQ(small.file_sha256, sha256_hex(test::kTestModel));
  EXPECT_EQ(small.file_sha256.size(), 64u);
  // From a file: the hash of its bytes, whatever the overrides and law choices made of them.
  const Model m = load_model(default_model_path(), {"plantar_fascia.area=2.4e-5"},
                             {parse_law_choice("contact=SmoothHuntCrossleyContact:stiffness=5e6")});
  EXPECT_EQ(m.file_sha256, sha256_file(default_model_path()));
  // The known value of FIPS 180-4's example "abc" (the function the loader uses).
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

}  // namespace
}  // namespace footbench
