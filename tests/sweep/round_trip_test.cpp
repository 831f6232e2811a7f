// A sweep end to end, with the real footbench executable as the tasks' command (FOOTBENCH_CLI):
// plan -> run -> collect gives exactly what `footbench run` gives for each task's settings; a
// task run again is skipped; a killed task (no result.json, a stale temporary folder) is reported
// missing and rerun alone; a failing task is reported with its reason; law parameters reach only
// the cases they concern; the Sobol indices of collect are those of the values in sweep.csv.
// The experiment is Ker's intact foot at 7 loads (the tasks take ~0.1 s each).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "../fit/fit_test_util.hpp"
#include "io/toml_reader.hpp"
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

const char* kKerSmall = R"toml(format = "footbench-experiment-1"
name = "ker1987"
title = "Ker 1987, two cases at 7 loads (sweep tests)"
source = "Ker RF et al. (1987) Nature 325:147-149"
figure_panel = "A"
measure = "elongation"
[defaults]
toe_angle_deg = 0.0
activation = 0.0
plantar_fascia_law = "PlantarFasciaNatali2010"
removed_muscles = []
removed_ligament_groups = []
loads_N = [0, 500, 1000, 1500, 2000, 2500, 3000]
[[cases]]
name = "1_intact_natali"
label = "all tissues, PF Natali"
reference = "ker1987_a_intact"
[[cases]]
name = "2_intact_gefen"
label = "all tissues, PF Gefen"
reference = "ker1987_a_intact"
plantar_fascia_law = "PlantarFasciaGefen2002"
)toml";

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

int run_cli(const std::string& args, const fs::path& log) {
  const std::string cmd = std::string(FOOTBENCH_CLI) + " " + args + " > " + log.string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// A study over the small experiment in `dir`, with the given sampling and parameters tables.
Study small_study(const fs::path& dir, const std::string& body) {
  write(dir / "ker_small.toml", kKerSmall);
  const std::string text = "format = \"footbench-study-1\"\nname = \"rt\"\n[task]\ncommand = \"run\"\n"
                           "experiment = \"ker_small.toml\"\n" + body;
  write(dir / "study.toml", text);
  return load_study(dir / "study.toml");
}

const char* kAreaGrid = R"([sampling]
method = "grid"
[[parameters]]
name = "fascia_area"
unit = "m2"
set = "plantar_fascia.area"
values = [5e-5, 7e-5, 1e-4]
)";

std::vector<std::size_t> unfinished(const fs::path& dir) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < read_plan(dir).tasks.size(); ++i)
    if (!read_task_status(dir, i).complete()) out.push_back(i);
  return out;
}

TEST(SweepRoundTrip, PlanRunCollectGivesTheResultsOfFootbenchRun) {
  TempDir tmp("sweep_rt");
  const Study study = small_study(tmp.path(), kAreaGrid);
  const fs::path dir = tmp.path() / "sweep";
  write_plan(make_plan(study), study.text, dir, false);
  EXPECT_EQ(slurp(dir / "plan.csv"), "task_id,fascia_area_m2\n0,5e-05\n1,7e-05\n2,0.0001\n");
  EXPECT_EQ(slurp(dir / "study.toml"), study.text);

  std::ostringstream progress;
  const LocalRunSummary s = run_tasks(dir, {}, FOOTBENCH_CLI, 2, 0, progress);
  ASSERT_EQ(s.finished.size(), 3u) << progress.str();
  for (const auto& [i, st] : s.finished) EXPECT_EQ(st.state, TaskState::kDone) << i << ": " << st.reason;
  const Collected c = collect(dir, false);
  EXPECT_TRUE(c.all_done());
  const std::string csv = slurp(dir / "sweep.csv");

  // The same settings through `footbench run` by hand.
  const fs::path direct = tmp.path() / "direct";
  ASSERT_EQ(run_cli("run " + (tmp.path() / "ker_small.toml").string() + " --set plantar_fascia.area=1e-4 --threads 1 --out " +
                        direct.string(),
                    tmp.path() / "direct.log"),
            0);
  const KeyResults want = run_results(direct);
  ASSERT_EQ(want.values.size(), 4u);  // per case: rms_mm, elongation_at_max_load_mm
  EXPECT_EQ(want.values[0].first, "ker1987/1_intact_natali/rms_mm");
  for (const auto& [name, v] : want.values) EXPECT_EQ(c.value(2, name), v) << name;
  EXPECT_THAT(csv, HasSubstr("\n2,0.0001,done," + number_text(want.values[0].second) + ","));
  // A thicker fascia stretches less: the elongation at 3 kN falls with the area.
  const std::string e = "ker1987/1_intact_natali/elongation_at_max_load_mm";
  EXPECT_GT(c.value(0, e), c.value(1, e));
  EXPECT_GT(c.value(1, e), c.value(2, e));

  // Run again: every task is complete and skipped.
  const LocalRunSummary again = run_tasks(dir, {}, FOOTBENCH_CLI, 2, 0, progress);
  EXPECT_EQ(again.skipped, 3u);
  EXPECT_TRUE(again.finished.empty());

  // A task killed mid-run: its temporary output exists, result.json does not.
  fs::remove(task_dir(dir, 1) / "result.json");
  fs::create_directories(task_dir(dir, 1) / "out.tmp-elsewhere-4242");
  write(task_dir(dir, 1) / "out.tmp-elsewhere-4242" / "report.json", "{");
  const Collected partial = gather(dir);
  EXPECT_EQ(partial.missing, 1u);
  const Shortfalls problems = task_problems(partial);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].item, "task 00001");
  EXPECT_THAT(problems[0].reason, HasSubstr("missing (fascia_area_m2 = 7e-05)"));
  ASSERT_EQ(unfinished(dir), (std::vector<std::size_t>{1}));
  const LocalRunSummary resumed = run_tasks(dir, unfinished(dir), FOOTBENCH_CLI, 2, 0, progress);
  ASSERT_EQ(resumed.finished.size(), 1u);
  EXPECT_EQ(resumed.finished[0].first, 1u);
  EXPECT_FALSE(fs::exists(task_dir(dir, 1) / "out.tmp-elsewhere-4242"));
  collect(dir, false);
  EXPECT_EQ(slurp(dir / "sweep.csv"), csv);  // the same table, byte for byte
}

