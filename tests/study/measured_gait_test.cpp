// Measured walking and the agreement measures (gait/measured_gait.hpp):
//   * RMSE and NCC of a hand-computed pair: s = (1, 2, 3, 4), m = (2, 2, 4, 4): RMSE =
//     sqrt((1 + 0 + 1 + 0) / 4) = 0.7071; deviations (-1.5, -0.5, 0.5, 1.5) and (-1, -1, 1, 1):
//     NCC = 4 / sqrt(5 x 4) = 0.8944; over a mask the same on the masked samples only; a constant
//     curve has no NCC;
//   * a periodic curve resampled at cycle percents: linear between samples, wrapping at the end;
//   * the measured data (reference_data/gait/experimental) read back: 100 samples, toe-off at
//     sample 65 (its README), stride length 1.377 m;
//   * a malformed file is an InputError naming the file and the cell.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "gait/measured_gait.hpp"
#include "io/input_error.hpp"
#include "../temp_path.hpp"

namespace footbench {
namespace {

namespace fs = std::filesystem;

TEST(MeasuredGait, RmseAndNccOfAHandComputedPair) {
  const std::vector<double> s{1, 2, 3, 4}, m{2, 2, 4, 4};
  const Agreement a = agreement(s, m);
  EXPECT_EQ(a.samples, 4);
  EXPECT_NEAR(a.rmse, std::sqrt(0.5), 1e-15);
  ASSERT_TRUE(a.ncc.has_value());
  EXPECT_NEAR(*a.ncc, 4.0 / std::sqrt(20.0), 1e-15);
  // Masked to the first three: s (1,2,3), m (2,2,4): RMSE sqrt(2/3); deviations (-1,0,1) and
  // (-2/3,-2/3,4/3): NCC = (2/3 + 4/3) / sqrt(2 x 24/9) = 2 / sqrt(16/3) = 0.8660.
  const Agreement b = agreement(s, m, {true, true, true, false});
  EXPECT_EQ(b.samples, 3);
  EXPECT_NEAR(b.rmse, std::sqrt(2.0 / 3.0), 1e-15);
  EXPECT_NEAR(*b.ncc, std::sqrt(3.0) / 2.0, 1e-15);
  // A curve equal to the other plus a constant: NCC 1, RMSE the constant.
  const Agreement c = agreement(std::vector<double>{1, 5, 2}, std::vector<double>{4, 8, 5});
  EXPECT_NEAR(c.rmse, 3.0, 1e-15);
  EXPECT_NEAR(*c.ncc, 1.0, 1e-15);
  EXPECT_FALSE(agreement(std::vector<double>{1, 1, 1}, std::vector<double>{1, 2, 3}).ncc.has_value());
  EXPECT_EQ(agreement(std::vector<double>{1}, std::vector<double>{2}).samples, 0);
}

TEST(MeasuredGait, APeriodicCurveIsResampledAtCyclePercents) {
  // Period 1 s, samples at 0, 0.25, 0.5, 0.75 s: y = 0, 4, 8, 4 (back to 0 at 1 s).
  const std::vector<double> t{0.0, 0.25, 0.5, 0.75}, y{0, 4, 8, 4};
  const std::vector<double> pct{0, 10, 50, 62.5, 90};
  const std::vector<double> r = resample_cycle(t, y, 1.0, pct);
  ASSERT_EQ(r.size(), 5u);
  EXPECT_NEAR(r[0], 0.0, 1e-12);
  EXPECT_NEAR(r[1], 1.6, 1e-12);  // 0.1 s: 0.4 of the way from 0 to 4
  EXPECT_NEAR(r[2], 8.0, 1e-12);
  EXPECT_NEAR(r[3], 6.0, 1e-12);  // halfway from 8 to 4
  EXPECT_NEAR(r[4], 1.6, 1e-12);  // 0.9 s: 0.6 of the way from 4 back to 0
  // A cycle that starts at t = 2 s: the same.
  const std::vector<double> t2{2.0, 2.25, 2.5, 2.75};
  EXPECT_NEAR(resample_cycle(t2, y, 1.0, pct)[1], 1.6, 1e-12);
}

fs::path measured_dir() {
  const fs::path own = default_measured_gait_dir();
  if (fs::exists(own / "falisse2019_s1_angles.csv")) return own;
  return fs::path(FOOTBENCH_SOURCE_DIR) / "reference_data" / "gait" / "experimental";
}

TEST(MeasuredGait, TheMeasuredWalkingReadsBack) {
  const MeasuredGait g = read_measured_gait(measured_dir());
  ASSERT_EQ(g.percent.size(), 100u);
  EXPECT_EQ(g.percent.front(), 0.0);
  EXPECT_EQ(g.percent.back(), 99.0);
  EXPECT_EQ(g.toe_off_sample, 65);  // README: right toe-off at sample 65
  EXPECT_NEAR(g.stride_length_m, 1.377, 0.0005);
  for (const char* k : {"hip_flexion", "knee_angle", "ankle_angle", "subtalar_angle"}) {
    EXPECT_TRUE(g.angles_deg.count(k)) << k;
    EXPECT_TRUE(g.moments_Nm.count(k)) << k;
  }
  EXPECT_TRUE(g.powers_W.count("ankle_angle"));
  EXPECT_TRUE(g.grf_percent_bw.count("fore_aft"));
  for (const char* k : {"soleus", "gastrocnemius_medialis", "tibialis_anterior", "peroneus_longus"})
    EXPECT_TRUE(g.emg.count(k)) << k;
  // The first row of the angles file: knee -12.2492 deg, ankle 3.68135 deg.
  EXPECT_DOUBLE_EQ(g.angles_deg.at("knee_angle").mean[0], -12.2492);
  EXPECT_DOUBLE_EQ(g.angles_deg.at("ankle_angle").sd[0], 1.42988);
}

TEST(MeasuredGait, AMalformedFileIsANamedError) {
  const fs::path dir = test::process_temp_path("footbench_measured_gait_bad");
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const fs::directory_entry& e : fs::directory_iterator(measured_dir()))
    if (e.path().extension() == ".csv") fs::copy_file(e.path(), dir / e.path().filename());
  {
    std::ofstream out(dir / "falisse2019_s1_moments.csv");
    out << "gait_cycle_percent,knee_angle_mean_Nm,knee_angle_sd_Nm\n0,1.5,0.1\n1,abc,0.1\n";
  }
  try {
    read_measured_gait(dir);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("falisse2019_s1_moments.csv"), std::string::npos) << w;
    EXPECT_NE(w.find("knee_angle_mean_Nm"), std::string::npos) << w;
    EXPECT_NE(w.find("abc"), std::string::npos) << w;
  }
  fs::remove(dir / "falisse2019_s1_grf.csv");
  EXPECT_THROW(read_measured_gait(dir), InputError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace footbench
