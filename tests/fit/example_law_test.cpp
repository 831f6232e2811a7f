// The worked example of a user law (src/laws/ligament_quadratic.hpp, registered in
// laws/registry.hpp; docs/validate-and-fit.md): it meets the registry's contract (looked up by
// name, defaults, range and unknown-parameter errors, double and Jet evaluation), the Ker
// experiment runs with it on every ligament by name, and the same law sampled as a table gives
// the same experiment.
#include <gtest/gtest.h>

#include <ceres/jet.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>

#include "fit/law_edits.hpp"
#include "fit_test_util.hpp"
#include "laws/registry.hpp"
#include "model/load_model.hpp"

namespace footbench {
namespace {

PathForceLaw make(const std::map<std::string, double>& p) {
  return make_path_force_law("LigamentQuadratic", p, "m.toml", "ligaments[LP1]");
}

double force(const PathForceLaw& law, double length, double slack, double area) {
  return path_force(law, length, slack, area);
}

TEST(UserLaw, QuadraticLigamentByNameWithDefaultAndOverride) {
  // l_s = 0.1 m, A = 1e-5 m^2, l = 0.11 m: strain 0.1, F = k A 0.01 = 10 N at k = 1e8 Pa.
  EXPECT_NEAR(force(make({}), 0.11, 0.1, 1e-5), 10.0, 1e-12);
  EXPECT_NEAR(force(make({{"k", 2e8}}), 0.11, 0.1, 1e-5), 20.0, 1e-12);
  // Slack and at the slack length: no force.
  EXPECT_EQ(force(make({}), 0.09, 0.1, 1e-5), 0.0);
  EXPECT_EQ(force(make({}), 0.1, 0.1, 1e-5), 0.0);
}

TEST(UserLaw, QuadraticLigamentParameterErrorsAreNamed) {
  try {
    make({{"c1", 1.0}});
    ADD_FAILURE() << "no error for an unknown parameter";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "m.toml: ligaments[LP1].parameters.c1 = 1: law LigamentQuadratic has no parameter 'c1' "
              "(it has: k)");
  }
  try {
    make({{"k", -1.0}});
    ADD_FAILURE() << "no error for k < 0";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ligaments[LP1].parameters.k = -1"), std::string::npos) << e.what();
  }
}

TEST(UserLaw, QuadraticLigamentJetDerivativeIsTheHandDerivative) {
  // F = k A e^2 = 1e8 * 1e-5 * 0.1^2 = 10 N and dF/dl = 2 k A e / l_s = 2 * 1e3 * 0.1 / 0.1
  // = 2000 N/m at l = 0.11 m (e = 0.1).
  using J = ceres::Jet<double, 1>;
  const LigamentQuadratic law(ParamValues{1e8});
  const J f = law.force(J(0.11, 0), 0.1, 1e-5);
  EXPECT_NEAR(f.a, 10.0, 1e-12);
  EXPECT_NEAR(f.v[0], 2000.0, 1e-9);
  // Just below slack both value and slope are 0 (the law is C1 at lambda = 1).
  const J g = law.force(J(0.0999, 0), 0.1, 1e-5);
  EXPECT_EQ(g.a, 0.0);
  EXPECT_EQ(g.v[0], 0.0);
}

// Ker intact (8 loads) with every ligament bundle given `law_text` (a --law PART=LAW[:...] value).
ExperimentResult run_ker_with(const std::string& law_text) {
  const Model nominal = load_model(default_model_path());
  const LawChoice c = parse_law_choice(law_text);
  const Experiment e = fit::apply_edits(fit::test::ker_intact_8_loads(), "PlantarFasciaNatali2010",
                                        fit::law_choice_edits(nominal, {c}));
  return run_experiment(e, RunSettings{});
}

constexpr double kUserK = 1e9;  // Pa: at 5 % strain 2.5 MPa, near the Gefen law's 3.9 MPa

// The registered law by name on every ligament bundle: Ker intact solves, and every bundle's
// force is the law's own value at its solved strain.
TEST(UserLaw, KerIntactRunsWithTheRegisteredQuadraticLawOnEveryBundle) {
  const ExperimentResult r = run_ker_with("ligaments=LigamentQuadratic:k=1e9");
  const CaseResult& cr = r.cases.at(0);
  ASSERT_EQ(cr.converged_count(), 8);
  const LigamentQuadratic law(ParamValues{kUserK});
  int stretched = 0;
  for (std::size_t i = 0; i < cr.rows.size(); ++i) {
    for (const PathForceElement& lig : cr.model->ligaments) {
      ASSERT_STREQ(law_name(lig.law), "LigamentQuadratic");
      const double strain = cr.rows[i].get("ligament_" + lig.name + "_strain_1");
      const double f = cr.rows[i].get("ligament_" + lig.name + "_force_N");
      // Same formula on the strain as printed (full precision): equal to rounding.
      EXPECT_NEAR(f, law.force(lig.slack_length * (1 + strain), lig.slack_length, lig.area),
                  1e-9 * (1 + std::abs(f)))
          << lig.name << " at " << cr.points[i].load << " N";
      stretched += strain > 0.001;
    }
  }
  EXPECT_GT(stretched, 20);  // bundles actually stretched in the comparison, not all slack
}

// The same law sampled as a stress-strain table (sigma = k (lambda - 1)^2, F = sigma A exactly as
// the table law multiplies) gives the same Ker curve as the compiled law.
TEST(UserLaw, TheLawSampledAsATableGivesTheSameKerCurve) {
  fit::test::TempDir tmp("user_law");
  const LigamentQuadratic law(ParamValues{kUserK});
  const std::filesystem::path table = tmp.path() / "quadratic.csv";
  {
    std::ofstream out(table);
    out << "# source: src/laws/ligament_quadratic.hpp, k = 1e9 Pa, sigma = F / A\n"
        << "strain_unitless,stress_Pa\n";
    char buf[64];
    for (int i = 0; i <= 3000; ++i) {  // strain 0 .. 0.3 every 1e-4
      const double e = 1e-4 * i;
      std::snprintf(buf, sizeof buf, "%.9g,%.17g\n", e, law.force(1.0 + e, 1.0, 1.0));
      out << buf;
    }
  }
  const ExperimentResult compiled = run_ker_with("ligaments=LigamentQuadratic:k=1e9");
  const ExperimentResult tabulated = run_ker_with("ligaments=TabulatedStressStrain:table=" + table.string());
  const CaseResult& a = compiled.cases.at(0);
  const CaseResult& b = tabulated.cases.at(0);
  ASSERT_EQ(a.converged_count(), 8);
  ASSERT_EQ(b.converged_count(), 8);
  for (const PathForceElement& lig : b.model->ligaments) ASSERT_STREQ(law_name(lig.law), "TabulatedStressStrain");
  double worst_force = 0, worst_elongation = 0;
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    for (const PathForceElement& lig : a.model->ligaments) {
      const std::string col = "ligament_" + lig.name + "_force_N";
      // PCHIP between rows 1e-4 apart: the value error of a quadratic is at most ~k h^2 / 8 =
      // 1.25 Pa, times A < 1e-4 m^2: < 1e-3 N per bundle.
      EXPECT_NEAR(b.rows[i].get(col), a.rows[i].get(col), 1e-3) << col << " at " << a.points[i].load << " N";
      worst_force = std::max(worst_force, std::abs(b.rows[i].get(col) - a.rows[i].get(col)));
    }
    // 1e-3 N on bundles stiffer than 1e4 N/m moves lengths by < 1e-7 m = 1e-4 mm.
    const double d = std::abs(b.rows[i].get("elongation_mm") - a.rows[i].get("elongation_mm"));
    EXPECT_LT(d, 1e-4) << "elongation at " << a.points[i].load << " N";
    worst_elongation = std::max(worst_elongation, d);
  }
  std::cout << "[ user law ] table vs compiled: largest bundle force difference " << worst_force
            << " N, largest elongation difference " << worst_elongation << " mm\n";
}

}  // namespace
}  // namespace footbench
