// The repository stands on its own: everything a command of the README, a test, CI or a script
// needs is inside it. Two checks:
//   * no tracked file refers to data outside the checkout (a sibling folder of the repository,
//     the machine the project was written on) or cites sections of a specification that is not
//     part of the repository; comments and docs cite publications or the project's own docs;
//   * the paths compiled into the tests point into the source tree or the build tree.
// The files are those `git ls-files` lists in FOOTBENCH_SOURCE_DIR; without git (or outside a git
// checkout, e.g. an unpacked archive) every file under the source tree except .git and build*/.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace footbench {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = fs::weakly_canonical(fs::path(FOOTBENCH_SOURCE_DIR));
const fs::path kBuild = fs::weakly_canonical(fs::path(FOOTBENCH_BUILD_DIR));

// Files of the checkout, relative to the source tree; empty if git cannot list them.
std::vector<std::string> git_listed_files() {
  std::vector<std::string> files;
  const std::string cmd = "git -C \"" + kSource.string() + "\" ls-files -z 2>/dev/null";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return files;
  std::string current;
  for (int c = std::fgetc(pipe); c != EOF; c = std::fgetc(pipe)) {
    if (c == '\0') {
      if (!current.empty()) files.push_back(current);
      current.clear();
    } else {
      current.push_back(static_cast<char>(c));
    }
  }
  const int status = pclose(pipe);
  if (status != 0) files.clear();
  return files;
}

std::vector<std::string> walked_files() {
  std::vector<std::string> files;
  for (auto it = fs::recursive_directory_iterator(kSource); it != fs::recursive_directory_iterator();
       ++it) {
    const std::string name = it->path().filename().string();
    if (it->is_directory() && (name == ".git" || name.rfind("build", 0) == 0 || name == "results")) {
      it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file()) files.push_back(fs::relative(it->path(), kSource).string());
  }
  return files;
}

std::vector<std::string> repository_files() {
  std::vector<std::string> files = git_listed_files();
  return files.empty() ? walked_files() : files;
}

struct Rule {
  std::string what;
  std::regex pattern;
};

// Built from pieces so that this file does not match its own rules.
std::vector<Rule> rules() {
  const std::string section = "\xC2\xA7";  // the section sign, UTF-8
  const std::string spec_file = "(gait|foot-model|experiments)\\.md";
  return {
      {"refers to the sibling data folder", std::regex("\\.\\./" "shared")},
      {"refers to the original machine's data folder", std::regex("/work" "/shared")},
      {"cites a section of the unpublished specification",
       std::regex("\\b[Ss]pec\\b[ .,;:(]*(" + spec_file + "\\s*)?" + section)},
      {"cites the unpublished specification by file",
       std::regex("\\b[Ss]pec(/|\\s+)" + spec_file)},
      {"cites a section of a specification file",
       std::regex("(^|[^\\w/.-])" + spec_file + "\\s*" + section)},
      {"build variable pointing outside the source tree",
       std::regex("(CMAKE|PROJECT|CMAKE_CURRENT)_SOURCE_DIR\\}/\\.\\.")},
  };
}

bool looks_binary(const std::string& text) {
  return text.find('\0', 0) != std::string::npos;
}

// Only lines with one of these can match a rule (the regexes are slow; most lines have none).
bool worth_matching(const std::string& line) {
  for (const char* k : {"shared", "\xC2\xA7", "spec", "Spec", "SOURCE_DIR"})
    if (line.find(k) != std::string::npos) return true;
  return false;
}

TEST(SelfContainedRepository, ListsTheFilesOfTheCheckout) {
  const std::vector<std::string> files = repository_files();
  // Sanity of the listing itself, so that the scan below cannot pass by reading nothing.
  bool cmake = false, readme = false, this_test = false;
  for (const std::string& f : files) {
    cmake |= f == "CMakeLists.txt";
    readme |= f == "README.md";
    this_test |= f == "tests/repo/self_contained_test.cpp";
  }
  EXPECT_TRUE(cmake && readme && this_test) << files.size() << " files listed in " << kSource;
  EXPECT_GT(files.size(), 200u);
}

