// Fig 2 from a results folder in the documented format (tests/plot/plot_fixture.hpp) and the
// project's reference curves (reference_data/, read by src/experiments/reference_data.hpp).
#include <gtest/gtest.h>

#include <regex>

#include "io/input_error.hpp"
#include "plot/fig2.hpp"
#include "plot_fixture.hpp"

namespace footbench::plot {
namespace {
using namespace footbench::plot::testing;

// The Fig 2 results folder and its data, made once for the tests of this file.
class Fig2Results : public ::testing::Test {
 protected:
  // Fig 2 is drawn once for the tests that look at its files.
  static void SetUpTestSuite() {
    tmp_ = new TempDir("fig2");
    write_fixture_results(tmp_->path() / "results");
    draw_fig2(load_fig2_data(results()), nullptr, fig2_out());
  }
  static OutputPaths fig2_out() { return output_paths((plots() / "fig2.png").string(), ""); }
  static void TearDownTestSuite() {
    delete tmp_;
    tmp_ = nullptr;
  }
  static fs::path results() { return tmp_->path() / "results"; }
  static fs::path plots() { return tmp_->path() / "plots"; }
  static TempDir* tmp_;
};
TempDir* Fig2Results::tmp_ = nullptr;

std::size_t total_failed(const Panel& p) {
  std::size_t n = 0;
  for (const auto& s : p.sims) n += s.failed;
  return n;
}

// The plot command of one panel of a generated script (with its continuation lines).
std::string panel_plot_command(const std::string& script, const std::string& letter) {
  const auto start = script.find("# ---- panel " + letter);
  if (start == std::string::npos) return "";
  auto at = script.find("\nplot ", start);
  if (at == std::string::npos) return "";
  ++at;
  std::string cmd;
  while (at < script.size()) {
    const auto nl = script.find('\n', at);
    const std::string line = script.substr(at, nl - at);
    cmd += line + "\n";
    if (line.empty() || line.back() != '\\' || nl == std::string::npos) break;
    at = nl + 1;
  }
  return cmd;
}

TEST_F(Fig2Results, KerCasesKeepTheirConditionsVariantsAndFailedPoints) {
  const Fig2Data d = load_fig2_data(results());
  ASSERT_EQ(d.ker.sims.size(), 7u);
  // Files in name order; the two intact runs share Ker a's colour, the compliant one its marker.
  EXPECT_EQ(d.ker.sims[0].source, "ker1987/a_intact_natali.csv");
  EXPECT_EQ(d.ker.sims[0].condition, "ker1987_a_intact");
  EXPECT_EQ(d.ker.sims[1].condition, "ker1987_a_intact");
  EXPECT_EQ(d.ker.sims[0].variant, "");
  EXPECT_EQ(d.ker.sims[1].variant, "compliant fascia");
  EXPECT_EQ(d.ker.variants, (std::vector<std::string>{"", "compliant fascia"}));
  ASSERT_EQ(d.ker.conditions.size(), 6u);  // a, fascia-removed (no experiment), c, d, e, f
  EXPECT_EQ(d.ker.conditions[0].label, "Ker a");
  EXPECT_EQ(d.ker.conditions[1].key, "case c_fascia_removed");
  // 24 loads in run 1 (0:50:300, 400:100:900, 1000:200:3000: 7 + 6 + 11), all converged.
  EXPECT_EQ(d.ker.sims[0].x.size(), 24u);
  EXPECT_EQ(d.ker.sims[0].failed, 0u);
  // Run 5 has 18 loads (0, 20, 40, 50:50:300, 400:100:900, 1000:200:1400), 2 failed: 16 drawn.
  EXPECT_EQ(d.ker.sims[4].total, 18u);
  EXPECT_EQ(d.ker.sims[4].failed, 2u);
  EXPECT_EQ(d.ker.sims[4].x.size(), 16u);
  EXPECT_EQ(total_failed(d.ker) + total_failed(d.yawar) + total_failed(d.welte), kFixtureFailed);
  EXPECT_EQ(d.ker.sims[3].structures.size(), 5u);
}

TEST_F(Fig2Results, KerLoopsAreScaledAsInThePaper) {
  const Fig2Data d = load_fig2_data(results());
  ASSERT_EQ(d.ker.experiments.size(), 5u);  // a, c, d, e, f (b is not digitised)
  const ExperimentLoop& a = d.ker.experiments[0];
  EXPECT_EQ(a.id, "ker1987_a_intact");
  EXPECT_EQ(a.label, "Ker a");
  // 40 loading + 43 unloading points (shared/reference_data/README.md).
  ASSERT_EQ(a.x.size(), 83u);
  // First loading point 1.164195973 mm, 0.026361393 kN; scaled x*sqrt(65/85) - 1, y*65/85.
  // Tolerance 1e-12: double rounding of two products only.
  EXPECT_NEAR(a.x.front(), 1.164195973 * std::sqrt(65.0 / 85.0) - 1.0, 1e-12);
  EXPECT_NEAR(a.y.front(), 0.026361393 * 65.0 / 85.0, 1e-12);
  // Loading end point after scaling: 6.726 mm at 2.881 kN (reference_data/README.md).
  EXPECT_NEAR(a.x[39], 6.726, 5e-4);
  EXPECT_NEAR(a.y[39], 2.881, 5e-4);
  // The unloading branch comes back reversed: the loop ends at its low-force end.
  EXPECT_LT(a.y.back(), 0.1);
  // Ker e is one digitised loop of 21 rows, drawn as it is.
  EXPECT_EQ(d.ker.experiments[3].id, "ker1987_e_short_plantar_removed");
  EXPECT_EQ(d.ker.experiments[3].x.size(), 21u);
  EXPECT_EQ(d.ker.experiments[3].condition, "ker1987_e_short_plantar_removed");
}

TEST_F(Fig2Results, YawarAndWelteColourByToeAngleAndMarkActivation) {
  const Fig2Data d = load_fig2_data(results());
  ASSERT_EQ(d.yawar.conditions.size(), 2u);
  EXPECT_EQ(d.yawar.conditions[0].label, "toes 0°");
  EXPECT_EQ(d.yawar.conditions[1].label, "toes 15°");
  ASSERT_EQ(d.yawar.experiments.size(), 2u);
  EXPECT_EQ(d.yawar.experiments[1].condition, "toes 15°");
  EXPECT_EQ(d.yawar.experiments[0].x.size(), 75u + 78u);
  ASSERT_EQ(d.welte.sims.size(), 4u);
  ASSERT_EQ(d.welte.conditions.size(), 2u);
  EXPECT_EQ(d.welte.conditions[0].label, "toes −30°");  // sorted by angle, not by file name
  EXPECT_EQ(d.welte.conditions[1].label, "toes +30°");
  EXPECT_EQ(d.welte.variants, (std::vector<std::string>{"a = 0.01", "a = 0"}));
  EXPECT_EQ(total_failed(d.welte), 1u);
}

TEST_F(Fig2Results, Fig2FilesAreValidAndNotBlank) {
  const OutputPaths out = fig2_out();
  const PngImage img = decode_png(out.png());
  EXPECT_EQ(img.width, 2250u);   // 7.5 in at 300 dpi
  EXPECT_EQ(img.height, 1680u);  // 5.6 in at 300 dpi
  // A white page with only axes has variance ~200; curves, symbols, table and text give far
  // more (measured ~1400). 600 separates a figure from an empty frame.
  EXPECT_GT(grey_variance(img), 600.0);
  // Coloured pixels (conditions): at least 0.3 % of the page.
  EXPECT_GT(coloured_fraction(img), 0.003);
  expect_valid_svg(out.svg(), 7.5 * 72, 5.6 * 72);
  expect_valid_pdf(out.pdf());
}

TEST_F(Fig2Results, ScriptHoldsOneSeriesPerConditionAndTheAxisLabels) {
  const Fig2Data d = load_fig2_data(results());
  const std::string gp = read_file(fig2_out().script());
  // Axis labels with units.
  for (const char* label :
       {"set xlabel 'arch elongation (mm)'", "set ylabel 'force (kN)'",
        "set xlabel 'ankle displacement (mm)'", "set ylabel 'force (BW)'",
        "set xlabel 'normalised arch compression (–)'"})
    EXPECT_NE(gp.find(label), std::string::npos) << label;
  // One '-' data series per simulated case and per experiment loop, per panel.
  for (const auto& [letter, panel] :
       {std::pair{"A", &d.ker}, std::pair{"B", &d.yawar}, std::pair{"C", &d.welte}}) {
    const std::string cmd = panel_plot_command(gp, letter);
    ASSERT_FALSE(cmd.empty()) << "panel " << letter;
    EXPECT_EQ(count_of(cmd, "'-'"), panel->sims.size() + panel->experiments.size())
        << "panel " << letter << ":\n" << cmd;
    for (const auto& s : panel->sims)
      EXPECT_NE(gp.find("simulation " + s.source + " '" + s.label + "'"), std::string::npos)
          << s.source;
  }
  // One data block per series ("e" ends each), as gnuplot-iostream sends them.
  EXPECT_EQ(count_of(gp, "\ne\n"), 7u + 5u + 2u + 2u + 4u + 2u);
  // Keys (labels, placed clear of the data) name line and symbols; Welte tells the activations apart.
  EXPECT_NE(gp.find("set label 'experiment (scaled as in the paper)' at screen"), std::string::npos);
  EXPECT_NE(gp.find("set label 'simulation, compliant fascia' at screen"), std::string::npos);
  EXPECT_NE(gp.find("set label 'simulation, a = 0.01' at screen"), std::string::npos);
  EXPECT_NE(gp.find("set label 'simulation, a = 0' at screen"), std::string::npos);
  EXPECT_NE(gp.find("set label 'toes 15°' at screen"), std::string::npos);
  // The caption counts the failed points.
  EXPECT_NE(gp.find("Not drawn (solve failed): 3 of"), std::string::npos);
  EXPECT_NE(gp.find("ker1987/e_long_plantar_removed.csv 2"), std::string::npos);
  // The condition table: a column per Ker case, "×" where a structure is present. Run 1 has 5
  // structures, ..., run 7 none: 5 + 5 + 4 + 3 + 2 + 1 + 0 = 20 marks.
  EXPECT_EQ(count_of(gp, "set label '×'"), 20u);
  EXPECT_NE(gp.find("'plantar fascia (compliant)'"), std::string::npos);
}

TEST_F(Fig2Results, CandidateIsOverlaidWithFilledSymbols) {
  const Fig2Data nominal = load_fig2_data(results());
  Fig2Data candidate = nominal;
  candidate.name = "candidate PF law";
  candidate.description = "plantar_fascia=PlantarFasciaGefen2002";
  for (Panel* p : {&candidate.ker, &candidate.yawar, &candidate.welte})
    for (auto& s : p->sims)
      for (double& y : s.y) y *= 0.9;
  const OutputPaths out = output_paths((plots() / "fig2_candidate.png").string(), "");
  draw_fig2(nominal, &candidate, out);
  const std::string gp = read_file(out.script());
  const std::string cmd = panel_plot_command(gp, "A");
  EXPECT_EQ(count_of(cmd, "'-'"), 2 * nominal.ker.sims.size() + nominal.ker.experiments.size());
  EXPECT_NE(gp.find("set label 'candidate PF law' at screen"), std::string::npos);
  EXPECT_NE(gp.find("with points pt 7"), std::string::npos);  // filled circle
  // The caption names the candidate with its description (kept on one line by the wrapping).
  EXPECT_NE(gp.find("candidate PF law (plantar_fascia=PlantarFasciaGefen2002), filled symbols: not"),
            std::string::npos);
  EXPECT_NE(gp.find("drawn 3 of"), std::string::npos);
  EXPECT_EQ(decode_png(out.png()).width, 2250u);
}

TEST_F(Fig2Results, EachPanelAsItsOwnFigure) {
  for (const char* experiment : {"ker1987", "yawar2021", "welte2018"}) {
    const Panel p = load_panel(results(), experiment, project_reference_lookup());
    const OutputPaths out = output_paths((plots() / experiment).string(), "");
    draw_panel(p, nullptr, "simulation", "", out);
    const FigureSize size = std::string(experiment) == "ker1987" ? kKerPanelSize : kPanelSize;
    const PngImage img = decode_png(out.png());
    EXPECT_EQ(img.width, static_cast<std::uint32_t>(size.png_width())) << experiment;
    EXPECT_EQ(img.height, static_cast<std::uint32_t>(size.png_height())) << experiment;
    EXPECT_GT(grey_variance(img), 600.0) << experiment;
    expect_valid_svg(out.svg(), size.width_in * 72, size.height_in * 72);
    expect_valid_pdf(out.pdf());
    EXPECT_NE(read_file(out.script()).find("set xlabel '" + p.x_label + "'"), std::string::npos);
  }
}

TEST(Fig2Errors, MissingResultsFolderIsNamed) {
  TempDir tmp("fig2_missing");
  const fs::path dir = tmp.path() / "no_such_results";
  try {
    load_fig2_data(dir);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "--from");
    EXPECT_NE(std::string(e.what()).find("results folder not found"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(dir.string()), std::string::npos) << e.what();
  }
}

TEST(Fig2Errors, MissingExperimentFolderIsNamed) {
  TempDir tmp("fig2_partial");
  write_fixture_results(tmp.path());
  fs::remove_all(tmp.path() / "yawar2021");
  try {
    load_fig2_data(tmp.path());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has no yawar2021 results"), std::string::npos)
        << e.what();
  }
}

TEST(Fig2Errors, UnknownReferenceCurveIsLeftOutAndNamed) {
  TempDir tmp("fig2_ref");
  write_fixture_results(tmp.path());
  // Yawar case that names a curve reference_data/ does not have.
  std::string text = read_file(tmp.path() / "yawar2021" / "toe15.csv");
  text = std::regex_replace(text, std::regex("# reference: yawar2021_toe15"),
                            "# reference: yawar2021_toe45");
  std::ofstream(tmp.path() / "yawar2021" / "toe15.csv") << text;
  const Panel p = load_panel(tmp.path(), "yawar2021", project_reference_lookup());
  ASSERT_EQ(p.not_drawn.size(), 1u);
  EXPECT_EQ(p.not_drawn[0].item, "Fig 2B experiment yawar2021_toe45");
  EXPECT_NE(p.not_drawn[0].reason.find("yawar2021_toe45"), std::string::npos) << p.not_drawn[0].reason;
  EXPECT_EQ(p.experiments.size(), 1u);  // toes 0 is still drawn
}

TEST(NiceAxis, RoundsToTicStepsOfThePaperPanels) {
  // Ker intact, scaled: elongation up to 6.726 mm, force up to 2.881 kN.
  const AxisRange x = nice_axis(0, 6.726), y = nice_axis(0, 2.881);
  EXPECT_EQ(x.lo, 0);
  EXPECT_DOUBLE_EQ(x.hi, 7);
  EXPECT_DOUBLE_EQ(x.step, 1);
  EXPECT_DOUBLE_EQ(y.hi, 3);
  EXPECT_DOUBLE_EQ(y.step, 0.5);
  // Yawar: -1.306 .. 12.009 mm (step 2 would need [-2, 14], 8 intervals).
  const AxisRange yx = nice_axis(-1.306, 12.009);
  EXPECT_DOUBLE_EQ(yx.lo, -2.5);
  EXPECT_DOUBLE_EQ(yx.hi, 12.5);
  // Welte: force up to 0.814 BW.
  const AxisRange wy = nice_axis(0, 0.814);
  EXPECT_DOUBLE_EQ(wy.hi, 1.0);
  EXPECT_DOUBLE_EQ(wy.step, 0.2);
}

}  // namespace
}  // namespace footbench::plot