TEST(SweepRoundTrip, AFailingTaskIsReportedWithItsReasonAndTheExitStatusIs3) {
  TempDir tmp("sweep_fail");
  const Study study = small_study(tmp.path(), kAreaGrid);
  const fs::path dir = tmp.path() / "sweep";
  write_plan(make_plan(study), study.text, dir, false);
  EXPECT_EQ(run_cli("sweep collect " + dir.string() + " --no-figure", tmp.path() / "c0.log"), 3);
  EXPECT_THAT(slurp(tmp.path() / "c0.log"), HasSubstr("\n  - task 00000: missing (fascia_area_m2 = 5e-05): not run"));
  fs::remove(tmp.path() / "ker_small.toml");  // every task's command now fails on its input
  EXPECT_EQ(run_cli("sweep task " + dir.string() + " --index 1", tmp.path() / "t.log"), 3);
  const TaskStatus s = read_task_status(dir, 1);
  EXPECT_EQ(s.state, TaskState::kFailed);
  EXPECT_THAT(s.reason, HasSubstr("exit status 2: footbench: error: "));
  EXPECT_THAT(s.reason, HasSubstr("ker_small.toml"));
  EXPECT_FALSE(fs::exists(task_dir(dir, 1) / "out"));
  EXPECT_EQ(run_cli("sweep collect " + dir.string() + " --no-figure", tmp.path() / "c1.log"), 3);
  EXPECT_THAT(slurp(tmp.path() / "c1.log"), HasSubstr("  - task 00001: failed (fascia_area_m2 = 7e-05): exit status 2"));
  EXPECT_THAT(slurp(dir / "sweep.md"), HasSubstr("- task 00001: failed"));
  EXPECT_EQ(run_cli("sweep task " + dir.string() + " --index 3", tmp.path() / "t3.log"), 2);
  EXPECT_THAT(slurp(tmp.path() / "t3.log"), HasSubstr("--index = 3: must be a task index from 0 to 2"));
  // Put the input back: resume reruns the failed and the missing tasks, and collect is clean.
  write(tmp.path() / "ker_small.toml", kKerSmall);
  EXPECT_EQ(run_cli("sweep resume " + dir.string() + " --local --workers 2", tmp.path() / "r.log"), 0);
  EXPECT_THAT(slurp(tmp.path() / "r.log"), HasSubstr("resuming 3 tasks: 0-2"));
  EXPECT_EQ(run_cli("sweep collect " + dir.string() + " --no-figure", tmp.path() / "c2.log"), 0);
}

