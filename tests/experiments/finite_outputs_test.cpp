// No NaN or inf in a converged row (experiments/runner.cpp): a solved point whose measure cannot
// be computed becomes failed, with the reason. Welte's normalised compression is undefined when a
// case has no converged load up to compression_max_load_bw (no first navicular height) or when its
// group's navicular does not drop (largest drop 0); Yawar's displacement when its reference case
// has no converged point. The CSV writer refuses a converged row with a non-finite value.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "experiments/runner.hpp"
#include "../temp_path.hpp"

namespace footbench {
namespace {

// A Welte experiment with the given compression_max_load_bw and one case at `loads`.
std::string welte(const std::string& max_bw, const std::string& loads) {
  return R"(format = "footbench-experiment-1"
name = "welte2018"
title = "Welte, cut down"
source = "test"
measure = "compression"
compression_max_load_bw = )" + max_bw + R"(
[defaults]
plantar_fascia_law = "PlantarFasciaNatali2010"
activation = 0.01
normalisation_group = "g"
[[cases]]
name = "toe_minus30"
label = "t"
reference = "none"
toe_angle_deg = -30.0
loads_N = )" + loads + "\n";
}

ExperimentResult run(const std::string& text) {
  RunSettings s;
  s.threads = 1;
  return run_experiment(load_experiment_from_string(text, "test.toml"), s);
}

void expect_no_converged_non_finite(const ExperimentResult& r) {
  for (const CaseResult& cr : r.cases)
    for (std::size_t i = 0; i < cr.rows.size(); ++i)
      if (cr.points[i].converged) {
        for (const auto& [name, v] : cr.rows[i].columns) EXPECT_TRUE(std::isfinite(v)) << name;
      }
}

TEST(FiniteOutputs, WelteGroupWithoutADropFailsItsPointsWithTheReason) {
  // One load per case: the drop from the first load is 0, so the group's largest drop is 0 and the
  // normalised compression 0 / 0.
  const ExperimentResult r = run(welte("1.0", "[100]"));
  const PointResult& p = r.cases[0].points[0];
  EXPECT_FALSE(p.converged);
  EXPECT_EQ(p.status, "compression_norm_1 undefined: the navicular of normalisation group g does not "
                      "drop up to 1 BW (largest drop 0 mm)");
  expect_no_converged_non_finite(r);
}

TEST(FiniteOutputs, WelteCaseWithoutALoadUpToTheLimitFailsItsPoints) {
  // compression_max_load_bw = 0.01 BW = 6.1 N, below every load: no first navicular height.
  const ExperimentResult r = run(welte("0.01", "[100, 200]"));
  for (const PointResult& p : r.cases[0].points) {
    EXPECT_FALSE(p.converged);
    EXPECT_EQ(p.status, "compression_norm_1 undefined: no converged load up to 0.01 BW in this case to "
                        "measure the navicular drop from");
  }
  expect_no_converged_non_finite(r);
}

TEST(FiniteOutputs, YawarCaseWhoseReferenceCaseFailedFailsItsPoints) {
  // The reference case carries only 1 MN (beyond the tibia's height bound): no highest ankle.
  const ExperimentResult r = run(R"(format = "footbench-experiment-1"
name = "yawar2021"
title = "Yawar, cut down"
source = "test"
measure = "displacement"
[defaults]
plantar_fascia_law = "PlantarFasciaNatali2010"
removed_muscles = ["FDB_r"]
displacement_reference_case = "toe0"
[[cases]]
name = "toe0"
label = "t0"
reference = "none"
loads_N = [1e6]
[[cases]]
name = "toe15"
label = "t15"
reference = "none"
toe_angle_deg = 15.0
loads_N = [100, 200]
)");
  ASSERT_EQ(r.cases.size(), 2u);
  EXPECT_FALSE(r.cases[0].points[0].converged);
  for (const PointResult& p : r.cases[1].points) {
    EXPECT_FALSE(p.converged);
    EXPECT_EQ(p.status, "displacement_mm undefined: the displacement reference case toe0 has no converged point");
  }
  expect_no_converged_non_finite(r);
}

TEST(FiniteOutputs, TheWriterRefusesAConvergedRowWithANonFiniteValue) {
  ExperimentResult r = run(welte("1.0", "[100, 200]"));
  ASSERT_TRUE(r.cases[0].points[1].converged) << r.cases[0].points[1].status;
  r.cases[0].rows[1].columns[3].second = std::nan("");
  const std::filesystem::path dir = test::process_temp_path("footbench_finite_writer");
  EXPECT_THROW(write_case_csvs(r, dir), std::logic_error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace footbench
