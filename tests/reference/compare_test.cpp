// Comparison of simulated and experimental force-deformation curves (report/compare.hpp), on
// synthetic curves with hand-computed answers. The real-data checks against
// reference_data/README.md are in reference_data_test.cpp.
#include "report/compare.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

namespace footbench {
namespace {

// Round-off of a few additions and one sqrt on O(1) numbers.
constexpr double kTight = 1e-12;

ForceDeformationCurve curve(const std::string& name, std::vector<double> force,
                            const std::function<double(double)>& d, const std::string& fu = "kN",
                            const std::string& du = "mm") {
  ForceDeformationCurve c{name, fu, du, std::move(force), {}};
  for (double f : c.force) c.deformation.push_back(d(f));
  return c;
}

std::vector<double> range(double from, double to, double step) {
  std::vector<double> v;
  for (int k = 0; from + k * step <= to + 1e-12; ++k) v.push_back(from + k * step);
  return v;
}

// Message of the ComparisonError thrown by f, or "" if none.
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ComparisonError& e) {
    return e.what();
  }
  return "";
}

// ---------------------------------------------------------------------------------------------
// Agreement with the loading branch.

TEST(LoadingBranchAgreement, ShiftedCopyDiffersByTheShiftEverywhere) {
  const auto sim = curve("sim", range(0, 10, 1), [](double f) { return 2 * f; });
  const auto exp = curve("exp", range(0.5, 9.5, 1), [](double f) { return 2 * f - 0.3; });
  const auto a = compare_loading_branch(sim, exp);
  EXPECT_EQ(a.overlap_points, 10);
  EXPECT_NEAR(a.rms, 0.3, kTight);
  EXPECT_NEAR(a.max_abs, 0.3, kTight);
  EXPECT_NEAR(a.mean, 0.3, kTight);  // positive: the simulation deforms more
  EXPECT_DOUBLE_EQ(a.force_min, 0.5);
  EXPECT_DOUBLE_EQ(a.force_max, 9.5);
  EXPECT_EQ(a.simulated, "sim");
  EXPECT_EQ(a.experimental, "exp");
}

TEST(LoadingBranchAgreement, SimulationIsInterpolatedLinearlyBetweenLoads) {
  // Simulation d = F^2 at F = 0,1,2,3; experiment d = 0 at F = 0.5, 1, 1.5, 2, 2.5.
  // Linear interpolation: 0.5, 1, 2.5, 4, 6.5 -> rms = sqrt(65.75 / 5), max 6.5 at 2.5.
  const auto sim = curve("sim", {0, 1, 2, 3}, [](double f) { return f * f; });
  const auto exp = curve("exp", {0.5, 1, 1.5, 2, 2.5}, [](double) { return 0.0; });
  const auto a = compare_loading_branch(sim, exp);
  EXPECT_EQ(a.overlap_points, 5);
  EXPECT_NEAR(a.rms, std::sqrt(65.75 / 5), kTight);
  EXPECT_NEAR(a.max_abs, 6.5, kTight);
  EXPECT_DOUBLE_EQ(a.force_at_max_abs, 2.5);
  EXPECT_NEAR(a.mean, 14.5 / 5, kTight);
}

TEST(LoadingBranchAgreement, OnlyExperimentalPointsInsideTheSimulatedRangeCount) {
  // Experiment beyond the simulation at both ends: those points are left out, not extrapolated.
  const auto sim = curve("sim", range(0, 3, 0.5), [](double f) { return f; });
  const auto exp = curve("exp", {-1, 0, 0.5, 1, 1.5, 2, 2.5, 3, 4}, [](double f) { return f; });
  const auto a = compare_loading_branch(sim, exp);
  EXPECT_EQ(a.overlap_points, 7);
  EXPECT_NEAR(a.rms, 0.0, kTight);
  EXPECT_DOUBLE_EQ(a.force_min, 0.0);
  EXPECT_DOUBLE_EQ(a.force_max, 3.0);
}

TEST(LoadingBranchAgreement, FewerThanFiveOverlappingPointsIsAnErrorNamingTheCurves) {
  const auto sim = curve("ker1987_a_intact_natali", {0, 1, 2, 3}, [](double f) { return f; });
  const auto four = curve("ker1987_a_intact_loading", {0.5, 1, 2, 2.5, 3.5, 4},
                          [](double f) { return f; });
  const std::string msg = error_of([&] { compare_loading_branch(sim, four); });
  EXPECT_NE(msg.find("ker1987_a_intact_loading"), std::string::npos) << msg;
  EXPECT_NE(msg.find("ker1987_a_intact_natali"), std::string::npos) << msg;
  EXPECT_NE(msg.find("only 4"), std::string::npos) << msg;
  const auto five = curve("exp", {0.5, 1, 2, 2.5, 3}, [](double f) { return f; });
  EXPECT_EQ(compare_loading_branch(sim, five).overlap_points, 5);
}

