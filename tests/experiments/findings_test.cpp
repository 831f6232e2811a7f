// The qualitative findings of D'Hondt et al. (2024) Fig 2, on the nominal model with the paper's
// protocol (experiments/*.toml, Ker et al. 1987; Yawar et al. 2021; Welte et al. 2018; D'Hondt et
// al. 2024 Fig 2). Slow: each suite runs one whole experiment (shared with the golden and agreement
// suites in the same process).
#include <gtest/gtest.h>

#include <iostream>
#include <string>
#include <vector>

#include "experiment_runs.hpp"
#include "report/compare.hpp"

namespace footbench {
namespace {

using test::case_run;
using test::experiment_run;
using test::value_at_load;

double ker_elongation(const std::string& c, double load) {
  return value_at_load(case_run("ker1987", c), load, "elongation_mm");
}

// Fig 2A: removing tissues one after another (cases 1 -> 4 -> 5 -> 6 -> 7: fascia and intrinsic
// muscle, long plantar, short plantar, spring ligament) makes the arch elongate more at a given
// load. Measured on the nominal model (mm, at 300 N): 1: 0.46, 3: 2.09, 4: 2.55, 5: 3.82,
// 6: 5.62, 7: 5.92. Strict order; no tolerance needed (the steps are >= 0.3 mm, far above the
// solver's 1e-6 mm).
TEST(SlowKerFindings, ElongationGrowsAsTissuesAreRemoved) {
  const std::vector<std::string> order = {"1_intact_natali", "4_no_fascia_no_intrinsic",
                                          "5_no_long_plantar", "6_no_short_plantar", "7_no_spring"};
  for (double load : {300.0, 600.0}) {
    for (std::size_t i = 1; i < order.size(); ++i) {
      if (load > case_run("ker1987", order[i]).experiment_case->loads.back()) continue;  // 7: to 300 N
      EXPECT_GT(ker_elongation(order[i], load), ker_elongation(order[i - 1], load))
          << order[i] << " vs " << order[i - 1] << " at " << load << " N";
    }
  }
}

// The paper's extra step (case 3: fascia removed, intrinsic muscle kept) lies between the intact
// foot and case 4: removing the fascia lengthens the arch, removing the intrinsic muscle too
// lengthens it further.
TEST(SlowKerFindings, RemovingTheFasciaAloneLiesBetweenIntactAndKerC) {
  for (double load : {300.0, 600.0, 1000.0, 2000.0}) {
    EXPECT_GT(ker_elongation("3_no_fascia", load), ker_elongation("1_intact_natali", load)) << load;
    EXPECT_LT(ker_elongation("3_no_fascia", load), ker_elongation("4_no_fascia_no_intrinsic", load)) << load;
  }
}

// The compliant fascia (Gefen 2002) lets the intact arch elongate more than the nominal
// (Natali 2010) at every load (measured at 300 N: 1.42 vs 0.46 mm).
TEST(SlowKerFindings, GefenFasciaElongatesMoreThanNatali) {
  for (double load : {100.0, 300.0, 600.0, 1000.0, 2000.0, 3000.0})
    EXPECT_GT(ker_elongation("2_intact_gefen", load), ker_elongation("1_intact_natali", load)) << load;
}

// Fig 2B: 15 deg of toe extension (windlass) shifts the force-displacement curve to smaller
// displacement, with a similar slope. Shift at the toes-0 loads (the paper's matched points):
// positive everywhere. Slopes: least-squares compliance of each curve over the common force
// range; their ratio must be within 5 % of 1. Why 5 %: over the 3.5 BW of the curve a 5 % slope
// difference accumulates ~1.1 mm, the size of the shift itself, so a larger one would no longer
// be "a shift with a similar slope". Measured on the nominal model: mean shift 1.02 mm,
// compliance ratio ~0.99 (the experimental curves: mean shift 1.30 mm).
TEST(SlowYawarFindings, ToeExtensionShiftsTheCurveToSmallerDisplacementWithASimilarSlope) {
  const ExperimentResult& er = experiment_run("yawar2021");
  const ForceDeformationCurve toe0 = simulated_curve(er, case_run("yawar2021", "toe0"));
  const ForceDeformationCurve toe15 = simulated_curve(er, case_run("yawar2021", "toe15"));
  MatchedForceOptions o;
  o.sampling = ForceSampling::kFirstCurvePoints;
  const CurveShift s = calc_curve_shift(toe0, toe15, o);
  EXPECT_GT(s.min_shift, 0.0) << "toes 15 deg must displace less at every matched force";
  EXPECT_GT(s.mean_shift, 0.5);
  EXPECT_LT(s.mean_shift, 2.0);
  const StiffnessRatio r = calc_stiffness_ratio(toe0, toe15);
  EXPECT_NEAR(r.slope_ratio, 1.0, 0.05) << "compliance toe0 " << r.compliance_first
                                        << " mm/BW, toe15 " << r.compliance_second << " mm/BW";
  std::cout << "[ yawar ] shift mean " << s.mean_shift << " mm (min " << s.min_shift << ", max "
            << s.max_shift << "), slope ratio " << r.slope_ratio << "\n";
}

// Fig 2C, Welte: arch stiffness with the toes at -30 deg relative to +30 deg, as the ratio of the
// fitted stiffnesses over 0..1 BW (compare.hpp: > 1 means the plantarflexed foot is stiffer, i.e.
// the dorsiflexed foot is less stiff) and the ratio of the normalised compressions at 1 BW.
StiffnessRatio welte_ratio(const std::string& group, const std::string& column) {
  const ExperimentResult& er = experiment_run("welte2018");
  return calc_stiffness_ratio(simulated_curve(er, case_run("welte2018", group + "_toe_minus30"), column),
                              simulated_curve(er, case_run("welte2018", group + "_toe_plus30"), column));
}

// The paper's finding, reproduced with the navicular height AS THE PAPER COMPUTED IT
// (compression_norm_published_1: 3dpredictsim getNavicularHeight.m multiplies every joint angle
// by pi/180 although they are already radians, D'Hondt et al. 2024 static tests): with baseline
// activation 0.01 the dorsiflexed toes (+30) give a less stiff arch (more compression), as Welte
// et al. measured; without activation the effect reverses. With the radians bug the "navicular
// drop" is mostly the drop of the tibia, so this reproduces the published figure, not a
// physically meaningful navicular drop (see the next test).
// The finding is read as the paper's figure shows it, on the compression reached at 1 BW (the
// secant ratio; the curves' end points 0.84 vs 1.00 with activation, 1.00 vs 0.88 without). The
// least-squares slope over 0..1 BW does not carry it with activation (measured 0.93: the
// published curves cross below 0.5 BW), so it is printed, not asserted.
TEST(SlowWelteFindings, PublishedMeasureDorsiflexedToesLessStiffWithActivationReversedWithout) {
  const StiffnessRatio baseline = welte_ratio("baseline", "compression_norm_published_1");
  const StiffnessRatio passive = welte_ratio("passive", "compression_norm_published_1");
  EXPECT_GT(baseline.secant_ratio, 1.0);
  EXPECT_LT(passive.secant_ratio, 1.0);
  std::cout << "[ welte published ] baseline slope ratio " << baseline.slope_ratio << ", secant "
            << baseline.secant_ratio << "; passive slope ratio " << passive.slope_ratio
            << ", secant " << passive.secant_ratio << "\n";
}

// What the model gives with the physically correct navicular drop (compression_norm_1, the real
// navicular station of midfoot_r in ground): the plantarflexed toes (-30) compress the arch MORE
// than +30 at both activations, i.e. the windlass stiffens the arch, the opposite of Welte's
// measurement and of the paper's activated result. Pinned here so that a change in the model
// that flips it is noticed (it is not a claim of the paper).
TEST(SlowWelteFindings, CorrectMeasurePlantarflexedToesCompressMoreAtBothActivations) {
  for (const char* group : {"baseline", "passive"}) {
    const StiffnessRatio r = welte_ratio(group, "compression_norm_1");
    EXPECT_LT(r.slope_ratio, 1.0) << group;
    EXPECT_LT(r.secant_ratio, 1.0) << group;
    // At 1 BW (600 N, the last load <= 608 N) the -30 foot reaches the group maximum 1.
    const double minus = value_at_load(case_run("welte2018", std::string(group) + "_toe_minus30"), 600,
                                       "compression_mm");
    const double plus = value_at_load(case_run("welte2018", std::string(group) + "_toe_plus30"), 600,
                                      "compression_mm");
    EXPECT_GT(minus, plus) << group << ": navicular drop at 600 N, -30 vs +30 deg";
    std::cout << "[ welte correct ] " << group << " slope ratio " << r.slope_ratio << ", secant "
              << r.secant_ratio << "; drop at 600 N: -30 " << minus << " mm, +30 " << plus << " mm\n";
  }
}

}  // namespace
}  // namespace footbench
