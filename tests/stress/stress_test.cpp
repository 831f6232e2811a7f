// The stress tier: `run all` with the physical parameters perturbed by up to +-30 % (perturbation.hpp,
// fixed seeds 1..kRuns). Every point must be converged with small residuals, finite outputs and a
// free-body check that holds, or failed with a reason; a perturbed model may also be refused by
// name (an InputError: a parameter left its declared range). Never silently wrong.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>

#include "experiments/runner.hpp"
#include "io/input_error.hpp"
#include "model/load_model.hpp"
#include "perturbation.hpp"

namespace footbench {
namespace {

constexpr int kRuns = 200;     // seeds 1..kRuns, in kBatches tests (run in parallel by ctest)
constexpr int kBatches = 8;
constexpr double kFraction = 0.30;
constexpr double kTendonFraction = 0.03;

struct Tally {
  int runs = 0, refused = 0, points = 0, converged = 0, failed = 0;
  std::map<std::string, int> failure_reasons;  // reason class -> points
  std::map<std::string, int> refusal_reasons;
};

// The reason without its numbers: "residual above tolerance: row N = X (NO_CONVERGENCE: ...)"
// -> its first clause, for the tally.
std::string reason_class(const std::string& status) {
  std::string s = status.substr(0, status.find(':'));
  if (s == "gave up after 2001 LM iterations (the point's budget)" || s.starts_with("gave up after"))
    s = status.substr(0, status.find(':', status.find(':') + 1));
  return s;
}

void check_run(std::uint32_t seed, const std::vector<Experiment>& experiments, const Model& nominal,
               Tally& t) {
  RunSettings rs;
  rs.model_file = default_model_path();
  rs.model_overrides = test::perturbed_overrides(nominal, seed, kFraction, kTendonFraction);
  rs.threads = 1;
  ++t.runs;
  for (const Experiment& e : experiments) {
    ExperimentResult er;
    try {
      er = run_experiment(e, rs);
    } catch (const InputError& err) {
      ++t.refused;
      ++t.refusal_reasons[err.key() + ": " + err.rule().substr(0, 60)];
      return;
    }
    for (const CaseResult& cr : er.cases) {
      const double bw = cr.model->static_test.body_weight();
      for (std::size_t i = 0; i < cr.points.size(); ++i) {
        const PointResult& p = cr.points[i];
        const OutputRow& row = cr.rows[i];
        const std::string where = "seed " + std::to_string(seed) + " " + e.name + "/" +
                                  cr.experiment_case->name + " at " + number_text(p.load) + " N";
        ++t.points;
        if (!p.converged) {
          ++t.failed;
          ++t.failure_reasons[reason_class(p.status)];
          EXPECT_FALSE(p.status.empty()) << where;
          EXPECT_NE(p.status, "converged") << where;
          continue;
        }
        ++t.converged;
        EXPECT_EQ(p.status, "converged") << where;
        for (const auto& [name, v] : row.columns) EXPECT_TRUE(std::isfinite(v)) << where << ": " << name << " = " << v;
        // The solver's acceptance (static_solver.cpp check()), re-read from the row.
        EXPECT_LE(row.get("residual_max_N"), 1e-6 * std::max(1.0, p.load / 1000.0)) << where;
        EXPECT_LE(row.get("residual_max_Nm"), 1e-6) << where;
        // Independent of the solver: the whole chain carries load + weight (vertical balance, same
        // tolerance as the tibia row), and every balance by virtual work (finite differences,
        // h = 1e-6: 1e-5 N m as in the nominal test, plus 1e-8 of the load for the differencing
        // error of the stiffer perturbed tissues).
        EXPECT_LE(std::abs(row.get("free_body_vertical_N")), 1e-6 * std::max(1.0, p.load / 1000.0)) << where;
        EXPECT_LE(row.get("free_body_max_Nm"), 1e-5 + 1e-8 * p.load) << where;
        EXPECT_GT(bw, 0) << where;
      }
    }
  }
}

class SlowStress : public ::testing::TestWithParam<int> {};

TEST_P(SlowStress, PerturbedParametersConvergeOrFailWithAReason) {
  const Model nominal = load_model(default_model_path());
  const std::vector<Experiment> experiments = {load_experiment(experiment_path("ker1987")),
                                               load_experiment(experiment_path("yawar2021")),
                                               load_experiment(experiment_path("welte2018"))};
  Tally t;
  for (int seed = 1 + GetParam(); seed <= kRuns; seed += kBatches)
    check_run(static_cast<std::uint32_t>(seed), experiments, nominal, t);
  std::cout << "stress batch " << GetParam() << ": " << t.runs << " runs, " << t.refused << " refused, "
            << t.points << " points, " << t.converged << " converged, " << t.failed << " failed\n";
  for (const auto& [r, n] : t.failure_reasons) std::cout << "  failed " << n << ": " << r << "\n";
  for (const auto& [r, n] : t.refusal_reasons) std::cout << "  refused " << n << ": " << r << "\n";
}

INSTANTIATE_TEST_SUITE_P(Batches, SlowStress, ::testing::Range(0, kBatches));

}  // namespace
}  // namespace footbench
