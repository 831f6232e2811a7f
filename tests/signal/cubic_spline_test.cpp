// Cubic splines and linear resampling (signal/cubic_spline.hpp): exact on cubics (not-a-knot),
// the periodic spline of a sinusoid against its closed form and its error bounds.
#include "signal/cubic_spline.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace footbench::signal {
namespace {

// p(t) = 2 - t + 0.5 t^2 - 0.7 t^3 on uneven knots: the not-a-knot spline is p itself, inside and
// (continuing the end cubics) outside the knots. To rounding: 1e-12 of the largest term.
TEST(CubicSpline, NotAKnotReproducesCubicExactly) {
  auto p = [](double t) { return 2.0 - t + 0.5 * t * t - 0.7 * t * t * t; };
  auto dp = [](double t) { return -1.0 + t - 2.1 * t * t; };
  auto ddp = [](double t) { return 1.0 - 4.2 * t; };
  Eigen::VectorXd x(7), y(7);
  x << 0.0, 0.3, 0.45, 1.0, 1.2, 1.9, 2.5;
  for (int i = 0; i < 7; ++i) y(i) = p(x(i));
  const CubicSpline s(x, y, SplineEnds::kNotAKnot);
  for (double t : {-0.2, 0.0, 0.1, 0.45, 0.77, 1.33, 2.2, 2.5, 2.7}) {
    const CubicSpline::Sample v = s.evaluate(t);
    EXPECT_NEAR(v.value, p(t), 1e-12 * 20.0) << t;
    EXPECT_NEAR(v.first_derivative, dp(t), 1e-12 * 20.0) << t;
    EXPECT_NEAR(v.second_derivative, ddp(t), 1e-12 * 20.0) << t;
  }
}

// Four knots (the minimum): the not-a-knot spline is the interpolating cubic.
TEST(CubicSpline, FourKnotsGiveInterpolatingCubic) {
  Eigen::VectorXd x(4), y(4);
  x << 0.0, 1.0, 3.0, 4.0;
  for (int i = 0; i < 4; ++i) y(i) = x(i) * x(i) * x(i) - 2.0 * x(i);
  const CubicSpline s(x, y, SplineEnds::kNotAKnot);
  EXPECT_NEAR(s.value(2.0), 4.0, 1e-12);
  EXPECT_NEAR(s.first_derivative(2.0), 10.0, 1e-12);
  EXPECT_NEAR(s.second_derivative(2.0), 12.0, 1e-12);
  EXPECT_THROW(CubicSpline(x.head(3), y.head(3), SplineEnds::kNotAKnot), std::invalid_argument);
}

// Periodic spline of y = sin(w t), w = 2 pi/P, on N uniform knots (h = P/N): by symmetry the knot
// second derivatives are M_i = m sin(w x_i) with, from h M_{i-1} + 4h M_i + h M_{i+1} =
// (6/h)(y_{i+1} - 2 y_i + y_{i-1}):  m = -6 (1 - cos(w h)) / (h^2 (2 + cos(w h))).
TEST(CubicSpline, PeriodicSinusoidKnotCurvatureMatchesClosedForm) {
  const double period = 1.0277;
  for (int n : {8, 20, 100}) {
    const double w = 2.0 * std::numbers::pi / period, h = period / n;
    Eigen::VectorXd x(n + 1), y(n + 1);
    for (int i = 0; i <= n; ++i) {
      x(i) = i * h;
      y(i) = std::sin(w * x(i));
    }
    y(n) = y(0);
    const CubicSpline s(x, y, SplineEnds::kPeriodic);
    const double m = -6.0 * (1.0 - std::cos(w * h)) / (h * h * (2.0 + std::cos(w * h)));
    for (int i = 0; i <= n; ++i)
      EXPECT_NEAR(s.knot_second_derivatives()(i), m * std::sin(w * x(i)), 1e-12 * w * w) << n << " " << i;
  }
}

// Error of the periodic spline of A sin(w t + phi) at 997 points per period, against the bounds
// of cubic spline interpolation (Hall & Meyer 1976, J Approx Theory 16:105): |e| <= 5/384 h^4
// |f''''|, |e'| <= 1/24 h^3 |f''''|, |e''| <= 3/8 h^2 |f''''|, |f''''| = A w^4; and the orders
// 4, 3, 2: halving h divides the errors by 16, 8 and 4 (within 10 %).
TEST(CubicSpline, PeriodicSinusoidDerivativesConvergeAtExpectedOrders) {
  const double period = 1.0277, amp = 0.3, phi = 0.4, w = 2.0 * std::numbers::pi / period;
  double previous[3] = {0, 0, 0};
  for (int n : {25, 50, 100}) {
    const double h = period / n;
    Eigen::VectorXd x(n + 1), y(n + 1);
    for (int i = 0; i <= n; ++i) {
      x(i) = i * h;
      y(i) = amp * std::sin(w * x(i) + phi);
    }
    y(n) = y(0);
    const CubicSpline s(x, y, SplineEnds::kPeriodic);
    double err[3] = {0, 0, 0};
    for (int k = 0; k < 997; ++k) {
      const double t = period * k / 997.0;
      const CubicSpline::Sample v = s.evaluate(t);
      err[0] = std::max(err[0], std::abs(v.value - amp * std::sin(w * t + phi)));
      err[1] = std::max(err[1], std::abs(v.first_derivative - amp * w * std::cos(w * t + phi)));
      err[2] = std::max(err[2], std::abs(v.second_derivative + amp * w * w * std::sin(w * t + phi)));
    }
    const double f4 = amp * std::pow(w, 4);
    EXPECT_LE(err[0], 5.0 / 384.0 * std::pow(h, 4) * f4) << n;
    EXPECT_LE(err[1], 1.0 / 24.0 * std::pow(h, 3) * f4) << n;
    EXPECT_LE(err[2], 3.0 / 8.0 * std::pow(h, 2) * f4) << n;
    if (previous[0] > 0) {
      EXPECT_NEAR(previous[0] / err[0], 16.0, 1.6) << n;
      EXPECT_NEAR(previous[1] / err[1], 8.0, 0.8) << n;
      EXPECT_NEAR(previous[2] / err[2], 4.0, 0.4) << n;
    }
    for (int j = 0; j < 3; ++j) previous[j] = err[j];
  }
}

// Periodic evaluation wraps by the period (both directions); the last value must close the cycle.
TEST(CubicSpline, PeriodicWrapsAndRequiresClosedCycle) {
  Eigen::VectorXd x(6), y(6);
  x << 0.0, 0.2, 0.5, 0.6, 0.8, 1.0;
  y << 1.0, 3.0, -1.0, 0.5, 2.0, 1.0;
  const CubicSpline s(x, y, SplineEnds::kPeriodic);
  for (double t : {0.05, 0.37, 0.91}) {
    EXPECT_NEAR(s.value(t + 1.0), s.value(t), 1e-12);
    EXPECT_NEAR(s.value(t - 2.0), s.value(t), 1e-12);
    EXPECT_NEAR(s.first_derivative(t + 3.0), s.first_derivative(t), 1e-10);
  }
  // C2 across the closing knot: the last interval's end (1e-12 before it; |S'''| < 1e4 here, so
  // the derivatives move by < 1e-8 over 1e-12) meets the first interval's start.
  EXPECT_NEAR(s.evaluate(0.0).value, s.evaluate(1.0 - 1e-12).value, 1e-8);
  EXPECT_NEAR(s.evaluate(0.0).first_derivative, s.evaluate(1.0 - 1e-12).first_derivative, 1e-8);
  EXPECT_NEAR(s.evaluate(0.0).second_derivative, s.evaluate(1.0 - 1e-12).second_derivative, 1e-8);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(s.value(x(i)), y(i), 1e-14) << i;
  y(5) = 1.0 + 1e-9;
  EXPECT_THROW(CubicSpline(x, y, SplineEnds::kPeriodic), std::invalid_argument);
  x(3) = x(2);
  y(5) = 1.0;
  EXPECT_THROW(CubicSpline(x, y, SplineEnds::kPeriodic), std::invalid_argument);
}

// Linear resampling reproduces linear functions exactly (per column), endpoints included, and
// refuses points outside the data.
TEST(LinearResampling, ReproducesLinearFunctionsAndRefusesExtrapolation) {
  Eigen::VectorXd x(4);
  x << 0.0, 0.1, 0.35, 1.0;
  Eigen::MatrixXd v(4, 2);
  for (int i = 0; i < 4; ++i) {
    v(i, 0) = 3.0 * x(i) - 1.0;
    v(i, 1) = -2.0 * x(i);
  }
  const Eigen::VectorXd at = Eigen::VectorXd::LinSpaced(7, 0.0, 1.0);
  const Eigen::MatrixXd r = interpolate_linear(x, v, at);
  for (int k = 0; k < 7; ++k) {
    EXPECT_NEAR(r(k, 0), 3.0 * at(k) - 1.0, 1e-15);
    EXPECT_NEAR(r(k, 1), -2.0 * at(k), 1e-15);
  }
  // Piecewise: between 0.1 (value 0.5 in a kinked column) and 0.35.
  Eigen::MatrixXd kinked(4, 1);
  kinked << 0.0, 1.0, 0.0, 2.0;
  EXPECT_NEAR(interpolate_linear(x, kinked, Eigen::VectorXd::Constant(1, 0.225))(0, 0), 0.5, 1e-15);
  EXPECT_THROW(interpolate_linear(x, v, Eigen::VectorXd::Constant(1, 1.0 + 1e-12)), std::invalid_argument);
  EXPECT_THROW(interpolate_linear(x, v, Eigen::VectorXd::Constant(1, -1e-12)), std::invalid_argument);
}

}  // namespace
}  // namespace footbench::signal
