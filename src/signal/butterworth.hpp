// Zero-phase low-pass filtering of sampled trajectories: a 2nd-order Butterworth low-pass applied
// forward and backward, as MATLAB's butter + filtfilt (PredSim VariousFunctions/getIK.m filters
// measured coordinates so, 6 Hz; Falisse et al. 2019, data-informed guess). Depends only on Eigen.
//
// Design (bilinear transform with pre-warping, = MATLAB butter(2, fc/(fs/2))): K = tan(pi fc/fs),
//   D = 1 + sqrt(2) K + K^2,  b = [K^2, 2 K^2, K^2] / D,  a = [1, 2 (K^2 - 1) / D, (1 - sqrt(2) K + K^2) / D].
// Its magnitude response is |H(f)|^2 = 1 / (1 + (tan(pi f/fs) / K)^4): exactly 1/2 at f = fc.
// Forward then backward filtering cancels the phase and squares the magnitude: the zero-phase
// gain is G(f) = |H(f)|^2 = 1 / (1 + (tan(pi f/fs) / tan(pi fc/fs))^4), G(fc) = 1/2 (a 4th-order
// response with -6 dB, not -3 dB, at the cutoff).
//
// Ends (as MATLAB filtfilt): the signal is extended at each end by 6 = 3 (filter order) samples
// of its odd reflection about the end value (2 x_0 - x_k, k = 6..1; likewise at the far end), and
// each pass starts from the filter's steady state for a constant input equal to its first sample
// (so a constant passes unchanged to rounding); the padding is cut off afterwards. Needs more
// than 6 samples. Time steps are taken as uniform; the sampling rate is 1 / (mean time step).
// The reflection leaves end transients (a ramp of slope s per sample comes out up to ~0.2 s off
// at its first and last samples for fc/fs = 6/96), as MATLAB's.
//
// Periodic variant, for a trajectory that repeats: samples 0..n-1 of one cycle plus the closing
// sample n-1 == 0 of the next cycle (the same convention as the periodic spline). The cycle is
// extended periodically by L >= n samples at each end, L long enough for the filter's transient
// (pole radius r = sqrt(a2)) to decay below 1e-17 (r^L); the closing sample is given the first
// sample's result. A sinusoid with a whole number of periods per cycle comes out multiplied by
// G(f) exactly, ends included.
#pragma once

#include <Eigen/Core>

namespace footbench::signal {

// y_k = b0 x_k + b1 x_{k-1} + b2 x_{k-2} - a1 y_{k-1} - a2 y_{k-2}  (a0 = 1).
struct Biquad {
  double b0, b1, b2, a1, a2;
};

// 2nd-order Butterworth low-pass; cutoff in (0, fs/2) (std::invalid_argument otherwise).
Biquad butterworth_lowpass2(double cutoff_hz, double sample_rate_hz);

// One pass of the filter (direct form II transposed) from the steady state for a constant
// input x_0.
Eigen::VectorXd filter_from_steady_state(const Biquad& f, const Eigen::VectorXd& x);

// Forward-backward (zero-phase) filtering with odd-reflection padding (see above).
Eigen::VectorXd filter_forward_backward(const Biquad& f, const Eigen::VectorXd& x);

// Forward-backward filtering of one closed cycle (x(n-1) == x(0) required, std::invalid_argument
// otherwise; n >= 3) with periodic extension (see above).
Eigen::VectorXd filter_forward_backward_periodic(const Biquad& f, const Eigen::VectorXd& x);

// Each column of `values` (rows = samples at `time`, strictly increasing) low-passed at
// cutoff_hz with the 2nd-order Butterworth forward and backward; fs = (n - 1) / (t_last - t_0).
Eigen::MatrixXd lowpass_zero_phase(const Eigen::VectorXd& time, const Eigen::MatrixXd& values,
                                   double cutoff_hz);

// The same for one closed cycle per column (filter_forward_backward_periodic).
Eigen::MatrixXd lowpass_zero_phase_periodic(const Eigen::VectorXd& time,
                                            const Eigen::MatrixXd& values, double cutoff_hz);

}  // namespace footbench::signal
