// A law without compiling: a stress-strain table (CSV) plugged in where a named law is, through
// the same --law translation as validate and fit (TabulatedStressStrain, docs/laws.md).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "fit/validate.hpp"
#include "fit_test_util.hpp"
#include "laws/plantar_fascia_natali2010.hpp"
#include "model/load_model.hpp"

namespace footbench::fit {
namespace {

using test::TempDir;

// Natali 2010 (defaults) sampled as the effective engineering stress F / A0 that the tabulated
// law multiplies by A0: the law's own area change and smooth slack step are folded into the
// numbers, so the table reproduces the force of this fascia (slack length l_s) exactly at the
// rows. Rows from strain 0 (F = 0 there: sigma(1) = 0) to 0.2 every 1e-4 (2001 rows).
void write_natali_table(const std::filesystem::path& file, double slack_length) {
  const PlantarFasciaNatali2010 natali(ParamValues{14.449e6, 254.02e6, 10.397, 0.4, 4000.0, 1.1});
  std::ofstream out(file);
  out << "# source: PlantarFasciaNatali2010 defaults, F(l_s (1 + strain)) / A0 with l_s = "
      << slack_length << " m (tests/fit/tabulated_law_test.cpp)\n"
      << "strain_unitless,stress_Pa\n";
  char buf[64];
  for (int i = 0; i <= 2000; ++i) {
    const double e = 1e-4 * i;
    const double area = 1.0;  // stress = force per unit initial area
    std::snprintf(buf, sizeof buf, "%.9g,%.17g\n", e, natali.force(slack_length * (1 + e), slack_length, area));
    out << buf;
  }
}

TEST(TabulatedLaw, NataliSampledAsATableReproducesNataliKerIntact) {
  TempDir tmp("tab_natali");
  const Model nominal = load_model(default_model_path());
  ASSERT_STREQ(law_name(nominal.plantar_fascia()->law), "PlantarFasciaNatali2010");
  const std::filesystem::path table = tmp.path() / "natali.csv";
  write_natali_table(table, nominal.plantar_fascia()->slack_length);

  const Experiment ker = test::ker_intact_8_loads();
  const LawChoice choice =
      parse_law_choice("plantar_fascia=TabulatedStressStrain:table=" + table.string());
  const Experiment tab = apply_edits(ker, "PlantarFasciaNatali2010", law_choice_edits(nominal, {choice}));
  const ExperimentResult a = run_experiment(ker, RunSettings{});
  const ExperimentResult b = run_experiment(tab, RunSettings{});
  ASSERT_STREQ(law_name(b.cases[0].model->plantar_fascia()->law), "TabulatedStressStrain");

  const CaseResult& ca = a.cases[0];
  const CaseResult& cb = b.cases[0];
  ASSERT_EQ(ca.converged_count(), 8);
  ASSERT_EQ(cb.converged_count(), 8);
  double max_strain = 0, max_diff = 0;
  for (std::size_t i = 0; i < ca.rows.size(); ++i) {
    max_strain = std::max(max_strain, ca.rows[i].get("plantar_fascia_strain_1"));
    max_diff = std::max(max_diff, std::abs(ca.rows[i].get("elongation_mm") - cb.rows[i].get("elongation_mm")));
    // Fascia force: the PCHIP error between rows 1e-4 apart of this smooth curve is below
    // 1e-6 relative; the only other difference is below slack, where the table gives 0 and
    // Natali a compressive force of at most ~0.5 N (sigma < 0 times the step, which is ~0.1 at
    // slack). Tolerance 1 N + 1e-4 relative (the fascia carries up to ~2.5 kN).
    const double fa = ca.rows[i].get("plantar_fascia_force_N"), fb = cb.rows[i].get("plantar_fascia_force_N");
    EXPECT_NEAR(fb, fa, 1.0 + 1e-4 * std::abs(fa)) << "load " << ca.points[i].load << " N";
  }
  // The table covers every strain the Ker loads reach (no extrapolation in this comparison).
  EXPECT_LT(max_strain, 0.2);
  EXPECT_GT(max_strain, 0.01);
  // Elongation: 0.01 mm, a hundredth of the smallest difference the report prints (3 decimals
  // are shown, Ker's data scatter by ~0.2 mm); measured 0.0003 mm or less when written.
  EXPECT_LT(max_diff, 0.01) << "largest elongation difference " << max_diff << " mm";
}

TEST(TabulatedLaw, MalformedTableIsANamedErrorBeforeAnySolve) {
  TempDir tmp("tab_bad");
  const std::filesystem::path table = tmp.path() / "bad.csv";
  std::ofstream(table) << "strain_unitless,stress_Pa\n0,0\n0.01,2e6\n0.02,1e6\n";
  ValidateRequest req;
  req.experiment_files = {experiment_path("ker1987")};
  req.laws = {parse_law_choice("plantar_fascia=TabulatedStressStrain:table=" + table.string())};
  req.out_dir = tmp.path() / "out";
  req.figure = false;
  std::string message;
  try {
    run_validate(req);
  } catch (const InputError& e) {
    message = e.what();
  }
  // The reader's message names the file, the row and the rule (laws/law_table.hpp).
  EXPECT_NE(message.find(table.string()), std::string::npos) << message;
  EXPECT_NE(message.find("row 3"), std::string::npos) << message;
  EXPECT_NE(message.find("non-decreasing"), std::string::npos) << message;
  // Nothing was solved: no results were written.
  EXPECT_FALSE(std::filesystem::exists(req.out_dir / "validate.json"));
}

TEST(TabulatedLaw, WrongHeaderIsANamedError) {
  TempDir tmp("tab_header");
  const std::filesystem::path table = tmp.path() / "force.csv";
  std::ofstream(table) << "strain_unitless,force_N\n0,0\n0.01,20\n";
  StudySettings s;
  const Model nominal = load_model(default_model_path());
  const LawChoice c = parse_law_choice("spring=TabulatedStressStrain:table=" + table.string());
  std::string message;
  try {
    load_edited_model(s, law_choice_edits(nominal, {c}));
  } catch (const InputError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find(table.string()), std::string::npos) << message;
  EXPECT_NE(message.find("stress_Pa"), std::string::npos) << message;
}

}  // namespace
}  // namespace footbench::fit
