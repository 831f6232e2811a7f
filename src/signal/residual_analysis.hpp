// Choosing a low-pass cutoff from the data: Winter's residual analysis (Winter DA, Biomechanics
// and Motor Control of Human Movement, 4th ed., Wiley 2009: "residual analysis").
//
// For a signal x sampled at fs, the residual R(fc) = sqrt(mean((x - lowpass(x, fc))^2)) falls as
// the cutoff fc rises. Above the signal's bandwidth what the filter removes is noise only, and R
// falls along a straight line; its intercept a at fc = 0 estimates the noise's RMS. The cutoff is
// the lowest candidate whose residual is at most a: there the signal that is removed is as large
// as the noise that is kept.
//
// Candidates: 0.5 Hz steps from 1 Hz up to 0.4 fs (the Butterworth design's limit is fs/2). The
// line is fitted by least squares to the residuals of the upper half of the candidates. A signal
// with no noise to find — the chosen cutoff lies in the fitted (noise) band, or the intercept is
// not positive — gets no cutoff: filtering it would only bias it. Fewer than four candidates
// (fs below 12.5 Hz) also give none.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include <Eigen/Core>

namespace footbench::signal {

struct ResidualAnalysis {
  std::vector<double> cutoffs_hz, residuals;  // the candidates and R at each
  double noise_rms = 0;                        // the line's intercept a
  std::optional<double> cutoff_hz;             // none: no noise found (do not filter)
};

// `lowpass(x, fc)` filters x at fc (the filter that will be applied, e.g. the periodic variant).
ResidualAnalysis residual_analysis(
    const Eigen::VectorXd& x, double sample_rate_hz,
    const std::function<Eigen::VectorXd(const Eigen::VectorXd&, double)>& lowpass);

}  // namespace footbench::signal
