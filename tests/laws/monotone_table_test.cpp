// Monotone cubic interpolation (laws/monotone_table.hpp), the CSV law-table reader
// (laws/law_table.hpp) and the table-based laws (laws/tabulated_*.hpp).
#include "laws/monotone_table.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <numbers>

#include "laws/law_table.hpp"
#include "laws/registry.hpp"
#include "law_test_util.hpp"

namespace footbench {
namespace {

using test::expect_derivative_matches_fd;

// Expects InputError with exactly `message`.
template <typename F>
void expect_input_error(const F& f, const std::string& message) {
  try {
    f();
    ADD_FAILURE() << "no InputError, expected: " << message;
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), message);
  }
}

// Hand-worked case: points (0,0), (1,1), (2,4). Secants 1, 3; interior slope (harmonic mean,
// equal spacing) 2 / (1/1 + 1/3) = 1.5; left end ((2+1)*1 - 1*3)/2 = 0; right end
// ((2+1)*3 - 1*1)/2 = 4. Hermite at t = 1/2 (basis 1/2, 1/8, 1/2, -1/8):
//   y(0.5) = 0/2 + 0/8 + 1/2 - 1.5/8 = 0.3125;  y(1.5) = 1/2 + 1.5/8 + 4/2 - 4/8 = 2.1875.
TEST(MonotoneCubicTable, ThreePointCaseMatchesHandComputation) {
  const MonotoneCubicTable t({0, 1, 2}, {0, 1, 4}, Extrapolation::kLinear, Extrapolation::kLinear);
  EXPECT_DOUBLE_EQ(t.slopes()[0], 0.0);
  EXPECT_DOUBLE_EQ(t.slopes()[1], 1.5);
  EXPECT_DOUBLE_EQ(t.slopes()[2], 4.0);
  EXPECT_DOUBLE_EQ(t(0.5), 0.3125);
  EXPECT_DOUBLE_EQ(t(1.5), 2.1875);
  for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(t(static_cast<double>(i)), t.y()[i]);
  // Linear extrapolation with the end slopes: left slope 0, right slope 4.
  EXPECT_DOUBLE_EQ(t(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(t(3.0), 8.0);
}

// Data on a straight line are reproduced exactly (all slopes equal the secant).
TEST(MonotoneCubicTable, StraightLineIsReproduced) {
  const MonotoneCubicTable t({0, 0.1, 0.35, 1.0}, {1, 1.2, 1.7, 3.0}, Extrapolation::kLinear,
                             Extrapolation::kLinear);
  for (double x = -0.5; x <= 1.5; x += 0.0625) EXPECT_NEAR(t(x), 1.0 + 2.0 * x, 1e-14) << x;
}

// A step in the data: no overshoot, non-decreasing everywhere (a natural cubic spline through
// these points overshoots both plateaus).
TEST(MonotoneCubicTable, StepDataGiveNoOvershoot) {
  const MonotoneCubicTable t({0, 1, 2, 3, 4, 5}, {0, 0, 0, 1, 1, 1}, Extrapolation::kConstant,
                             Extrapolation::kConstant);
  double prev = -1.0;
  for (double x = -0.5; x <= 5.5; x += 0.01) {
    const double y = t(x);
    EXPECT_GE(y, 0.0) << x;
    EXPECT_LE(y, 1.0) << x;
    EXPECT_GE(y, prev - 1e-15) << x;
    prev = y;
  }
  EXPECT_EQ(t(1.5), 0.0);  // flat on the plateau
}

TEST(MonotoneCubicTable, ExtrapolationRulesBelowAndAbove) {
  const MonotoneCubicTable c({0, 1, 2}, {0, 1, 4}, Extrapolation::kConstant, Extrapolation::kConstant);
  EXPECT_EQ(c(-5.0), 0.0);
  EXPECT_EQ(c(7.0), 4.0);
  const MonotoneCubicTable e({0, 1, 2}, {0, 1, 4}, Extrapolation::kError, Extrapolation::kError, "m.csv");
  EXPECT_EQ(e(2.0), 4.0);  // the ends themselves are inside
  expect_input_error([&] { e(2.5); },
                     "m.csv: x = 2.5: is above the table range [0, 2] and extrapolation there is \"error\"");
  expect_input_error([&] { e(-0.25); },
                     "m.csv: x = -0.25: is below the table range [0, 2] and extrapolation there is \"error\"");
  EXPECT_EQ(parse_extrapolation("constant", "f", "k"), Extrapolation::kConstant);
  expect_input_error([] { parse_extrapolation("cubic", "m.toml", "k.extrapolation_above"); },
                     "m.toml: k.extrapolation_above = \"cubic\": must be \"linear\", \"constant\" or \"error\"");
}

TEST(MonotoneCubicTable, InvalidDataAreRejectedWithTheEntryNamed) {
  const auto lin = Extrapolation::kLinear;
  expect_input_error([&] { MonotoneCubicTable({0.0}, {1.0}, lin, lin, "s"); },
                     "s: x = 1 points: a table needs >= 2 points");
  expect_input_error([&] { MonotoneCubicTable({0.0, 1.0}, {1.0}, lin, lin, "s"); },
                     "s: y = 1 values: must have as many values as x (2)");
  expect_input_error([&] { MonotoneCubicTable({0.0, 1.0, 1.0}, {0, 1, 2}, lin, lin, "s"); },
                     "s: x[2] = 1: must be > x[1] = 1 (x strictly increasing)");
  expect_input_error([&] { MonotoneCubicTable({0.0, 1.0}, {0.0, NAN}, lin, lin, "s"); },
                     "s: y[1] = nan: must be a finite number");
}

// dy/dx by Jet vs central differences inside intervals, within 1e-6 of every knot (either side),
// and in both extrapolation regions. The interpolant is a cubic per piece: step 1e-7 gives
// truncation h^2 |y'''|/6 ~ 1e-13 and round-off 1e-16 * 5 / 1e-7 = 5e-9; rtol 1e-6, atol 1e-7.
// At a knot the Jet slope equals the PCHIP slope (C1).
TEST(MonotoneCubicTable, JetDerivativesMatchFiniteDifferencesAndSlopes) {
  const MonotoneCubicTable t({-0.3, 0.0, 0.1, 0.4, 0.5}, {-2.0, 0.0, 0.5, 0.6, 3.0},
                             Extrapolation::kLinear, Extrapolation::kLinear);
  auto f = [&](auto x) { return t(x); };
  for (double x : {-0.5, -0.2, 0.05, 0.3, 0.45, 0.7})
    expect_derivative_matches_fd(f, x, 1e-7, 1e-6, 1e-7, "inside/extrapolated");
  for (std::size_t k = 0; k < t.x().size(); ++k) {
    for (double side : {-1e-6, 1e-6})
      expect_derivative_matches_fd(f, t.x()[k] + side, 1e-7, 1e-6, 1e-7, "knot " + std::to_string(k));
    EXPECT_NEAR(test::jet_derivative(f, t.x()[k]), t.slopes()[k], 1e-12) << k;
  }
}

// --- CSV law tables -----------------------------------------------------------------------

class LawTableFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) /
           ("footbench_laws_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
  std::filesystem::path dir_;
};

TEST_F(LawTableFile, ReadsCommentsHeaderAndRows) {
  const std::string p = write("ok.csv",
                              "# source: test\n# units: SI\nstrain_unitless,stress_Pa\n"
                              "0, 0\n0.01,+5e5\r\n\n0.05 ,4e6\n");
  const LawTable t = read_law_table(p, LawTableKind::kStressStrain);
  EXPECT_EQ(t.comments, (std::vector<std::string>{"source: test", "units: SI"}));
  EXPECT_EQ(t.x, (std::vector<double>{0.0, 0.01, 0.05}));
  EXPECT_EQ(t.y, (std::vector<double>{0.0, 5e5, 4e6}));
  EXPECT_EQ(t.lines, (std::vector<int>{4, 5, 7}));
}

TEST_F(LawTableFile, BadTablesGiveInputErrorNamingFileRowColumnAndValue) {
  const std::string h = "strain_unitless,stress_Pa\n";
  const auto kind = LawTableKind::kStressStrain;
  std::string p = write("mpa.csv", "strain_unitless,stress_MPa\n0,0\n0.1,1\n");
  expect_input_error([&] { read_law_table(p, kind); },
                     p + ": header (line 1), column 2 = \"stress_MPa\": must be \"stress_Pa\" "
                         "(header \"strain_unitless,stress_Pa\", SI units)");
  p = write("nohead.csv", "# only a comment\n");
  expect_input_error([&] { read_law_table(p, kind); },
                     p + ": header: missing; the first non-comment line must be "
                         "\"strain_unitless,stress_Pa\"");
  p = write("one.csv", h + "0,0\n");
  expect_input_error([&] { read_law_table(p, kind); }, p + ": rows = 1: a law table needs >= 2 data rows");
  p = write("nan.csv", h + "0,0\n0.1,nan\n");
  expect_input_error([&] { read_law_table(p, kind); },
                     p + ": row 2 (line 3), column 2 (stress_Pa) = nan: must be a finite number");
  p = write("word.csv", h + "0,0\n0.1,abc\n");
  expect_input_error([&] { read_law_table(p, kind); },
                     p + ": row 2 (line 3), column 2 (stress_Pa) = \"abc\": must be a number");
  p = write("three.csv", h + "0,0,1\n");
  expect_input_error([&] { read_law_table(p, kind); },
                     p + ": row 1 (line 2) = \"0,0,1\": must have 2 comma-separated values");
  p = write("order.csv", h + "0,0\n0.2,1\n0.1,2\n");
  expect_input_error([&] { read_law_table(p, kind); },
                     p + ": row 3 (line 4), column 1 (strain_unitless) = 0.1: must be > "
                         "0.2 of the previous row (strain_unitless strictly increasing)");
  p = write("drop.csv", h + "0,0\n0.1,2\n0.2,1\n");
  expect_input_error([&] { read_law_table(p, kind); },
                     p + ": row 3 (line 4), column 2 (stress_Pa) = 1: must be >= 2 of the previous row "
                         "(stress_Pa non-decreasing: a passive tension may not drop with stretch)");
  // A moment table may be non-monotone.
  p = write("moment.csv", "angle_rad,moment_Nm\n-0.5,40\n0,0\n0.5,-110\n0.6,-100\n");
  EXPECT_EQ(read_law_table(p, LawTableKind::kMomentAngle).y.size(), 4u);
  expect_input_error([&] { read_law_table((dir_ / "absent.csv").string(), kind); },
                     (dir_ / "absent.csv").string() + ": file: no such file");
}

// D'Hondt et al. 2024, lumped midtarsal moment PredSim-law column (N m) at q_mtj = -30..30 deg, as
// a lumped midtarsal moment table: the law reproduces every row, stays within each interval's
// bracket (data are decreasing), and extrapolates linearly by default.
TEST_F(LawTableFile, MidtarsalMomentTableThroughRegistry) {
  const double q_deg[] = {-30, -25, -20, -15, -10, -5, 0, 2.5, 5, 7.5, 10, 12.5, 15, 17.5, 20, 25, 30};
  const double m[] = {40.620, 24.369, 14.039, 7.607, 3.679, 1.307, -0.003, -0.153, -3.416,
                      -7.423, -12.395, -18.227, -25.129, -33.366, -43.282, -69.996, -110.338};
  std::string text = "# lumped midtarsal moment, PredSim law\nangle_rad,moment_Nm\n";
  for (int i = 0; i < 17; ++i) text += test::to_csv_number(q_deg[i] * std::numbers::pi / 180.0) + "," + test::to_csv_number(m[i]) + "\n";
  write("mtj.csv", text);
  const std::string model = (dir_ / "model.toml").string();  // the table is relative to it
  const CoordinateMomentLaw law = make_coordinate_moment_law(
      "TabulatedCoordinateMoment", {}, {{"table", "mtj.csv"}}, model, "coordinate_moments[mtj_lig]");
  for (int i = 0; i < 17; ++i) EXPECT_NEAR(coordinate_moment(law, q_deg[i] * std::numbers::pi / 180.0), m[i], 1e-12);
  for (int i = 0; i + 1 < 17; ++i) {
    const double mid = coordinate_moment(law, 0.5 * (q_deg[i] + q_deg[i + 1]) * std::numbers::pi / 180.0);
    EXPECT_LE(mid, m[i]) << i;
    EXPECT_GE(mid, m[i + 1]) << i;
  }
  const auto& curve = *std::get<TabulatedCoordinateMoment>(law).curve;
  const double q_end = 30.0 * std::numbers::pi / 180.0;
  EXPECT_NEAR(coordinate_moment(law, q_end + 0.1), -110.338 + 0.1 * curve.slopes().back(), 1e-9);
  expect_derivative_matches_fd([&](auto q) { return coordinate_moment(law, q); }, 0.1, 1e-7, 1e-6, 1e-7, "mtj table");
}

TEST_F(LawTableFile, StressAndForceTablesGiveTension) {
  write("s.csv", "strain_unitless,stress_Pa\n0,0\n0.02,1e6\n0.05,4e6\n");
  write("f.csv", "strain_unitless,force_N\n0,0\n0.02,10\n0.05,40\n");
  const std::string model = (dir_ / "m.toml").string();
  const PathForceLaw s = make_path_force_law("TabulatedStressStrain", {}, {{"table", "s.csv"}}, model, "pf");
  const PathForceLaw f = make_path_force_law("TabulatedForceStrain", {}, {{"table", "f.csv"}}, model, "pf");
  // At a row: stress x area; force tables ignore area. Below the first row: constant (0).
  EXPECT_NEAR(path_force(s, 0.1 * 1.02, 0.1, 70e-6), 1e6 * 70e-6, 1e-9);
  EXPECT_NEAR(path_force(f, 0.1 * 1.02, 0.1, 70e-6), 10.0, 1e-12);
  EXPECT_EQ(path_force(f, 0.1 * 1.02, 0.1, 1.0), path_force(f, 0.1 * 1.02, 0.1, 70e-6));
  EXPECT_EQ(path_force(s, 0.09, 0.1, 70e-6), 0.0);
  // Above the last row: linear with the end slope.
  const auto& c = *std::get<TabulatedForceStrain>(f).curve;
  EXPECT_NEAR(path_force(f, 0.1 * 1.10, 0.1, 1.0), 40.0 + 0.05 * c.slopes().back(), 1e-9);
  // Extrapolation rules are text parameters.
  const PathForceLaw e = make_path_force_law("TabulatedForceStrain", {},
                                             {{"table", "f.csv"}, {"extrapolation_above", "constant"}}, model, "pf");
  EXPECT_EQ(path_force(e, 0.2, 0.1, 1.0), 40.0);
  // Built from vectors, the same checks apply.
  expect_input_error([] { TabulatedStressStrain({0.0, 0.1}, {1e6, 0.0}); },
                     "<stress-strain table>: row 2, column 2 (stress_Pa) = 0: must be >= 1e+06 of the "
                     "previous row (stress_Pa non-decreasing: a passive tension may not drop with stretch)");
}

TEST_F(LawTableFile, TableLawParameterErrorsAreNamed) {
  expect_input_error([] { make_path_force_law("TabulatedStressStrain", {}, {}, "m.toml", "ligaments[LP1]"); },
                     "m.toml: ligaments[LP1].parameters.table: missing; law TabulatedStressStrain requires "
                     "it (a CSV law table; relative paths are relative to the model file)");
  expect_input_error(
      [] { make_path_force_law("TabulatedStressStrain", {{"scale", 2.0}}, {{"table", "x.csv"}}, "m.toml", "l"); },
      "m.toml: l.parameters.scale = 2: law TabulatedStressStrain has no parameter 'scale' (it has: none)");
  expect_input_error(
      [] { make_path_force_law("PlantarFasciaNatali2010", {}, {{"table", "x.csv"}}, "m.toml", "plantar_fascia"); },
      "m.toml: plantar_fascia.parameters.table = \"x.csv\": law PlantarFasciaNatali2010 has no text "
      "parameter 'table' (it has: none)");
  write("s.csv", "strain_unitless,stress_Pa\n0,0\n0.02,1e6\n");
  const std::string model = (dir_ / "m.toml").string();
  expect_input_error(
      [&] {
        make_path_force_law("TabulatedStressStrain", {}, {{"table", "s.csv"}, {"extrapolation_below", "zero"}},
                            model, "l");
      },
      model + ": l.parameters.extrapolation_below = \"zero\": must be \"linear\", \"constant\" or \"error\"");
}

}  // namespace
}  // namespace footbench
