// NLP iterate files (ocp/iterate_file.hpp), the warm starts and resumes of gait predict: x and a
// solver state read back to the last bit with the comment lines skipped; files that do not fit the
// problem, are malformed or hold an incomplete or impossible state get errors naming the file, the
// line or key and the value.
#include "ocp/iterate_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "io/input_error.hpp"
#include "../temp_path.hpp"

namespace footbench::ocp {
namespace {

namespace fs = std::filesystem;

std::string error_of(const fs::path& file, int n) {
  try {
    (void)read_iterate(file, n);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void write_text(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

TEST(IterateFile, ValuesReadBackExactly) {
  const fs::path file = test::process_temp_path("footbench_iterate_test", ".iterate");
  const std::vector<double> x = {0.1, -2.5e-17, 1.0 / 3.0, 1e300, -0.0};
  write_iterate(file, x, "two lines\nof comment");
  EXPECT_EQ(read_iterate(file, 5), x);
  EXPECT_EQ(read_iterate(file), x);  // any size
  EXPECT_FALSE(fs::exists(file.string() + ".partial"));
  fs::remove(file);
}

TEST(IterateFile, FilesThatDoNotFitGetNamedErrors) {
  const fs::path file = test::process_temp_path("footbench_iterate_bad", ".iterate");
  const std::string head = "# footbench NLP iterate\n# a comment\nn = 2\n";
  write_text(file, head + "1\n2\n");
  EXPECT_EQ(error_of(file, 2), "");
  EXPECT_NE(error_of(file, 3).find(file.string() + ": n = 2: the problem has 3 variables"), std::string::npos);
  write_text(file, head + "1\n2\n3\n");
  EXPECT_NE(error_of(file, 2).find("line 6 = 3: more values than n = 2"), std::string::npos) << error_of(file, 2);
  write_text(file, head + "1\n");
  EXPECT_NE(error_of(file, 2).find("values = 1: fewer than n = 2"), std::string::npos) << error_of(file, 2);
  write_text(file, head + "1\nnan\n");
  EXPECT_NE(error_of(file, 2).find("line 5 = nan: must be a finite number"), std::string::npos) << error_of(file, 2);
  write_text(file, head + "1\n2x\n");
  EXPECT_NE(error_of(file, 2).find("line 5 = 2x: must be a finite number"), std::string::npos) << error_of(file, 2);
  write_text(file, "# footbench NLP iterate\nm = 2\n1\n2\n");
  EXPECT_NE(error_of(file, 2).find("line 2 = m = 2: must be \"n = <count>\""), std::string::npos) << error_of(file, 2);
  write_text(file, "x\n");
  EXPECT_NE(error_of(file, 2).find("line 1 = x: must be \"# footbench NLP iterate\""), std::string::npos) << error_of(file, 2);
  fs::remove(file);
  EXPECT_NE(error_of(file, 2).find("file: no such file"), std::string::npos) << error_of(file, 2);
  // Only a regular file: a folder (or a FIFO, which would block) is refused before it is opened.
  fs::create_directories(file);
  EXPECT_NE(error_of(file, 2).find("not a file"), std::string::npos) << error_of(file, 2);
  fs::remove(file);
}

TEST(IterateFile, ASolverStateReadsBackExactly) {
  const fs::path file = test::process_temp_path("footbench_iterate_state", ".last_iterate");
  NlpIterate it;
  it.x = {0.1, -2.5e-17, 1.0 / 3.0};
  it.has_state = true;
  it.state.mu = 2.5119e-7;
  it.state.z_lower = {0.0, 1e-300, 7.0 / 3.0};
  it.state.z_upper = {5e-9, 0.0, 1e12};
  it.state.lambda = {-1.0 / 7.0, 3e5};
  it.state.objective_scaling = 1.0 / 1200;
  it.state.constraint_scaling = {0.004, 1.0};
  write_iterate(file, it, "iteration 310");
  const NlpIterate back = read_iterate_file(file, 3, 2);
  ASSERT_TRUE(back.has_state);
  EXPECT_EQ(back.x, it.x);
  EXPECT_EQ(back.state.mu, it.state.mu);
  EXPECT_EQ(back.state.z_lower, it.state.z_lower);
  EXPECT_EQ(back.state.z_upper, it.state.z_upper);
  EXPECT_EQ(back.state.lambda, it.state.lambda);
  EXPECT_EQ(back.state.objective_scaling, it.state.objective_scaling);
  EXPECT_EQ(back.state.constraint_scaling, it.state.constraint_scaling);
  EXPECT_EQ(read_iterate(file, 3), it.x);  // x only
  write_iterate(file, it.x);
  EXPECT_FALSE(read_iterate_file(file, 3, 2).has_state);
  fs::remove(file);
}

std::string state_error_of(const fs::path& file, int n, int m) {
  try {
    (void)read_iterate_file(file, n, m);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(IterateFile, AnIncompleteOrImpossibleStateGetsNamedErrors) {
  const fs::path file = test::process_temp_path("footbench_iterate_bad_state", ".last_iterate");
  const std::string x = "# footbench NLP iterate\nn = 2\n1\n2\n";
  const std::string z = "z_lower = 2\n0\n1\nz_upper = 2\n1\n0\n";
  const std::string lambda = "lambda = 1\n-4\n", scaling = "objective_scaling = 0.01\nconstraint_scaling = 1\n0.5\n";
  write_text(file, x + "mu = 1e-6\n" + z + lambda + scaling);
  EXPECT_EQ(state_error_of(file, 2, 1), "");
  EXPECT_NE(state_error_of(file, 2, 3).find("lambda = 1: the problem has 3 constraints"), std::string::npos)
      << state_error_of(file, 2, 3);
  write_text(file, x + "mu = 1e-6\n" + z);
  EXPECT_NE(state_error_of(file, 2, 1).find("lambda: missing: a solver state needs mu, z_lower, z_upper, lambda, "
                                            "objective_scaling and constraint_scaling"),
            std::string::npos)
      << state_error_of(file, 2, 1);
  write_text(file, x + "mu = 0\n" + z + lambda + scaling);
  EXPECT_NE(state_error_of(file, 2, 1).find("mu = 0: must be a positive finite number"), std::string::npos)
      << state_error_of(file, 2, 1);
  write_text(file, x + "mu = 1e-6\nz_lower = 2\n0\n-1\nz_upper = 2\n1\n0\n" + lambda + scaling);
  EXPECT_NE(state_error_of(file, 2, 1).find("z_lower[1] = -1.000000: a bound multiplier must be >= 0"),
            std::string::npos)
      << state_error_of(file, 2, 1);
  write_text(file, x + "mu = 1e-6\nz_lower = 3\n0\n1\n1\n");
  EXPECT_NE(state_error_of(file, 2, 1).find("z_lower = 3: the problem has 2 variables"), std::string::npos)
      << state_error_of(file, 2, 1);
  write_text(file, x + "mu = 1e-6\n" + z + lambda + scaling + "5\n");
  EXPECT_NE(state_error_of(file, 2, 1).find("line 17 = 5: more values than constraint_scaling = 1"), std::string::npos)
      << state_error_of(file, 2, 1);
  write_text(file, x + "mu = 1e-6\n" + z + lambda);
  EXPECT_NE(state_error_of(file, 2, 1).find("objective_scaling: missing"), std::string::npos)
      << state_error_of(file, 2, 1);
  write_text(file, x + "mu = 1e-6\n" + z + lambda + "objective_scaling = -1\nconstraint_scaling = 1\n0.5\n");
  EXPECT_NE(state_error_of(file, 2, 1).find("objective_scaling = -1: must be a positive finite number"),
            std::string::npos)
      << state_error_of(file, 2, 1);
  write_text(file, x + "mu = 1e-6\n" + z + lambda + "objective_scaling = 0.01\nconstraint_scaling = 1\n0\n");
  EXPECT_NE(state_error_of(file, 2, 1).find("constraint_scaling[0] = 0.000000: a scaling factor must be > 0"),
            std::string::npos)
      << state_error_of(file, 2, 1);
  write_text(file, x + "mu = 1e-6\n" + z + lambda + "objective_scaling = 0.01\nconstraint_scaling = 2\n1\n1\n");
  EXPECT_NE(state_error_of(file, 2, 1).find("constraint_scaling = 2: the problem has 1 constraints (lambda)"),
            std::string::npos)
      << state_error_of(file, 2, 1);
  write_text(file, x + "z_lower = 2\n");
  EXPECT_NE(state_error_of(file, 2, 1).find("line 5 = z_lower = 2: must be \"mu = <value>\""), std::string::npos)
      << state_error_of(file, 2, 1);
  fs::remove(file);
}

}  // namespace
}  // namespace footbench::ocp