TEST(SweepRoundTrip, AFasciaLawParameterReachesOnlyTheCasesWithTheNominalFasciaLaw) {
  TempDir tmp("sweep_law");
  const Study study = small_study(tmp.path(), R"([sampling]
method = "list"
[[parameters]]
name = "fascia_k"
unit = "Pa"
law = "plantar_fascia.k"
values = [254.02e6, 600e6]
[[parameters]]
name = "spring_c1"
unit = "Pa"
law = "spring.c1"
values = [7.9884e6, 7.9884e6]
)");
  const fs::path dir = tmp.path() / "sweep";
  const Plan plan = make_plan(study);
  EXPECT_EQ(plan.tasks[1].edits.laws,
            (std::vector<std::string>{"plantar_fascia=PlantarFasciaNatali2010:k=6e+08",
                                      "spring=LigamentGefen2002ExponentialLinear:c1=7988400"}));
  write_plan(plan, study.text, dir, false);
  std::ostringstream progress;
  run_tasks(dir, {}, FOOTBENCH_CLI, 2, 0, progress);
  const Collected c = collect(dir, false);
  ASSERT_TRUE(c.all_done()) << progress.str();
  const std::string natali = "ker1987/1_intact_natali/elongation_at_max_load_mm";
  const std::string gefen = "ker1987/2_intact_gefen/elongation_at_max_load_mm";
  EXPECT_LT(c.value(1, natali), c.value(0, natali) - 0.1);  // stiffer fascia: less elongation
  EXPECT_EQ(c.value(1, gefen), c.value(0, gefen));          // the Gefen case is not touched
  // Task 0 holds the defaults of both laws: exactly the nominal run.
  ASSERT_EQ(run_cli("run " + (tmp.path() / "ker_small.toml").string() + " --threads 1 --out " +
                        (tmp.path() / "nominal").string(),
                    tmp.path() / "nominal.log"),
            0);
  for (const auto& [name, v] : run_results(tmp.path() / "nominal").values) EXPECT_EQ(c.value(0, name), v) << name;
}

TEST(SweepRoundTrip, AValidateTaskGivesTheCandidatesResults) {
  TempDir tmp("sweep_validate");
  write(tmp.path() / "ker_small.toml", kKerSmall);
  write(tmp.path() / "study.toml", R"(format = "footbench-study-1"
name = "v"
[task]
command = "validate"
experiments = ["ker_small.toml"]
[sampling]
method = "list"
[[parameters]]
name = "fascia_k"
unit = "Pa"
law = "plantar_fascia.k"
values = [6e8]
)");
  const Study study = load_study(tmp.path() / "study.toml");
  const fs::path dir = tmp.path() / "sweep";
  write_plan(make_plan(study), study.text, dir, false);
  EXPECT_EQ(run_cli("sweep run " + dir.string(), tmp.path() / "run.log"), 0) << slurp(tmp.path() / "run.log");
  const Collected c = gather(dir);
  ASSERT_TRUE(c.all_done());
  const fs::path direct = tmp.path() / "direct";
  ASSERT_EQ(run_cli("validate --law plantar_fascia=PlantarFasciaNatali2010:k=6e+08 --no-figure --threads 1 --experiments " +
                        (tmp.path() / "ker_small.toml").string() + " --out " + direct.string(),
                    tmp.path() / "direct.log"),
            0);
  const KeyResults want = run_results(direct / "candidate");
  ASSERT_EQ(want.values.size(), 4u);
  for (const auto& [name, v] : want.values) EXPECT_EQ(c.value(0, name), v) << name;
}

// CSV rows of a file as maps column -> cell.
std::vector<std::map<std::string, std::string>> read_csv(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream h(line);
  for (std::string cell; std::getline(h, cell, ',');) header.push_back(cell);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::map<std::string, std::string> row;
    std::stringstream r(line);
    std::size_t i = 0;
    for (std::string cell; std::getline(r, cell, ',') && i < header.size(); ++i) row[header[i]] = cell;
    rows.push_back(row);
  }
  return rows;
}

