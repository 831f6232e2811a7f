// The published 3-segment foot: models/dhondt2024_3seg.toml is exactly the importer output, its
// settings are the paper settings without the midtarsal parts, and the model is the 4-segment one
// with the midtarsal welded and without plantar fascia, ligaments and FDB (docs/opensim-import.md).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <toml++/toml.h>

#include "import_test_util.hpp"
#include "io/osim_import.hpp"

namespace footbench {
namespace {

namespace fs = std::filesystem;

const std::string kSource = FOOTBENCH_SOURCE_DIR;
const std::string kOsim3 = kSource + "/models/opensim/DHondt_et_al_2024_3seg.osim";
const std::string kOsim4 = kSource + "/models/opensim/DHondt_et_al_2024_4seg.osim";
const std::string kSettings3 = kSource + "/models/dhondt2024_3seg_settings.toml";
const std::string kSettings4 = kSource + "/models/dhondt2024_paper_settings.toml";
const std::string kModel3 = kSource + "/models/dhondt2024_3seg.toml";

TEST(ThreeSegmentModelFile, IsExactlyTheImporterOutput) {
  test::expect_file_is_importer_output(kOsim3, kSettings3, kModel3);
}

// Every table of the 3-segment settings is the same-named table of the paper settings; the paper
// tables left out are exactly the midtarsal ones.
TEST(ThreeSegmentSettings, AreThePaperSettingsWithoutTheMidtarsalParts) {
  const toml::table s3 = toml::parse_file(kSettings3);
  const toml::table s4 = toml::parse_file(kSettings4);
  std::set<std::string> left_out;
  for (auto&& [key, node] : s4) {
    const std::string k(key.str());
    if (k == "source") continue;
    if (const toml::array* a4 = node.as_array()) {
      for (const toml::node& e4 : *a4) {
        const std::string name = (*e4.as_table())["name"].value<std::string>().value();
        const toml::table* match = nullptr;
        if (const toml::array* a3 = s3[k].as_array())
          for (const toml::node& e3 : *a3)
            if ((*e3.as_table())["name"].value<std::string>() == name) match = e3.as_table();
        if (match)
          EXPECT_EQ(*match, *e4.as_table()) << k << "[" << name << "]";
        else
          left_out.insert(k + "[" + name + "]");
      }
    } else if (k == "static_test") {
      toml::table st4 = *node.as_table();
      st4["bounds"].as_table()->erase("mtj_angle_r");
      EXPECT_EQ(*s3[k].as_table(), st4);
    } else if (!s3.contains(k)) {
      left_out.insert(k);
    }
  }
  std::set<std::string> expected = {"plantar_fascia", "muscles[FDB_r]",
                                    "coordinate_moments[mtj_limit_torque_r]"};
  for (const char* l : {"LongPlantar1_r", "LongPlantar2_r", "LongPlantar3_r", "LongPlantar4_r",
                        "CalcaneoNavicularPlantar1Mus_r", "CalcaneoNavicularPlantar2Mus_r",
                        "CalcaneoNavicularPlantar3Mus_r", "CalcaneoCuboidPlantar1Mus_r",
                        "CalcaneoCuboidPlantar2Mus_r", "CalcaneoCuboidDorsalMus_r",
                        "CalcaneoNavicularBifurcateMus_r", "CalcaneoCuboidBifurcateMus_r"})
    expected.insert(std::string("ligaments[") + l + "]");
  EXPECT_EQ(left_out, expected);
}

// The 3-segment .osim is the 4-segment one with the midtarsal welded and without the plantar
// fascia, the 12 ligaments and FDB: every other imported entry is identical (sources aside).
TEST(ThreeSegmentModelFile, IsTheFourSegmentModelWithTheMidtarsalWelded) {
  ImportResult r3 = import_osim(kOsim3, OsimImportOptions{});
  ImportResult r4 = import_osim(kOsim4, OsimImportOptions{});
  auto strip = [](toml::table t) {
    t.erase("source");
    return t;
  };
  std::set<std::string> differing;
  for (const char* section : {"bodies", "frames", "joints", "coordinates", "wrap_cylinders",
                              "contact_spheres", "muscles"}) {
    const toml::array& a4 = *r4.document[section].as_array();
    const toml::array* a3 = r3.document[section].as_array();
    ASSERT_NE(a3, nullptr) << section;
    for (const toml::node& e4 : a4) {
      const std::string name = (*e4.as_table())["name"].value<std::string>().value();
      const toml::table* match = nullptr;
      for (const toml::node& e3 : *a3)
        if ((*e3.as_table())["name"].value<std::string>() == name) match = e3.as_table();
      if (!match || strip(*match) != strip(*e4.as_table())) differing.insert(name);
    }
  }
  EXPECT_EQ(differing, (std::set<std::string>{"midtarsal_r", "mtj_angle_r", "FDB_r"}));
  const toml::table* mtj3 = nullptr;
  for (const toml::node& j : *r3.document["joints"].as_array())
    if ((*j.as_table())["name"].value<std::string>() == "midtarsal_r") mtj3 = j.as_table();
  ASSERT_NE(mtj3, nullptr);
  EXPECT_EQ((*mtj3)["type"].value<std::string>(), "weld");
  EXPECT_FALSE(r3.document["plantar_fascia"]);
  EXPECT_FALSE(r3.document["ligaments"]);
  EXPECT_TRUE(r3.report.has_mismatch());  // 12 muscles, no ligaments: reported, not hidden
  EXPECT_TRUE(r3.report.unsupported.empty());
}

}  // namespace
}  // namespace footbench
