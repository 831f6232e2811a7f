// Names from input files are never paths, and no message echoes more than a line of input:
//   * InputError cuts its VALUE to its first line, at most 60 bytes (a UTF-8 character is never
//     split), and says so with "..."; a key path (which can hold names) to 120;
//   * experiment, experiment case, gait study, gait case and sweep study names are identifiers
//     (io/toml_reader.hpp, is_identifier): "../x", "a/b", "-x", 65 characters and a 10 MB name
//     are refused with file, key and the cut value;
//   * `footbench run x.toml --out D` of an experiment named "../escape" writes nothing, outside D
//     or in it (exit status 2).
// And a gait study's numbers are held to plausible ranges (predict/gait_study.cpp), the values of
// the issue each refused with file, key, value and range, while the shipped study and the fuzz
// seeds still load.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "../cli/cli_runner.hpp"
#include "experiments/experiment.hpp"
#include "io/input_error.hpp"
#include "io/toml_reader.hpp"
#include "predict/gait_study.hpp"
#include "sweep/study.hpp"

namespace footbench {
namespace {

namespace fs = std::filesystem;
using ::testing::EndsWith;
using ::testing::HasSubstr;
using ::testing::Not;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

TEST(InputErrorValue, IsCutToOneLineOfAtMost60BytesAndSaysSo) {
  EXPECT_EQ(InputError("f.toml", "k", "1.5", "must be > 2").what(), std::string("f.toml: k = 1.5: must be > 2"));
  const std::string huge(10'000'000, 'a');
  const InputError big("f.toml", "name", huge, "rule");
  EXPECT_EQ(big.what(), "f.toml: name = " + std::string(60, 'a') + "...: rule");
  EXPECT_EQ(big.value(), std::string(60, 'a') + "...");
  EXPECT_EQ(InputError("f", "k", "first\nsecond", "r").what(), std::string("f: k = first...: r"));
  EXPECT_EQ(InputError("f", "k", "a\r\nb", "r").value(), "a...");
  // 59 ASCII bytes then a 2-byte character: the cut goes before the character, not through it.
  const std::string utf8 = std::string(59, 'x') + "\xc3\xa9" + "zzz";
  EXPECT_EQ(InputError("f", "k", utf8, "r").value(), std::string(59, 'x') + "...");
  EXPECT_EQ(InputError("f", "k", std::string(60, 'y'), "r").value(), std::string(60, 'y'));  // fits: not cut
  EXPECT_EQ(InputError("f", "cases." + std::string(1000, 'c'), "", "r").key(), "cases." + std::string(394, 'c') + "...");
}

TEST(Identifier, LettersDigitsUnderscoreDotDashUpTo64WithoutDotDot) {
  for (const std::string& ok : std::vector<std::string>{"ker1987", "1_intact_natali", "gait2024", "a.b-c_d", "A",
                                                        std::string(64, 'n')})
    EXPECT_TRUE(is_identifier(ok)) << ok;
  for (const std::string& bad : std::vector<std::string>{"", "../x", "..", ".", "a/b", "a\\b", "-x", "_x", ".hidden",
                                                         "a..b", "a b", "\xc3\xa9", std::string(65, 'n'),
                                                         std::string("a\0b", 3)})
    EXPECT_FALSE(is_identifier(bad)) << bad;
}

const char* kExperiment = R"(format = "footbench-experiment-1"
name = "NAME"
title = "t"
source = "s"
measure = "elongation"
[defaults]
loads_N = [0, 1000]
[[cases]]
name = "CASE"
reference = "none"
)";

std::string experiment(const std::string& name, const std::string& case_name) {
  std::string t = kExperiment;
  t.replace(t.find("NAME"), 4, name);
  t.replace(t.find("CASE"), 4, case_name);
  return t;
}

TEST(InputNames, ExperimentAndCaseNamesThatAreNotIdentifiersAreRefusedByName) {
  EXPECT_NO_THROW(load_experiment_from_string(experiment("mine", "c1"), "x.toml"));
  EXPECT_THAT(error_of([] { load_experiment_from_string(experiment("../escape", "c1"), "x.toml"); }),
              HasSubstr("x.toml: name = \"../escape\": must be 1 to 64 letters, digits"));
  EXPECT_THAT(error_of([] { load_experiment_from_string(experiment("mine", "../../c"), "x.toml"); }),
              HasSubstr("name = \"../../c\": must be 1 to 64 letters"));
  EXPECT_THAT(error_of([] { load_experiment_from_string(experiment("mine", "sub/c"), "x.toml"); }),
              HasSubstr("name = \"sub/c\": must be"));
  const std::string msg = error_of([] { load_experiment_from_string(experiment(std::string(10'000'000, 'e'), "c"), "x.toml"); });
  EXPECT_THAT(msg, HasSubstr("x.toml: name = \"eeee"));
  EXPECT_LT(msg.size(), 400u);
}

TEST(InputNames, AnExperimentLabelOrTitleIsOneLine) {
  std::string t = experiment("mine", "c1");
  t.replace(t.find("reference = \"none\""), 0, "label = \"a\\nb\"\n");
  EXPECT_THAT(error_of([&] { load_experiment_from_string(t, "x.toml"); }),
              HasSubstr("label = \"a\\nb\": must be one line of at most 200 characters"));
  std::string long_title = experiment("mine", "c1");
  long_title.replace(long_title.find("title = \"t\""), 11, "title = \"" + std::string(5000, 't') + "\"");
  EXPECT_THAT(error_of([&] { load_experiment_from_string(long_title, "x.toml"); }),
              HasSubstr("must be one line of at most 200 characters"));
}

TEST(InputNames, RunOfAnExperimentNamedWithDotDotWritesNothing) {
  test::CliDir dir("name_escape");
  fs::create_directories(dir.path() / "inside" / "deeper");
  {
    std::ofstream(dir.path() / "x.toml") << experiment("../../escape", "c1");
  }
  const test::CliRun r = test::run_footbench("run " + dir.str("x.toml") + " --out " + dir.str("inside/deeper/out"), dir.path());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("name = \"../../escape\": must be 1 to 64 letters"));
  EXPECT_FALSE(fs::exists(dir.path() / "escape"));
  EXPECT_FALSE(fs::exists(dir.path() / "inside" / "deeper" / "out"));
}

