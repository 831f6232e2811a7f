// Study files (sweep/study.hpp) and their planning (sweep/plan.hpp): what a good file gives, and
// a named error "FILE: KEY = VALUE: RULE" for every kind of bad one.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "io/input_error.hpp"
#include "sweep/plan.hpp"
#include "sweep/study.hpp"

namespace footbench::sweep {
namespace {

using ::testing::HasSubstr;

const std::string kHead = R"(format = "footbench-study-1"
name = "t"
[task]
command = "run"
experiment = "ker1987"
)";

Study parse(const std::string& body) { return parse_study(kHead + body, "s.toml"); }

std::string error_of(const std::string& text, bool plan = false) {
  try {
    const Study s = parse_study(text, "s.toml");
    if (plan) make_plan(s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SweepStudy, GridOverARangeAndValues) {
  const Study s = parse(R"(
[sampling]
method = "grid"
[[parameters]]
name = "area"
unit = "m2"
set = "plantar_fascia.area"
range = [3.5e-5, 1.4e-4]
levels = 3
distribution = "log_uniform"
[[parameters]]
name = "lock"
unit = "1"
set = "coordinates[mtj_angle_r].locked"
values = [false, true]
)");
  EXPECT_EQ(s.task_count(), 6u);
  EXPECT_EQ(s.parameters[0].column(), "area_m2");
  const Plan p = make_plan(s);
  ASSERT_EQ(p.tasks.size(), 6u);
  EXPECT_EQ(p.tasks[0].edits.set, (std::vector<std::string>{"plantar_fascia.area=3.5e-05",
                                                            "coordinates[mtj_angle_r].locked=false"}));
  EXPECT_EQ(p.tasks[5].edits.set[0], "plantar_fascia.area=0.00014");
  EXPECT_EQ(p.tasks[5].values[1].label, "true");
  EXPECT_FALSE(p.tasks[5].values[1].numeric);
}

TEST(SweepStudy, WildcardKeysAndLawParametersBecomeOverridesAndLawChoices) {
  const Study s = parse(R"(
[sampling]
method = "list"
[[parameters]]
name = "shift"
unit = "1"
set = "muscles[*].passive_shift"
values = [0.85]
[[parameters]]
name = "lp_c1"
unit = "Pa"
law = "long_plantar.c1"
values = [9e6]
[[parameters]]
name = "lp_c2"
unit = "1"
law = "long_plantar.c2"
values = [8.5]
)");
  const Plan p = make_plan(s);
  ASSERT_EQ(p.tasks.size(), 1u);
  ASSERT_EQ(p.parameters[0].set_keys.size(), 13u);  // every muscle of the nominal model
  EXPECT_EQ(p.parameters[0].set_keys[0], "muscles[med_gas_r].passive_shift");
  EXPECT_EQ(p.tasks[0].edits.set[0], "muscles[med_gas_r].passive_shift=0.85");
  // Both parameters of the part in one choice, with the model's law of the part.
  EXPECT_EQ(p.tasks[0].edits.laws,
            (std::vector<std::string>{"long_plantar=LigamentGefen2002ExponentialLinear:c1=9e+06,c2=8.5"}));
}

TEST(SweepStudy, SaltelliTaskCountAndRows) {
  const Study s = parse(R"(
[sampling]
method = "saltelli"
samples = 4
seed = 3
[[parameters]]
name = "a"
unit = "m2"
set = "plantar_fascia.area"
range = [5e-5, 1e-4]
[[parameters]]
name = "k"
unit = "N_per_m2"
set = "contact_spheres[heel_r].parameters.stiffness"
range = [5e6, 2e7]
distribution = "log_uniform"
)");
  const Plan p = make_plan(s);
  ASSERT_EQ(p.tasks.size(), 16u);  // 4 (2 + 2)
  ASSERT_TRUE(p.tasks[7].saltelli);
  EXPECT_EQ(p.tasks[7].saltelli->base_row, 1u);
  EXPECT_EQ(p.tasks[7].saltelli->matrix, 3u);
  EXPECT_EQ(saltelli_matrix_name(p, 3), "AB_k");
  for (const PlannedTask& t : p.tasks) {
    EXPECT_GE(t.values[1].number, 5e6);
    EXPECT_LE(t.values[1].number, 2e7);
  }
  // Same seed, same plan.
  const Plan q = make_plan(s);
  EXPECT_EQ(q.tasks[11].values[0].text, p.tasks[11].values[0].text);
}

TEST(SweepStudy, NamedErrors) {
  const std::string grid = "[sampling]\nmethod = \"grid\"\n[[parameters]]\nname = \"a\"\nunit = \"m2\"\n";
  EXPECT_EQ(error_of(kHead + "[sampling]\nmethod = \"grids\"\n"),
            "s.toml: sampling.method = \"grids\": must be list, grid, random, latin_hypercube or saltelli");
  EXPECT_EQ(error_of(kHead + grid + "set = \"plantar_fascia.area\"\nrange = [2e-5, 1e-5]\nlevels = 2\n"),
            "s.toml: parameters[a].range = [2e-05, 1e-05]: must be [lo, hi] with lo < hi");
  EXPECT_EQ(error_of(kHead + grid + "set = \"plantar_fascia.area\"\nrange = [0, 1e-5]\nlevels = 2\n"
                                    "distribution = \"log_uniform\"\n"),
            "s.toml: parameters[a].range = [0, 1e-05]: log_uniform needs lo > 0");
  EXPECT_EQ(error_of(kHead + grid + "set = \"plantar_fascia.area\"\nlaw = \"spring.c1\"\nvalues = [1]\n"),
            "s.toml: parameters[a].law = \"spring.c1\": give either set (model key paths) or law (PART.NAME), not both");
  EXPECT_EQ(error_of(kHead + grid + "set = \"plantar_fascia.area\"\nvalues = [1]\ncolour = 1\n"),
            "s.toml: parameters[a].colour: unknown key (allowed: name, unit, set, law, values, range, levels, distribution)");
  EXPECT_EQ(error_of(kHead + "[sampling]\nmethod = \"saltelli\"\nsamples = 1\n"),
            "s.toml: sampling.samples = 1: must be an integer from 2 to 100000");
  EXPECT_EQ(error_of(kHead + "[sampling]\nmethod = \"random\"\nsamples = 3\n[[parameters]]\nname = \"a\"\n"
                             "unit = \"m2\"\nset = \"plantar_fascia.area\"\nvalues = [1]\n"),
            "s.toml: parameters[a].values = [1]: method random samples a range: give range = [lo, hi]");
  EXPECT_THAT(error_of(kHead + "[sampling]\nmethod = \"grid\"\n[[parameters]]\nname = \"a\"\nunit = \"1\"\n"
                             "set = \"x\"\nrange = [0, 1]\nlevels = 200000\n"),
              HasSubstr("parameters[a].levels = 200000: must be an integer from 2 to 100000"));
  EXPECT_EQ(error_of(R"(format = "footbench-study-1"
name = "t"
[task]
command = "gait"
)"),
            "s.toml: task.command = \"gait\": must be run, validate or gait_predict");
  EXPECT_EQ(error_of(R"(format = "footbench-study-1"
name = "t"
[task]
command = "run"
experiments = ["ker1987"]
)"),
            "s.toml: task.experiments: unknown key (allowed: command, experiment, model, set, laws, case_set, threads)");
  // Two parameters with the same column; list values of unequal length.
  EXPECT_THAT(error_of(kHead + "[sampling]\nmethod = \"list\"\n[[parameters]]\nname = \"a\"\nunit = \"1\"\nset = \"x\"\n"
                             "values = [1, 2]\n[[parameters]]\nname = \"b\"\nunit = \"1\"\nset = \"y\"\nvalues = [1]\n"),
              HasSubstr("parameters[b].values = 1 values: method list pairs the i-th values of every parameter"));
}

TEST(SweepStudy, NamedErrorsThatNeedTheModel) {
  const std::string list = "[sampling]\nmethod = \"list\"\n[[parameters]]\nname = \"a\"\nunit = \"1\"\n";
  EXPECT_EQ(error_of(kHead + list + "set = \"plantar_fascia.areas\"\nvalues = [1e-5]\n", true),
            "s.toml: task 00000 (a_1 = 1e-05): " FOOTBENCH_SOURCE_DIR
            "/models/dhondt2024_4seg.toml: plantar_fascia.areas = 1e-05: --set: plantar_fascia has no key 'areas'");
  EXPECT_THAT(error_of(kHead + list + "set = \"plantar_fascia.area\"\nvalues = [1e-5, -1e-5]\n", true),
              HasSubstr("s.toml: task 00001 (a_1 = -1e-05): "));
  EXPECT_EQ(error_of(kHead + list + "law = \"long_plantar.c9\"\nvalues = [1]\n", true),
            "s.toml: parameters[a].law = \"long_plantar.c9\": unknown parameter \"c9\" of "
            "LigamentGefen2002ExponentialLinear (law of LongPlantar1_r; its numeric parameters: c1, c2, c3, lambda_lin)");
  EXPECT_EQ(error_of(kHead + list + "law = \"long_plantar.c1\"\nvalues = [-1]\n", true),
            "s.toml: parameters[a].law = \"long_plantar.c1\": bounds [-1, -1] leave the admissible range of "
            "LigamentGefen2002ExponentialLinear.c1 (>= 0, <= inf)");
  EXPECT_EQ(error_of(kHead + list + "law = \"tendon.c1\"\nvalues = [1]\n", true),
            "s.toml: parameters[a].law = \"tendon.c1\": unknown part \"tendon\" (known: plantar_fascia, "
            "long_plantar, short_plantar, spring, other, ligaments, contact)");
  EXPECT_THAT(error_of(kHead + list + "set = \"frogs[*].size\"\nvalues = [1]\n", true),
              HasSubstr("s.toml: parameters[a].set = \"frogs[*].size\": frogs is not a non-empty array of tables"));
  EXPECT_THAT(error_of(R"(format = "footbench-study-1"
name = "t"
[task]
command = "run"
experiment = "kerr1987"
[sampling]
method = "list"
[[parameters]]
name = "a"
unit = "1"
set = "plantar_fascia.area"
values = [1e-5]
)",
                       true),
              HasSubstr("s.toml: task.experiment = \"kerr1987\": no experiment of that name"));
}

}  // namespace
}  // namespace footbench::sweep
