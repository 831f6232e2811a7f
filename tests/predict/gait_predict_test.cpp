// `footbench gait predict` end to end on the planar model (models/opensim/README.md, gait1018, the CI model) at a
// small mesh and a loose tolerance, from the quasi-random guess:
//   * IPOPT converges; the constraint violation (every collocation, continuity, symmetry and
//     speed row, unscaled) is below IPOPT's constr_viol_tol 1e-6, so the half cycle is symmetric
//     and the average speed is the target to 1e-6;
//   * t_f lies strictly inside its bounds; the objective terms sum to the objective;
//   * the mean vertical GRF over the rebuilt cycle is the body weight: the collocated dynamics
//     close the vertical momentum over the cycle exactly, but the mean over 2N mesh rows is
//     another quadrature than the collocation's, so at N = 20 it is checked to 3 % (measured
//     0.3 %);
//   * every output file exists; gait.mot reads back (inDegrees=yes, every collocation point) with one column per
//     coordinate and starts at right initial contact (right vertical GRF at the threshold in
//     row 0, below it in the last row);
//   * a warm start from the solution converges again in a few iterations.
// (From this guess the legs stay identical: the solution is a two-legged hop; the next test
// walks.)
#include <gtest/gtest.h>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "io/storage.hpp"
#include "predict/gait_prediction.hpp"
#include "predict/gait_study.hpp"
#include "../temp_path.hpp"

extern char** environ;

