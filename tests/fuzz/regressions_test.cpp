// Every seed of the fuzz corpus (tests/fuzz/<target>/) and every input a fuzzer ever found
// (tests/fuzz/regressions/<target>/) through its fuzz target (targets.hpp), in the normal test
// binary: the reader accepts the input or refuses it with an InputError; anything else fails.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <typeinfo>

#include "io/input_error.hpp"
#include "targets.hpp"

namespace footbench::fuzz {
namespace {

namespace fs = std::filesystem;

const fs::path kFuzzDir = fs::path(FOOTBENCH_SOURCE_DIR) / "tests" / "fuzz";

std::vector<fs::path> inputs_in(const fs::path& dir) {
  std::vector<fs::path> files;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class FuzzInputs : public ::testing::TestWithParam<NamedTarget> {};

// The seeds are valid files of the project: each is read without error (so that the corpus
// starts inside the format, and a reader that refuses everything is noticed).
TEST_P(FuzzInputs, SeedsAreRead) {
  const NamedTarget& t = GetParam();
  const std::vector<fs::path> seeds = inputs_in(kFuzzDir / t.name);
  EXPECT_FALSE(seeds.empty()) << "no seeds in " << (kFuzzDir / t.name);
  for (const fs::path& p : seeds) {
    try {
      t.run(bytes_of(p));
    } catch (const std::exception& e) {
      ADD_FAILURE() << p << ": " << typeid(e).name() << ": " << e.what();
    }
  }
}

// What the fuzzers found: each input is read or refused by name, never anything else.
TEST_P(FuzzInputs, FoundInputsAreReadOrRefusedByName) {
  const NamedTarget& t = GetParam();
  for (const fs::path& p : inputs_in(kFuzzDir / "regressions" / t.name)) {
    try {
      t.run(bytes_of(p));
    } catch (const InputError&) {
    } catch (const std::exception& e) {
      ADD_FAILURE() << p << ": " << typeid(e).name() << " escaped: " << e.what();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzInputs, ::testing::ValuesIn(targets()),
                         [](const auto& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace footbench::fuzz
