// footbench gait analyze: trajectory reading and differentiation against analytic signals, the
// analysis of the published inverse-kinematics cycle end to end (measured data, not dynamically
// consistent: only what is honest is asserted), and named errors for bad input.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include <nlohmann/json.hpp>

#include "gait/analysis.hpp"
#include "gait/trajectory.hpp"
#include "io/input_error.hpp"
#include "io/storage.hpp"
#include "model/load_model.hpp"
#include "../temp_path.hpp"

namespace footbench {
namespace {

namespace fs = std::filesystem;

fs::path gait_model_file() { return fs::path(FOOTBENCH_SOURCE_DIR) / "models" / "dhondt2024_4seg_gait.toml"; }
#define REQUIRE_GAIT_MODEL() \
  if (!fs::exists(gait_model_file())) GTEST_SKIP() << "no gait model yet"
fs::path ik_file() { return fs::path(FOOTBENCH_SOURCE_DIR) / "reference_data" / "gait" / "IK_Guess_Full_GC.mot"; }

fs::path temp_dir(const std::string& name) {
  const fs::path d = footbench::test::process_temp_path("footbench_gait_" + name);
  fs::create_directories(d);
  return d;
}

std::string write_file(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p.string();
}

// A .mot with every coordinate of `m` following q_c(t) = a_c sin(2 pi t / T) (+ v t for
// pelvis_tx), n samples over one period T (the end one step after the last sample).
std::string sinusoid_mot(const Model& m, int n, double T, double v_forward) {
  std::ostringstream s;
  s << "sinusoids\nversion=1\nnRows=" << n << "\nnColumns=" << m.coordinates.size() + 1
    << "\ninDegrees=no\nendheader\ntime";
  for (const Coordinate& c : m.coordinates) s << "\t" << c.name;
  s << "\n";
  s.precision(17);
  for (int i = 0; i < n; ++i) {
    const double t = T * i / n;
    s << t;
    for (std::size_t c = 0; c < m.coordinates.size(); ++c) {
      const double a = 0.01 * static_cast<double>(c + 1);
      double q = a * std::sin(2 * std::numbers::pi * t / T);
      if (m.coordinates[c].name == "pelvis_tx") q += v_forward * t;
      if (m.coordinates[c].name == "pelvis_ty") q += 0.94;
      s << "\t" << q;
    }
    s << "\n";
  }
  return s.str();
}

TEST(GaitTrajectory, PeriodicSinusoidsAreDifferentiatedToTheirDerivatives) {
  REQUIRE_GAIT_MODEL();
  const Model m = load_model(gait_model_file());
  const fs::path dir = temp_dir("sin");
  const double T = 1.0, v = 1.3;
  const int n = 100;
  const std::string file = write_file(dir / "sin.mot", sinusoid_mot(m, n, T, v));
  TrajectoryOptions opt;
  opt.filter_cutoff_hz = 0;  // exact data: no filter
  CoordinateTrajectory t = read_coordinate_trajectory(file, m, opt);
  differentiate(t, m, opt);
  EXPECT_TRUE(t.periodic);
  EXPECT_NEAR(t.period_s, T, 1e-12);
  const double w = 2 * std::numbers::pi / T;
  double worst_v = 0, worst_a = 0;
  for (std::size_t c = 0; c < m.coordinates.size(); ++c) {
    const double a = 0.01 * static_cast<double>(c + 1);
    for (int i = 0; i < n; ++i) {
      const double ti = T * i / n;
      const double v_true = a * w * std::cos(w * ti) + (m.coordinates[c].name == "pelvis_tx" ? v : 0.0);
      const double a_true = -a * w * w * std::sin(w * ti);
      worst_v = std::max(worst_v, std::abs(t.qdot(i, static_cast<Eigen::Index>(c)) - v_true) / (a * w));
      worst_a = std::max(worst_a, std::abs(t.qddot(i, static_cast<Eigen::Index>(c)) - a_true) / (a * w * w));
    }
  }
  // A periodic cubic spline with 100 knots per period: derivative errors O(h^2) ~ (2 pi/100)^2.
  EXPECT_LT(worst_v, 2e-4);
  EXPECT_LT(worst_a, 5e-3);
  fs::remove_all(dir);
}

TEST(GaitTrajectory, AHalfCycleIsNotPeriodic) {
  REQUIRE_GAIT_MODEL();
  const Model m = load_model(gait_model_file());
  const fs::path dir = temp_dir("half");
  // Only the first half of the sinusoid: the ends do not meet.
  std::istringstream full(sinusoid_mot(m, 100, 2.0, 1.3));
  std::ostringstream half;
  std::string line;
  int row = -7;
  while (std::getline(full, line)) {
    if (line.rfind("nRows=", 0) == 0) line = "nRows=50";
    if (row++ < 50) half << line << "\n";
  }
  const std::string file = write_file(dir / "half.mot", half.str());
  TrajectoryOptions opt;
  CoordinateTrajectory t = read_coordinate_trajectory(file, m, opt);
  differentiate(t, m, opt);
  EXPECT_FALSE(t.periodic);
  fs::remove_all(dir);
}

TEST(GaitAnalyze, PublishedInverseKinematicsCycleEndToEnd) {
  REQUIRE_GAIT_MODEL();
  const fs::path root = temp_dir("ik"), out = root / "a";
  const std::string cmd = std::string(FOOTBENCH_CLI) + " gait analyze " + ik_file().string() +
                          " --set 'coordinates[mtj_angle_r].locked=true'"
                          " --set 'coordinates[mtj_angle_l].locked=true' --out " + out.string() +
                          " > " + (root / "stdout.txt").string() + " 2>&1";
  // Another subject's kinematics on this model: the feet sink into the contact spheres (mean
  // vertical GRF 4.3 BW), and the load checks say the loads cannot be trusted: exit status 3.
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc));
  ASSERT_EQ(WEXITSTATUS(rc), 3) << std::ifstream(root / "stdout.txt").rdbuf();
  for (const char* f : {"grf.mot", "grf_external_loads.xml", "contact.sto", "id.sto", "passive.sto",
                        "report.md", "report.json", "manifest.json", "analysis.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  // The GRF file has exactly OpenSim's external-loads columns.
  const StorageTable grf = read_storage(out / "grf.mot");
  std::vector<std::string> expected{"time"};
  for (const char* s : {"r", "l"}) {
    for (const char* c : {"vx", "vy", "vz", "px", "py", "pz"}) expected.push_back(std::string("ground_force_") + s + "_" + c);
    for (const char* c : {"x", "y", "z"}) expected.push_back(std::string("ground_torque_") + s + "_" + c);
  }
  // ... then each contact sphere's force and point, which grf_external_loads.xml applies.
  for (const ContactSphere& sp : load_model(gait_model_file()).contact_spheres)
    for (const char* c : {"_force_vx", "_force_vy", "_force_vz", "_force_px", "_force_py", "_force_pz"})
      expected.push_back(sp.name + c);
  EXPECT_EQ(grf.columns, expected);
  EXPECT_EQ(grf.rows(), 100);
  EXPECT_TRUE(grf.data.allFinite());
  const StorageTable id = read_storage(out / "id.sto");
  EXPECT_TRUE(id.data.allFinite());
  EXPECT_TRUE(id.find_column("pelvis_tx_force").has_value());
  EXPECT_TRUE(id.find_column("knee_angle_r_moment").has_value());
  EXPECT_TRUE(read_storage(out / "passive.sto").data.allFinite());
  EXPECT_TRUE(read_storage(out / "contact.sto").data.allFinite());
  nlohmann::json r;
  std::ifstream(out / "report.json") >> r;
  for (const char* k : {"body_weight_N", "mean_vertical_grf_N", "stance_percent_r", "stance_percent_l",
                        "pelvis_residual_rms_N", "peak_plantar_fascia_force_N", "stance_threshold_N"})
    ASSERT_TRUE(r.contains(k)) << k;
  EXPECT_NEAR(r["body_weight_N"].get<double>(), 62.0 * 9.80665, 0.1);
  EXPECT_TRUE(r["periodic"].get<bool>()) << "one measured cycle";
  EXPECT_FALSE(r["complete"].get<bool>());
  EXPECT_GT(r["mean_vertical_grf_bw"].get<double>(), 2.0);
  bool grf_named = false;
  for (const auto& f : r["shortfalls"]) grf_named |= f["item"].get<std::string>() == "load check mean_vertical_grf";
  EXPECT_TRUE(grf_named) << r["shortfalls"].dump();
  fs::remove_all(root);
}

// --ground-offset auto: the pelvis height that makes the cycle-mean vertical GRF body weight
// (6.7 mm higher, measured), and then the phases are found; the pelvis residuals (0.37 BW RMS,
// measured) still exceed the limit, so the run stays incomplete (exit 3) and says why.
TEST(GaitAnalyze, TheMeasuredCycleWithAFittedGroundOffset) {
  REQUIRE_GAIT_MODEL();
  const fs::path out = temp_dir("ik_offset");
  const std::string cmd = std::string(FOOTBENCH_CLI) + " gait analyze " + ik_file().string() +
                          " --missing default --ground-offset auto --out " + (out / "a").string() + " > " +
                          (out / "stdout.txt").string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc));
  ASSERT_EQ(WEXITSTATUS(rc), 3) << std::ifstream(out / "stdout.txt").rdbuf();
  nlohmann::json r;
  std::ifstream(out / "a" / "report.json") >> r;
  EXPECT_TRUE(r["ground_offset_fitted"].get<bool>());
  EXPECT_NEAR(r["mean_vertical_grf_bw"].get<double>(), 1.0, 1e-4);
  EXPECT_GT(r["ground_offset_m"].get<double>(), 0.0);
  EXPECT_LT(r["ground_offset_m"].get<double>(), 0.05);
  // Phases are found: each foot is in stance for part of the cycle, not all of it.
  for (const char* k : {"stance_percent_r", "stance_percent_l"}) {
    EXPECT_GT(r[k].get<double>(), 10.0) << k;
    EXPECT_LT(r[k].get<double>(), 95.0) << k;
  }
  std::vector<std::string> failed;
  for (const auto& c : r["load_checks"])
    if (!c["passed"].get<bool>()) failed.push_back(c["name"].get<std::string>());
  EXPECT_EQ(failed, (std::vector<std::string>{"pelvis_residual_force_rms", "pelvis_residual_moment_rms"}));
  fs::remove_all(out);
}

