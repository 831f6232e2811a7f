// NLP iterate files (ocp/iterate_file.hpp), the warm starts and resumes of gait predict: x reads
// back to the last bit with its comment lines skipped; files that do not fit the problem or are
// malformed get errors naming the file, the line or key and the value.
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
  EXPECT_NE(error_of(file, 2).find("cannot be opened"), std::string::npos);
}

}  // namespace
}  // namespace footbench::ocp
