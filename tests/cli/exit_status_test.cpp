// The exit-status contract (cli/exit_status.hpp): 0 complete, 3 incomplete (listed), 2 bad input,
// 1 internal error; an unknown verb is named; --help is 0.
#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>

#include "cli/exit_status.hpp"
#include "io/input_error.hpp"

namespace footbench::cli {
namespace {

struct Result {
  int status;
  std::string out, err;
};

// A two-verb app: `work` does what `behaviour` says.
Result run(const std::vector<std::string>& args, const std::string& behaviour) {
  CLI::App app{"test"};
  app.require_subcommand(1);
  VerbOutcome outcome;
  CLI::App* work = app.add_subcommand("work", "a verb");
  int n = 1;
  work->add_option("--n", n)->check(CLI::Range(1, 10));
  work->callback([&] {
    if (behaviour == "input") throw InputError("model.toml", "bodies[calcn_r].mass", "-1", "must be > 0");
    if (behaviour == "internal") throw std::out_of_range("map::at");
    if (behaviour == "incomplete") {
      outcome.add("ker1987/1_intact_natali at 1200 N", "residual above tolerance");
      outcome.add({{"ker1987/2 vs ker1987_b", "reference_data/ker1987_b_loading.csv: file: cannot be opened"}});
    }
  });
  CLI::App* nested = app.add_subcommand("plot", "a verb with verbs");
  nested->require_subcommand(1);
  nested->add_subcommand("fig2", "a sub-verb");
  std::vector<const char*> argv = {"footbench"};
  for (const auto& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const int status = run_command_line(app, static_cast<int>(argv.size()), argv.data(), outcome, out, err);
  return {status, out.str(), err.str()};
}

TEST(ExitStatus, CompleteIsZeroAndSilent) {
  const Result r = run({"work"}, "");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "");
}

TEST(ExitStatus, IncompleteIsThreeWithTheShortfallsAtTheEnd) {
  const Result r = run({"work"}, "incomplete");
  EXPECT_EQ(r.status, 3);
  EXPECT_EQ(r.out,
            "incomplete: 2 results missing (exit status 3):\n"
            "  - ker1987/1_intact_natali at 1200 N: residual above tolerance\n"
            "  - ker1987/2 vs ker1987_b: reference_data/ker1987_b_loading.csv: file: cannot be opened\n");
  EXPECT_NE(r.err.find("incomplete: 2 requested results missing"), std::string::npos) << r.err;
}

TEST(ExitStatus, InputErrorIsTwoNamed) {
  const Result r = run({"work"}, "input");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "footbench: error: model.toml: bodies[calcn_r].mass = -1: must be > 0\n");
}

TEST(ExitStatus, OtherExceptionIsOneInternal) {
  const Result r = run({"work"}, "internal");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "footbench: internal error: map::at\n");
}

TEST(ExitStatus, CommandLineErrorIsTwo) {
  const Result r = run({"work", "--n", "0"}, "");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("footbench: error: command line: --n: Value 0 not in range 1 to 10"), std::string::npos)
      << r.err;
}

TEST(ExitStatus, UnknownVerbIsNamed) {
  Result r = run({"wrok"}, "");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "footbench: error: command line: verb = \"footbench wrok\": unknown verb (verbs of "
                   "footbench: work, plot)\n");
  r = run({"plot", "fig3"}, "");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "footbench: error: command line: verb = \"footbench plot fig3\": unknown verb (verbs of "
                   "footbench plot: fig2)\n");
  EXPECT_EQ(run({"plot", "fig2"}, "").status, 0);
}

TEST(ExitStatus, HelpIsZero) {
  const Result r = run({"--help"}, "");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("work"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace footbench::cli
