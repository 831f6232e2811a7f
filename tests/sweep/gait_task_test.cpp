// The gait_predict task kind of a sweep (sweep/task_kinds.hpp): a study over a gait case plans
// into tasks whose command lines are `footbench gait predict STUDY/CASE` with the task's model
// edits, mesh, tolerance and threads, the plan keeps them (task.json read back), bad gait tasks
// get named errors at plan time, and the key results are read from gait predict's report.json
// (a solve that did not converge makes the task incomplete).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "../fit/fit_test_util.hpp"
#include "io/input_error.hpp"
#include "sweep/plan.hpp"
#include "sweep/study.hpp"
#include "sweep/task_kinds.hpp"

namespace footbench::sweep {
namespace {

namespace fs = std::filesystem;
using fit::test::TempDir;
using ::testing::HasSubstr;

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

const char* kGaitStudy = R"(format = "footbench-study-1"
name = "g"
[task]
command = "gait_predict"
case = "gait2024/gait1018"
mesh = 20
tolerance = 1e-3
threads = 2
[sampling]
method = "list"
[[parameters]]
name = "heel_stiffness"
unit = "N_per_m2"
set = ["contact_spheres[heel_r].parameters.stiffness", "contact_spheres[heel_l].parameters.stiffness"]
values = [1e6, 3e6]
)";

TEST(SweepGaitTask, PlansGaitPredictCommandLines) {
  TempDir tmp("sweep_gait");
  write(tmp.path() / "study.toml", kGaitStudy);
  const Study study = load_study(tmp.path() / "study.toml");
  const Plan plan = make_plan(study);
  ASSERT_EQ(plan.tasks.size(), 2u);
  const fs::path dir = tmp.path() / "sweep";
  write_plan(plan, study.text, dir, false);
  const TaskManifest m = read_task_manifest(dir, 1);
  EXPECT_EQ(m.spec.gait_case, "gait2024/gait1018");
  EXPECT_EQ(m.spec.mesh, 20);
  EXPECT_DOUBLE_EQ(m.spec.tolerance, 1e-3);
  const TaskKind* kind = find_task_kind("gait_predict");
  ASSERT_NE(kind, nullptr);
  const std::vector<std::string> args = kind->arguments(m.spec, m.edits, m.spec.threads, "OUT");
  EXPECT_THAT(args, ::testing::ElementsAre(
                        "gait", "predict", "gait2024/gait1018", "--out=OUT", "--threads=2",
                        "--set=contact_spheres[heel_r].parameters.stiffness=3e+06",
                        "--set=contact_spheres[heel_l].parameters.stiffness=3e+06", "--mesh=20",
                        "--tol=0.001"));
}

TEST(SweepGaitTask, BadGaitTasksGetNamedErrors) {
  TempDir tmp("sweep_gait_bad");
  const auto error = [&](const std::string& text) {
    write(tmp.path() / "study.toml", text);
    try {
      make_plan(load_study(tmp.path() / "study.toml"));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  std::string s = kGaitStudy;
  EXPECT_THAT(error(std::string(s).replace(s.find("gait1018\""), 9, "nope\"")), HasSubstr("unknown case"));
  EXPECT_THAT(error(std::string(s).replace(s.find("mesh = 20"), 9, "mesh = 1")), HasSubstr("task.mesh"));
  EXPECT_THAT(error(std::string(s).replace(s.find("heel_r]"), 7, "hell_r]")), HasSubstr("hell_r"));
}

TEST(SweepGaitTask, KeyResultsComeFromTheReport) {
  TempDir tmp("sweep_gait_results");
  write(tmp.path() / "gait2024" / "gait1018" / "report.json",
        R"({"converged": true, "ipopt_status": "Optimal Solution Found.", "objective": 2013.2,
            "iterations": 206, "stride_time_s": 0.98, "stride_length_m": 1.23,
            "speed_m_per_s": 1.25, "stance_percent_r": 52.5, "cost_of_transport_J_per_kg_m": 3.47,
            "peak_mtp_extension_deg": null})");
  const KeyResults r = gait_predict_results(tmp.path());
  EXPECT_TRUE(r.problems.empty());
  const auto value = [&](const std::string& k) {
    for (const auto& [name, v] : r.values)
      if (name == k) return v;
    return -1.0;
  };
  EXPECT_EQ(value("converged_1"), 1.0);
  EXPECT_EQ(value("objective"), 2013.2);
  EXPECT_EQ(value("cost_of_transport_J_per_kg_m"), 3.47);
  EXPECT_TRUE(std::isnan(value("peak_mtp_extension_deg")));  // not in the planar model
  write(tmp.path() / "gait2024" / "gait1018" / "report.json",
        R"({"converged": false, "ipopt_status": "Maximum Number of Iterations Exceeded."})");
  const KeyResults f = gait_predict_results(tmp.path());
  ASSERT_EQ(f.problems.size(), 1u);
  EXPECT_THAT(f.problems[0], HasSubstr("Maximum Number of Iterations"));
}

}  // namespace
}  // namespace footbench::sweep
