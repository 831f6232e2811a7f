// A task is done only while its outputs are: collect and resume read every complete task's
// results again from its out/ folder (sweep/task.hpp, read_task_status). A task whose folder is
// gone, or whose case CSV was truncated, emptied, garbled, given a NaN or edited after it
// finished, is failed with the reason, collect exits 3, and resume runs exactly those tasks again.
// The tasks are Ker's intact foot at 4 loads through the real footbench executable (FOOTBENCH_CLI,
// ~0.1 s each).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "../fit/fit_test_util.hpp"
#include "io/input_error.hpp"
#include "sweep/collect.hpp"
#include "sweep/plan.hpp"
#include "sweep/study.hpp"
#include "sweep/task.hpp"
#include "sweep/task_kinds.hpp"

namespace footbench::sweep {
namespace {

namespace fs = std::filesystem;
using fit::test::TempDir;
using ::testing::HasSubstr;

const char* kKerTiny = R"toml(format = "footbench-experiment-1"
name = "ker1987"
title = "Ker 1987, one case at 4 loads (collect tests)"
source = "Ker RF et al. (1987) Nature 325:147-149"
figure_panel = "A"
measure = "elongation"
[defaults]
toe_angle_deg = 0.0
activation = 0.0
plantar_fascia_law = "PlantarFasciaNatali2010"
removed_muscles = []
removed_ligament_groups = []
loads_N = [0, 1000, 2000, 3000]
[[cases]]
name = "1_intact_natali"
label = "all tissues, PF Natali"
reference = "ker1987_a_intact"
)toml";

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::trunc) << text; }

