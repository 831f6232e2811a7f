// Fits that must recover known parameters: the reference curves are made by the model itself
// with a perturbed parameter (written in the project's reference format to a temp folder), and
// the fit starts from the nominal value. The synthetic curves are sampled at the loads the fit
// solves, so J = 0 exactly at the true value and any error in the recovery is the optimiser's
// (or a broken translation of the parameter into the model, which would make J > 0 everywhere).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "fit/fit.hpp"
#include "fit_test_util.hpp"
#include "model/load_model.hpp"

namespace footbench::fit {
namespace {

using test::TempDir;

constexpr double kNataliK = 254.02e6;  // Pa, PlantarFasciaNatali2010 default (PredSim)

TEST(FitRecovery, NataliFasciaStiffnessFromASyntheticKerIntactCurve) {
  TempDir tmp("recover_k");
  const Experiment ker = test::ker_intact_8_loads();
  const double k_true = 1.2 * kNataliK;
  // Perturbed model written by hand (not through the fit's own translation).
  test::write_synthetic_curve(tmp.path(), ker, {"plantar_fascia.parameters.k=" + std::to_string(k_true)});

  FitRequest req;
  req.settings.reference_dir = tmp.path();
  req.experiments = {ker};
  req.target_tokens = {"ker1987/1_intact_natali"};
  req.parameters = {parse_fit_parameter("plantar_fascia.k=254.02e6:150e6:450e6")};
  req.options.max_evals = 40;
  req.options.profile = {-0.10, 0.10};
  const FitResult r = run_fit(req);

  ASSERT_EQ(r.parameters.size(), 1u);
  const ParameterReport& p = r.parameters[0];
  // The brief's criterion: recovered within 1 %.
  EXPECT_NEAR(p.fitted / k_true, 1.0, 0.01) << "fitted k = " << p.fitted;
  // The start is measurably off (k 20 % low gives a visibly more compliant arch) and the fit
  // removes almost all of it.
  EXPECT_GT(r.start.objective, 1e-4);
  EXPECT_LT(r.best.objective, 1e-3 * r.start.objective);
  EXPECT_EQ(r.penalised_evaluations, 0);
  EXPECT_EQ(r.failed_points, 0);
  EXPECT_LE(r.evaluations, req.options.max_evals);
  // Every evaluation solves the one target case: one sweep of 8 loads.
  EXPECT_EQ(r.load_points, 8 * r.sweeps);
  // A minimum: positive curvature, and J rises on both sides of the +-10 % profile.
  EXPECT_GT(p.curvature_scaled, 0.0);
  ASSERT_EQ(p.profile.size(), 2u);
  EXPECT_GT(p.profile[0].objective, r.best.objective);
  EXPECT_GT(p.profile[1].objective, r.best.objective);
  // How well determined, from the curvature and from the parabola through the profile: both
  // finite, and both say a tiny change of k raises the (near-zero) J* by 10 %.
  ASSERT_TRUE(std::isfinite(p.relative_change_for_10pct));
  ASSERT_TRUE(std::isfinite(p.relative_change_for_10pct_profile));
  EXPECT_GT(p.relative_change_for_10pct_profile, 0.0);
  EXPECT_LT(p.relative_change_for_10pct_profile, 0.01);
  EXPECT_LT(p.relative_change_for_10pct, 0.01);
  // J is smooth here (synthetic curve at the solved loads): the two estimates agree (measured:
  // within 0.04 %); 5 % allows for the quartic terms of J over the +-10 % profile.
  EXPECT_NEAR(p.relative_change_for_10pct_profile / p.relative_change_for_10pct, 1.0, 0.05);
  std::cout << "[ fit ] k: +10 % J at dk/k " << p.relative_change_for_10pct << " (curvature), "
            << p.relative_change_for_10pct_profile << " (profile)\n";
  // The target was compared over all 8 synthetic points.
  ASSERT_EQ(r.best.targets.size(), 1u);
  EXPECT_TRUE(r.best.targets[0].compared);
  EXPECT_EQ(r.best.targets[0].overlap_points, 8);
}

TEST(FitRecovery, SbplxRecoversTheSameStiffnessFromKerAndYawarCurves) {
  TempDir tmp("recover_k_two");
  const Experiment ker = test::ker_intact_8_loads();
  const Experiment yawar = test::yawar_toe0_8_loads();
  const double k_true = 1.2 * kNataliK;
  const std::string set = "plantar_fascia.parameters.k=" + std::to_string(k_true);
  test::write_synthetic_curve(tmp.path(), ker, {set});
  test::write_synthetic_curve(tmp.path(), yawar, {set});

  FitRequest req;
  req.settings.reference_dir = tmp.path();
  req.experiments = {ker, yawar};
  // A curve id and an EXPERIMENT/CASE: both forms of --target.
  req.target_tokens = {"ker1987_a_intact", "yawar2021/toe0"};
  req.parameters = {parse_fit_parameter("plantar_fascia.k=254.02e6:150e6:450e6")};
  req.options.algorithm = "sbplx";
  req.options.max_evals = 40;
  req.options.analyse = false;
  const FitResult r = run_fit(req);

  EXPECT_NEAR(r.parameters[0].fitted / k_true, 1.0, 0.01) << "fitted k = " << r.parameters[0].fitted;
  ASSERT_EQ(r.best.targets.size(), 2u);
  // Both terms vanish together (J = 0 at the truth for each curve); each started > 0.
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_GT(r.start.targets[i].term, 0.0) << r.start.targets[i].target;
    EXPECT_LT(r.best.targets[i].term, 1e-3 * r.start.targets[i].term) << r.best.targets[i].target;
  }
  EXPECT_EQ(r.load_points, 16 * r.evaluations);  // one Ker and one Yawar sweep per evaluation
}

// Two parameters: the fascia stiffness and the stress scale c1 of every ligament, from the Ker
// intact curve and Ker c (fascia and intrinsic muscle removed: the ligaments alone), each
// perturbed +20 %.
TEST(FitRecovery, SlowFasciaAndLigamentScaleFromTwoKerCurves) {
  TempDir tmp("recover_two");
  const Experiment intact = test::ker_intact_8_loads();
  const Experiment no_fascia =
      test::one_case("ker1987", "4_no_fascia_no_intrinsic", {0, 200, 400, 800, 1200, 1600, 2000, 2200});
  const double k_true = 1.2 * kNataliK, c1_true = 1.2 * 7.9884e6;
  std::vector<std::string> set = {"plantar_fascia.parameters.k=" + std::to_string(k_true)};
  const Model m = load_model(default_model_path());
  for (const PathForceElement& e : m.ligaments)
    set.push_back("ligaments[" + e.name + "].parameters.c1=" + std::to_string(c1_true));
  test::write_synthetic_curve(tmp.path(), intact, set);
  test::write_synthetic_curve(tmp.path(), no_fascia, set);

  Experiment both = intact;
  both.cases.push_back(no_fascia.cases[0]);
  FitRequest req;
  req.settings.reference_dir = tmp.path();
  req.experiments = {both};
  req.target_tokens = {"1_intact_natali", "4_no_fascia_no_intrinsic"};
  req.parameters = {parse_fit_parameter("plantar_fascia.k=254.02e6:150e6:450e6"),
                    parse_fit_parameter("ligaments.c1=7.9884e6:4e6:16e6")};
  req.options.max_evals = 80;
  const FitResult r = run_fit(req);
  EXPECT_NEAR(r.parameters[0].fitted / k_true, 1.0, 0.01);
  EXPECT_NEAR(r.parameters[1].fitted / c1_true, 1.0, 0.01);
  ASSERT_EQ(r.hessian_scaled.size(), 2u);
  // Positive definite at the minimum.
  const auto& h = r.hessian_scaled;
  EXPECT_GT(h[0][0], 0.0);
  EXPECT_GT(h[0][0] * h[1][1] - h[0][1] * h[1][0], 0.0);
}

}  // namespace
}  // namespace footbench::fit
