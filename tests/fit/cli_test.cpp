// `footbench validate` and `footbench fit` as a user runs them (FOOTBENCH_CLI): named errors exit
// with status 2 before anything is solved.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "fit_test_util.hpp"

namespace footbench::fit {
namespace {

struct CliResult {
  int status;
  std::string err;
};

CliResult run_cli(const std::string& args, const std::filesystem::path& dir) {
  const std::filesystem::path err = dir / "stderr.txt";
  const std::string cmd = std::string(FOOTBENCH_CLI) + " " + args + " > " + (dir / "stdout.txt").string() +
                          " 2> " + err.string();
  const int rc = std::system(cmd.c_str());
  std::ifstream in(err);
  std::stringstream ss;
  ss << in.rdbuf();
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, ss.str()};
}

TEST(FitCli, UnknownLawIsExitStatus2) {
  test::TempDir tmp("cli_law");
  const CliResult r = run_cli("validate --law spring=LigamentHooke --out " + (tmp.path() / "out").string(), tmp.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("footbench: error: command line: --law = \"spring=LigamentHooke\": unknown "
                       "path-force law \"LigamentHooke\""),
            std::string::npos)
      << r.err;
}

TEST(FitCli, UnknownPartIsExitStatus2) {
  test::TempDir tmp("cli_part");
  const CliResult r = run_cli("fit --param tendon.k=1:0:2 --target ker1987_a_intact --out " + (tmp.path() / "out").string(),
                              tmp.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown part \"tendon\""), std::string::npos) << r.err;
}

TEST(FitCli, UnknownParameterIsExitStatus2) {
  test::TempDir tmp("cli_param");
  const CliResult r = run_cli(
      "fit --param plantar_fascia.stiffness=1:0:2 --target ker1987_a_intact --out " + (tmp.path() / "out").string(),
      tmp.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown parameter \"stiffness\" of PlantarFasciaNatali2010"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(tmp.path() / "out"));
}

TEST(FitCli, StartOutsideTheBoundsIsExitStatus2) {
  test::TempDir tmp("cli_bounds");
  const CliResult r = run_cli(
      "fit --param plantar_fascia.k=7e8:1e8:6e8 --target ker1987_a_intact --out " + (tmp.path() / "out").string(),
      tmp.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("START = 7e+08 is outside the bounds [1e+08, 6e+08]"), std::string::npos) << r.err;
}

TEST(FitCli, UnknownAlgorithmIsExitStatus2) {
  test::TempDir tmp("cli_alg");
  const CliResult r = run_cli("fit --param plantar_fascia.k=2e8:1e8:6e8 --target ker1987_a_intact "
                              "--algorithm lbfgs --out " + (tmp.path() / "out").string(),
                              tmp.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--algorithm = \"lbfgs\": unknown algorithm (known: bobyqa, sbplx"),
            std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace footbench::fit