TEST(SweepRoundTrip, SobolIndicesOfCollectAreThoseOfTheValuesInSweepCsv) {
  TempDir tmp("sweep_sobol");
  const Study study = small_study(tmp.path(), R"([sampling]
method = "saltelli"
samples = 4
seed = 5
[[parameters]]
name = "fascia_area"
unit = "m2"
set = "plantar_fascia.area"
range = [3.5e-5, 1.4e-4]
distribution = "log_uniform"
[[parameters]]
name = "heel_stiffness"
unit = "N_per_m2"
set = ["contact_spheres[heel_r].parameters.stiffness", "contact_spheres[hindfoot_lat_r].parameters.stiffness"]
range = [5e6, 2e7]
[collect]
results = ["*/1_intact_natali/*"]
bootstrap = 200
)");
  const fs::path dir = tmp.path() / "sweep";
  write_plan(make_plan(study), study.text, dir, false);
  std::ostringstream progress;
  run_tasks(dir, {}, FOOTBENCH_CLI, 2, 0, progress);
  const Collected c = collect(dir, true);
  ASSERT_TRUE(c.all_done()) << progress.str();
  ASSERT_EQ(c.shown.size(), 2u);
  ASSERT_EQ(c.sobol.size(), 2u);
  EXPECT_TRUE(fs::exists(dir / "sweep.png"));
  EXPECT_THAT(slurp(dir / "sweep.md"), HasSubstr("## Sobol indices"));

  // Rebuild A, B and AB_i from the files a user sees: plan.csv and sweep.csv.
  const auto plan_rows = read_csv(dir / "plan.csv");
  const auto sweep_rows = read_csv(dir / "sweep.csv");
  ASSERT_EQ(plan_rows.size(), 16u);
  for (const ResultIndices& r : c.sobol) {
    SaltelliValues v;
    v.a.assign(4, 0);
    v.b.assign(4, 0);
    v.ab.assign(2, std::vector<double>(4, 0));
    for (std::size_t t = 0; t < 16; ++t) {
      const std::size_t j = std::stoul(plan_rows[t].at("saltelli_row"));
      const std::string m = plan_rows[t].at("saltelli_matrix");
      const double y = std::stod(sweep_rows[t].at(r.result));
      if (m == "A") v.a[j] = y;
      else if (m == "B") v.b[j] = y;
      else if (m == "AB_fascia_area") v.ab[0][j] = y;
      else if (m == "AB_heel_stiffness") v.ab[1][j] = y;
      else ADD_FAILURE() << m;
    }
    BootstrapOptions o;
    o.resamples = 200;
    o.seed = 5;
    const SobolIndices want = sobol_indices(v, o);
    ASSERT_TRUE(r.computed) << r.why_not;
    EXPECT_EQ(r.rows_used, 4u);
    for (int i = 0; i < 2; ++i) {
      EXPECT_EQ(r.indices.first[i].value, want.first[i].value);
      EXPECT_EQ(r.indices.total[i].lo, want.total[i].lo);
      EXPECT_EQ(r.indices.total[i].hi, want.total[i].hi);
    }
  }
  // (With 4 base rows the indices themselves are far too uncertain to say more: the worked
  // example, docs/sweep-example.md, uses 128.)
}

TEST(SweepCli, PlanAndDryRunSlurm) {
  TempDir tmp("sweep_cli");
  small_study(tmp.path(), kAreaGrid);
  const fs::path dir = tmp.path() / "sweep";
  write(tmp.path() / "bad.toml", "format = \"footbench-study-1\"\nname = \"b\"\n[task]\ncommand = \"run\"\n");
  EXPECT_EQ(run_cli("sweep plan " + (tmp.path() / "bad.toml").string() + " --out " + dir.string(), tmp.path() / "b.log"), 2);
  EXPECT_THAT(slurp(tmp.path() / "b.log"), HasSubstr("bad.toml: task.experiment: missing key"));
  EXPECT_FALSE(fs::exists(dir));
  ASSERT_EQ(run_cli("sweep plan " + (tmp.path() / "study.toml").string() + " --out " + dir.string(), tmp.path() / "p.log"), 0);
  EXPECT_THAT(slurp(tmp.path() / "p.log"), HasSubstr("planned 3 tasks (grid, 1 parameter, task: run)"));
  EXPECT_EQ(run_cli("sweep plan " + (tmp.path() / "study.toml").string() + " --out " + dir.string(), tmp.path() / "p2.log"), 2);
  EXPECT_THAT(slurp(tmp.path() / "p2.log"), HasSubstr("holds a planned sweep already (give --force"));
  EXPECT_EQ(run_cli("sweep plan " + (tmp.path() / "study.toml").string() + " --out " + dir.string() + " --force",
                    tmp.path() / "p3.log"),
            0);
  ASSERT_EQ(run_cli("sweep slurm " + dir.string() + " --dry-run --max-running 2 --time 0:10:00 --partition debug",
                    tmp.path() / "s.log"),
            0);
  const std::string script = slurp(dir / "sweep.sbatch");
  EXPECT_THAT(script, HasSubstr("#SBATCH --array=0-2%2\n"));
  EXPECT_THAT(script, HasSubstr("#SBATCH --time=0:10:00\n#SBATCH --partition=debug\n"));
  EXPECT_THAT(script, HasSubstr(" sweep task '" + fs::absolute(dir).lexically_normal().string() +
                                    "' --index \"$SLURM_ARRAY_TASK_ID\" --threads \"${SLURM_CPUS_PER_TASK:-1}\"\n"));
  EXPECT_FALSE(fs::exists(dir / "slurm.json"));  // a dry run submits nothing
  EXPECT_EQ(run_cli("sweep slurm " + dir.string() + " --dry-run --time 10min", tmp.path() / "s2.log"), 2);
  EXPECT_THAT(slurp(tmp.path() / "s2.log"), HasSubstr("--time = 10min: must be HH:MM:SS or D-HH:MM:SS"));
  EXPECT_EQ(run_cli("sweep run " + tmp.path().string(), tmp.path() / "r.log"), 2);
  EXPECT_THAT(slurp(tmp.path() / "r.log"), HasSubstr("not a sweep folder (no plan.json"));
}

}  // namespace
}  // namespace footbench::sweep
