#include "model/scalar_function.hpp"

#include <stdexcept>

namespace footbench {

ScalarFunction ScalarFunction::constant(double v, double scale) {
  ScalarFunction f;
  f.kind = Kind::kConstant;
  f.value = v;
  f.scale = scale;
  return f;
}

ScalarFunction ScalarFunction::linear(double slope, double intercept, double scale) {
  ScalarFunction f;
  f.kind = Kind::kLinear;
  f.slope = slope;
  f.intercept = intercept;
  f.scale = scale;
  return f;
}

const char* ScalarFunction::kind_name() const {
  switch (kind) {
    case Kind::kConstant: return "constant";
    case Kind::kLinear: return "linear";
    case Kind::kSimmSpline: return "simm_spline";
  }
  return "?";
}

// Forsythe, Malcolm & Moler's SPLINE: coefficients of s(x) = y_i + b_i dx + c_i dx^2 + d_i dx^3
// on [x_i, x_{i+1}], with the end conditions written out in the header.
ScalarFunction ScalarFunction::simm_spline(std::vector<double> xs, std::vector<double> ys,
                                           double scale) {
  const std::size_t n = xs.size();
  if (n < 2) throw std::invalid_argument("a SimmSpline needs at least 2 knots, got " + std::to_string(n));
  if (ys.size() != n)
    throw std::invalid_argument("a SimmSpline needs as many y as x values (" + std::to_string(n) +
                                " x, " + std::to_string(ys.size()) + " y)");
  for (std::size_t i = 0; i + 1 < n; ++i)
    if (!(xs[i + 1] > xs[i]))
      throw std::invalid_argument("SimmSpline knots must increase strictly (x[" + std::to_string(i) +
                                  "] = " + std::to_string(xs[i]) + ", x[" + std::to_string(i + 1) +
                                  "] = " + std::to_string(xs[i + 1]) + ")");
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(xs[i]) || !std::isfinite(ys[i]))
      throw std::invalid_argument("SimmSpline knot " + std::to_string(i) + " is not finite");
  ScalarFunction f;
  f.kind = Kind::kSimmSpline;
  f.scale = scale;
  std::vector<double> b(n, 0.0), c(n, 0.0), d(n, 0.0);
  const std::vector<double>& x = xs;
  const std::vector<double>& y = ys;
  if (n == 2) {
    b[0] = b[1] = (y[1] - y[0]) / (x[1] - x[0]);
  } else {
    const std::size_t nm1 = n - 1;
    // Tridiagonal system for the second-derivative-like unknowns (FMM notation):
    // d = interval widths, b = diagonal, c = right-hand side.
    d[0] = x[1] - x[0];
    c[1] = (y[1] - y[0]) / d[0];
    for (std::size_t i = 1; i < nm1; ++i) {
      d[i] = x[i + 1] - x[i];
      b[i] = 2.0 * (d[i - 1] + d[i]);
      c[i + 1] = (y[i + 1] - y[i]) / d[i];
      c[i] = c[i + 1] - c[i];
    }
    // End conditions: third derivatives at x[0] and x[n-1] from divided differences.
    b[0] = -d[0];
    b[nm1] = -d[n - 2];
    c[0] = 0.0;
    c[nm1] = 0.0;
    if (n > 3) {
      c[0] = c[2] / (x[3] - x[1]) - c[1] / (x[2] - x[0]);
      c[nm1] = c[n - 2] / (x[nm1] - x[n - 3]) - c[n - 3] / (x[n - 2] - x[n - 4]);
      c[0] = c[0] * d[0] * d[0] / (x[3] - x[0]);
      c[nm1] = -c[nm1] * d[n - 2] * d[n - 2] / (x[nm1] - x[n - 4]);
    }
    // Forward elimination and back substitution.
    for (std::size_t i = 1; i < n; ++i) {
      const double t = d[i - 1] / b[i - 1];
      b[i] -= t * d[i - 1];
      c[i] -= t * c[i - 1];
    }
    c[nm1] /= b[nm1];
    for (std::size_t k = n - 1; k-- > 0;) c[k] = (c[k] - d[k] * c[k + 1]) / b[k];
    // Polynomial coefficients.
    b[nm1] = (y[nm1] - y[n - 2]) / d[n - 2] + d[n - 2] * (c[n - 2] + 2.0 * c[nm1]);
    for (std::size_t i = 0; i < nm1; ++i) {
      b[i] = (y[i + 1] - y[i]) / d[i] - d[i] * (c[i + 1] + 2.0 * c[i]);
      d[i] = (c[i + 1] - c[i]) / d[i];
      c[i] = 3.0 * c[i];
    }
    c[nm1] = 3.0 * c[nm1];
    d[nm1] = d[n - 2];
  }
  f.x = std::move(xs);
  f.y = std::move(ys);
  f.b = std::move(b);
  f.c = std::move(c);
  f.d = std::move(d);
  return f;
}

}  // namespace footbench
