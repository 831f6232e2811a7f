// Every verb keeps the exit-status contract (cli/exit_status.hpp), run as a user runs it: 0 only
// when every point converged and every comparison was made; 3 with the shortfalls listed at the
// end of stdout and in the JSON report; 2 for bad input with nothing written.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace footbench::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A one-case Ker experiment at three loads; `reference` is its curve id, `loads` its loads (N).
std::string ker_experiment(const std::string& reference, const std::string& loads = "[0, 500, 1000]") {
  return "format = \"footbench-experiment-1\"\n"
         "name = \"ker1987\"\n"
         "title = \"Ker, one case\"\n"
         "source = \"test\"\n"
         "figure_panel = \"A\"\n"
         "measure = \"elongation\"\n"
         "[defaults]\n"
         "plantar_fascia_law = \"PlantarFasciaNatali2010\"\n"
         "[[cases]]\n"
         "name = \"1_intact_natali\"\n"
         "label = \"intact\"\n"
         "reference = \"" + reference + "\"\n"
         "loads_N = " + loads + "\n";
}

fs::path write(const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
  return file;
}

json read_json(const fs::path& file) { return json::parse(read_text_file(file)); }

TEST(VerbsExitStatus, RunCompleteIsZero) {
  CliDir d("run_complete");
  const fs::path e = write(d.path() / "ker.toml", ker_experiment("ker1987_a_intact"));
  const CliRun r = run_footbench("run " + e.string() + " --out " + d.str("out"), d.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(contains(r.out, "incomplete")) << r.out;
  const json rep = read_json(d.path() / "out" / "report.json");
  EXPECT_TRUE(rep["complete"].get<bool>());
  EXPECT_TRUE(rep["shortfalls"].empty());
}

TEST(VerbsExitStatus, RunWithAMissingReferenceCurveIsThreeAndSaysWhy) {
  CliDir d("run_noref");
  const fs::path e = write(d.path() / "ker.toml", ker_experiment("ker1987_no_such_curve"));
  const CliRun r = run_footbench("run " + e.string() + " --out " + d.str("out"), d.path());
  ASSERT_EQ(r.status, 3) << r.err;
  EXPECT_TRUE(contains(r.out, "incomplete: 1 result missing (exit status 3):\n"
                              "  - ker1987/1_intact_natali vs ker1987_no_such_curve: "))
      << r.out;
  EXPECT_TRUE(contains(r.out, "ker1987_no_such_curve")) << r.out;
  // The results are written, and the report says what is missing.
  EXPECT_TRUE(fs::exists(d.path() / "out" / "ker1987" / "1_intact_natali.csv"));
  const json rep = read_json(d.path() / "out" / "report.json");
  EXPECT_FALSE(rep["complete"].get<bool>());
  ASSERT_EQ(rep["shortfalls"].size(), 1u);
  EXPECT_EQ(rep["shortfalls"][0]["item"], "ker1987/1_intact_natali vs ker1987_no_such_curve");
  EXPECT_TRUE(contains(read_text_file(d.path() / "out" / "report.md"), "## Incomplete"));
}

TEST(VerbsExitStatus, RunWithAFailedPointIsThree) {
  CliDir d("run_failed");
  // 1 MN on the tibia: beyond the bounds of the static problem, the point cannot converge.
  const fs::path e = write(d.path() / "ker.toml", ker_experiment("ker1987_a_intact", "[0, 500, 1e6]"));
  const CliRun r = run_footbench("run " + e.string() + " --out " + d.str("out"), d.path());
  ASSERT_EQ(r.status, 3) << r.err << r.out;
  EXPECT_TRUE(contains(r.out, "  - ker1987/1_intact_natali at 1e+06 N: ")) << r.out;
  const json rep = read_json(d.path() / "out" / "report.json");
  EXPECT_EQ(rep["shortfalls"][0]["item"], "ker1987/1_intact_natali at 1e+06 N");
}

TEST(VerbsExitStatus, RunBadInputIsTwoAndWritesNothing) {
  CliDir d("run_bad");
  const fs::path e = write(d.path() / "ker.toml", ker_experiment("ker1987_a_intact"));
  CliRun r = run_footbench("run " + e.string() + " --set bodies[calcn_r].mass=-1 --out " + d.str("out"), d.path());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "footbench: error: ")) << r.err;
  EXPECT_FALSE(fs::exists(d.path() / "out"));
  for (const char* threads : {"0", "-3", "two", "1.5"}) {
    r = run_footbench("run " + e.string() + " --threads " + threads + " --out " + d.str("out"), d.path());
    EXPECT_EQ(r.status, 2) << threads;
    EXPECT_TRUE(contains(r.err, "--threads")) << r.err;
  }
  EXPECT_FALSE(fs::exists(d.path() / "out"));
  r = run_footbench("run " + e.string() + " --threads all --out " + d.str("out"), d.path());
  EXPECT_EQ(r.status, 0) << r.err;
}

