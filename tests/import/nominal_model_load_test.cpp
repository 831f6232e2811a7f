// The committed nominal model is read by the strict model reader (model/load_model.hpp) and the
// 3-segment variant is the 4-segment model with the midtarsal locked (docs/opensim-import.md).
#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>
#include <string>

#include "model/load_model.hpp"

namespace footbench {
namespace {

const std::string kNominal = std::string(FOOTBENCH_SOURCE_DIR) + "/models/dhondt2024_4seg.toml";

TEST(NominalModelLoad, StrictReaderAcceptsTheImportedModel) {
  const Model m = load_model(kNominal);
  int bodies = 0, frames = 0;
  for (const Body& b : m.bodies) (b.is_frame ? frames : bodies)++;
  EXPECT_EQ(bodies, 7);  // ground + tibia, talus, calcn, midfoot, forefoot, toes
  EXPECT_EQ(frames, 1);  // femur_r
  EXPECT_EQ(m.coordinates.size(), 11u);  // 6 rig + knee, ankle, subtalar, mtj, mtp
  EXPECT_EQ(m.muscles.size(), 13u);
  EXPECT_EQ(m.ligaments.size(), 12u);
  ASSERT_TRUE((m.plantar_fascia() != nullptr));
  EXPECT_EQ(m.contact_spheres.size(), 5u);
  EXPECT_EQ(m.coordinate_moments.size(), 5u);
  EXPECT_EQ(m.stations.size(), 5u);
  EXPECT_EQ(m.static_test.mtp_coupling, 0.4751);
  const Coordinate& knee = m.coordinates[m.require_coordinate("knee_angle_r")];
  EXPECT_TRUE(knee.locked);
  EXPECT_EQ(knee.default_value, -std::numbers::pi / 2);
  EXPECT_FALSE(m.coordinates[m.require_coordinate("mtj_angle_r")].locked);
}

TEST(NominalModelLoad, ThreeSegmentVariantIsTheMidtarsalLocked) {
  const Model m = load_model(kNominal, {"coordinates[mtj_angle_r].locked=true"});
  const Coordinate& mtj = m.coordinates[m.require_coordinate("mtj_angle_r")];
  EXPECT_TRUE(mtj.locked);
  EXPECT_EQ(mtj.default_value, 0.0);
}

}  // namespace
}  // namespace footbench
