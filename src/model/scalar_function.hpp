// Functions of one coordinate used by the model: joint transform axes and moving path points
// (OpenSim Constant, LinearFunction, SimmSpline, each optionally inside a MultiplierFunction).
//   constant      f(x) = scale * c
//   linear        f(x) = scale * (slope x + intercept)
//   simm_spline   f(x) = scale * s(x), s the cubic through the knots (x_i, y_i) with the
//                 end conditions of Forsythe, Malcolm & Moler (1977), "Computer Methods for
//                 Mathematical Computations", routine SPLINE (the third derivative at each end
//                 matches that of the cubic through the four end knots); two knots give the
//                 straight line; outside the knots s continues linearly with the end slope
//                 (OpenSim SimmSpline::calcValue semantics, De Groote et al. 2016; docs/gait.md).
// Templated on the scalar (double, ceres::Jet). Units: those of the coordinate and the value.
#pragma once

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace footbench {

struct ScalarFunction {
  enum class Kind { kConstant, kLinear, kSimmSpline };
  Kind kind = Kind::kConstant;
  double scale = 1.0;      // MultiplierFunction scale (1 when there is none)
  double value = 0.0;      // constant
  double slope = 0.0, intercept = 0.0;  // linear
  std::vector<double> x, y;             // spline knots (strictly increasing x)
  std::vector<double> b, c, d;          // spline coefficients per knot (make_simm_spline)

  static ScalarFunction constant(double v, double scale = 1.0);
  static ScalarFunction linear(double slope, double intercept, double scale = 1.0);
  // Throws std::invalid_argument for fewer than 2 knots, unequal sizes or x not increasing.
  static ScalarFunction simm_spline(std::vector<double> x, std::vector<double> y, double scale = 1.0);

  bool is_constant() const { return kind == Kind::kConstant || scale == 0.0; }
  const char* kind_name() const;

  template <typename T>
  T operator()(const T& q) const {
    switch (kind) {
      case Kind::kConstant:
        return T(scale * value);
      case Kind::kLinear:
        return T(scale * slope) * q + T(scale * intercept);
      case Kind::kSimmSpline:
        return T(scale) * spline(q);
    }
    return T(0.0);
  }

  // df/dq.
  template <typename T>
  T derivative(const T& q) const {
    switch (kind) {
      case Kind::kConstant:
        return T(0.0);
      case Kind::kLinear:
        return T(scale * slope);
      case Kind::kSimmSpline:
        return T(scale) * spline_derivative(q);
    }
    return T(0.0);
  }

 private:
  // Index i of the knot interval [x_i, x_{i+1}) holding q, for q strictly inside the knots.
  std::size_t interval(double qv) const {
    std::size_t lo = 0, hi = x.size() - 1;
    while (hi - lo > 1) {
      const std::size_t mid = (lo + hi) / 2;
      (qv < x[mid] ? hi : lo) = mid;
    }
    return lo;
  }
  template <typename T>
  T spline_derivative(const T& q) const {
    const double qv = scalar_part(q);
    if (qv <= x.front()) return T(b.front());
    if (qv >= x.back()) return T(b.back());
    const std::size_t i = interval(qv);
    const T dx = q - T(x[i]);
    return T(b[i]) + dx * (T(2.0 * c[i]) + dx * T(3.0 * d[i]));
  }
  template <typename T>
  T spline(const T& q) const {
    const double qv = scalar_part(q);
    if (qv <= x.front()) return T(y.front()) + T(b.front()) * (q - T(x.front()));
    if (qv >= x.back()) return T(y.back()) + T(b.back()) * (q - T(x.back()));
    const std::size_t lo = interval(qv);
    const T dx = q - T(x[lo]);
    return T(y[lo]) + dx * (T(b[lo]) + dx * (T(c[lo]) + dx * T(d[lo])));
  }
  static double scalar_part(double v) { return v; }
  template <typename J>
  static double scalar_part(const J& v) {
    return v.a;
  }
};

}  // namespace footbench