std::string gait_study(const std::string& name, const std::string& case_name, const std::string& defaults = "") {
  return "format = \"footbench-gait-study-1\"\nname = \"" + name + "\"\ndescription = \"d\"\n[defaults]\n"
         "description = \"x\"\nmodel = \"m.toml\"\n" + defaults + "[cases." + case_name + "]\ndescription = \"c\"\n";
}

TEST(InputNames, GaitStudyAndCaseNamesThatAreNotIdentifiersAreRefusedByName) {
  const fs::path f = fs::temp_directory_path() / "s.toml";
  EXPECT_NO_THROW(parse_gait_study(gait_study("s", "a"), f));
  EXPECT_THAT(error_of([&] { parse_gait_study(gait_study("../up", "a"), f); }), HasSubstr("name = \"../up\": must be 1 to 64"));
  EXPECT_THAT(error_of([&] { parse_gait_study(gait_study("a/b", "a"), f); }), HasSubstr("name = \"a/b\": must be"));
  EXPECT_THAT(error_of([&] { parse_gait_study(gait_study("s", "\"../../x\""), f); }),
              HasSubstr("cases = \"../../x\": a case name must be 1 to 64"));
  EXPECT_THAT(error_of([&] { parse_gait_study(gait_study("s", "\"x/y\""), f); }), HasSubstr("cases = \"x/y\": a case name"));
  const std::string msg = error_of([&] { parse_gait_study(gait_study("s", std::string(10'000'000, 'k')), f); });
  EXPECT_THAT(msg, HasSubstr("cases = \"kkkk"));
  EXPECT_THAT(msg, HasSubstr("...: a case name must be"));
  EXPECT_LT(msg.size(), 400u);
}

TEST(InputNames, SweepStudyNamesThatAreNotIdentifiersAreRefusedByName) {
  const std::string body = "\n[task]\ncommand = \"run\"\nexperiment = \"ker1987\"\n[sampling]\nmethod = \"list\"\n"
                           "[[parameters]]\nname = \"a\"\nunit = \"m2\"\nset = \"plantar_fascia.area\"\nvalues = [7e-5]\n";
  const fs::path f = fs::path(FOOTBENCH_SOURCE_DIR) / "experiments" / "sweeps" / "x.toml";
  EXPECT_NO_THROW(sweep::parse_study("format = \"footbench-study-1\"\nname = \"ok.1-b\"" + body, f));
  EXPECT_THAT(error_of([&] { sweep::parse_study("format = \"footbench-study-1\"\nname = \"..\"" + body, f); }),
              HasSubstr("name = \"..\": must be 1 to 64"));
  EXPECT_THAT(error_of([&] { sweep::parse_study("format = \"footbench-study-1\"\nname = \"-x\"" + body, f); }),
              HasSubstr("name = \"-x\": must be 1 to 64"));
}

