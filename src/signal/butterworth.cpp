#include "signal/butterworth.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace footbench::signal {

namespace {
constexpr Eigen::Index kPad = 6;  // 3 * filter order, as MATLAB filtfilt
}  // namespace

Biquad butterworth_lowpass2(double cutoff_hz, double sample_rate_hz) {
  if (!(sample_rate_hz > 0.0) || !(cutoff_hz > 0.0) || !(cutoff_hz < 0.5 * sample_rate_hz))
    throw std::invalid_argument("Butterworth low-pass: cutoff " + std::to_string(cutoff_hz) +
                                " Hz must lie in (0, fs/2) for fs = " +
                                std::to_string(sample_rate_hz) + " Hz");
  const double k = std::tan(std::numbers::pi * cutoff_hz / sample_rate_hz);
  const double k2 = k * k, d = 1.0 + std::numbers::sqrt2 * k + k2;
  return {k2 / d, 2.0 * k2 / d, k2 / d, 2.0 * (k2 - 1.0) / d, (1.0 - std::numbers::sqrt2 * k + k2) / d};
}

Eigen::VectorXd filter_from_steady_state(const Biquad& f, const Eigen::VectorXd& x) {
  Eigen::VectorXd y(x.size());
  if (x.size() == 0) return y;
  // Steady state of the two delay registers for the constant input x_0 (output gain * x_0).
  const double gain = (f.b0 + f.b1 + f.b2) / (1.0 + f.a1 + f.a2);
  double z2 = (f.b2 - f.a2 * gain) * x(0);
  double z1 = (f.b1 + f.b2 - (f.a1 + f.a2) * gain) * x(0);
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double yi = f.b0 * x(i) + z1;
    z1 = f.b1 * x(i) - f.a1 * yi + z2;
    z2 = f.b2 * x(i) - f.a2 * yi;
    y(i) = yi;
  }
  return y;
}

Eigen::VectorXd filter_forward_backward(const Biquad& f, const Eigen::VectorXd& x) {
  const Eigen::Index n = x.size();
  if (n <= kPad)
    throw std::invalid_argument("zero-phase filter: " + std::to_string(n) +
                                " samples; needs more than " + std::to_string(kPad));
  // Odd reflection about each end value.
  Eigen::VectorXd ext(n + 2 * kPad);
  for (Eigen::Index k = 0; k < kPad; ++k) {
    ext(k) = 2.0 * x(0) - x(kPad - k);
    ext(n + kPad + k) = 2.0 * x(n - 1) - x(n - 2 - k);
  }
  ext.segment(kPad, n) = x;
  // Forward, then backward over the reversed result.
  const Eigen::VectorXd forward = filter_from_steady_state(f, ext);
  const Eigen::VectorXd backward = filter_from_steady_state(f, forward.reverse());
  return backward.reverse().segment(kPad, n);
}

Eigen::VectorXd filter_forward_backward_periodic(const Biquad& f, const Eigen::VectorXd& x) {
  const Eigen::Index n = x.size();
  if (n < 3) throw std::invalid_argument("periodic zero-phase filter: needs >= 3 samples");
  if (x(n - 1) != x(0))
    throw std::invalid_argument("periodic zero-phase filter: the last sample " +
                                std::to_string(x(n - 1)) + " must close the cycle (equal the first " +
                                std::to_string(x(0)) + ")");
  const Eigen::Index period = n - 1;
  // Padding: r^L <= 1e-17 for the pole radius r = sqrt(a2) (complex pair), and >= one period.
  const double r = std::sqrt(f.a2);
  const Eigen::Index decay = r > 0.0 ? static_cast<Eigen::Index>(std::ceil(-39.2 / std::log(r))) : 1;
  const Eigen::Index pad = std::max(period, decay);
  Eigen::VectorXd ext(period + 2 * pad);
  for (Eigen::Index k = 0; k < ext.size(); ++k) {
    const Eigen::Index i = ((k - pad) % period + period) % period;
    ext(k) = x(i);
  }
  const Eigen::VectorXd forward = filter_from_steady_state(f, ext);
  const Eigen::VectorXd backward = filter_from_steady_state(f, forward.reverse()).reverse();
  Eigen::VectorXd y(n);
  y.head(period) = backward.segment(pad, period);
  y(period) = y(0);
  return y;
}

namespace {

// fs = (n - 1) / (t_last - t_0) after checking the sizes and the times.
double sample_rate_of(const Eigen::VectorXd& time, const Eigen::MatrixXd& values) {
  const Eigen::Index n = time.size();
  if (values.rows() != n)
    throw std::invalid_argument("zero-phase filter: " + std::to_string(values.rows()) +
                                " rows of values for " + std::to_string(n) + " times");
  if (n < 2) throw std::invalid_argument("zero-phase filter: needs at least 2 samples");
  for (Eigen::Index i = 1; i < n; ++i)
    if (!(time(i) > time(i - 1)))
      throw std::invalid_argument("zero-phase filter: time must be strictly increasing (sample " +
                                  std::to_string(i) + ")");
  return static_cast<double>(n - 1) / (time(n - 1) - time(0));
}

}  // namespace

Eigen::MatrixXd lowpass_zero_phase(const Eigen::VectorXd& time, const Eigen::MatrixXd& values,
                                   double cutoff_hz) {
  const Biquad f = butterworth_lowpass2(cutoff_hz, sample_rate_of(time, values));
  Eigen::MatrixXd out(values.rows(), values.cols());
  for (Eigen::Index c = 0; c < values.cols(); ++c) out.col(c) = filter_forward_backward(f, values.col(c));
  return out;
}

Eigen::MatrixXd lowpass_zero_phase_periodic(const Eigen::VectorXd& time,
                                            const Eigen::MatrixXd& values, double cutoff_hz) {
  const Biquad f = butterworth_lowpass2(cutoff_hz, sample_rate_of(time, values));
  Eigen::MatrixXd out(values.rows(), values.cols());
  for (Eigen::Index c = 0; c < values.cols(); ++c)
    out.col(c) = filter_forward_backward_periodic(f, values.col(c));
  return out;
}

}  // namespace footbench::signal
