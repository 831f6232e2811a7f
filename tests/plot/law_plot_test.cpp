// `plot law` curves and `plot result` columns.
#include <gtest/gtest.h>

#include "io/input_error.hpp"
#include "plot/law_plot.hpp"
#include "plot/result_plot.hpp"
#include "plot_fixture.hpp"

namespace footbench::plot {
namespace {
using namespace footbench::plot::testing;

// Value of a curve at x (the samples include it exactly).
double at(const Curve& c, double x) {
  for (std::size_t i = 0; i < c.x.size(); ++i)
    if (std::abs(c.x[i] - x) < 1e-12) return c.y[i];
  ADD_FAILURE() << "no sample at " << x;
  return NAN;
}

TEST(LawPlot, NataliFasciaMatchesTheSpecTable) {
  LawPlotOptions opt;
  opt.range = {0.0, 5.0};
  opt.samples = 21;  // every 0.25 %
  const CurveFigure fig = law_curves({parse_law_request("PlantarFasciaNatali2010", {})}, opt);
  ASSERT_EQ(fig.curves.size(), 1u);
  EXPECT_EQ(fig.x_label, "strain l/l_s − 1 (%)");
  EXPECT_EQ(fig.y_label, "tension (N)");
  // docs/laws.md (A0 = 70 mm², l_s = 0.146 m), quoted to 0.01 N.
  const Curve& c = fig.curves[0];
  EXPECT_NEAR(at(c, 0.25), 35.91, 0.01);
  EXPECT_NEAR(at(c, 1.0), 231.22, 0.01);
  EXPECT_NEAR(at(c, 2.0), 516.87, 0.01);
  EXPECT_NEAR(at(c, 5.0), 1871.30, 0.01);
}

TEST(LawPlot, SeveralFasciaLawsOverlaidWithTheirParameters) {
  LawPlotOptions opt;
  opt.range = {0.0, 4.0};
  opt.samples = 5;
  const CurveFigure fig = law_curves(
      {parse_law_request("PlantarFasciaNatali2010", {}),
       parse_law_request("PlantarFasciaNatali2010:k=127.01e6", {}),
       parse_law_request("PlantarFasciaGefen2002", {})},
      opt);
  ASSERT_EQ(fig.curves.size(), 3u);
  EXPECT_EQ(fig.curves[1].label, "PlantarFasciaNatali2010 (k = 127010000)");
  // Gefen 2002 at 2 % and 4 %: 99.19 N and 243.44 N (docs/laws.md).
  EXPECT_NEAR(at(fig.curves[2], 2.0), 99.19, 0.01);
  EXPECT_NEAR(at(fig.curves[2], 4.0), 243.44, 0.01);
  // Halving k lowers the force at 4 % strain.
  EXPECT_LT(at(fig.curves[1], 4.0), at(fig.curves[0], 4.0));
}

TEST(LawPlot, HillMuscleCurvesAtOptimalLength) {
  LawPlotOptions opt;
  opt.range = {0.5, 1.5};
  opt.samples = 11;
  const CurveFigure fig = law_curves({parse_law_request("MuscleDeGroote2016", {})}, opt);
  ASSERT_EQ(fig.curves.size(), 3u);  // total, active, passive
  // De Groote et al. 2016: fL(1) = 0.99943346, fV(0) = 1.00211922, fPE(1.0) = 0.036249 (shift 0.9).
  EXPECT_NEAR(at(fig.curves[1], 1.0), 0.99943346 * 1.00211922, 1e-7);
  EXPECT_NEAR(at(fig.curves[2], 1.0), 0.036249, 1e-6);
  EXPECT_NEAR(at(fig.curves[0], 1.0), at(fig.curves[1], 1.0) + at(fig.curves[2], 1.0), 1e-12);
  // Half activation halves the active curve.
  const CurveFigure half =
      law_curves({parse_law_request("MuscleDeGroote2016", {"activation=0.5"})}, opt);
  EXPECT_NEAR(at(half.curves[1], 1.0), 0.5 * at(fig.curves[1], 1.0), 1e-12);
}

TEST(LawPlot, ContactAndCoordinateMomentCurves) {
  LawPlotOptions opt;
  opt.range = {0.0, 5.0};
  opt.samples = 6;
  const CurveFigure contact = law_curves({parse_law_request("SmoothHuntCrossleyContact", {})}, opt);
  EXPECT_EQ(contact.x_label, "indentation (mm)");
  // Hertz at 5 mm, R = 32 mm, E = 1e7: 4/3 k sqrt(R k) (d^2 + cf)^(3/4) (1 + tanh(300 d))/2 with
  // k = E^(2/3)/2 (computed here from the formula of contact_smooth_hunt_crossley.hpp).
  const double k = 0.5 * std::pow(1e7, 2.0 / 3.0), d = 0.005;
  const double f = 4.0 / 3.0 * k * std::sqrt(0.032 * k) * std::pow(d * d + 1e-5, 0.75) * 0.5 *
                   (1 + std::tanh(300 * d));
  EXPECT_NEAR(at(contact.curves[0], 5.0), f, 1e-9 * f);
  opt.range = {-20.0, 20.0};
  opt.samples = 5;
  const CurveFigure spring =
      law_curves({parse_law_request("LinearRotationalSpring:stiffness=2", {})}, opt);
  EXPECT_EQ(spring.y_label, "moment (N·m)");
  // tau = -k q: -2 N·m/rad * 20° = -0.6981 N·m.
  EXPECT_NEAR(at(spring.curves[0], 20.0), -2.0 * 20.0 * M_PI / 180.0, 1e-12);
}

TEST(LawPlot, BadRequestsAreNamedErrors) {
  EXPECT_THROW(parse_law_request("NoSuchLaw", {}), InputError);
  try {
    parse_law_request("NoSuchLaw", {});
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("PlantarFasciaNatali2010"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("MuscleDeGroote2016"), std::string::npos);
  }
  EXPECT_THROW(parse_law_request("PlantarFasciaNatali2010", {"k"}), InputError);
  // Unknown parameter, out-of-range value: the law's own checks.
  EXPECT_THROW(law_curves({parse_law_request("PlantarFasciaNatali2010", {"kk=1"})}, {}), InputError);
  EXPECT_THROW(law_curves({parse_law_request("PlantarFasciaNatali2010:alpha=-1", {})}, {}), InputError);
  // Laws of different kinds cannot share axes.
  EXPECT_THROW(law_curves({parse_law_request("PlantarFasciaNatali2010", {}),
                           parse_law_request("SmoothHuntCrossleyContact", {})},
                          {}),
               InputError);
  EXPECT_EQ(parse_range("-1:5", "--range"), (std::pair{-1.0, 5.0}));
  EXPECT_THROW(parse_range("5:1", "--range"), InputError);
  EXPECT_THROW(parse_range("1-5", "--range"), InputError);
  EXPECT_THROW(parse_range("a:5", "--range"), InputError);
}

TEST(LawPlot, DrawsALawFigure) {
  TempDir tmp("law_draw");
  const OutputPaths out = output_paths((tmp.path() / "law.png").string(), "");
  draw_curves(law_curves({parse_law_request("PlantarFasciaNatali2010", {}),
                          parse_law_request("PlantarFasciaGefen2002", {})},
                         {}),
              out, "footbench plot law PlantarFasciaNatali2010 PlantarFasciaGefen2002");
  const PngImage img = decode_png(out.png());
  EXPECT_EQ(img.width, static_cast<std::uint32_t>(kCurveSize.png_width()));
  EXPECT_EQ(img.height, static_cast<std::uint32_t>(kCurveSize.png_height()));
  EXPECT_GT(grey_variance(img), 300.0);  // two curves, key, labels (blank frame ~150)
  expect_valid_svg(out.svg(), kCurveSize.width_in * 72, kCurveSize.height_in * 72);
  expect_valid_pdf(out.pdf());
  const std::string gp = read_file(out.script());
  EXPECT_EQ(count_of(gp, "'-' using 1:2"), 2u);
  EXPECT_NE(gp.find("set xlabel 'strain l/l_s − 1 (%)'"), std::string::npos);
  EXPECT_NE(gp.find("set ylabel 'tension (N)'"), std::string::npos);
}

TEST(ResultPlot, ColumnsAgainstLoadWithoutFailedPoints) {
  TempDir tmp("result_plot");
  write_fixture_results(tmp.path());
  const fs::path f = tmp.path() / "ker1987" / "e_long_plantar_removed.csv";
  const CurveFigure fig =
      result_curves({f}, "load_N", split_columns("plantar_fascia_force_N,ligament_LongPlantar1_r_force_N", "--y"));
  ASSERT_EQ(fig.curves.size(), 2u);
  EXPECT_EQ(fig.x_label, "load (N)");
  EXPECT_EQ(fig.y_label, "value (N)");
  EXPECT_EQ(fig.curves[0].label, "plantar fascia force (N)");
  EXPECT_EQ(fig.curves[0].x.size(), 16u);  // 18 loads, 2 failed
  // The fixture writes the fascia force as 0.9 * load.
  EXPECT_DOUBLE_EQ(fig.curves[0].y[5], 0.9 * fig.curves[0].x[5]);
  ASSERT_EQ(fig.caption.size(), 1u);
  EXPECT_NE(fig.caption[0].find("2 of 18"), std::string::npos) << fig.caption[0];
  const OutputPaths out = output_paths((tmp.path() / "plots" / "r.svg").string(), "");
  draw_curves(fig, out, "footbench plot result");
  EXPECT_EQ(decode_png(out.png()).width, static_cast<std::uint32_t>(kCurveSize.png_width()));
}

TEST(ResultPlot, BadColumnAndMissingFileAreNamed) {
  TempDir tmp("result_bad");
  write_fixture_results(tmp.path());
  const fs::path f = tmp.path() / "yawar2021" / "toe0.csv";
  try {
    result_curves({f}, "load_N", {"plantar_fascia_force_kN"});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "--y");
    EXPECT_EQ(e.value(), "plantar_fascia_force_kN");
  }
  try {
    result_curves({f}, "lod_N", {"plantar_fascia_force_N"});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "--x");
  }
  EXPECT_THROW(result_curves({tmp.path() / "nope.csv"}, "load_N", {"force_kN"}), InputError);
  EXPECT_THROW(split_columns("a,,b", "--y"), InputError);
}

}  // namespace
}  // namespace footbench::plot