// Bad input: each gets an InputError naming file, key and value.
struct BadTrajectory {
  const char* name;
  std::string text;
  const char* message_part;
};

TEST(GaitAnalyze, BadTrajectoriesGetNamedErrors) {
  REQUIRE_GAIT_MODEL();
  const Model m = load_model(gait_model_file());
  const fs::path dir = temp_dir("bad");
  std::string header_row = "time";
  for (const Coordinate& c : m.coordinates) header_row += "\t" + c.name;
  auto rows = [&](int n, double step) {
    std::string s;
    for (int i = 0; i < n; ++i) {
      s += std::to_string(i * step);
      for (std::size_t c = 0; c < m.coordinates.size(); ++c) s += "\t0.1";
      s += "\n";
    }
    return s;
  };
  const std::string head = "x\nversion=1\ninDegrees=no\nendheader\n";
  std::string nan_row = "0.05\tnan";
  for (std::size_t c = 1; c < m.coordinates.size(); ++c) nan_row += "\t0.1";
  nan_row += "\n";
  std::vector<BadTrajectory> cases{
      {"no_endheader.mot", "x\nversion=1\ninDegrees=no\n" + header_row + "\n" + rows(10, 0.01), "endheader"},
      {"duplicate.mot", head + header_row + "\tpelvis_tilt\n" + rows(10, 0.01), "pelvis_tilt"},
      {"nan.mot", head + header_row + "\n" + rows(5, 0.01) + nan_row, "nan"},
      {"time.mot", head + header_row + "\n" + rows(10, 0.0), "time"},
      {"degrees.mot", "x\nversion=1\nendheader\n" + header_row + "\n" + rows(10, 0.01), "inDegrees"},
      {"missing.mot", head + "time\tpelvis_tilt\n0\t0\n0.01\t0\n0.02\t0\n0.03\t0\n0.04\t0\n0.05\t0\n0.06\t0\n0.07\t0\n", "pelvis_list"},
  };
  for (const BadTrajectory& b : cases) {
    const std::string file = write_file(dir / b.name, b.text);
    try {
      TrajectoryOptions opt;
      CoordinateTrajectory t = read_coordinate_trajectory(file, m, opt);
      differentiate(t, m, opt);
      ADD_FAILURE() << b.name << ": no error";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(file), std::string::npos) << b.name << ": " << what;
      EXPECT_NE(what.find(b.message_part), std::string::npos) << b.name << ": " << what;
    }
  }
  fs::remove_all(dir);
}

TEST(GaitAnalyze, AModelWithoutContactSpheresIsRefused) {
  REQUIRE_GAIT_MODEL();
  const Model full = load_model(gait_model_file());
  Model m = full;
  m.contact_spheres.clear();
  CoordinateTrajectory t;
  t.time = Eigen::VectorXd::LinSpaced(10, 0, 0.09);
  t.q = t.qdot = t.qddot = Eigen::MatrixXd::Zero(10, static_cast<Eigen::Index>(m.coordinates.size()));
  try {
    analyze_gait(m, t);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("contact_spheres"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace footbench
