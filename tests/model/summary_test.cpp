// The model summary, the `footbench summary` command and the nominal model file.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "model/load_model.hpp"
#include "model/summary.hpp"
#include "test_model.hpp"

namespace footbench {
namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(ModelSummary, ListsEveryPartOfTheTestModel) {
  const Model m = load_model_from_string(test::kTestModel, test::kTestModelFile);
  const std::string s = model_summary(m);
  EXPECT_TRUE(contains(s, "Model two_segment_test (test.toml)")) << s;
  // 1.0 kg + 3 kg; the femur frame has no mass.
  EXPECT_TRUE(contains(s, "Bodies: 2 (+ 1 massless frame), total mass 4 kg")) << s;
  EXPECT_TRUE(contains(s, "Joints: 3")) << s;
  EXPECT_TRUE(contains(s, "(0, 0.6, 0.8)")) << s;  // the normalised ankle axis
  EXPECT_TRUE(contains(s, "locked at -1.5708")) << s;  // knee
  EXPECT_TRUE(contains(s, "[-30, 30]")) << s;         // ankle range +-0.5236 rad in degrees
  EXPECT_TRUE(contains(s, "Contact spheres: 1")) << s;
  EXPECT_TRUE(contains(s, "dissipation=1.5")) << s;
  EXPECT_TRUE(contains(s, "Plantar fascia: PlantarFascia")) << s;
  EXPECT_TRUE(contains(s, "Ligaments: 1")) << s;
  EXPECT_TRUE(contains(s, "wraps MetatarsalHead [0, 1]")) << s;
  EXPECT_TRUE(contains(s, "femur if knee_angle in [-2, -0.8]")) << s;
  EXPECT_TRUE(contains(s, "Muscles: 1")) << s;
  EXPECT_TRUE(contains(s, "1558")) << s;
  EXPECT_TRUE(contains(s, "CoordinateLimitTorque(K1=-2.03")) << s;
  EXPECT_TRUE(contains(s, "BW = 62 kg * 9.81 m/s^2 = 608.22 N")) << s;
  EXPECT_TRUE(contains(s, "ankle_angle [-0.8, 0.8]")) << s;
  EXPECT_DOUBLE_EQ(total_body_mass(m), 4.0);
}

// Runs the footbench executable; returns exit status and combined output.
std::pair<int, std::string> run_cli(const std::string& args) {
  const std::string command = std::string(FOOTBENCH_CLI) + " " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return {-1, "popen failed"};
  std::string out;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe)) out += buf.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

TEST(SummaryCommand, PrintsTheSummaryWithOverrides) {
  const std::filesystem::path file =
      std::filesystem::path(::testing::TempDir()) / "footbench_summary_test.toml";
  {
    std::ofstream out(file);
    out << test::kTestModel;
  }
  const auto [status, out] =
      run_cli("summary --model " + file.string() + " --set bodies[foot].mass=2 --set tibia=1");
  // The second --set names no key: exit status 2 (bad input) with the message.
  EXPECT_EQ(status, 2) << out;
  EXPECT_TRUE(contains(out, file.string() + ": tibia = 1: --set: the file has no key 'tibia'"))
      << out;
  const auto [ok_status, ok_out] =
      run_cli("summary --model " + file.string() + " --set bodies[foot].mass=2");
  EXPECT_EQ(ok_status, 0) << ok_out;
  EXPECT_TRUE(contains(ok_out, "total mass 5 kg")) << ok_out;  // 2 + 3
  std::filesystem::remove(file);
}

// D'Hondt et al. 2024 model: the six bodies of the published right leg.
TEST(NominalModel, LoadsWithThePublishedBodiesAndForces) {
  const std::filesystem::path file = default_model_path();
  if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " is not there yet";
  const Model m = load_model(file);
  int bodies = 0, frames = 0;
  for (std::size_t b = 1; b < m.bodies.size(); ++b) (m.bodies[b].is_frame ? frames : bodies)++;
  EXPECT_EQ(bodies, 6);
  EXPECT_EQ(frames, 1);
  EXPECT_EQ(m.muscles.size(), 13u);
  EXPECT_EQ(m.ligaments.size(), 12u);
  EXPECT_TRUE((m.plantar_fascia() != nullptr));
  EXPECT_EQ(m.contact_spheres.size(), 5u);
  // Sum of the six masses of the D'Hondt et al. 2024 model, and the 10 digits the reference table gives for
  // it.
  const double spec_sum = 3.0056463803283915 + 0.1146107610586188 + 0.61234489257640645 +
                          0.29545720755743304 + 0.49884953688625716 + 0.27422978466560655;
  EXPECT_NEAR(total_body_mass(m), spec_sum, 1e-14);  // same numbers, summing order may differ
  EXPECT_NEAR(total_body_mass(m), 4.801138563, 5e-10);  // rounding of the printed value
  // Iyy = 0 for calcn_r and midfoot_r loads (docs/model-format.md).
  EXPECT_EQ(m.bodies[m.require_body("calcn_r")].inertia_com(1, 1), 0.0);
}

}  // namespace
}  // namespace footbench