namespace footbench {
namespace {

namespace fs = std::filesystem;

int run(const std::string& args, const fs::path& log) {
  const std::string cmd = std::string(FOOTBENCH_CLI) + " " + args + " > " + log.string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string text(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(GaitPredict, PlanarGaitConvergesSymmetricAtTheTargetSpeed) {
  const fs::path out = test::process_temp_path("footbench_gait_predict_test");
  fs::remove_all(out);
  const fs::path log = test::process_temp_path("footbench_gait_predict_test", ".log");
  const int rc = run("gait predict gait2024/gait1018 --mesh 20 --tol 1e-3 --threads 2 --out " + out.string(), log);
  ASSERT_EQ(rc, 0) << text(log);
  const fs::path dir = out / "gait2024" / "gait1018";
  for (const char* f : {"gait.mot", "grf.mot", "grf_external_loads.xml", "contact.sto", "activations.sto",
                        "tendon_forces.sto", "metabolics.sto", "id.sto", "powers.sto", "passive.sto",
                        "solution.iterate", "report.md", "report.json", "manifest.json", "gait.png"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
  const nlohmann::json r = nlohmann::json::parse(text(dir / "report.json"));
  std::cout << r.dump(2) << "\n";
  EXPECT_TRUE(r["converged"].get<bool>());
  EXPECT_LE(r["constraint_violation"].get<double>(), 1e-6);
  EXPECT_NEAR(r["speed_m_per_s"].get<double>(), 1.25, 1e-6);
  EXPECT_NEAR(r["target_speed_m_per_s"].get<double>(), 1.25, 0.0);
  const double tf = r["half_cycle_time_s"].get<double>();
  EXPECT_GT(tf, 0.1 + 1e-3);
  EXPECT_LT(tf, 1.0 - 1e-3);
  double sum = 0;
  for (auto& [k, v] : r["objective_terms"].items()) sum += v.get<double>();
  // IPOPT's objective at the final point vs the terms evaluated there again (the points' values
  // from the Jet evaluation there, from the double one here: rounding, measured 1e-9 relative).
  EXPECT_NEAR(sum, r["objective"].get<double>(), 1e-8 * std::abs(sum));
  EXPECT_NEAR(r["mean_vertical_grf_bw"].get<double>(), 1.0, 0.03);
  EXPECT_GT(r["stance_percent_r"].get<double>(), 40.0);
  EXPECT_LT(r["stance_percent_r"].get<double>(), 80.0);
  EXPECT_GT(r["cost_of_transport_J_per_kg_m"].get<double>(), 0.0);
  // The time split: the linear systems are a part of IPOPT's own time (ocp's IpoptSolver tests
  // check them against IPOPT's timing report).
  EXPECT_GT(r["linear_algebra_time_s"].get<double>(), 0.0);
  EXPECT_LE(r["linear_algebra_time_s"].get<double>(), r["ipopt_time_s"].get<double>());
  EXPECT_NE(text(dir / "report.md").find("of which linear systems"), std::string::npos);
  // L-BFGS's low-rank part in the factorised system, footbench's default for gait (named).
  EXPECT_EQ(r["limited_memory_aug_solver"].get<std::string>(), "extended");
  EXPECT_NE(text(dir / "report.md").find("limited-memory (L-BFGS) (its linear systems: extended)"), std::string::npos);
  // gait.mot: OpenSim's layout, degrees, every coordinate.
  const StorageTable mot = read_storage(dir / "gait.mot");
  ASSERT_TRUE(mot.in_degrees.has_value());
  EXPECT_TRUE(*mot.in_degrees);
  EXPECT_EQ(mot.rows(), 120);  // 2 N intervals x (mesh point + 2 collocation points inside)
  // Row 3 i is mesh row i (the analysis's rows in grf.mot): the same time.
  const StorageTable grf_rows = read_storage(dir / "grf.mot");
  for (Eigen::Index i = 0; i < grf_rows.rows(); ++i) EXPECT_NEAR(mot.data(3 * i, 0), grf_rows.data(i, 0), 1e-12);
  for (const char* c : {"pelvis_tilt", "pelvis_tx", "pelvis_ty", "hip_flexion_r", "knee_angle_l", "ankle_angle_r", "lumbar_extension"}) {
    EXPECT_TRUE(mot.find_column(c).has_value()) << c;
  }
  EXPECT_DOUBLE_EQ(mot.column("pelvis_tx")[0], 0.0);
  // tendon_forces.sto: per muscle the normalised and absolute tendon force and the normalised
  // fibre length (gait_metrics' fibre_length_norm, tested on its own), at the mesh rows of grf.mot.
  const StorageTable tendons = read_storage(dir / "tendon_forces.sto");
  EXPECT_EQ(tendons.rows(), grf_rows.rows());
  for (const char* c : {"soleus_r/tendon_force_norm", "soleus_r/tendon_force_N", "soleus_r/fibre_length_norm"})
    EXPECT_TRUE(tendons.find_column(c).has_value()) << c;
  const StorageTable grf = read_storage(dir / "grf.mot");
  const double threshold = r["stance_threshold_N"].get<double>();
  EXPECT_GE(grf.column("ground_force_r_vy")[0], threshold);
  EXPECT_LT(grf.column("ground_force_r_vy")[grf.rows() - 1], threshold);
  // Warm start from the solution: converged again, in few iterations.
  const fs::path warm = out / "warm";
  const int rc2 = run("gait predict gait2024/gait1018 --mesh 20 --tol 1e-3 --threads 2 --guess " +
                          dir.string() + " --out " + warm.string(), log);
  ASSERT_EQ(rc2, 0) << text(log);
  const nlohmann::json w = nlohmann::json::parse(text(warm / "gait2024" / "gait1018" / "report.json"));
  EXPECT_TRUE(w["converged"].get<bool>());
  EXPECT_LT(w["iterations"].get<int>(), r["iterations"].get<int>());
  EXPECT_NEAR(w["objective"].get<double>(), r["objective"].get<double>(), 0.02 * std::abs(r["objective"].get<double>()));
  fs::remove_all(out);
}

// From the measured cycle as data-informed guess (Falisse et al. 2019, data-informed guess; mtj is not in the planar model)
// the planar problem converges to walking, not to the two-legged hop the quasi-random guess
// leads to: each foot has one stance phase per cycle, a single-support share of a walk, and a
// cost of transport of a walk (measured 3.47 J/kg/m; the hop costs 7.9 and its objective is ten
// times larger).
TEST(GaitPredict, PlanarGaitFromMeasuredKinematicsWalks) {
  const fs::path out = test::process_temp_path("footbench_gait_predict_walk_test");
  fs::remove_all(out);
  const fs::path log = test::process_temp_path("footbench_gait_predict_walk_test", ".log");
  const std::string guess = std::string(FOOTBENCH_SOURCE_DIR) + "/reference_data/gait/IK_Guess_Full_GC.mot";
  const int rc = run("gait predict gait2024/gait1018 --mesh 20 --tol 1e-3 --threads 2 --guess " + guess +
                         " --out " + out.string(), log);
  ASSERT_EQ(rc, 0) << text(log);
  const fs::path dir = out / "gait2024" / "gait1018";
  const nlohmann::json r = nlohmann::json::parse(text(dir / "report.json"));
  EXPECT_TRUE(r["converged"].get<bool>());
  EXPECT_LE(r["constraint_violation"].get<double>(), 1e-6);
  EXPECT_NEAR(r["speed_m_per_s"].get<double>(), 1.25, 1e-6);
  EXPECT_NE(r["guess"].get<std::string>().find("data-informed"), std::string::npos);
  EXPECT_GT(r["stance_percent_r"].get<double>(), 45.0);
  EXPECT_LT(r["stance_percent_r"].get<double>(), 70.0);
  EXPECT_GT(r["cost_of_transport_J_per_kg_m"].get<double>(), 2.0);
  EXPECT_LT(r["cost_of_transport_J_per_kg_m"].get<double>(), 6.0);
  EXPECT_NEAR(r["mean_vertical_grf_bw"].get<double>(), 1.0, 0.03);
  // One stance phase per foot and cycle: one rising edge of the vertical GRF through the
  // threshold, and the feet out of phase (the left loads while the right swings).
  const StorageTable grf = read_storage(dir / "grf.mot");
  const double threshold = r["stance_threshold_N"].get<double>();
  for (const char* side : {"r", "l"}) {
    const Eigen::VectorXd fy = grf.column(std::string("ground_force_") + side + "_vy");
    int rising = 0;
    for (Eigen::Index i = 0; i < fy.size(); ++i)
      rising += fy[i] >= threshold && fy[(i + fy.size() - 1) % fy.size()] < threshold;
    EXPECT_EQ(rising, 1) << side;
  }
  const Eigen::VectorXd r_fy = grf.column("ground_force_r_vy"), l_fy = grf.column("ground_force_l_vy");
  const Eigen::Index mid = r_fy.size() * 3 / 4;  // late in the cycle: right swing
  EXPECT_LT(r_fy[mid], threshold);
  EXPECT_GT(l_fy[mid], threshold);
  fs::remove_all(out);
}

// --coarse-mesh: gait1018 solved at 10 intervals from the quasi-random guess, then at 20 from that
// solution, carried across (predict/mesh_resampling.hpp) with IPOPT's warm-start options. The
// coarse solve keeps its own folder; the fine one converges (measured: 456 and 321 iterations,
// to objective 1859.6, a walk where the quasi-random guess at 20 intervals gives a 21,908 hop), is
// reported as started from the coarse solution with both stages' totals, and its iterate 0 is near
// the coarse optimum (its objective within 5 % of the coarse one: the transcription at 20 intervals
// of the same motion), where IPOPT's cold start from the quasi-random guess is at 7,503 (spec
// docs/gait.md) for the 3D model and here tens of thousands. A coarse mesh not below the fine one is refused.
TEST(GaitPredict, ACoarseMeshSolutionStartsTheFineSolve) {
  const fs::path out = test::process_temp_path("footbench_gait_predict_coarse_test");
  fs::remove_all(out);
  const fs::path log = test::process_temp_path("footbench_gait_predict_coarse_test", ".log");
  const int rc = run("gait predict gait2024/gait1018 --coarse-mesh 10 --mesh 20 --tol 1e-3 --threads 1 --out " +
                         out.string(), log);
  ASSERT_EQ(rc, 0) << text(log);
  const fs::path coarse_dir = out / "gait2024" / "gait1018.mesh10", dir = out / "gait2024" / "gait1018";
  const nlohmann::json coarse = nlohmann::json::parse(text(coarse_dir / "report.json"));
  const nlohmann::json r = nlohmann::json::parse(text(dir / "report.json"));
  EXPECT_EQ(coarse["mesh_intervals"].get<int>(), 10);
  EXPECT_TRUE(coarse["converged"].get<bool>());
  EXPECT_EQ(r["mesh_intervals"].get<int>(), 20);
  EXPECT_TRUE(r["converged"].get<bool>());
  EXPECT_LE(r["constraint_violation"].get<double>(), 1e-6);
  EXPECT_NE(r["guess"].get<std::string>().find("at 10 mesh intervals, carried to 20"), std::string::npos) << r["guess"];
  ASSERT_TRUE(r.contains("coarse_stage"));
  EXPECT_EQ(r["coarse_stage"]["iterations"].get<int>(), coarse["iterations"].get<int>());
  EXPECT_EQ(r["total_iterations"].get<int>(), coarse["iterations"].get<int>() + r["iterations"].get<int>());
  EXPECT_NEAR(r["total_solve_time_s"].get<double>(),
              coarse["solve_time_s"].get<double>() + r["solve_time_s"].get<double>(), 1e-9);
  EXPECT_EQ(r["ipopt_options"]["bound_mult_init_method"].get<std::string>(), "mu-based");
  EXPECT_NE(text(dir / "report.md").find("Started from the solution at 10 mesh intervals"), std::string::npos);
  // Iteration 0 of the fine solve, from its progress lines (the second table in the log).
  const std::string t = text(log);
  const std::size_t second = t.find("iter ", t.find("then at 20 mesh intervals"));
  ASSERT_NE(second, std::string::npos) << t;
  const std::size_t line = t.find("\n", second) + 1;
  const double objective0 = std::stod(t.substr(line + 6, 16));
  EXPECT_NEAR(objective0, coarse["objective"].get<double>(), 0.05 * coarse["objective"].get<double>()) << t.substr(line, 80);
  std::cout << "gait1018: " << coarse["iterations"] << " iterations at 10 intervals (objective " << coarse["objective"]
            << "), then " << r["iterations"] << " at 20 from objective " << objective0 << " to " << r["objective"] << "\n";
  EXPECT_EQ(run("gait predict gait2024/gait1018 --coarse-mesh 20 --mesh 20 --out " + out.string(), log), 2);
  EXPECT_NE(text(log).find("--coarse-mesh = 20: must be below the mesh of the solve (20)"), std::string::npos) << text(log);
  fs::remove_all(out);
}

// A solve that cannot converge in its budget exits 3, says so, and still writes its last
// iterate marked as not converged.
TEST(GaitPredict, ASolveStoppedByItsIterationLimitIsReportedFailed) {
  const fs::path out = test::process_temp_path("footbench_gait_predict_fail_test");
  fs::remove_all(out);
  const fs::path log = test::process_temp_path("footbench_gait_predict_fail_test", ".log");
  const int rc = run("gait predict gait2024/gait1018 --mesh 4 --max-iter 3 --threads 1 --out " + out.string(), log);
  EXPECT_EQ(rc, 3) << text(log);
  EXPECT_NE(text(log).find("IPOPT did not converge"), std::string::npos) << text(log);
  const fs::path dir = out / "gait2024" / "gait1018";
  ASSERT_TRUE(fs::exists(dir / "report.json"));
  const nlohmann::json r = nlohmann::json::parse(text(dir / "report.json"));
  EXPECT_FALSE(r["converged"].get<bool>());
  EXPECT_NE(r["iterate"].get<std::string>().find("NOT converged"), std::string::npos);
  EXPECT_NE(text(dir / "gait.mot").find("NOT CONVERGED"), std::string::npos);
  // Which of IPOPT's termination tests held it: in the log, report.json and report.md. After 3
  // iterations from the quasi-random guess the overall error is far above tol (1e-4 here: the
  // case's), so that test is unmet. IPOPT scales the objective down, never up (0 < factor <= 1).
  EXPECT_NE(text(log).find("IPOPT's termination tests at the last iterate"), std::string::npos) << text(log);
  ASSERT_EQ(r["termination_tests"].size(), 4u);
  const nlohmann::json& overall = r["termination_tests"][0];
  EXPECT_EQ(overall["option"].get<std::string>(), "tol");
  EXPECT_DOUBLE_EQ(overall["tolerance"].get<double>(), 1e-4);
  EXPECT_FALSE(overall["met"].get<bool>());
  EXPECT_GT(overall["value"].get<double>(), 1e-4);
  const double scaling = r["objective_scaling"].get<double>();
  EXPECT_GT(scaling, 0);
  EXPECT_LE(scaling, 1);
  EXPECT_NE(text(dir / "report.md").find("| `tol` | overall NLP error (scaled) |"), std::string::npos)
      << text(dir / "report.md");
  fs::remove_all(out);
}

// The same command twice, in two processes, gives the same iterates to the last bit: the last
// iterate files are byte-identical, also with another number of evaluation threads. With the
// default ordering, scotch, that needs SCOTCH to order with one thread: with
// SCOTCH_PTHREAD_NUMBER=2 two of these runs part within the 15 iterations (at iteration 5 at 20
// intervals). amf is deterministic as it is. OpenBLAS must run one thread, whatever the machine's
// cores (its count changes the rounding). Both variables are cleared here, so the solve must act.
void expect_the_same_iterates_in_two_processes(const std::string& ordering_option, const std::string& ordering) {
  ASSERT_EQ(unsetenv("SCOTCH_PTHREAD_NUMBER"), 0);
  ASSERT_EQ(unsetenv("OPENBLAS_NUM_THREADS"), 0);
  std::string iterate[2];
  for (int k = 0; k < 2; ++k) {
    const std::string stem = "footbench_gait_predict_repro_" + ordering + "_" + std::to_string(k);
    const fs::path out = test::process_temp_path(stem);
    fs::remove_all(out);
    const fs::path log = test::process_temp_path(stem, ".log");
    const int rc = run("gait predict gait2024/gait1018 --mesh 20 --tol 1e-3 --max-iter 15 --threads " +
                           std::to_string(2 - k) + ordering_option + " --out " + out.string(),
                       log);
    ASSERT_TRUE(rc == 0 || rc == 3) << text(log);
    const fs::path dir = out / "gait2024" / "gait1018";
    const nlohmann::json r = nlohmann::json::parse(text(dir / "report.json"));
    EXPECT_EQ(r["linear_solver_ordering"].get<std::string>(), ordering);
    EXPECT_TRUE(r["reproducible"].get<bool>());
    EXPECT_EQ(r["blas_threads"].get<int>(), 1);
    iterate[k] = text(dir / "solution.iterate");
    ASSERT_FALSE(iterate[k].empty());
    fs::remove_all(out);
  }
  EXPECT_TRUE(iterate[0] == iterate[1]) << "the two runs' iterates differ (" << ordering << ")";
}

TEST(GaitPredict, TheSameCommandGivesTheSameIteratesInEveryProcess) {
  expect_the_same_iterates_in_two_processes("", "scotch");
}

// A second solve in the same process (validate --gait's candidate after its nominal, the fine
// stage of --coarse-mesh) orders as the first: SCOTCH's generator is reset before each solve.
// Without that reset it went on from the first solve's draws, and these two iterates differed in
// almost every variable (docs/decisions.md), as did validate --gait's candidate from `gait predict`
// (tests/cli/validate_gait_test.cpp).
TEST(GaitPredict, ASecondSolveInTheSameProcessGivesTheSameIterates) {
  GaitRun o;
  o.threads = 1;
  GaitCase c = find_gait_case("gait2024/gait1018");
  c.ocp.mesh_intervals = 20;
  c.tolerance = 1e-3;
  c.max_iterations = 15;
  ASSERT_EQ(c.ordering, "scotch");
  const GaitPrediction first = predict_gait(c, o);
  const GaitPrediction second = predict_gait(c, o);
  ASSERT_EQ(first.solve.iterations, 15);
  ASSERT_EQ(second.solve.iterations, 15);
  ASSERT_EQ(first.solve.x.size(), second.solve.x.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < first.solve.x.size(); ++i) differ += first.solve.x[i] != second.solve.x[i];
  EXPECT_EQ(differ, 0u) << "objectives " << first.solve.objective << " and " << second.solve.objective;
}

TEST(GaitPredict, TheAmfOrderingIsReproducibleToo) {
  expect_the_same_iterates_in_two_processes(" --ordering amf", "amf");
}

// The solves tell glibc's malloc to keep MUMPS's freed workspace in the heap for the next
// factorisation (src/ocp/ipopt_solver.cpp) and say so in report.json, unless the user tunes malloc
// through GLIBC_TUNABLES; then they leave it alone. (A sanitizer brings its own malloc, where
// mallopt means nothing: there only the second half is checked. The sanitizer tiers of
// scripts/test_sanitizers.sh leave GaitPredict out anyway.)
bool heap_reuse_reported(const std::string& stem) {
  const fs::path out = test::process_temp_path(stem);
  fs::remove_all(out);
  const fs::path log = test::process_temp_path(stem, ".log");
  const int rc = run("gait predict gait2024/gait1018 --mesh 4 --max-iter 3 --threads 1 --out " + out.string(), log);
  EXPECT_EQ(rc, 3) << text(log);
  const nlohmann::json r = nlohmann::json::parse(text(out / "gait2024" / "gait1018" / "report.json"));
  fs::remove_all(out);
  return r.at("heap_keeps_freed_memory").get<bool>();
}

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitizedMalloc = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
constexpr bool kSanitizedMalloc = true;
#else
constexpr bool kSanitizedMalloc = false;
#endif
#else
constexpr bool kSanitizedMalloc = false;
#endif

TEST(GaitPredict, TheHeapKeepsFreedMemoryUnlessTheUserTunesMalloc) {
  ASSERT_EQ(unsetenv("GLIBC_TUNABLES"), 0);
  const bool untuned = heap_reuse_reported("footbench_gait_predict_heap");
  if (!kSanitizedMalloc) {
    EXPECT_TRUE(untuned);
  }
  ASSERT_EQ(setenv("GLIBC_TUNABLES", "glibc.malloc.hugetlb=0", 1), 0);
  EXPECT_FALSE(heap_reuse_reported("footbench_gait_predict_heap_tuned"));
  ASSERT_EQ(unsetenv("GLIBC_TUNABLES"), 0);
}

// SIGTERM (scancel, a job's time limit) or Ctrl-C during a solve: the run stops at the next
// iteration and still writes its report and last iterate, marked as not converged, exit status 3
// (the default action would kill it with nothing written).
TEST(GaitPredict, ASignalStopsTheSolveAndTheLastIterateIsWritten) {
  const fs::path out = test::process_temp_path("footbench_gait_predict_signal");
  fs::remove_all(out);
  const fs::path log = test::process_temp_path("footbench_gait_predict_signal", ".log");
  const std::string cmd = std::string("exec ") + FOOTBENCH_CLI +
                          " gait predict gait2024/gait1018 --mesh 10 --max-iter 100000 --threads 1 --out " +
                          out.string() + " > " + log.string() + " 2>&1";
  const char* argv[] = {"/bin/sh", "-c", cmd.c_str(), nullptr};
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char* const*>(argv), environ), 0);
  bool started = false;  // iteration 5 printed
  for (int i = 0; i < 1200 && !started; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    started = text(log).find("\n   5  ") != std::string::npos;
  }
  ASSERT_TRUE(started) << text(log);
  ASSERT_EQ(kill(pid, SIGTERM), 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "ended by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0) << "\n"
                                 << text(log);
  EXPECT_EQ(WEXITSTATUS(status), 3) << text(log);
  const fs::path dir = out / "gait2024" / "gait1018";
  const nlohmann::json r = nlohmann::json::parse(text(dir / "report.json"));
  EXPECT_FALSE(r["converged"].get<bool>());
  EXPECT_EQ(r["ipopt_status"].get<std::string>(), "Stopped by the user.");
  EXPECT_TRUE(r["stopped"].get<bool>());  // resumable, not an IPOPT failure
  EXPECT_GE(r["iterations"].get<int>(), 5);
  EXPECT_TRUE(fs::exists(dir / "solution.iterate"));
  EXPECT_NE(text(dir / "report.md").find("NOT converged"), std::string::npos);
  fs::remove_all(out);
}

// A solve stopped near its end (gait1018 at 4 intervals: 190 iterations in one go, stopped at 170)
// and resumed from its .last_iterate, which holds IPOPT's multipliers, mu and scaling, continues
// to the optimum of the uninterrupted solve (objective to 1e-6 relative; measured 4e-9) in about
// the iterations that solve had left (20; measured 22; at most twice that is accepted, for the
// L-BFGS memory the resume starts without). From the same x alone, IPOPT's default start moves
// it: 104 iterations to a neighbouring point (objective 3131.430 against 3131.089). The iterates
// are reproducible (the tests above), so these counts are too.
nlohmann::json predict_report(const std::string& stem, const std::string& options) {
  const fs::path out = test::process_temp_path(stem);
  fs::remove_all(out);
  const fs::path log = test::process_temp_path(stem, ".log");
  const int rc = run("gait predict gait2024/gait1018 --mesh 4 --threads 1 " + options + " --out " + out.string(), log);
  EXPECT_TRUE(rc == 0 || rc == 3) << text(log);
  nlohmann::json r = nlohmann::json::parse(text(out / "gait2024" / "gait1018" / "report.json"));
  r["log"] = text(log);
  return r;
}

TEST(GaitPredict, AStoppedSolveResumesFromItsLastIterate) {
  const nlohmann::json full = predict_report("footbench_gait_resume_full", "");
  ASSERT_TRUE(full["converged"].get<bool>()) << full["log"];
  const int stop_at = 170;
  ASSERT_GT(full["iterations"].get<int>(), stop_at + 10);

  const fs::path stopped_out = test::process_temp_path("footbench_gait_resume_stopped");
  fs::remove_all(stopped_out);
  const fs::path log = test::process_temp_path("footbench_gait_resume_stopped", ".log");
  EXPECT_EQ(run("gait predict gait2024/gait1018 --mesh 4 --threads 1 --max-iter " + std::to_string(stop_at) +
                    " --out " + stopped_out.string(),
                log),
            3)
      << text(log);
  const fs::path state = test::process_temp_path("footbench_gait_resume", ".last_iterate");
  const fs::path x_only = test::process_temp_path("footbench_gait_resume_x", ".last_iterate");
  fs::copy_file(stopped_out / "gait2024" / "gait1018.last_iterate", state, fs::copy_options::overwrite_existing);
  fs::remove_all(stopped_out);
  {
    std::ifstream in(state);
    std::ofstream out(x_only);
    std::string line;
    bool has_state = false;
    while (std::getline(in, line) && !(has_state = line.rfind("mu = ", 0) == 0)) out << line << '\n';
    ASSERT_TRUE(has_state) << "the last iterate has no solver state";
  }

  const nlohmann::json resumed = predict_report("footbench_gait_resume_state", "--guess " + state.string());
  ASSERT_TRUE(resumed["converged"].get<bool>()) << resumed["log"];
  EXPECT_NE(resumed["guess"].get<std::string>().find("resumed from a stopped solve's state"), std::string::npos)
      << resumed["guess"];
  const double optimum = full["objective"].get<double>();
  EXPECT_NEAR(resumed["objective"].get<double>(), optimum, 1e-6 * optimum);
  const int left = full["iterations"].get<int>() - stop_at;
  EXPECT_LE(resumed["iterations"].get<int>(), 2 * left);

  const nlohmann::json restarted = predict_report("footbench_gait_resume_x", "--guess " + x_only.string());
  ASSERT_TRUE(restarted["converged"].get<bool>()) << restarted["log"];
  EXPECT_EQ(restarted["guess"].get<std::string>().find("resumed"), std::string::npos) << restarted["guess"];
  EXPECT_GT(restarted["iterations"].get<int>(), resumed["iterations"].get<int>());

  // --warm-start: from x alone with IPOPT's options for a start near an optimum, reported as such;
  // refused for a state, which resumes.
  const nlohmann::json warm = predict_report("footbench_gait_resume_warm", "--guess " + x_only.string() + " --warm-start");
  ASSERT_TRUE(warm["converged"].get<bool>()) << warm["log"];
  EXPECT_NE(warm["guess"].get<std::string>().find("; IPOPT started near it (warm-start options)"), std::string::npos)
      << warm["guess"];
  EXPECT_EQ(warm["ipopt_options"]["bound_push"].get<double>(), 1e-8) << warm["ipopt_options"];
  EXPECT_EQ(warm["ipopt_options"]["mu_init"].get<double>(), 1e-4) << warm["ipopt_options"];
  EXPECT_EQ(restarted["ipopt_options"].find("bound_push"), restarted["ipopt_options"].end());
  EXPECT_EQ(run("gait predict gait2024/gait1018 --mesh 4 --threads 1 --guess " + state.string() + " --warm-start --out " +
                    test::process_temp_path("footbench_gait_resume_warm_state").string(),
                log),
            2);
  EXPECT_NE(text(log).find("command line: --warm-start = " + state.string() + ": is a stopped solve's state"),
            std::string::npos)
      << text(log);
  std::cout << "gait1018 at 4 intervals, from x alone with --warm-start: " << warm["iterations"] << " iterations (objective "
            << warm["objective"] << ")\n";
  std::cout << "gait1018 at 4 intervals: " << full["iterations"] << " iterations in one go; stopped at " << stop_at
            << ", resumed with the state in " << resumed["iterations"] << " (objective " << resumed["objective"]
            << " against " << full["objective"] << "), from x alone in " << restarted["iterations"] << " (objective "
            << restarted["objective"] << ")\n";
  fs::remove(state);
  fs::remove(x_only);
  for (const char* stem : {"footbench_gait_resume_full", "footbench_gait_resume_state", "footbench_gait_resume_x",
                           "footbench_gait_resume_warm", "footbench_gait_resume_warm_state"})
    fs::remove_all(test::process_temp_path(stem));
}

// A converged solve writes IPOPT's state at its last iteration into solution.iterate (the
// multipliers, mu and scaling, after x). --warm-start-multipliers from that folder restarts the
// same problem with them: the optimum again in fewer iterations than --warm-start, which starts
// from x alone with multipliers from mu (at 4 intervals: 3 against 151; at 20 intervals, tolerance
// 1e-3: 5 against 21). The restart's three L-BFGS steps move the objective within IPOPT's
// tolerance 1e-4 (measured 1.2e-6 relative; checked to 1e-5). A solution without the state, and
// one of another mesh, are refused by name (exit 2).
TEST(GaitPredict, ASolutionWithItsMultipliersRestartsTheSameProblemSooner) {
  const nlohmann::json full = predict_report("footbench_gait_multipliers_full", "");
  ASSERT_TRUE(full["converged"].get<bool>()) << full["log"];
  const fs::path solution = test::process_temp_path("footbench_gait_multipliers_full") / "gait2024" / "gait1018";
  const std::string iterate = text(solution / "solution.iterate");
  const int n = full["variables"].get<int>();
  for (const std::string& key : {std::string("mu = "), "z_lower = " + std::to_string(n), "z_upper = " + std::to_string(n),
                                 "lambda = " + std::to_string(full["constraints"].get<int>()), std::string("objective_scaling = ")})
    EXPECT_NE(iterate.find("\n" + key), std::string::npos) << key;

  const nlohmann::json with = predict_report("footbench_gait_multipliers_with",
                                             "--guess " + solution.string() + " --warm-start-multipliers");
  ASSERT_TRUE(with["converged"].get<bool>()) << with["log"];
  EXPECT_NE(with["guess"].get<std::string>().find("with its multipliers and IPOPT's scaling"), std::string::npos)
      << with["guess"];
  const nlohmann::json without = predict_report("footbench_gait_multipliers_x", "--guess " + solution.string() + " --warm-start");
  ASSERT_TRUE(without["converged"].get<bool>()) << without["log"];
  EXPECT_EQ(without["guess"].get<std::string>().find("with its multipliers"), std::string::npos) << without["guess"];
  const double optimum = full["objective"].get<double>();
  EXPECT_NEAR(with["objective"].get<double>(), optimum, 1e-5 * optimum);
  EXPECT_LT(with["iterations"].get<int>(), without["iterations"].get<int>());
  std::cout << "gait1018 at 4 intervals, the same problem from its solution: " << with["iterations"]
            << " iterations with the multipliers, " << without["iterations"] << " from x alone (--warm-start)\n";

  const fs::path x_only = test::process_temp_path("footbench_gait_multipliers_xonly");
  fs::remove_all(x_only);
  fs::create_directories(x_only);
  {
    std::ofstream out(x_only / "solution.iterate");
    out << iterate.substr(0, iterate.find("\nmu = ") + 1);
  }
  const fs::path log = test::process_temp_path("footbench_gait_multipliers", ".log");
  EXPECT_EQ(run("gait predict gait2024/gait1018 --mesh 4 --threads 1 --guess " + x_only.string() +
                    " --warm-start-multipliers --out " + test::process_temp_path("footbench_gait_multipliers_refused").string(),
                log),
            2);
  EXPECT_NE(text(log).find("command line: --warm-start-multipliers = " + (x_only / "solution.iterate").string() +
                           ": holds x alone"),
            std::string::npos)
      << text(log);
  EXPECT_EQ(run("gait predict gait2024/gait1018 --mesh 5 --threads 1 --guess " + solution.string() +
                    " --warm-start-multipliers --out " + test::process_temp_path("footbench_gait_multipliers_refused").string(),
                log),
            2);
  EXPECT_NE(text(log).find("its multipliers do not carry over"), std::string::npos) << text(log);
  for (const char* stem : {"footbench_gait_multipliers_full", "footbench_gait_multipliers_with", "footbench_gait_multipliers_x",
                           "footbench_gait_multipliers_xonly", "footbench_gait_multipliers_refused"})
    fs::remove_all(test::process_temp_path(stem));
}

TEST(GaitPredict, BadCommandLinesGetNamedErrors) {
  const fs::path log = test::process_temp_path("footbench_gait_predict_bad", ".log");
  EXPECT_EQ(run("gait predict gait2024/nope", log), 2);
  EXPECT_NE(text(log).find("unknown case"), std::string::npos) << text(log);
  EXPECT_EQ(run("gait predict gait2024/gait1018 --mesh 1", log), 2);
  EXPECT_NE(text(log).find("--mesh"), std::string::npos) << text(log);
  EXPECT_EQ(run("gait predict gait2024/gait1018 --tol -1", log), 2);
  EXPECT_EQ(run("gait predict gait2024/gait1018 --threads 0", log), 2);
  EXPECT_EQ(run("gait predict gait2024/gait1018 --guess nothing.txt", log), 2);
  EXPECT_NE(text(log).find("--guess"), std::string::npos) << text(log);
  EXPECT_EQ(run("gait predict gait2024/gait1018 --law plantar_fascia=PlantarFasciaGefen2002", log), 2);
  EXPECT_NE(text(log).find("plantar_fascia"), std::string::npos) << text(log);
  EXPECT_EQ(run("gait predict gait2024/gait1018 --ordering nested", log), 2);
  EXPECT_NE(text(log).find("--ordering"), std::string::npos) << text(log);
  EXPECT_EQ(run("gait predict gait2024/gait1018 --ipopt no_such_option=3", log), 2);
  EXPECT_NE(text(log).find("--ipopt = no_such_option=3: IPOPT does not take it"), std::string::npos) << text(log);
  EXPECT_EQ(run("gait predict gait2024/gait1018 --ipopt limited_memory_max_history=many", log), 2);
  EXPECT_NE(text(log).find("limited_memory_max_history=\"many\""), std::string::npos) << text(log);
  EXPECT_EQ(run("gait predict gait2024/gait1018 --ipopt tol=1e-2", log), 2);
  EXPECT_NE(text(log).find("is set by footbench's own options"), std::string::npos) << text(log);
  EXPECT_EQ(run("gait predict gait2024/gait1018 --ipopt tol", log), 2);
  EXPECT_NE(text(log).find("must be NAME=VALUE"), std::string::npos) << text(log);
  EXPECT_EQ(run("gait predict gait2024/gait1018 --mesh 4 --warm-start", log), 2);
  EXPECT_NE(text(log).find("command line: --warm-start = \"quasi_random\": starts IPOPT near its guess"),
            std::string::npos)
      << text(log);
  // A .mot with --warm-start is refused before it is read: a file that does not exist gets the
  // --warm-start error, not the reader's.
  EXPECT_EQ(run("gait predict gait2024/gait1018 --mesh 4 --warm-start --guess /nonexistent/guess.mot", log), 2);
  EXPECT_NE(text(log).find("command line: --warm-start = /nonexistent/guess.mot: starts IPOPT near its guess"),
            std::string::npos)
      << text(log);
  EXPECT_EQ(run("gait predict gait2024/gait1018 --coarse-mesh 1", log), 2);
  EXPECT_NE(text(log).find("--coarse-mesh = 1: must be from 2 to 1000"), std::string::npos) << text(log);
  // An iterate whose size is that of no mesh of the case (3 values).
  const fs::path odd = test::process_temp_path("footbench_gait_predict_bad", ".iterate");
  {
    std::ofstream f(odd);
    f << "# footbench NLP iterate\nn = 3\n1\n2\n3\n";
  }
  EXPECT_EQ(run("gait predict gait2024/gait1018 --guess " + odd.string(), log), 2);
  EXPECT_NE(text(log).find(odd.string() + ": n = 3: is the size of no mesh of this problem"), std::string::npos)
      << text(log);
  fs::remove(odd);
}

}  // namespace
}  // namespace footbench