int run_cli(const std::string& args, const fs::path& log) {
  const std::string cmd = std::string(FOOTBENCH_CLI) + " " + args + " > " + log.string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

fs::path case_csv(const fs::path& dir, std::size_t task) {
  return task_dir(dir, task) / "out" / "ker1987" / "1_intact_natali.csv";
}

// The text with its line `n` (0-based, counted from the end when negative) replaced by `f(line)`.
template <typename F>
std::string edit_line(const std::string& text, int n, F f) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  const std::size_t i = n >= 0 ? static_cast<std::size_t>(n) : lines.size() - static_cast<std::size_t>(-n);
  lines.at(i) = f(lines[i]);
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

TEST(SweepCollectVerifies, ATaskWhoseOutputsWereDamagedIsFailedWithItsReasonAndResumeRunsItAgain) {
  TempDir tmp("collect_verify");
  write(tmp.path() / "ker_tiny.toml", kKerTiny);
  write(tmp.path() / "study.toml", R"(format = "footbench-study-1"
name = "verify"
[task]
command = "run"
experiment = "ker_tiny.toml"
[sampling]
method = "grid"
[[parameters]]
name = "fascia_area"
unit = "m2"
set = "plantar_fascia.area"
values = [5e-5, 6e-5, 7e-5, 8e-5, 9e-5, 1e-4, 1.1e-4, 1.2e-4]
)");
  const Study study = load_study(tmp.path() / "study.toml");
  const fs::path dir = tmp.path() / "sweep";
  write_plan(make_plan(study), study.text, dir, false);
  ASSERT_EQ(run_cli("sweep run " + dir.string() + " --workers 2", tmp.path() / "run.log"), 0) << slurp(tmp.path() / "run.log");
  ASSERT_EQ(run_cli("sweep collect " + dir.string() + " --no-figure", tmp.path() / "c0.log"), 0);
  const std::string csv_before = slurp(dir / "sweep.csv");
  const std::string good = slurp(case_csv(dir, 1));
  ASSERT_THAT(good, HasSubstr("\n3000,1,converged,"));

  // 0: the output folder deleted.
  fs::remove_all(task_dir(dir, 0) / "out");
  // 1: truncated after a whole row (the last load point lost).
  write(case_csv(dir, 1), good.substr(0, good.rfind("\n3000,")) + "\n");
  // 2: truncated in the middle of a row.
  write(case_csv(dir, 2), good.substr(0, good.size() - 40));
  // 3: emptied.
  write(case_csv(dir, 3), "");
  // 4: garbled: a number of the last row is not one.
  write(case_csv(dir, 4), edit_line(slurp(case_csv(dir, 4)), -1, [](const std::string& l) { return l.substr(0, l.rfind(',') + 1) + "x"; }));
  // 5: a NaN in a converged row.
  write(case_csv(dir, 5), edit_line(slurp(case_csv(dir, 5)), -1, [](const std::string& l) {
    const std::size_t c = l.find(',', l.find("converged,") + 10);  // after force_kN
    return l.substr(0, c + 1) + "nan" + l.substr(l.find(',', c + 1));
  }));
  // 6: the report's case CSV replaced by another task's file (the elongation at 3 kN differs).
  write(case_csv(dir, 6), slurp(case_csv(dir, 7)));
  // 7 stays as it was.

  const Collected c = gather(dir);
  EXPECT_EQ(c.done, 1u);
  EXPECT_EQ(c.failed, 7u);
  for (std::size_t i = 0; i < 7; ++i) {
    EXPECT_EQ(c.status[i].state, TaskState::kFailed) << i;
    EXPECT_THAT(c.status[i].reason, HasSubstr("its outputs changed after it finished")) << i;
    EXPECT_TRUE(c.status[i].results.empty()) << i;  // no number of a damaged task is collected
  }
  EXPECT_THAT(c.status[0].reason, HasSubstr("00000/out is missing"));
  EXPECT_THAT(c.status[1].reason, HasSubstr("points = \"4, converged: 4, failed: 0\": disagrees with the rows (3 rows"));
  EXPECT_THAT(c.status[2].reason, HasSubstr("1_intact_natali.csv"));
  EXPECT_THAT(c.status[3].reason, HasSubstr("1_intact_natali.csv"));
  EXPECT_THAT(c.status[4].reason, HasSubstr("= \"x\": must be a number"));
  EXPECT_THAT(c.status[5].reason, HasSubstr("row 4, force_bw = nan: a converged point must be finite"));
  EXPECT_THAT(c.status[6].reason, HasSubstr("result ker1987/1_intact_natali/elongation_at_max_load_mm reads "));
  EXPECT_EQ(c.status[7].state, TaskState::kDone);

  // The CLI: collect lists them and exits 3; resume runs those seven again; collect is then clean
  // and gives the table it gave before, byte for byte.
  EXPECT_EQ(run_cli("sweep collect " + dir.string() + " --no-figure", tmp.path() / "c1.log"), 3);
  const std::string log = slurp(tmp.path() / "c1.log");
  EXPECT_THAT(log, HasSubstr("8 tasks: done 1, incomplete 0, failed 7, missing 0"));
  EXPECT_THAT(log, HasSubstr("task 00003: failed (fascia_area_m2 = 8e-05): its outputs changed after it finished"));
  EXPECT_EQ(run_cli("sweep resume " + dir.string() + " --local --workers 2", tmp.path() / "r.log"), 0) << slurp(tmp.path() / "r.log");
  EXPECT_THAT(slurp(tmp.path() / "r.log"), HasSubstr("resuming 7 tasks: 0-6"));
  EXPECT_EQ(run_cli("sweep collect " + dir.string() + " --no-figure", tmp.path() / "c2.log"), 0) << slurp(tmp.path() / "c2.log");
  EXPECT_EQ(slurp(dir / "sweep.csv"), csv_before);
}

// gait predict's report.json is checked too: present, a gait predict report, every figure a finite
// number or null.
TEST(SweepCollectVerifies, AGaitPredictReportMustHoldFiniteFiguresOrNull) {
  TempDir tmp("collect_verify_gait");
  const fs::path out = tmp.path() / "out";
  EXPECT_THROW(gait_predict_results(out), InputError);  // no folder
  fs::create_directories(out / "gait2024" / "gait1018");
  EXPECT_THROW(gait_predict_results(out), InputError);  // no report
  const fs::path report = out / "gait2024" / "gait1018" / "report.json";
  write(report, R"({"converged": true, "objective": 12.5, "peak_plantar_fascia_force_N": null, "iterations": 80})");
  const KeyResults r = gait_predict_results(out);
  ASSERT_GE(r.values.size(), 3u);
  EXPECT_EQ(r.values[0], (std::pair<std::string, double>{"converged_1", 1.0}));
  EXPECT_EQ(r.values[1], (std::pair<std::string, double>{"objective", 12.5}));
  EXPECT_TRUE(r.problems.empty());
  write(report, R"({"converged": true, "objective": "12.5"})");
  try {
    gait_predict_results(out);
    ADD_FAILURE() << "a figure that is text was taken";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("objective = \"12.5\": must be a finite number or null"));
  }
  write(report, R"({"objective": 12.5})");
  EXPECT_THROW(gait_predict_results(out), InputError);  // not a gait predict report
  write(report, R"({"converged": true, "objective": 1)");
  EXPECT_THROW(gait_predict_results(out), InputError);  // truncated
}

}  // namespace
}  // namespace footbench::sweep
