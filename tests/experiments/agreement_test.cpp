// Agreement of every simulated case with its digitised curve (loading branch, matched force;
// report/compare.hpp), against the tolerances stored in reference_data/*_loading.csv and
// *_loop.csv (tolerance_rms_<unit>, tolerance_max_<unit>; their tolerance_reason says what was
// measured and why the model is not expected to match better). These are regression guards, not
// claims of validity: the tolerances are the agreement measured on the nominal model, rounded up.
#include <gtest/gtest.h>

#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "experiment_runs.hpp"
#include "experiments/reference_data.hpp"

namespace footbench {
namespace {

const std::vector<std::string> kExperiments = {"ker1987", "yawar2021", "welte2018"};

// Fast: without running anything, every digitised loading curve is compared by at least one case
// of the experiment files, every case's reference exists, and every tolerance has been measured.
TEST(ReferenceCoverage, EveryDigitisedCurveIsComparedByACaseAndHasTolerances) {
  std::map<std::string, int> cases_per_curve;
  for (const std::string& name : kExperiments) {
    const Experiment e = load_experiment(experiment_path(name));
    for (const ExperimentCase& c : e.cases) {
      if (c.reference == "none") continue;
      EXPECT_NO_THROW(find_loading_reference(default_reference_data_dir(), c.reference))
          << name << "/" << c.name << " names reference " << c.reference;
      ++cases_per_curve[c.reference];
    }
  }
  int curves = 0;
  for (const ReferenceCurve& rc : read_reference_directory(default_reference_data_dir())) {
    if (rc.branch == ReferenceBranch::kUnloading) continue;
    ++curves;
    EXPECT_GT(cases_per_curve[rc.curve], 0) << rc.id << ": no experiment case is compared with it";
    EXPECT_TRUE(rc.tolerance_rms.has_value()) << rc.id << ": tolerance_rms is TBD";
    EXPECT_TRUE(rc.tolerance_max.has_value()) << rc.id << ": tolerance_max is TBD";
    EXPECT_EQ(rc.tolerance_reason.find("TBD"), std::string::npos) << rc.id;
  }
  EXPECT_EQ(curves, 9);  // Ker a, c, d, e, f; Yawar 0, 15; Welte -30, +30
}

// Slow: run the experiment and check every case with a reference against its tolerances. A case
// whose comparison fails (too little overlap, no converged points) fails the test.
void check_agreement(const std::string& name) {
  const ExperimentResult& er = test::experiment_run(name);
  const auto dir = default_reference_data_dir();
  const nlohmann::json ex = compare_experiment(er, dir);
  int compared = 0;
  for (const nlohmann::json& c : ex["cases"]) {
    const std::string reference = c["reference"];
    if (reference == "none") continue;
    const std::string label = name + "/" + c["name"].get<std::string>() + " vs " + reference;
    EXPECT_EQ(c["failed"].get<int>(), 0) << label << ": failed load points";
    if (!c.contains("agreement")) {
      ADD_FAILURE() << label << ": no agreement: " << c.value("agreement_error", std::string("?"));
      continue;
    }
    const ReferenceCurve rc = find_loading_reference(dir, reference);
    if (!rc.tolerance_rms || !rc.tolerance_max) {
      ADD_FAILURE() << label << ": tolerances of " << rc.id << " are TBD";
      continue;
    }
    const double rms = c["agreement"]["rms"], max_abs = c["agreement"]["max_abs"];
    EXPECT_LE(rms, *rc.tolerance_rms) << label << " (" << rc.deformation_unit << ")";
    EXPECT_LE(max_abs, *rc.tolerance_max) << label << " (" << rc.deformation_unit << ")";
    std::cout << "[ agreement ] " << label << ": rms " << rms << " (tolerance " << *rc.tolerance_rms
              << "), max " << max_abs << " (tolerance " << *rc.tolerance_max << ") "
              << rc.deformation_unit << "\n";
    ++compared;
  }
  EXPECT_GT(compared, 0);
}

TEST(SlowAgreement, Ker1987EveryCaseWithinItsReferenceTolerance) { check_agreement("ker1987"); }
TEST(SlowAgreement, Yawar2021EveryCaseWithinItsReferenceTolerance) { check_agreement("yawar2021"); }
TEST(SlowAgreement, Welte2018EveryCaseWithinItsReferenceTolerance) { check_agreement("welte2018"); }

}  // namespace
}  // namespace footbench