TEST(VerbsExitStatus, UnknownVerbIsNamed) {
  CliDir d("verb");
  CliRun r = run_footbench("rnu all", d.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, "verb = \"footbench rnu\": unknown verb (verbs of footbench: summary, "
                              "import-osim, run, plot, validate, fit"))
      << r.err;
  r = run_footbench("plot fig3", d.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, "unknown verb (verbs of footbench plot: fig2, ker1987")) << r.err;
}

TEST(VerbsExitStatus, ValidateWithAMissingReferenceCurveIsThree) {
  CliDir d("validate_noref");
  const fs::path e = write(d.path() / "ker.toml", ker_experiment("ker1987_no_such_curve"));
  const CliRun r = run_footbench("validate --law plantar_fascia=PlantarFasciaGefen2002 --experiments " +
                                     e.string() + " --no-figure --out " + d.str("out"),
                                 d.path());
  ASSERT_EQ(r.status, 3) << r.err;
  EXPECT_TRUE(contains(r.out, "  - nominal ker1987/1_intact_natali vs ker1987_no_such_curve: ")) << r.out;
  EXPECT_TRUE(contains(r.out, "  - candidate ker1987/1_intact_natali vs ker1987_no_such_curve: ")) << r.out;
  const json rep = read_json(d.path() / "out" / "validate.json");
  EXPECT_FALSE(rep["complete"].get<bool>());
  EXPECT_EQ(rep["shortfalls"].size(), 2u);
}

TEST(VerbsExitStatus, FitWithAFailedPointOfTheFittedModelIsThree) {
  CliDir d("fit_failed");
  const fs::path e = write(d.path() / "ker.toml", ker_experiment("ker1987_a_intact", "[0, 500, 1000, 1e6]"));
  const CliRun r = run_footbench("fit --param plantar_fascia.k=254.02e6:100e6:600e6 --target ker1987_a_intact "
                                     "--experiments " + e.string() + " --max-evals 2 --no-analysis --out " +
                                     d.str("out"),
                                 d.path());
  ASSERT_EQ(r.status, 3) << r.err << r.out;
  EXPECT_TRUE(contains(r.out, "  - fitted ker1987/1_intact_natali at 1e+06 N: ")) << r.out;
  const json rep = read_json(d.path() / "out" / "fit.json");
  EXPECT_FALSE(rep["complete"].get<bool>());
  const CliRun bad = run_footbench("fit --param plantar_fascia.k=2e8:1e8:6e8 --target ker1987_a_intact --xtol 0 "
                                   "--out " + d.str("out2"),
                                   d.path());
  EXPECT_EQ(bad.status, 2);
  EXPECT_TRUE(contains(bad.err, "--xtol: must be a finite number > 0, not \"0\"")) << bad.err;
  EXPECT_FALSE(fs::exists(d.path() / "out2"));
}

TEST(VerbsExitStatus, PlotWithAnUnreadableReferenceCurveIsThree) {
  CliDir d("plot_noref");
  const fs::path e = write(d.path() / "ker.toml", ker_experiment("ker1987_no_such_curve"));
  ASSERT_EQ(run_footbench("run " + e.string() + " --out " + d.str("res"), d.path()).status, 3);
  const CliRun r = run_footbench("plot ker1987 --from " + d.str("res") + " --out " + d.str("ker.png"), d.path());
  ASSERT_EQ(r.status, 3) << r.err;
  EXPECT_TRUE(contains(r.out, "  - Fig 2A experiment ker1987_no_such_curve: ")) << r.out;
  EXPECT_TRUE(fs::exists(d.path() / "ker.png"));
}

TEST(VerbsExitStatus, SummaryAndImportBadInputIsTwo) {
  CliDir d("summary_bad");
  CliRun r = run_footbench("summary --model " + d.str("absent.toml"), d.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, "absent.toml: file: no such file")) << r.err;
  r = run_footbench("summary --model /dev/zero", d.path(), 60);
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, "/dev/zero: file: is not a regular file")) << r.err;
  r = run_footbench("summary --model " + d.str(), d.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, "file: is a directory, not a file")) << r.err;
  r = run_footbench("import-osim " + d.str("absent.osim") + " --out " + d.str("x.toml"), d.path());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_FALSE(fs::exists(d.path() / "x.toml"));
}

}  // namespace
}  // namespace footbench::test