TEST(LoadingBranchAgreement, DisjointForceRangesAreAnError) {
  const auto sim = curve("sim", range(0, 1, 0.1), [](double f) { return f; });
  const auto exp = curve("exp", range(2, 3, 0.1), [](double f) { return f; });
  EXPECT_NE(error_of([&] { compare_loading_branch(sim, exp); }).find("only 0"), std::string::npos);
}

TEST(LoadingBranchAgreement, WigglingExperimentalBranchIsComparedPointByPoint) {
  // The digitiser steps back in force at the loop tip (3 then 2.9): every point still counts,
  // each at its own force.
  const auto sim = curve("sim", range(0, 4, 1), [](double f) { return 2 * f; });
  const auto exp = curve("exp", {0, 1, 2, 3, 2.9}, [](double f) { return 2 * f + 0.1; });
  const auto a = compare_loading_branch(sim, exp);
  EXPECT_EQ(a.overlap_points, 5);
  EXPECT_NEAR(a.mean, -0.1, kTight);
  EXPECT_NEAR(a.rms, 0.1, kTight);
}

TEST(LoadingBranchAgreement, SimulationMustIncreaseInForce) {
  const auto sim = curve("sim", {0, 1, 1, 2}, [](double f) { return f; });
  const auto exp = curve("exp", range(0, 2, 0.25), [](double f) { return f; });
  const std::string msg = error_of([&] { compare_loading_branch(sim, exp); });
  EXPECT_NE(msg.find("'sim'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("increase strictly"), std::string::npos) << msg;
}

TEST(LoadingBranchAgreement, CurvesInDifferentUnitsAreNotCompared) {
  // The same curve, simulated in N and digitised in kN: compared only after conversion.
  const auto sim = curve("sim", range(0, 2000, 250), [](double f) { return f / 1000; }, "N");
  const auto exp = curve("exp", range(0, 2, 0.25), [](double f) { return f; }, "kN");
  EXPECT_NE(error_of([&] { compare_loading_branch(sim, exp); }).find("different units"),
            std::string::npos);
  const auto a = compare_loading_branch(with_force_unit(sim, "kN"), exp);
  EXPECT_EQ(a.overlap_points, 9);
  EXPECT_NEAR(a.max_abs, 0.0, kTight);
}

TEST(LoadingBranchAgreement, NonFinitePointsAreRejected) {
  auto sim = curve("sim", range(0, 2, 0.25), [](double f) { return f; });
  sim.deformation[3] = std::nan("");
  const auto exp = curve("exp", range(0, 2, 0.25), [](double f) { return f; });
  EXPECT_NE(error_of([&] { compare_loading_branch(sim, exp); }).find("point 4"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// Interpolation on a digitised branch.

TEST(DeformationAtForce, StepsBackInForceAreSkipped) {
  // Force 0, 1, 2, 1.9 (step back), 3: the 1.9 point is dropped from the interpolant.
  const ForceDeformationCurve c{"c", "bw", "1", {0, 1, 2, 1.9, 3}, {0, 1, 2, 5, 3}};
  const auto inc = force_increasing_part(c);
  EXPECT_EQ(inc.force, (std::vector<double>{0, 1, 2, 3}));
  EXPECT_EQ(inc.deformation, (std::vector<double>{0, 1, 2, 3}));
  EXPECT_NEAR(deformation_at_force(c, 2.5), 2.5, kTight);
  EXPECT_NEAR(deformation_at_force(c, 3.0), 3.0, kTight);
  EXPECT_NE(error_of([&] { deformation_at_force(c, 3.1); }).find("outside"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// Shift between two curves (Yawar).

TEST(CurveShift, ConstantShiftIsRecoveredByBothDefinitions) {
  const auto toe0 = curve("toe0", range(0, 3, 0.25), [](double f) { return 3 * f; }, "bw");
  const auto toe15 =
      curve("toe15", range(0, 3, 0.25), [](double f) { return 3 * f - 1.3; }, "bw");
  const auto s = calc_curve_shift(toe0, toe15);
  EXPECT_EQ(s.points, 201);
  EXPECT_NEAR(s.mean_shift, 1.3, kTight);
  EXPECT_NEAR(s.rms_about_mean, 0.0, 1e-7);  // sqrt of a round-off-sized variance
  EXPECT_NEAR(s.paper_offset, 1.3, kTight);
  EXPECT_NEAR(s.paper_rmse, 0.0, 1e-7);
  EXPECT_NEAR(s.min_shift, 1.3, kTight);
  EXPECT_NEAR(s.max_shift, 1.3, kTight);
}

TEST(CurveShift, ShiftGrowingWithForceGivesTheHandComputedStatistics) {
  // s(F) = 1 + 0.2 F sampled at F = 0, 0.5, 1: s = 1, 1.1, 1.2.
  //   mean 1.1, rms about mean sqrt(0.02 / 3); paper offset o = rms(s) = sqrt(3.65 / 3);
  //   paper rmse = rms(s - o) = sqrt(mean s^2 - 2 o mean s + o^2) = sqrt(2 o^2 - 2.2 o).
  const auto a = curve("a", range(0, 1, 0.25), [](double f) { return 3 * f; });
  const auto b = curve("b", range(0, 1, 0.25), [](double f) { return 3 * f - (1 + 0.2 * f); });
  MatchedForceOptions o;
  o.grid_points = 3;
  o.min_points = 3;
  const auto s = calc_curve_shift(a, b, o);
  const double offset = std::sqrt(3.65 / 3);
  EXPECT_EQ(s.points, 3);
  EXPECT_NEAR(s.mean_shift, 1.1, kTight);
  EXPECT_NEAR(s.rms_about_mean, std::sqrt(0.02 / 3), kTight);
  EXPECT_NEAR(s.paper_offset, offset, kTight);
  EXPECT_NEAR(s.paper_rmse, std::sqrt(2 * offset * offset - 2.2 * offset), 1e-9);
  EXPECT_NEAR(s.min_shift, 1.0, kTight);
  EXPECT_NEAR(s.max_shift, 1.2, kTight);
}

TEST(CurveShift, SimulationsAtTheSameLoadsAreMatchedAtTheirOwnPoints) {
  // Two simulated runs solved at the same loads: the paper's matched points.
  const auto loads = range(0.1, 1.0, 0.1);
  const auto a = curve("sim toe0", loads, [](double f) { return 4 * f * f; }, "bw");
  const auto b = curve("sim toe15", loads, [](double f) { return 4 * f * f - 1 + 0.5 * f; }, "bw");
  MatchedForceOptions o;
  o.sampling = ForceSampling::kFirstCurvePoints;
  const auto s = calc_curve_shift(a, b, o);
  EXPECT_EQ(s.points, 10);
  EXPECT_NEAR(s.mean_shift, 1 - 0.5 * 0.55, kTight);  // mean load 0.55
  o.force_max = 0.75;
  EXPECT_EQ(calc_curve_shift(a, b, o).points, 7);
  o.force_max = 0.35;  // 0.1, 0.2, 0.3: too few
  EXPECT_NE(error_of([&] { calc_curve_shift(a, b, o); }).find("only 3 matched forces"),
            std::string::npos);
}

TEST(CurveShift, CommonRangeIsTheIntersectionOfBothCurves) {
  const auto a = curve("a", range(0, 1, 0.1), [](double f) { return f; });
  const auto b = curve("b", range(0.2, 1.5, 0.1), [](double f) { return f - 0.5; });
  const auto s = calc_curve_shift(a, b);
  EXPECT_NEAR(s.force_min, 0.2, kTight);
  EXPECT_NEAR(s.force_max, 1.0, kTight);
  EXPECT_NEAR(s.mean_shift, 0.5, kTight);
  const auto c = curve("c", range(2, 3, 0.1), [](double f) { return f; });
  EXPECT_NE(error_of([&] { calc_curve_shift(a, c); }).find("no common force range"),
            std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// Stiffness ratio (Welte).

TEST(StiffnessRatio, LinearCurvesGiveTheRatioOfTheirSlopes) {
  // -30: d = 0.5 F (k = 2); +30: d = 0.1 + 0.8 F (k = 1.25). Slope ratio 1.6 whatever the
  // offset; secant ratio at F = 1: 0.9 / 0.5 = 1.8, at F = 0.5: 0.5 / 0.25 = 2.
  const auto m30 = curve("m30", range(0, 1, 0.25), [](double f) { return 0.5 * f; }, "bw", "1");
  const auto p30 =
      curve("p30", range(0, 1, 0.25), [](double f) { return 0.1 + 0.8 * f; }, "bw", "1");
  const auto r = calc_stiffness_ratio(m30, p30);
  EXPECT_NEAR(r.compliance_first, 0.5, kTight);
  EXPECT_NEAR(r.compliance_second, 0.8, kTight);
  EXPECT_NEAR(r.stiffness_first, 2.0, kTight);
  EXPECT_NEAR(r.stiffness_second, 1.25, kTight);
  EXPECT_NEAR(r.slope_ratio, 1.6, kTight);
  EXPECT_NEAR(r.secant_force, 1.0, kTight);
  EXPECT_NEAR(r.secant_ratio, 1.8, kTight);
  EXPECT_NEAR(calc_stiffness_ratio(m30, p30, {}, 0.5).secant_ratio, 2.0, kTight);
  EXPECT_NE(error_of([&] { calc_stiffness_ratio(m30, p30, {}, 1.5); }).find("outside"),
            std::string::npos);
}

TEST(StiffnessRatio, CurveThatDoesNotDeformUnderLoadIsAnError) {
  const auto m30 = curve("m30", range(0, 1, 0.25), [](double f) { return 0.5 * f; }, "bw", "1");
  const auto flat = curve("flat", range(0, 1, 0.25), [](double f) { return 1 - 0.5 * f; }, "bw",
                          "1");
  EXPECT_NE(error_of([&] { calc_stiffness_ratio(m30, flat); }).find("'flat'"), std::string::npos);
}

}  // namespace
}  // namespace footbench
