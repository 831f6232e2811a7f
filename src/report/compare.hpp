// Comparison of simulated force-deformation curves with the digitised experiments
// (Ker et al. 1987; Yawar et al. 2021; Welte et al. 2018; D'Hondt et al. 2024 Fig 2;
// reference_data/README.md).
//
// 1. Agreement with the loading branch (every case with a reference curve):
//    overlapping force range [F_lo, F_hi] = [max(F_sim,first, min F_exp), min(F_sim,last, max F_exp)].
//    Every experimental point i with F_lo <= F_i <= F_hi is compared at its own force:
//      e_i = d_sim(F_i) - d_exp,i,   d_sim = linear interpolation of the simulation in force.
//    rms = sqrt(mean e_i^2), max_abs = max |e_i|, mean = mean e_i (positive: simulation deforms
//    more). Fewer than 5 such points -> ComparisonError naming both curves.
//    The simulation must increase strictly in force (converged points in load order). The
//    experimental branch may wiggle in force (the digitiser going round the loop tip, e.g. Welte
//    rows 74-75): it is never reordered, smoothed or interpolated; each of its points is simply
//    compared at its own force, so a wiggle costs nothing but the points it holds.
//
// 2. Shift between two curves at matched force (Yawar: toes 0 deg vs 15 deg), for simulated and
//    experimental pairs alike: s(F) = d_first(F) - d_second(F) at forces F_k in the common range.
//      mean_shift     = mean s                 rms_about_mean = rms(s - mean_shift)
//      paper_offset   = rms(s)                 paper_rmse     = rms(s - paper_offset)
//    The paper's two are what Lars-DHondt-KUL/3dpredictsim Plots/plot_paper_figure_static.m
//    @73fe6359 prints: offset = rms(dH_0 - dH_15), rmse = rms(dH_0 - (dH_15 + offset)).
//
// 3. Stiffness ratio between two curves (Welte: toes -30 deg vs +30 deg). Definition used here:
//    over the common force range, sampled at matched forces, fit d = a + c F by least squares to
//    each curve (c = compliance, deformation unit per force unit; stiffness k = 1/c).
//      slope_ratio  = k_first / k_second = c_second / c_first
//    The fit ignores each curve's zero (an offset in d does not change it) and averages over the
//    whole range. Also given: the secant ratio at one force F_s (default: top of the common range)
//      secant_ratio = (F_s / d_first(F_s)) / (F_s / d_second(F_s)) = d_second(F_s) / d_first(F_s)
//    For Welte, > 1 means the plantarflexed (-30 deg) foot is stiffer.
//
// Matched forces for 2 and 3: both curves are reduced to their force-increasing part (a point is
// kept only if its force exceeds every earlier force; this drops the digitiser's steps back at a
// loop tip and nothing from a simulation), interpolated linearly in force, and sampled either on
// a uniform grid over the common range, or at the first curve's own forces (two simulations
// solved at the same loads: the paper's matched points).
#pragma once

#include <optional>
#include <stdexcept>
#include <string>

#include "experiments/reference_data.hpp"

namespace footbench {

// Two curves that cannot be compared; the message names the curves and the reason.
class ComparisonError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Smallest number of compared points for any agreement, shift or ratio.
inline constexpr int kMinOverlapPoints = 5;

struct LoadingBranchAgreement {
  std::string simulated, experimental;  // curve names
  std::string force_unit, deformation_unit;
  double force_min = 0, force_max = 0;  // overlapping force range
  int overlap_points = 0;               // experimental points compared
  double rms = 0;                       // rms of d_sim - d_exp at matched force
  double max_abs = 0;                   // largest |d_sim - d_exp|
  double force_at_max_abs = 0;          // experimental force where it occurs
  double mean = 0;                      // mean of d_sim - d_exp
};

// Agreement of a simulated curve (converged points, load order) with an experimental loading
// branch in the same units. ComparisonError when fewer than min_overlap_points overlap.
LoadingBranchAgreement compare_loading_branch(const ForceDeformationCurve& simulated,
                                              const ForceDeformationCurve& experimental,
                                              int min_overlap_points = kMinOverlapPoints);

// The points whose force exceeds the force of every earlier point (order kept).
ForceDeformationCurve force_increasing_part(const ForceDeformationCurve& curve);

// Deformation at `force` by linear interpolation on force_increasing_part(curve).
// ComparisonError outside its force range.
double deformation_at_force(const ForceDeformationCurve& curve, double force);

enum class ForceSampling {
  kUniformGrid,        // grid_points forces evenly spaced over the common range, ends included
  kFirstCurvePoints,   // the first curve's own forces inside the common range
};

struct MatchedForceOptions {
  ForceSampling sampling = ForceSampling::kUniformGrid;
  int grid_points = 201;
  // Narrow the common range (never widen it: no extrapolation).
  std::optional<double> force_min, force_max;
  int min_points = kMinOverlapPoints;
};

struct CurveShift {
  std::string first, second;
  std::string force_unit, deformation_unit;
  double force_min = 0, force_max = 0;  // range actually sampled
  int points = 0;
  double mean_shift = 0;       // mean of d_first - d_second
  double rms_about_mean = 0;   // rms of (shift - mean_shift)
  double min_shift = 0, max_shift = 0;
  double paper_offset = 0;     // rms(d_first - d_second)                (3dpredictsim "offset")
  double paper_rmse = 0;       // rms(d_first - (d_second + paper_offset)) (3dpredictsim "rmse")
};

// Shift of `second` relative to `first` at matched force (Yawar: first = toes 0, second = 15).
CurveShift calc_curve_shift(const ForceDeformationCurve& first, const ForceDeformationCurve& second,
                            const MatchedForceOptions& options = {});

struct StiffnessRatio {
  std::string first, second;
  std::string force_unit, deformation_unit;
  double force_min = 0, force_max = 0;  // range actually sampled
  int points = 0;
  double compliance_first = 0, compliance_second = 0;  // fitted slope d(deformation)/d(force)
  double stiffness_first = 0, stiffness_second = 0;    // 1 / compliance
  double slope_ratio = 0;   // stiffness_first / stiffness_second
  double secant_force = 0;
  double secant_ratio = 0;  // d_second(secant_force) / d_first(secant_force)
};

// Stiffness of `first` relative to `second` (Welte: first = toes -30, second = +30).
// secant_force defaults to the top of the common range.
StiffnessRatio calc_stiffness_ratio(const ForceDeformationCurve& first,
                                    const ForceDeformationCurve& second,
                                    const MatchedForceOptions& options = {},
                                    std::optional<double> secant_force = std::nullopt);

}  // namespace footbench
