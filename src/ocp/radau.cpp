#include "ocp/radau.hpp"

#include <cmath>
#include <iterator>
#include <stdexcept>
#include <string>

namespace footbench::ocp {
namespace {

// Monomial coefficients (c_0 + c_1 tau + ...) of the Lagrange basis polynomial l_i.
std::vector<double> lagrange_coefficients(std::span<const double> tau, std::size_t i) {
  std::vector<double> c{1.0};
  for (std::size_t j = 0; j < tau.size(); ++j) {
    if (j == i) continue;
    // Multiply by (tau - tau_j) / (tau_i - tau_j).
    const double scale = 1.0 / (tau[i] - tau[j]);
    std::vector<double> next(c.size() + 1, 0.0);
    for (std::size_t p = 0; p < c.size(); ++p) {
      next[p + 1] += c[p] * scale;
      next[p] -= c[p] * tau[j] * scale;
    }
    c = std::move(next);
  }
  return c;
}

// l_i(t) and l_i'(t) from the product form (exact zeros where t is another point).
double lagrange_value(std::span<const double> tau, std::size_t i, double t) {
  double v = 1;
  for (std::size_t j = 0; j < tau.size(); ++j)
    if (j != i) v *= (t - tau[j]) / (tau[i] - tau[j]);
  return v;
}
double lagrange_derivative(std::span<const double> tau, std::size_t i, double t) {
  double sum = 0;  // sum_m 1/(tau_i - tau_m) prod_{j != i, m} (t - tau_j)/(tau_i - tau_j)
  for (std::size_t m = 0; m < tau.size(); ++m) {
    if (m == i) continue;
    double term = 1.0 / (tau[i] - tau[m]);
    for (std::size_t j = 0; j < tau.size(); ++j)
      if (j != i && j != m) term *= (t - tau[j]) / (tau[i] - tau[j]);
    sum += term;
  }
  return sum;
}

}  // namespace

CollocationScheme make_collocation_scheme(std::span<const double> tau) {
  if (tau.size() < 2) throw std::invalid_argument("collocation scheme: needs at least two points");
  if (tau.front() != 0.0 || tau.back() != 1.0)
    throw std::invalid_argument("collocation scheme: points must start at 0 and end at 1, got " +
                                std::to_string(tau.front()) + " .. " + std::to_string(tau.back()));
  for (std::size_t i = 1; i < tau.size(); ++i)
    if (!(tau[i] > tau[i - 1]))
      throw std::invalid_argument("collocation scheme: points must increase strictly (point " +
                                  std::to_string(i) + ")");

  const auto n = static_cast<Eigen::Index>(tau.size());
  CollocationScheme s;
  s.tau.assign(tau.begin(), tau.end());
  s.C.resize(n, n);
  s.D.resize(n);
  s.B.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    for (Eigen::Index r = 0; r < n; ++r)
      s.C(i, r) = lagrange_derivative(tau, ui, tau[static_cast<std::size_t>(r)]);
    s.D(i) = lagrange_value(tau, ui, 1.0);
    const std::vector<double> c = lagrange_coefficients(tau, ui);
    double integral = 0;  // int_0^1 sum_p c_p tau^p = sum_p c_p / (p + 1)
    for (std::size_t p = 0; p < c.size(); ++p) integral += c[p] / static_cast<double>(p + 1);
    s.B(i) = integral;
  }
  return s;
}

const CollocationScheme& radau3() {
  static const CollocationScheme scheme = [] {
    const double r6 = std::sqrt(6.0);
    const double tau[] = {0.0, (4.0 - r6) / 10.0, (4.0 + r6) / 10.0, 1.0};
    static_assert(std::size(tau) == kRadau3Degree + 1, "radau3: the mesh point and kRadau3Degree points");
    return make_collocation_scheme(tau);
  }();
  return scheme;
}

std::vector<double> lagrange_weights(std::span<const double> tau, double t) {
  std::vector<double> w(tau.size());
  for (std::size_t i = 0; i < tau.size(); ++i) w[i] = lagrange_value(tau, i, t);
  return w;
}

}  // namespace footbench::ocp
