// Whether gait analyze's loads can be trusted: Winter's residual analysis on signals of known
// noise, cycles sampled at uneven (collocation) points, the load checks on hand-made analyses,
// the ground-offset fit, trajectories in the wrong units or with several cycles refused by name,
// and the command line's output rules (a refusal creates nothing; SIGTERM leaves nothing).
#include <gtest/gtest.h>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "gait/analysis.hpp"
#include "gait/load_checks.hpp"
#include "gait/trajectory.hpp"
#include "io/input_error.hpp"
#include "model/load_model.hpp"
#include "signal/butterworth.hpp"
#include "signal/residual_analysis.hpp"
#include "../cli/cli_runner.hpp"

extern char** environ;

namespace footbench {
namespace {

namespace fs = std::filesystem;
using test::contains;

const double kPi = std::numbers::pi;

fs::path model_file(const std::string& name) { return fs::path(FOOTBENCH_SOURCE_DIR) / "models" / name; }
const Model& gait1018() {
  static const Model m = load_model(model_file("gait1018.toml"));
  return m;
}

// A deterministic noise of uniform samples in [-a, a] (RMS a / sqrt(3)).
Eigen::VectorXd noise(Eigen::Index n, double a) {
  Eigen::VectorXd e(n);
  std::uint64_t s = 12345;
  for (Eigen::Index i = 0; i < n; ++i) {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    e[i] = a * (2.0 * static_cast<double>(s >> 11) / 9007199254740992.0 - 1.0);
  }
  return e;
}

signal::ResidualAnalysis analyse(const Eigen::VectorXd& t, const Eigen::VectorXd& x) {
  const double fs = (t.size() - 1) / (t[t.size() - 1] - t[0]);
  return signal::residual_analysis(x, fs, [&](const Eigen::VectorXd& v, double fc) -> Eigen::VectorXd {
    return signal::lowpass_zero_phase(t, Eigen::MatrixXd(v), fc).col(0);
  });
}

TEST(ResidualAnalysis, ASmoothSignalIsNotFiltered) {
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(201, 0, 2);  // 100 Hz
  Eigen::VectorXd x(t.size());
  for (Eigen::Index i = 0; i < t.size(); ++i) x[i] = 0.4 * std::sin(2 * kPi * t[i]) + 0.1 * std::sin(6 * kPi * t[i]);
  const auto r = analyse(t, x);
  EXPECT_EQ(r.cutoffs_hz.front(), 1.0);
  EXPECT_EQ(r.cutoffs_hz.back(), 40.0);  // 0.4 fs
  EXPECT_FALSE(r.cutoff_hz.has_value()) << *r.cutoff_hz << " Hz, noise " << r.noise_rms;
}

TEST(ResidualAnalysis, NoiseIsFoundAndTheCutoffLiesAboveTheSignal) {
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(1001, 0, 10);  // 100 Hz
  const double a = 0.01;
  Eigen::VectorXd x = noise(t.size(), a);
  for (Eigen::Index i = 0; i < t.size(); ++i) x[i] += 0.5 * std::sin(2 * kPi * t[i]) + 0.2 * std::sin(2 * kPi * 3 * t[i]);
  const auto r = analyse(t, x);
  ASSERT_TRUE(r.cutoff_hz.has_value());
  // The intercept estimates the noise RMS, a / sqrt(3) = 5.77e-3 (white noise's residual falls
  // linearly to 0 at Nyquist): to 20 %.
  EXPECT_NEAR(r.noise_rms, a / std::sqrt(3.0), 0.2 * a / std::sqrt(3.0));
  // The cutoff keeps the 3 Hz harmonic (the filter's gain at fc is 1/2) and removes most noise.
  EXPECT_GT(*r.cutoff_hz, 3.0);
  EXPECT_LT(*r.cutoff_hz, 20.0);
}

// A periodic cycle sampled as a Radau solution is written (mesh point and the two interior
// collocation points of each interval, tau = 0, 0.155, 0.645): the period is the cycle's, not
// n times the mean step, and the derivatives match the analytic ones.
TEST(GaitTrajectory, ACycleAtCollocationPointsIsPeriodicWithItsOwnPeriod) {
  const Model& m = gait1018();
  const int intervals = 30;
  const double T = 1.1, h = T / intervals, v = 1.2;
  const double taus[3] = {0.0, 0.155051025721682, 0.644948974278318};
  std::ostringstream s;
  s << "radau\nversion=1\ninDegrees=no\nendheader\ntime";
  for (const Coordinate& c : m.coordinates) s << "\t" << c.name;
  s << "\n";
  s.precision(17);
  auto q_of = [&](std::size_t c, double t) {
    double q = 0.05 * static_cast<double>(c + 1) * std::sin(2 * kPi * t / T);
    if (m.coordinates[c].name == "pelvis_tx") q = v * t;
    if (m.coordinates[c].name == "pelvis_ty") q = 0.94 + 0.01 * std::sin(4 * kPi * t / T);
    return q;
  };
  for (int k = 0; k < intervals; ++k)
    for (double tau : taus) {
      const double t = (k + tau) * h;
      s << t;
      for (std::size_t c = 0; c < m.coordinates.size(); ++c) s << "\t" << q_of(c, t);
      s << "\n";
    }
  const test::CliDir dir("radau_cycle");
  { std::ofstream(dir.str("radau.mot")) << s.str(); }
  TrajectoryOptions opt;
  opt.filter_auto = true;
  CoordinateTrajectory t = read_coordinate_trajectory(dir.str("radau.mot"), m, opt);
  differentiate(t, m, opt);
  EXPECT_TRUE(t.periodic);
  EXPECT_FALSE(t.evenly_sampled);
  EXPECT_NEAR(t.period_s, T, 1e-12);
  for (double fc : t.filter_cutoff_hz) EXPECT_EQ(fc, 0.0) << "uneven samples are not filtered";
  double worst_v = 0;
  const int knee = m.coordinate_index("knee_angle_r");
  const int tx = m.coordinate_index("pelvis_tx");
  for (Eigen::Index i = 0; i < t.time.size(); ++i) {
    const double a = 0.05 * (knee + 1);
    worst_v = std::max(worst_v, std::abs(t.qdot(i, knee) - a * 2 * kPi / T * std::cos(2 * kPi * t.time[i] / T)));
    EXPECT_NEAR(t.qdot(i, tx), v, 1e-6) << "the forward speed, ramp included";
  }
  EXPECT_LT(worst_v, 2e-3 * 0.05 * (knee + 1) * 2 * kPi / T);
  // Time weights of uneven samples: each stands for half its two steps.
  const Eigen::VectorXd w = sample_weights(t);
  EXPECT_NEAR(w.sum(), 1.0, 1e-14);
  EXPECT_NEAR(w[1], 0.5 * (taus[2] - taus[0]) * h / T, 1e-14);
  EXPECT_NEAR(w[0], 0.5 * (1.0 - taus[2] + taus[1]) * h / T, 1e-14);
}

// The checks, on analyses made by hand.
TEST(GaitLoadChecks, HandMadeAnalysesPassAndFailWhereTheyShould) {
  const Model& m = gait1018();
  CoordinateTrajectory t;
  t.periodic = true;
  GaitAnalysis a;
  a.body_weight_N = 600;
  a.mean_vertical_grf_N = 660;          // 1.10 BW: |1.10 - 1| = 0.10 > 0.05
  a.pelvis_residual_rms_N = 30;         // 0.05 BW <= 0.15
  a.pelvis_residual_moment_rms_Nm = 66; // 0.11 BW m > 0.10
  GaitSample g;
  g.time = 0.3;
  g.sphere_indentation.assign(m.contact_spheres.size(), 0.0);
  g.sphere_indentation[0] = 1.5 * m.contact_spheres[0].radius;  // 1.5 radii <= 2
  g.feet[0].force = Vec3(0, 1800, 0);                            // 3 BW <= 5
  a.samples.push_back(g);
  const auto checks = check_gait_loads(m, t, a);
  ASSERT_EQ(checks.size(), 5u);
  EXPECT_EQ(checks[0].name, "mean_vertical_grf");
  EXPECT_NEAR(checks[0].value, 0.10, 1e-12);
  EXPECT_FALSE(checks[0].passed);
  EXPECT_NEAR(checks[1].value, 0.05, 1e-12);
  EXPECT_TRUE(checks[1].passed);
  EXPECT_NEAR(checks[2].value, 0.11, 1e-12);
  EXPECT_FALSE(checks[2].passed);
  EXPECT_NEAR(checks[3].value, 1.5, 1e-12);
  EXPECT_TRUE(checks[3].passed);
  EXPECT_TRUE(contains(checks[3].rule, m.contact_spheres[0].name));
  EXPECT_NEAR(checks[4].value, 3.0, 1e-12);
  EXPECT_TRUE(checks[4].passed);
  const Shortfalls s = load_check_shortfalls(checks);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_TRUE(contains(s[0].item, "mean_vertical_grf"));
  EXPECT_TRUE(contains(s[1].item, "pelvis_residual_moment_rms"));
  // Not one cycle: the mean-GRF rule does not apply (and cannot fail).
  t.periodic = false;
  EXPECT_FALSE(check_gait_loads(m, t, a)[0].applies);
  EXPECT_TRUE(check_gait_loads(m, t, a)[0].passed);
}

// A pose held still: the fitted offset makes the contact carry body weight, and raising the pelvis
// from there unloads it.
TEST(GaitLoadChecks, TheGroundOffsetFitMakesTheMeanGrfBodyWeight) {
  const Model& m = gait1018();
  const Eigen::Index n = 20, nc = static_cast<Eigen::Index>(m.coordinates.size());
  CoordinateTrajectory t;
  t.file = "still pose";
  t.time = Eigen::VectorXd::LinSpaced(n, 0, 0.19);
  t.q = Eigen::MatrixXd::Zero(n, nc);
  t.qdot = t.qddot = Eigen::MatrixXd::Zero(n, nc);
  const int ty = vertical_base_coordinate(m);
  EXPECT_EQ(m.coordinates[ty].name, "pelvis_ty");
  t.q.col(ty).setConstant(0.80);  // deep in the floor
  const double d = fit_ground_offset(m, t);
  CoordinateTrajectory fitted = t;
  apply_ground_offset(m, fitted, d);
  const GaitAnalysis a = analyze_gait(m, fitted);
  EXPECT_NEAR(a.mean_vertical_grf_N / a.body_weight_N, 1.0, 1e-3);
  EXPECT_GT(d, 0.0);
  apply_ground_offset(m, fitted, 0.002);
  EXPECT_LT(analyze_gait(m, fitted).mean_vertical_grf_N, a.mean_vertical_grf_N);
  // A pose far above the floor cannot be brought onto it within 0.5 m.
  CoordinateTrajectory high = t;
  high.q.col(ty).setConstant(2.0);
  EXPECT_THROW(fit_ground_offset(m, high), InputError);
}

// Trajectories in the wrong units, with gaps, at absurd time scales or holding two cycles.
std::string cycle_mot(const Model& m, int n, double T, bool degrees_header, double scale, int cycles = 1,
                      double time_scale = 1.0) {
  std::ostringstream s;
  s << "x\nversion=1\ninDegrees=" << (degrees_header ? "yes" : "no") << "\nendheader\ntime";
  for (const Coordinate& c : m.coordinates) s << "\t" << c.name;
  s << "\n";
  s.precision(17);
  for (int i = 0; i < n * cycles; ++i) {
    const double t = T * i / n;
    s << t * time_scale;
    for (const Coordinate& c : m.coordinates) {
      double q = 0.3 * std::sin(2 * kPi * t / T + 0.1 * c.joint) + 0.5 * (c.range_min + c.range_max);
      if (c.is_translation) q = c.name == "pelvis_ty" ? 0.94 : (c.name == "pelvis_tx" ? 1.2 * t : 0.0);
      else q *= scale;
      s << "\t" << q;
    }
    s << "\n";
  }
  return s.str();
}

std::string refusal(const Model& m, const std::string& file, const std::string& text, TrajectoryOptions opt = {}) {
  { std::ofstream(file) << text; }
  try {
    CoordinateTrajectory t = read_coordinate_trajectory(file, m, opt);
    differentiate(t, m, opt);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(GaitTrajectory, WrongUnitsGapsTimeScalesAndSeveralCyclesAreRefusedByName) {
  const Model& m = gait1018();
  const test::CliDir dir("units");
  const std::string f = dir.str("x.mot");
  EXPECT_EQ(refusal(m, f, cycle_mot(m, 100, 1.0, false, 1.0)), "") << "a plausible cycle in rad";
  EXPECT_EQ(refusal(m, f, cycle_mot(m, 100, 1.0, true, 180 / kPi)), "") << "the same in degrees";
  // Degrees under inDegrees=no: names the column, the value, the range and the flag.
  std::string e = refusal(m, f, cycle_mot(m, 100, 1.0, false, 180 / kPi));
  EXPECT_TRUE(contains(e, f) && contains(e, "inDegrees=no") && contains(e, "range") && contains(e, "rad")) << e;
  // Radians under inDegrees=yes.
  e = refusal(m, f, cycle_mot(m, 100, 1.0, true, 1.0));
  EXPECT_TRUE(contains(e, "inDegrees = yes") && contains(e, "radians")) << e;
  // Two cycles in one file.
  e = refusal(m, f, cycle_mot(m, 100, 1.0, false, 1.0, 2));
  EXPECT_TRUE(contains(e, "more than one gait cycle") && contains(e, "after 100 samples")) << e;
  TrajectoryOptions not_periodic;
  not_periodic.periodic = Periodicity::kNo;
  EXPECT_EQ(refusal(m, f, cycle_mot(m, 100, 1.0, false, 1.0, 2), not_periodic), "");
  // Time in microseconds, or in thousands of seconds.
  e = refusal(m, f, cycle_mot(m, 100, 1.0, false, 1.0, 1, 1e-6));
  EXPECT_TRUE(contains(e, "time") && contains(e, "seconds")) << e;
  e = refusal(m, f, cycle_mot(m, 100, 1.0, false, 1.0, 1, 1e3));
  EXPECT_TRUE(contains(e, "time")) << e;
  // A 1000 s gap.
  std::string gap = cycle_mot(m, 100, 1.0, false, 1.0);
  gap.pop_back();  // the last row's newline
  const auto at = gap.rfind('\n');
  gap.replace(at + 1, gap.find('\t', at) - at - 1, "1000.99");
  gap += "\n";
  e = refusal(m, f, gap);
  EXPECT_TRUE(contains(e, "gap") || contains(e, "time")) << e;
  // One absurd value.
  std::string big = cycle_mot(m, 100, 1.0, false, 1.0);
  const auto row = big.find("\n0.5");
  const auto tab = big.find('\t', row + 1);
  big.replace(tab + 1, big.find('\t', tab + 1) - tab - 1, "1e5");
  e = refusal(m, f, big);
  EXPECT_TRUE(contains(e, "pelvis_tilt = 100000 rad") && contains(e, "range")) << e;
  // --filter out of range for the sampling rate (100 Hz).
  TrajectoryOptions low, high;
  low.filter_cutoff_hz = 1e-6;
  high.filter_cutoff_hz = 60;
  EXPECT_TRUE(contains(refusal(m, f, cycle_mot(m, 100, 1.0, false, 1.0), low), "--filter"));
  EXPECT_TRUE(contains(refusal(m, f, cycle_mot(m, 100, 1.0, false, 1.0), high), "--filter"));
}

// The command line: a refusal creates nothing, --out is never an input's folder, a report says
// complete / shortfalls, and a predicted cycle passes the checks.
TEST(GaitAnalyzeCli, RefusalsCreateNothingAndTheOutputIsNeverBesideTheInput) {
  const test::CliDir dir("analyze_out");
  const Model& m = gait1018();
  { std::ofstream(dir.str("in.mot")) << cycle_mot(m, 100, 1.0, false, 180 / kPi); }  // degrees as rad
  const std::string model = " --model " + model_file("gait1018.toml").string();
  test::CliRun r = test::run_footbench("gait analyze " + dir.str("in.mot") + model + " --out " + dir.str("o/a/b"), dir.path());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_FALSE(fs::exists(dir.path() / "o")) << "a refused run leaves no folder";
  r = test::run_footbench("gait analyze " + dir.str("in.mot") + model + " --out " + dir.str(), dir.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, "contains an input")) << r.err;
  r = test::run_footbench("gait analyze " + dir.str("in.mot") + model + " --out " + dir.str("in.mot"), dir.path());
  EXPECT_EQ(r.status, 2) << r.err;
  r = test::run_footbench("gait analyze " + dir.str("in.mot") + model + " --out ''", dir.path());
  EXPECT_EQ(r.status, 2) << r.err;
  { std::ofstream(dir.str("good.mot")) << cycle_mot(m, 100, 1.0, false, 1.0); }
  for (const char* bad : {"--filter 1e-6", "--filter 80", "--filter abc", "--ground-offset 3", "--periodic maybe"}) {
    r = test::run_footbench("gait analyze " + dir.str("good.mot") + model + " " + bad + " --out " + dir.str("o"), dir.path());
    EXPECT_EQ(r.status, 2) << bad << ": " << r.err;
    EXPECT_TRUE(contains(r.err, "command line")) << bad << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir.path() / "o"));
  }
  // A FIFO as the trajectory is refused at once, not read forever.
  ASSERT_EQ(::mkfifo(dir.str("fifo.mot").c_str(), 0600), 0);
  r = test::run_footbench("gait analyze " + dir.str("fifo.mot") + model + " --out " + dir.str("o"), dir.path(), 60);
  EXPECT_EQ(r.status, 2) << r.err;
}

// SIGTERM during a run that holds no solve to stop (a fit): the staging folder goes, the exit
// status is 3, and stderr says what happened.
TEST(StopSignal, SigtermRemovesTheOutputBeingWritten) {
  const test::CliDir dir("sigterm");
  const fs::path out = dir.path() / "fit";
  const std::string cmd = std::string("exec ") + FOOTBENCH_CLI +
                          " fit --param plantar_fascia.mu=14.449e6:0:40e6 --target ker1987/1_intact_natali"
                          " --experiments ker1987 --algorithm isres --max-evals 100000 --out " +
                          out.string() + " > " + dir.str("log") + " 2>&1";
  const char* argv[] = {"/bin/sh", "-c", cmd.c_str(), nullptr};
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char* const*>(argv), environ), 0);
  auto staging = [&] {
    for (const auto& e : fs::directory_iterator(dir.path()))
      if (contains(e.path().filename().string(), "fit.partial-")) return true;
    return false;
  };
  bool started = false;
  for (int i = 0; i < 600 && !started; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    started = staging();
  }
  ASSERT_TRUE(started) << test::read_text_file(dir.path() / "log");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_EQ(kill(pid, SIGTERM), 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  const std::string log = test::read_text_file(dir.path() / "log");
  ASSERT_TRUE(WIFEXITED(status)) << "ended by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0) << "\n" << log;
  EXPECT_EQ(WEXITSTATUS(status), 3) << log;
  EXPECT_TRUE(contains(log, "stopped by SIGTERM")) << log;
  EXPECT_FALSE(staging()) << "the partial folder is removed";
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace footbench