// Each value the issue found accepted, now refused with file, key, value and range.
TEST(GaitStudyRanges, ImplausibleValuesAreRefusedWithTheirRange) {
  const fs::path f = fs::temp_directory_path() / "s.toml";
  const auto err = [&](const std::string& line) { return error_of([&] { parse_gait_study(gait_study("s", "a", line + "\n"), f); }); };
  EXPECT_THAT(err("speed = 1e308"), HasSubstr("s.toml: defaults.speed = 1e+308: outside the plausible range [0.05, 12.5] m/s"));
  EXPECT_THAT(err("speed = 1e-300"), HasSubstr("defaults.speed = 1e-300: outside the plausible range [0.05, 12.5] m/s"));
  EXPECT_THAT(err("metabolic_smoothing = 1e308"), HasSubstr("defaults.metabolic_smoothing = 1e+308: outside the plausible range [1, 10000] 1"));
  EXPECT_THAT(err("tendon_force_upper = 1e308"), HasSubstr("defaults.tendon_force_upper = 1e+308: outside the plausible range [1, 100] 1"));
  EXPECT_THAT(err("final_time = [1e-300, 1e308]"),
              HasSubstr("defaults.final_time = [1e-300, 1e+308]: outside the plausible range [0.01, 10] s"));
  EXPECT_THAT(err("activation_lower = 0.999999"), HasSubstr("defaults.activation_lower = 0.999999: outside the plausible range [0, 0.5] 1"));
  EXPECT_THAT(err("tolerance = 1e-300"), HasSubstr("defaults.tolerance = 1e-300: outside the plausible range [1e-10, 1] 1"));
  EXPECT_THAT(err("max_wall_time = 1e308"), HasSubstr("defaults.max_wall_time = 1e+308: outside the plausible range"));
  EXPECT_THAT(err("weights = { metabolic = 1e308, activation = 1, joint_acceleration = 1, limit_torque = 1, slack = 1, arm_excitation = 1 }"),
              HasSubstr("defaults.weights.metabolic = 1e+308: outside the plausible range [0, 1e+09] 1"));
  EXPECT_THAT(err("bounds = { pelvis_height_factors = [0.5, 1e308] }"),
              HasSubstr("defaults.bounds.pelvis_height_factors = [0.5, 1e+308]: outside the plausible range [0.1, 3] 1"));
  EXPECT_THAT(err("bounds = { pelvis_ty = [0.5, 1000] }"), HasSubstr("defaults.bounds.pelvis_ty = [0.5, 1000]: outside the plausible range [0.05, 3] m"));
  EXPECT_THAT(err("bounds = { pelvis_height_guess = 93.85 }"), HasSubstr("pelvis_height_guess = 93.85: outside the plausible range [0.05, 3] m"));
  EXPECT_THAT(err("bounds = { pelvis_tilt_lower = -90 }"), HasSubstr("pelvis_tilt_lower = -90: outside the plausible range"));
  EXPECT_THAT(err("lock = { pelvis_list = 1e308 }"), HasSubstr("defaults.lock.pelvis_list = 1e+308: outside the plausible range [-100, 100] rad or m"));
  EXPECT_THAT(err("distances = [{ body1 = \"a\", body2 = \"b\", lower = 0.1, upper = 1e308 }]"),
              HasSubstr("upper = 1e+308: outside the plausible range [0, 5] m"));
  // The bounds are inclusive: the ends load.
  EXPECT_NO_THROW(parse_gait_study(gait_study("s", "a", "speed = 12.5\nactivation_lower = 0.5\nmetabolic_smoothing = 1\n"), f));
}

TEST(GaitStudyRanges, TheShippedStudyAndTheFuzzSeedsStillLoad) {
  const GaitStudy g = read_gait_study(fs::path(FOOTBENCH_SOURCE_DIR) / "experiments" / "gait2024.toml");
  EXPECT_GE(g.cases.size(), 10u);
  for (const auto& e : fs::directory_iterator(fs::path(FOOTBENCH_SOURCE_DIR) / "tests" / "fuzz" / "gait_study")) {
    std::ifstream in(e.path());
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NO_THROW(parse_gait_study(text, fs::path(FOOTBENCH_SOURCE_DIR) / "experiments" / e.path().filename())) << e.path();
  }
}

}  // namespace
}  // namespace footbench
