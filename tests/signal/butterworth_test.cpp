// Zero-phase Butterworth low-pass (signal/butterworth.hpp) against its closed-form design, the
// analytic forward-backward gain of a sinusoid, and constant signals.
#include "signal/butterworth.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace footbench::signal {
namespace {

// fc = fs/4: K = tan(pi/4) = 1, D = 2 + sqrt(2): b0 = 1/(2 + sqrt 2) = 0.29289321881, b1 = 2 b0,
// a1 = 0, a2 = (2 - sqrt 2)/(2 + sqrt 2) = 0.17157287525 (MATLAB butter(2, 0.5):
// b = [0.2929 0.5858 0.2929], a = [1 0 0.1716]).
TEST(Butterworth, QuarterSamplingRateCoefficientsMatchClosedForm) {
  const Biquad f = butterworth_lowpass2(25.0, 100.0);
  EXPECT_NEAR(f.b0, 0.29289321881345248, 1e-15);
  EXPECT_NEAR(f.b1, 0.58578643762690497, 1e-15);
  EXPECT_NEAR(f.b2, 0.29289321881345248, 1e-15);
  EXPECT_NEAR(f.a1, 0.0, 1e-15);
  EXPECT_NEAR(f.a2, 0.17157287525380990, 1e-15);
  EXPECT_THROW(butterworth_lowpass2(50.0, 100.0), std::invalid_argument);
  EXPECT_THROW(butterworth_lowpass2(0.0, 100.0), std::invalid_argument);
}

// Forward-backward gain G(f) = |H(f)|^2 = 1 / (1 + (tan(pi f/fs) / tan(pi fc/fs))^4), phase 0:
// G(fc) = 1/2. Sinusoids sin(2 pi f t) at fs = 100 Hz over 20 s, fc = 6 Hz; least-squares fit of
// A sin + B cos over the interior [2 s, 18 s] (the end transients decay as the pole radius
// 0.766^k, e^-53 after 200 samples): A = G(f) and B = 0 to 1e-10.
TEST(Butterworth, ForwardBackwardGainOfSinusoidIsSquaredMagnitude) {
  const double fs = 100.0, fc = 6.0;
  const Biquad filt = butterworth_lowpass2(fc, fs);
  const int n = 2001;
  for (double f : {1.0, 3.0, 6.0, 12.0, 20.0}) {
    Eigen::VectorXd x(n), t(n);
    for (int i = 0; i < n; ++i) {
      t(i) = i / fs;
      x(i) = std::sin(2.0 * std::numbers::pi * f * t(i));
    }
    const Eigen::VectorXd y = filter_forward_backward(filt, x);
    Eigen::MatrixXd basis(1601, 2);
    Eigen::VectorXd rhs(1601);
    for (int k = 0; k < 1601; ++k) {
      const double w = 2.0 * std::numbers::pi * f * t(200 + k);
      basis(k, 0) = std::sin(w);
      basis(k, 1) = std::cos(w);
      rhs(k) = y(200 + k);
    }
    const Eigen::Vector2d ab = basis.colPivHouseholderQr().solve(rhs);
    const double ratio = std::tan(std::numbers::pi * f / fs) / std::tan(std::numbers::pi * fc / fs);
    const double gain = 1.0 / (1.0 + std::pow(ratio, 4));
    EXPECT_NEAR(ab(0), gain, 1e-10) << f << " Hz";
    EXPECT_NEAR(ab(1), 0.0, 1e-10) << f << " Hz (phase)";
    if (f == fc) {
      EXPECT_NEAR(ab(0), 0.5, 1e-10);
    }
  }
}

// A constant passes unchanged everywhere, ends included (odd reflection of a constant is the
// constant, and each pass starts in its steady state).
TEST(Butterworth, ConstantPassesUnchangedIncludingEnds) {
  const Biquad filt = butterworth_lowpass2(6.0, 96.3);
  const Eigen::VectorXd x = Eigen::VectorXd::Constant(50, 0.9024);
  const Eigen::VectorXd y = filter_forward_backward(filt, x);
  EXPECT_LT((y - x).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_THROW(filter_forward_backward(filt, Eigen::VectorXd::Zero(6)), std::invalid_argument);
  EXPECT_NO_THROW(filter_forward_backward(filt, Eigen::VectorXd::Zero(7)));
}

// One pass from the steady state equals the difference equation run by hand over the first
// samples of a step (x = 1, 1, 2, 2, ...): y_k = b0 x_k + b1 x_{k-1} + b2 x_{k-2} - a1 y_{k-1}
// - a2 y_{k-2} with the history x_{-1} = x_{-2} = 1, y_{-1} = y_{-2} = G = 1.
TEST(Butterworth, SinglePassFollowsDifferenceEquation) {
  const Biquad f = butterworth_lowpass2(6.0, 100.0);
  Eigen::VectorXd x(6);
  x << 1, 1, 2, 2, 2, 2;
  const Eigen::VectorXd y = filter_from_steady_state(f, x);
  double xm1 = 1, xm2 = 1, ym1 = 1, ym2 = 1;
  for (int k = 0; k < 6; ++k) {
    const double yk = f.b0 * x(k) + f.b1 * xm1 + f.b2 * xm2 - f.a1 * ym1 - f.a2 * ym2;
    EXPECT_NEAR(y(k), yk, 1e-14) << k;
    xm2 = xm1;
    xm1 = x(k);
    ym2 = ym1;
    ym1 = yk;
  }
}

// The sampling rate comes from the mean time step: (n - 1)/(t_last - t_0) = 99/1.0277 Hz for the
// IK file's grid (Falisse et al. 2019, data-informed guess), one column at a time.
TEST(Butterworth, LowpassUsesMeanTimeStep) {
  const int n = 100;
  Eigen::VectorXd t(n);
  Eigen::MatrixXd v(n, 2);
  for (int i = 0; i < n; ++i) {
    t(i) = 1.0277 * i / 99.0 + (i % 3 == 1 ? 1e-4 : 0.0);  // slightly uneven steps
    v(i, 0) = std::sin(6.0 * t(i)) + 0.05 * std::sin(200.0 * t(i));
    v(i, 1) = std::cos(3.0 * t(i));
  }
  const Eigen::MatrixXd y = lowpass_zero_phase(t, v, 6.0);
  const Biquad f = butterworth_lowpass2(6.0, 99.0 / 1.0277);
  EXPECT_LT((y.col(0) - filter_forward_backward(f, v.col(0))).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((y.col(1) - filter_forward_backward(f, v.col(1))).cwiseAbs().maxCoeff(), 1e-15);
  Eigen::VectorXd bad = t;
  bad(5) = bad(4);
  EXPECT_THROW(lowpass_zero_phase(bad, v, 6.0), std::invalid_argument);
}

// Periodic variant: one closed cycle of 100 samples at fs = 99/1.0277 Hz (the IK file's grid)
// holding m = 1, 4, 6 and 15 whole periods of cos(2 pi m k/100 + 0.3) comes out as G(f) times
// itself at every sample, ends included (f = m fs/100; circular filtering of a sinusoid is
// exact): to 1e-12. A ramp is not periodic: the open cycle is refused.
TEST(Butterworth, PeriodicCycleFiltersSinusoidsExactlyIncludingEnds) {
  const double fs = 99.0 / 1.0277, fc = 6.0;
  const Biquad filt = butterworth_lowpass2(fc, fs);
  for (int m : {1, 4, 6, 15}) {
    Eigen::VectorXd x(101);
    for (int k = 0; k <= 100; ++k) x(k) = std::cos(2.0 * std::numbers::pi * m * k / 100.0 + 0.3);
    x(100) = x(0);
    const Eigen::VectorXd y = filter_forward_backward_periodic(filt, x);
    const double f = m * fs / 100.0;
    const double ratio = std::tan(std::numbers::pi * f / fs) / std::tan(std::numbers::pi * fc / fs);
    const double gain = 1.0 / (1.0 + std::pow(ratio, 4));
    EXPECT_LT((y - gain * x).cwiseAbs().maxCoeff(), 1e-12) << m << " periods, gain " << gain;
  }
  Eigen::VectorXd ramp = Eigen::VectorXd::LinSpaced(101, 0.0, 1.0);
  EXPECT_THROW(filter_forward_backward_periodic(filt, ramp), std::invalid_argument);
  // Per column with the sampling rate from the time grid.
  Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(101, 0.0, 1.0277 * 100.0 / 99.0);
  Eigen::MatrixXd v(101, 1);
  for (int k = 0; k <= 100; ++k) v(k, 0) = std::sin(2.0 * std::numbers::pi * 4 * k / 100.0);
  v(100, 0) = v(0, 0);
  const Eigen::MatrixXd y = lowpass_zero_phase_periodic(t, v, fc);
  EXPECT_LT((y.col(0) - filter_forward_backward_periodic(filt, v.col(0))).cwiseAbs().maxCoeff(), 1e-15);
}

}  // namespace
}  // namespace footbench::signal
