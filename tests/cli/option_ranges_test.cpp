// Every numeric option of `gait predict`, `validate --gait-*` and the `sweep` verbs is range-checked
// before any numerics (exit status 2, the option and its range named); `--out ""` is refused; the
// IPOPT options take an integer where IPOPT's option is a Number (mu_init=1), and an output_file
// that cannot be opened is a named refusal; `--hessian` offers what it takes; messages count in
// the singular for one; after `gait predict` the console lists the files the folder holds.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli/exit_status.hpp"
#include "cli_runner.hpp"
#include "ocp/ipopt_solver.hpp"

namespace footbench {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

TEST(OptionRanges, GaitPredictNumbersOutsideTheirRangesAreRefusedBeforeTheSolve) {
  test::CliDir dir("option_ranges_gait");
  const std::string out = " --out " + dir.str("out");
  const struct {
    std::string args, message;
  } cases[] = {
      {"--tol 1e308", "--tol: must be a number in [1e-10, 1], not \"1e308\""},
      {"--tol 1e-300", "--tol: must be a number in [1e-10, 1]"},
      {"--max-iter 0", "--max-iter: must be an integer in [1, 1000000], not \"0\""},
      {"--max-iter 99999999", "--max-iter: must be an integer in [1, 1000000]"},
      {"--max-time 1e308", "--max-time: must be a number in [0.001, 3.2e+07] s"},
      {"--max-time nan", "--max-time: must be a number in"},
      {"--mesh 100000", "--mesh = 100000: must be from 2 to 1000"},
      {"--coarse-mesh 0", "--coarse-mesh = 0: must be from 2 to 1000"},
      {"--threads 100000", "--threads"},
      {"--ipopt mu_init=1e300", "the number must lie in [-1e20, 1e20]"},
      {"--hessian exact", "--hessian"},
      {"--ipopt output_file=/nonexistent/folder/ipopt.txt",
       "--ipopt = output_file=\"/nonexistent/folder/ipopt.txt\": cannot be opened for writing: no folder /nonexistent/folder"},
  };
  for (const auto& c : cases) {
    const std::string mesh = c.args.find("mesh") == std::string::npos ? " --mesh 4" : "";
    const test::CliRun r = test::run_footbench("gait predict gait2024/gait1018 " + c.args + mesh + out, dir.path(), 60);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
    EXPECT_THAT(r.err, HasSubstr(c.message)) << c.args;
    EXPECT_THAT(r.out, Not(HasSubstr("iter"))) << c.args << ": the solve started";
  }
  const test::CliRun empty = test::run_footbench("gait predict gait2024/gait1018 --out ''", dir.path(), 60);
  EXPECT_EQ(empty.status, 2);
  EXPECT_THAT(empty.err, HasSubstr("command line: --out = \"\": must name a folder"));
}

TEST(OptionRanges, HessianHelpOffersWhatTheOptionTakes) {
  test::CliDir dir("option_ranges_help");
  const test::CliRun r = test::run_footbench("gait predict --help", dir.path(), 60);
  EXPECT_EQ(r.status, 0);
  EXPECT_THAT(r.out, HasSubstr("{limited_memory,limited_memory_nonlinear,finite_difference}"));
  EXPECT_THAT(r.out, Not(HasSubstr(",exact}")));
}

TEST(OptionRanges, IpoptOptionsTakeTheTypeIpoptRegisteredAndAnOutputFileMustOpen) {
  EXPECT_EQ(ocp::ipopt_option_problem("mu_init", 1), "");        // an integer for a Number option
  EXPECT_EQ(ocp::ipopt_option_problem("max_soc", 4.0), "");      // an integral number for an Integer one
  EXPECT_NE(ocp::ipopt_option_problem("max_soc", 4.5), "");      // not integral: refused
  EXPECT_NE(ocp::ipopt_option_problem("mu_init", -1), "");       // out of IPOPT's range
  EXPECT_NE(ocp::ipopt_option_problem("no_such_option", 1), "");
  EXPECT_THAT(ocp::ipopt_option_problem("output_file", std::string("/nonexistent/x/ipopt.txt")),
              HasSubstr("cannot be opened for writing: no folder /nonexistent/x"));
  EXPECT_THAT(ocp::ipopt_option_problem("output_file", std::string("/")), HasSubstr("it is a folder"));
  EXPECT_EQ(ocp::ipopt_option_problem("output_file", (fs::temp_directory_path() / "ipopt_log.txt").string()), "");
}

TEST(OptionRanges, RunValidateAndSweepRefuseAnEmptyOutAndNumbersOutOfRange) {
  test::CliDir dir("option_ranges_verbs");
  for (const std::string& args : {std::string("run ker1987 --out ''"),
                                  std::string("validate --law plantar_fascia=PlantarFasciaGefen2002 --out ''"),
                                  std::string("sweep plan x.toml --out ''")}) {
    const test::CliRun r = test::run_footbench(args, dir.path(), 60);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_THAT(r.err, HasSubstr("--out = \"\": must name a folder")) << args;
  }
  EXPECT_FALSE(fs::exists(dir.path() / "ker1987"));
  const test::CliRun tol = test::run_footbench(
      "validate --law plantar_fascia=PlantarFasciaGefen2002 --gait gait2024/gait1018 --gait-tol 1e308 --out " + dir.str("v"),
      dir.path(), 60);
  EXPECT_EQ(tol.status, 2);
  EXPECT_THAT(tol.err, HasSubstr("--gait-tol: must be a number in [1e-10, 1]"));
  const test::CliRun mesh = test::run_footbench(
      "validate --law plantar_fascia=PlantarFasciaGefen2002 --gait gait2024/gait1018 --gait-mesh 1 --out " + dir.str("v"),
      dir.path(), 60);
  EXPECT_EQ(mesh.status, 2);
  EXPECT_THAT(mesh.err, HasSubstr("--gait-mesh: must be an integer in [2, 1000]"));
  fs::create_directories(dir.path() / "sw");
  std::ofstream(dir.path() / "sw" / "plan.json") << "{}";
  const test::CliRun workers = test::run_footbench("sweep run " + dir.str("sw") + " --workers 100000", dir.path(), 60);
  EXPECT_EQ(workers.status, 2);
  EXPECT_THAT(workers.err, HasSubstr("--workers = 100000: must be from 1 to 4096"));
}

TEST(CountedMessages, OneMissingResultIsSingular) {
  CLI::App app{"test"};
  app.require_subcommand(1);
  cli::VerbOutcome outcome;
  app.add_subcommand("work", "a verb")->callback([&] { outcome.add("ker1987/1 at 1200 N", "residual above tolerance"); });
  const char* argv[] = {"footbench", "work"};
  std::ostringstream out, err;
  EXPECT_EQ(cli::run_command_line(app, 2, argv, outcome, out, err), 3);
  EXPECT_THAT(out.str(), HasSubstr("incomplete: 1 result missing (exit status 3)"));
  EXPECT_THAT(err.str(), HasSubstr("incomplete: 1 requested result missing (listed"));
}

// The console's "written:" list is the folder's contents (gait1018, 4 mesh intervals, 3 iterations),
// but for the hidden marker that says footbench wrote the folder (io/output_dir.hpp).
TEST(GaitPredictConsole, TheWrittenListNamesEveryFileOfTheFolder) {
  test::CliDir dir("option_ranges_written");
  const test::CliRun r =
      test::run_footbench("gait predict gait2024/gait1018 --mesh 4 --max-iter 3 --threads 1 --out " + dir.str("out"), dir.path(), 300);
  ASSERT_TRUE(r.status == 0 || r.status == 3) << r.err;
  const fs::path folder = dir.path() / "out" / "gait2024" / "gait1018";
  ASSERT_TRUE(fs::is_directory(folder));
  const std::size_t at = r.out.find("written: ");
  ASSERT_NE(at, std::string::npos) << r.out;
  const std::string line = r.out.substr(at, r.out.find('\n', at) - at);
  int files = 0;
  for (const auto& e : fs::directory_iterator(folder)) {
    if (e.path().filename().string().front() == '.') {
      EXPECT_THAT(line, Not(HasSubstr(e.path().filename().string()))) << line;
      continue;
    }
    ++files;
    EXPECT_THAT(line, HasSubstr(e.path().filename().string())) << line;
  }
  EXPECT_GE(files, 10);
  EXPECT_THAT(line, HasSubstr(folder.string() + "/{"));
}

}  // namespace
}  // namespace footbench
