#include "signal/cubic_spline.hpp"

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace footbench::signal {

namespace {

void check_knots(const Eigen::VectorXd& x, Eigen::Index n_values, Eigen::Index min_knots,
                 const char* what) {
  if (x.size() != n_values)
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(n_values) +
                                " values for " + std::to_string(x.size()) + " knots");
  if (x.size() < min_knots)
    throw std::invalid_argument(std::string(what) + ": needs >= " + std::to_string(min_knots) +
                                " knots, got " + std::to_string(x.size()));
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x(i))) throw std::invalid_argument(std::string(what) + ": a knot is not finite");
    if (i > 0 && !(x(i) > x(i - 1)))
      throw std::invalid_argument(std::string(what) + ": knots must be strictly increasing (knot " +
                                  std::to_string(i) + ")");
  }
}

// Index i of the interval [x_i, x_{i+1}] holding t (the first or last one outside).
Eigen::Index interval_of(const Eigen::VectorXd& x, double t) {
  const Eigen::Index n = x.size() - 1;  // intervals
  const double* begin = x.data();
  const Eigen::Index i = std::upper_bound(begin, begin + x.size(), t) - begin - 1;
  return std::clamp<Eigen::Index>(i, 0, n - 1);
}

}  // namespace

CubicSpline::CubicSpline(const Eigen::VectorXd& x, const Eigen::VectorXd& y, SplineEnds ends)
    : x_(x), y_(y), ends_(ends) {
  check_knots(x, y.size(), 4, "cubic spline");
  if (!y.allFinite()) throw std::invalid_argument("cubic spline: a value is not finite");
  const Eigen::Index n = x.size() - 1;  // intervals
  if (ends == SplineEnds::kPeriodic && y(n) != y(0))
    throw std::invalid_argument("periodic cubic spline: the last value " + std::to_string(y(n)) +
                                " must equal the first " + std::to_string(y(0)));
  const Eigen::VectorXd h = x.tail(n) - x.head(n);
  const Eigen::VectorXd slope = (y.tail(n) - y.head(n)).cwiseQuotient(h);
  // Unknowns: M_0..M_n (not-a-knot) or M_0..M_{n-1} with M_n = M_0 (periodic).
  const Eigen::Index m = ends == SplineEnds::kPeriodic ? n : n + 1;
  std::vector<Eigen::Triplet<double>> a;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(m);
  auto add = [&](Eigen::Index row, Eigen::Index col, double v) {
    a.emplace_back(static_cast<int>(row), static_cast<int>(col % m), v);
  };
  // Continuity of S'' rows: interior knots i = 1..n-1 (and knot 0 = knot n when periodic).
  for (Eigen::Index i = 1; i < n; ++i) {
    add(i, i - 1, h(i - 1));
    add(i, i, 2.0 * (h(i - 1) + h(i)));
    add(i, i + 1, h(i));
    rhs(i) = 6.0 * (slope(i) - slope(i - 1));
  }
  if (ends == SplineEnds::kPeriodic) {
    add(0, n - 1, h(n - 1));
    add(0, 0, 2.0 * (h(n - 1) + h(0)));
    add(0, 1, h(0));
    rhs(0) = 6.0 * (slope(0) - slope(n - 1));
  } else {
    // Not-a-knot: (M_1 - M_0)/h_0 = (M_2 - M_1)/h_1, and the same at the far end.
    add(0, 0, h(1));
    add(0, 1, -(h(0) + h(1)));
    add(0, 2, h(0));
    add(n, n - 2, h(n - 1));
    add(n, n - 1, -(h(n - 2) + h(n - 1)));
    add(n, n, h(n - 2));
  }
  Eigen::SparseMatrix<double> mat(static_cast<int>(m), static_cast<int>(m));
  mat.setFromTriplets(a.begin(), a.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(mat);
  if (lu.info() != Eigen::Success) throw std::invalid_argument("cubic spline: singular system");
  const Eigen::VectorXd sol = lu.solve(rhs);
  m_.resize(n + 1);
  m_.head(m) = sol;
  if (ends == SplineEnds::kPeriodic) m_(n) = m_(0);
}

CubicSpline::Sample CubicSpline::evaluate(double t) const {
  const Eigen::Index n = x_.size() - 1;
  if (ends_ == SplineEnds::kPeriodic) {
    const double period = x_(n) - x_(0);
    double u = std::fmod(t - x_(0), period);
    if (u < 0.0) u += period;
    t = x_(0) + u;
  }
  const Eigen::Index i = interval_of(x_, t);
  const double h = x_(i + 1) - x_(i), s = t - x_(i);
  const double mi = m_(i), mj = m_(i + 1);
  const double b = (y_(i + 1) - y_(i)) / h - h * (2.0 * mi + mj) / 6.0;
  const double d = (mj - mi) / (6.0 * h);
  return {y_(i) + s * (b + s * (0.5 * mi + s * d)), b + s * (mi + 3.0 * d * s), mi + 6.0 * d * s};
}

Eigen::MatrixXd interpolate_linear(const Eigen::VectorXd& x, const Eigen::MatrixXd& values,
                                   const Eigen::VectorXd& at) {
  check_knots(x, values.rows(), 2, "linear interpolation");
  Eigen::MatrixXd out(at.size(), values.cols());
  for (Eigen::Index k = 0; k < at.size(); ++k) {
    const double t = at(k);
    if (!(t >= x(0) && t <= x(x.size() - 1)))
      throw std::invalid_argument("linear interpolation: point " + std::to_string(t) +
                                  " outside [" + std::to_string(x(0)) + ", " +
                                  std::to_string(x(x.size() - 1)) + "]");
    const Eigen::Index i = interval_of(x, t);
    const double w = (t - x(i)) / (x(i + 1) - x(i));
    out.row(k) = (1.0 - w) * values.row(i) + w * values.row(i + 1);
  }
  return out;
}

}  // namespace footbench::signal
