// Helpers for the law tests: tolerances from printed digits and Jet-vs-finite-difference checks.
#pragma once

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>

namespace footbench::test {

// Half a unit in the last printed digit of a decimal number as printed in a spec table:
// "74.98" -> 0.005, "-0.01307" -> 5e-6, "1802" -> 0.5, "3.2e20" -> 5e18, "2.3e-5" -> 5e-7.
// A value rounded to its printed digits differs from the exact one by at most this much.
inline double half_unit_last_digit(const std::string& printed) {
  const std::size_t e = printed.find_first_of("eE");
  const std::string mantissa = printed.substr(0, e);
  const int exponent = e == std::string::npos ? 0 : std::atoi(printed.c_str() + e + 1);
  const std::size_t dot = mantissa.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(mantissa.size() - dot - 1);
  return 0.5 * std::pow(10.0, exponent - decimals);
}

inline double printed_value(const std::string& printed) { return std::strtod(printed.c_str(), nullptr); }

// EXPECT that `computed` rounds to the printed value: |computed - printed| <= half a unit of the
// last printed digit (plus 1e-12 relative for the decimal representation of the bound itself).
#define EXPECT_MATCHES_PRINTED(computed, printed, what)                                        \
  do {                                                                                         \
    const double fb_v_ = ::footbench::test::printed_value(printed);                            \
    const double fb_tol_ = ::footbench::test::half_unit_last_digit(printed) * (1.0 + 1e-9) +   \
                           1e-12 * std::abs(fb_v_);                                            \
    EXPECT_NEAR((computed), fb_v_, fb_tol_) << (what) << " (printed " << (printed) << ")";     \
  } while (0)

// Round-trip text of a double for writing test tables.
inline std::string to_csv_number(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

using Jet1 = ceres::Jet<double, 1>;

// Derivative of a scalar function f (a generic lambda taking double or Jet1) at x, by Jet.
template <typename F>
double jet_derivative(const F& f, double x) {
  return f(Jet1(x, 0)).v[0];
}

// Central finite difference (f(x+h) - f(x-h)) / (2h): truncation error h^2/6 |f'''|, round-off
// ~ eps |f| / h.
template <typename F>
double central_difference(const F& f, double x, double h) {
  return (f(x + h) - f(x - h)) / (2.0 * h);
}

// EXPECT the Jet derivative to equal the central difference with step h within
// rtol * max(|jet|, |fd|) + atol, and the Jet value to equal the double value to rounding
// (Jet division multiplies by the reciprocal, so the last bit may differ: 1e-12 relative + 1e-15).
template <typename F>
void expect_derivative_matches_fd(const F& f, double x, double h, double rtol, double atol,
                                  const std::string& what) {
  const Jet1 j = f(Jet1(x, 0));
  const double fd = central_difference(f, x, h);
  const double v = f(x);
  EXPECT_NEAR(j.a, v, 1e-12 * std::abs(v) + 1e-15) << what << ": Jet value differs from double value at x = " << x;
  EXPECT_TRUE(std::isfinite(j.v[0])) << what << ": non-finite derivative at x = " << x;
  EXPECT_NEAR(j.v[0], fd, rtol * std::max(std::abs(j.v[0]), std::abs(fd)) + atol)
      << what << " at x = " << x << " (step " << h << ")";
}

// EXPECT every partial derivative of a function of N inputs (a generic lambda taking
// std::array<T, N> for T = double and ceres::Jet<double, N>) to equal the central difference with
// step h[i] in input i, within rtol * max(|jet|, |fd|) + atol; and the Jet value to equal the
// double value to rounding (as expect_derivative_matches_fd).
template <std::size_t N, typename F>
void expect_gradient_matches_fd(const F& f, const std::array<double, N>& x,
                                const std::array<double, N>& h, double rtol, double atol,
                                const std::string& what) {
  using JetN = ceres::Jet<double, static_cast<int>(N)>;
  std::array<JetN, N> xj;
  for (std::size_t i = 0; i < N; ++i) xj[i] = JetN(x[i], static_cast<int>(i));
  const JetN j = f(xj);
  const double v = f(x);
  EXPECT_NEAR(j.a, v, 1e-12 * std::abs(v) + 1e-15) << what << ": Jet value differs from double value";
  for (std::size_t i = 0; i < N; ++i) {
    std::array<double, N> xp = x, xm = x;
    xp[i] += h[i];
    xm[i] -= h[i];
    const double fd = (f(xp) - f(xm)) / (2.0 * h[i]);
    EXPECT_TRUE(std::isfinite(j.v[i])) << what << ": non-finite derivative in input " << i;
    EXPECT_NEAR(j.v[i], fd, rtol * std::max(std::abs(j.v[i]), std::abs(fd)) + atol)
        << what << ", derivative in input " << i << " (step " << h[i] << ")";
  }
}

}  // namespace footbench::test
