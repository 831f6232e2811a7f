#include <gtest/gtest.h>

#include "multibody/kinematics.hpp"
#include "laws/registry.hpp"

namespace footbench {
TEST(Registry, KnowsNatali) {
  auto law = make_path_force_law("PlantarFasciaNatali2010", {}, "f", "k");
  EXPECT_NEAR(path_force(law, 0.146 * 1.01, 0.146, 70e-6), 231.22, 0.01);
}
}  // namespace footbench