TEST(SelfContainedRepository, NoFileRefersOutsideTheRepositoryOrToSpecSections) {
  const std::vector<Rule> rs = rules();
  std::ostringstream found;
  int hits = 0;
  for (const std::string& f : repository_files()) {
    std::ifstream in(kSource / f, std::ios::binary);
    if (!in) continue;  // listed by git but deleted in the work tree
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    if (looks_binary(text)) continue;
    std::istringstream lines(text);
    int number = 0;
    for (std::string line; std::getline(lines, line);) {
      ++number;
      if (!worth_matching(line)) continue;
      for (const Rule& r : rs) {
        if (!std::regex_search(line, r.pattern)) continue;
        ++hits;
        if (hits <= 200)
          found << f << ":" << number << ": " << r.what << ": " << line.substr(0, 160) << "\n";
        break;
      }
    }
  }
  EXPECT_EQ(hits, 0) << hits << " lines (the first 200):\n" << found.str();
}

// The rules find what they must (so that the scan above can fail): each sample line is caught by
// a rule, and a citation of a publication or of the project's own docs is not.
TEST(SelfContainedRepository, TheRulesCatchTheirSamples) {
  const std::vector<Rule> rs = rules();
  const auto caught = [&](const std::string& line) {
    if (!worth_matching(line)) return false;
    for (const Rule& r : rs)
      if (std::regex_search(line, r.pattern)) return true;
    return false;
  };
  const std::string s = "\xC2\xA7";
  EXPECT_TRUE(caught("model = \"../" "shared/models/x.osim\""));
  EXPECT_TRUE(caught("see /work" "/shared/gait"));
  EXPECT_TRUE(caught("// the bounds (spec " + s + "1.3)"));
  EXPECT_TRUE(caught("// Spec" " gait.md " + s + "4.8.2: the guess"));
  EXPECT_TRUE(caught("(spec" "/foot-model.md)"));
  EXPECT_TRUE(caught("# as in spec" " gait.md"));
  EXPECT_TRUE(caught("(foot-model.md " + s + "6.2)"));
  EXPECT_TRUE(caught("  X=\"${CMAKE_SOURCE_DIR}" "/../data\""));
  EXPECT_FALSE(caught("// De Groote et al. 2016, activation dynamics (docs/gait.md)"));
  EXPECT_FALSE(caught("see docs/validate-and-fit.md " + s + "4"));
  EXPECT_FALSE(caught("const LawSpec& spec = law_spec;"));
  EXPECT_FALSE(caught("model = \"../models/gait1018.toml\""));
}

bool inside(const fs::path& p, const fs::path& dir) {
  const fs::path rel = fs::weakly_canonical(p).lexically_relative(dir);
  return !rel.empty() && rel.native().rfind("..", 0) != 0;
}

// The paths compiled into the tests (CMakeLists.txt): the source tree, the build tree, and the
// command-line program built there. Nothing else is passed, in particular no data folder.
TEST(SelfContainedRepository, TheTestsCompileInOnlyPathsOfTheSourceAndBuildTrees) {
  EXPECT_TRUE(fs::is_regular_file(kSource / "CMakeLists.txt")) << kSource;
  EXPECT_TRUE(fs::is_directory(kBuild)) << kBuild;
  EXPECT_TRUE(inside(fs::path(FOOTBENCH_CLI), kBuild)) << FOOTBENCH_CLI << " not under " << kBuild;
  // Every data file the tests read is in the source tree.
  for (const char* f : {"models/opensim/DHondt_et_al_2024_4seg.osim", "models/opensim/gait1018.osim",
                        "reference_data/gait/IK_Guess_Full_GC.mot",
                        "reference_data/gait/experimental/falisse2019_s1_angles.csv",
                        "reference_data/gait/predsim/muscles_DHondt2024.csv"})
    EXPECT_TRUE(fs::is_regular_file(kSource / f)) << f;
}

}  // namespace
}  // namespace footbench
