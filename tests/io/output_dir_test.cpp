// Outputs are written whole or not at all, never over an input (io/output_dir.hpp); inputs are
// read only from regular files within the size limit (io/input_file.hpp).
#include <gtest/gtest.h>

#include <sys/stat.h>

#include "../cli/cli_runner.hpp"
#include "io/input_error.hpp"
#include "io/input_file.hpp"
#include "io/output_dir.hpp"

namespace footbench {
namespace {

namespace fs = std::filesystem;
using test::CliDir;
using test::contains;
using test::read_text_file;

void write(const fs::path& f, const std::string& text) { std::ofstream(f) << text; }

long entries(const fs::path& dir) {
  return std::distance(fs::directory_iterator(dir), fs::directory_iterator());
}

std::string input_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

TEST(OutputDir, CommitReplacesTheOldOutputAsAWhole) {
  CliDir d("outdir_replace");
  const fs::path target = d.path() / "results";
  {
    OutputDir o(target, {});
    write(o.path() / "old.csv", "old");
    write(o.path() / "report.json", "{}");
    EXPECT_FALSE(fs::exists(target));  // nothing at the target before commit
    o.commit();
  }
  ASSERT_TRUE(fs::exists(target / "old.csv"));
  EXPECT_TRUE(fs::exists(target / OutputDir::kMarker));
  {
    OutputDir o(target, {});
    write(o.path() / "new.csv", "new");
    EXPECT_TRUE(fs::exists(target / "old.csv"));  // the old output stays whole until commit
    o.commit();
  }
  EXPECT_FALSE(fs::exists(target / "old.csv"));  // no stale file of the previous run
  EXPECT_EQ(read_text_file(target / "new.csv"), "new");
  EXPECT_EQ(entries(d.path()), 1);  // nothing left beside it
}

TEST(OutputDir, AFailedRunLeavesThePreviousOutputAndNothingElse) {
  CliDir d("outdir_fail");
  const fs::path target = d.path() / "results";
  {
    OutputDir o(target, {});
    write(o.path() / "a.csv", "first");
    o.commit();
  }
  try {
    OutputDir o(target, {});
    write(o.path() / "a.csv", "half");
    throw std::runtime_error("the run fails");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(read_text_file(target / "a.csv"), "first");
  EXPECT_EQ(entries(d.path()), 1);
}

TEST(OutputDir, RefusesAFolderFootbenchDidNotWriteAndAFile) {
  CliDir d("outdir_refuse");
  fs::create_directories(d.path() / "mine");
  write(d.path() / "mine" / "thesis.tex", "precious");
  EXPECT_TRUE(contains(input_error([&] { OutputDir o(d.path() / "mine", {}); }),
                       "exists and was not written by footbench (no .footbench-output in it)"));
  EXPECT_TRUE(fs::exists(d.path() / "mine" / "thesis.tex"));
  write(d.path() / "file", "x");
  EXPECT_TRUE(contains(input_error([&] { OutputDir o(d.path() / "file", {}); }), "exists and is not a folder"));
  // An empty folder and an older footbench output (report.json) are replaced.
  fs::create_directories(d.path() / "empty");
  EXPECT_NO_THROW(OutputDir(d.path() / "empty", {}));
  fs::create_directories(d.path() / "older");
  write(d.path() / "older" / "report.json", "{}");
  EXPECT_NO_THROW(OutputDir(d.path() / "older", {}));
}

TEST(OutputDir, RefusesATargetThatIsOrContainsAnInput) {
  CliDir d("outdir_input");
  fs::create_directories(d.path() / "models");
  write(d.path() / "models" / "m.toml", "x");
  const std::vector<fs::path> inputs = {d.path() / "models" / "m.toml"};
  EXPECT_TRUE(contains(input_error([&] { OutputDir o(d.path() / "models", inputs); }),
                       "contains an input of this run"));
  EXPECT_TRUE(contains(input_error([&] { OutputDir o(d.path() / "models" / "m.toml", inputs); }),
                       "is an input of this run"));
  // Relative and non-normal spellings of the same path are the same path.
  const fs::path cwd = fs::current_path();
  fs::current_path(d.path());
  EXPECT_TRUE(contains(input_error([&] { OutputDir o("./models/../models/", {"models/m.toml"}); }),
                       "contains an input"));
  fs::current_path(cwd);
  EXPECT_TRUE(contains(input_error([&] { StagedFiles s({d.path() / "models" / "m.toml"}, inputs); }),
                       "is an input of this run"));
}

TEST(StagedFiles, ReplacesOnlyItsFilesOnCommit) {
  CliDir d("staged_files");
  write(d.path() / "fig.png", "old png");
  write(d.path() / "notes.txt", "mine");
  {
    StagedFiles s({d.path() / "fig.png", d.path() / "fig.svg"}, {});
    write(s.dir() / "fig.png", "new png");
    write(s.dir() / "fig.svg", "new svg");
    EXPECT_EQ(read_text_file(d.path() / "fig.png"), "old png");
    s.commit();
  }
  EXPECT_EQ(read_text_file(d.path() / "fig.png"), "new png");
  EXPECT_EQ(read_text_file(d.path() / "fig.svg"), "new svg");
  EXPECT_EQ(read_text_file(d.path() / "notes.txt"), "mine");
  EXPECT_EQ(entries(d.path()), 3);
}

TEST(InputFile, ReadsRegularFilesWithinTheLimitOnly) {
  CliDir d("input_file");
  write(d.path() / "ok.txt", "hello");
  EXPECT_EQ(read_input_file(d.path() / "ok.txt", "ok.txt"), "hello");
  EXPECT_EQ(input_error([&] { read_input_file(d.path() / "ok.txt", "ok.txt", 4); }),
            "ok.txt: file: is 5 bytes, larger than the limit of 4 bytes for an input file");
  EXPECT_EQ(input_error([&] { read_input_file(d.path(), "dir"); }), "dir: file: is a directory, not a file");
  EXPECT_EQ(input_error([&] { read_input_file(d.path() / "absent", "absent"); }), "absent: file: no such file");
  ASSERT_EQ(::mkfifo((d.path() / "fifo").c_str(), 0600), 0);
  EXPECT_EQ(input_error([&] { read_input_file(d.path() / "fifo", "fifo"); }),
            "fifo: file: is not a regular file (a FIFO, device or socket is not read)");
  EXPECT_EQ(input_error([&] { read_input_file("/dev/zero", "/dev/zero"); }),
            "/dev/zero: file: is not a regular file (a FIFO, device or socket is not read)");
  // A sparse file larger than the limit is refused by its size, without reading it.
  {
    std::ofstream big(d.path() / "big.toml", std::ios::binary);
    big.seekp(static_cast<std::streamoff>(kMaxInputFileBytes) + 1);
    big << 'x';
  }
  EXPECT_TRUE(contains(input_error([&] { read_input_file(d.path() / "big.toml", "big.toml"); }),
                       "larger than the limit of 64 MiB"));
}

TEST(OutputDirCli, RunRefusesAnOutThatHoldsItsInputs) {
  CliDir d("cli_out_input");
  const std::string experiments = std::string(FOOTBENCH_SOURCE_DIR) + "/experiments";
  test::CliRun r = test::run_footbench("run ker1987 --out " + experiments, d.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, "--out = \"" + experiments + "\": contains an input of this run")) << r.err;
  EXPECT_TRUE(fs::exists(experiments + "/ker1987.toml"));
  const std::string model = std::string(FOOTBENCH_SOURCE_DIR) + "/models/dhondt2024_4seg.toml";
  r = test::run_footbench("run ker1987 --out " + model, d.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, "is an input of this run")) << r.err;
}

}  // namespace
}  // namespace footbench
