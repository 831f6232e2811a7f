// Cases solved in parallel (RunSettings::threads, `run --threads`) give exactly the results of one
// thread: the cases share only the immutable model and the experiment, and each solve is
// deterministic. This is also one of the tests the ThreadSanitizer build runs
// (scripts/test_sanitizers.sh), so it uses more threads than cases to make them overlap.
#include <gtest/gtest.h>

#include <string>

#include "experiments/runner.hpp"

namespace footbench {
namespace {

// The experiment with every case cut to its first `n` loads (each case still a sweep of solves).
Experiment first_loads(const std::string& name, std::size_t n) {
  Experiment e = load_experiment(experiment_path(name));
  for (ExperimentCase& c : e.cases)
    if (c.loads.size() > n) c.loads.resize(n);
  return e;
}

void expect_same_results(const ExperimentResult& a, const ExperimentResult& b) {
  ASSERT_EQ(a.cases.size(), b.cases.size());
  for (std::size_t i = 0; i < a.cases.size(); ++i) {
    const CaseResult& ca = a.cases[i];
    const CaseResult& cb = b.cases[i];
    const std::string& name = ca.experiment_case->name;
    EXPECT_EQ(name, cb.experiment_case->name);
    ASSERT_EQ(ca.points.size(), cb.points.size()) << name;
    ASSERT_EQ(ca.rows.size(), cb.rows.size()) << name;
    for (std::size_t p = 0; p < ca.points.size(); ++p) {
      EXPECT_EQ(ca.points[p].converged, cb.points[p].converged) << name << " point " << p;
      ASSERT_EQ(ca.rows[p].columns.size(), cb.rows[p].columns.size()) << name << " point " << p;
      for (std::size_t k = 0; k < ca.rows[p].columns.size(); ++k) {
        const auto& [column, va] = ca.rows[p].columns[k];
        const double vb = cb.rows[p].columns[k].second;
        EXPECT_EQ(column, cb.rows[p].columns[k].first);
        if (column.ends_with("_ms")) continue;  // solve times
        // Bit for bit (NaN, which a failed point may carry, equals NaN here).
        EXPECT_TRUE(va == vb || (va != va && vb != vb)) << name << " point " << p << " " << column
                                                         << ": " << va << " vs " << vb;
      }
    }
  }
}

TEST(ParallelRuns, ThreadsGiveTheResultsOfOneThread) {
  for (const std::string name : {"ker1987", "yawar2021", "welte2018"}) {
    SCOPED_TRACE(name);
    const Experiment e = first_loads(name, 3);
    RunSettings one;
    one.threads = 1;
    RunSettings many;
    many.threads = static_cast<int>(e.cases.size()) + 2;  // as many threads as cases (capped)
    const ExperimentResult a = run_experiment(e, one);
    const ExperimentResult b = run_experiment(e, many);
    for (const CaseResult& c : a.cases) EXPECT_GT(c.converged_count(), 0) << c.experiment_case->name;
    expect_same_results(a, b);
  }
}

}  // namespace
}  // namespace footbench
