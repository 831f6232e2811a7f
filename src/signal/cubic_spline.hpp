// Interpolating cubic splines of sampled trajectories (value, first and second derivative at any
// time), and linear resampling. Depends only on Eigen.
//
// On each interval [x_i, x_{i+1}], h_i = x_{i+1} - x_i, s = t - x_i, with knot second
// derivatives M_i:
//   S(t) = y_i + b_i s + M_i/2 s^2 + (M_{i+1} - M_i)/(6 h_i) s^3,
//   b_i = (y_{i+1} - y_i)/h_i - h_i (2 M_i + M_{i+1})/6.
// C2 continuity at the interior knots gives, for i = 1..n-1,
//   h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 [(y_{i+1} - y_i)/h_i - (y_i - y_{i-1})/h_{i-1}],
// closed by the end conditions:
//   not-a-knot  S''' continuous at x_1 and x_{n-1} (the first two and the last two intervals are
//               one cubic each), as MATLAB's spline(x, y) (PredSim getIK.m uses it;
//               Falisse et al. 2019, data-informed guess). Reproduces any cubic exactly. Outside
//               [x_0, x_n] the end cubics continue (MATLAB ppval's extrapolation).
//   periodic    S, S', S'' equal at x_0 and x_n; requires y_n == y_0 exactly (the caller closes
//               the cycle); t outside [x_0, x_n] is wrapped by the period x_n - x_0.
// Needs >= 4 knots, strictly increasing, all finite (std::invalid_argument otherwise). The
// (almost tridiagonal) system is solved by sparse LU: O(n).
#pragma once

#include <Eigen/Core>

namespace footbench::signal {

enum class SplineEnds { kNotAKnot, kPeriodic };

class CubicSpline {
 public:
  CubicSpline(const Eigen::VectorXd& x, const Eigen::VectorXd& y, SplineEnds ends);

  struct Sample {
    double value, first_derivative, second_derivative;
  };
  Sample evaluate(double t) const;
  double value(double t) const { return evaluate(t).value; }
  double first_derivative(double t) const { return evaluate(t).first_derivative; }
  double second_derivative(double t) const { return evaluate(t).second_derivative; }

  const Eigen::VectorXd& knots() const { return x_; }
  // The spline's second derivatives at the knots, M_0..M_n.
  const Eigen::VectorXd& knot_second_derivatives() const { return m_; }

 private:
  Eigen::VectorXd x_, y_, m_;
  SplineEnds ends_;
};

// Linear interpolation of each column of `values` (rows = samples at strictly increasing `x`)
// at the points `at`, which must lie within [x_0, x_last] (std::invalid_argument otherwise).
Eigen::MatrixXd interpolate_linear(const Eigen::VectorXd& x, const Eigen::MatrixXd& values,
                                   const Eigen::VectorXd& at);

}  // namespace footbench::signal
