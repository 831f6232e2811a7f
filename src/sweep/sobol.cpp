#include "sweep/sobol.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "sweep/sampling.hpp"

namespace footbench::sweep {
namespace {

// The estimates over base rows `rows` (indices into the value lists, repeats allowed).
SobolIndices estimate(const SaltelliValues& v, const std::vector<std::size_t>& rows) {
  const std::size_t k = v.ab.size();
  const double n = static_cast<double>(rows.size());
  double mean = 0;
  for (std::size_t j : rows) mean += v.a[j] + v.b[j];
  mean /= 2 * n;
  double var = 0;
  for (std::size_t j : rows) var += (v.a[j] - mean) * (v.a[j] - mean) + (v.b[j] - mean) * (v.b[j] - mean);
  var /= 2 * n;
  SobolIndices s;
  s.variance = var;
  s.first.resize(k);
  s.total.resize(k);
  for (std::size_t i = 0; i < k; ++i) {
    double first = 0, total = 0;
    for (std::size_t j : rows) {
      first += (v.b[j] - mean) * (v.ab[i][j] - v.a[j]);
      total += (v.a[j] - v.ab[i][j]) * (v.a[j] - v.ab[i][j]);
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    s.first[i].value = var > 0 ? first / n / var : nan;
    s.total[i].value = var > 0 ? total / (2 * n) / var : nan;
  }
  return s;
}

void check(const SaltelliValues& v) {
  const std::size_t n = v.a.size();
  if (n < 2 || v.b.size() != n) throw std::invalid_argument("Sobol indices: need f_A and f_B of equal length >= 2");
  for (const auto& ab : v.ab)
    if (ab.size() != n) throw std::invalid_argument("Sobol indices: f_AB lists must have the length of f_A");
  auto finite = [](const std::vector<double>& x) {
    return std::all_of(x.begin(), x.end(), [](double d) { return std::isfinite(d); });
  };
  bool ok = finite(v.a) && finite(v.b);
  for (const auto& ab : v.ab) ok = ok && finite(ab);
  if (!ok) throw std::invalid_argument("Sobol indices: every value must be finite");
}

std::vector<std::size_t> all_rows(std::size_t n) {
  std::vector<std::size_t> r(n);
  for (std::size_t j = 0; j < n; ++j) r[j] = j;
  return r;
}

}  // namespace

double percentile(std::vector<double>& values, double q) {
  std::sort(values.begin(), values.end());
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double pos = q * static_cast<double>(values.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(pos));
  if (i + 1 >= values.size()) return values.back();
  const double w = pos - static_cast<double>(i);
  return values[i] + w * (values[i + 1] - values[i]);
}

SobolIndices sobol_point_estimates(const SaltelliValues& v) {
  check(v);
  return estimate(v, all_rows(v.a.size()));
}

SobolIndices sobol_indices(const SaltelliValues& v, const BootstrapOptions& o) {
  check(v);
  const std::size_t n = v.a.size(), k = v.ab.size();
  SobolIndices s = estimate(v, all_rows(n));
  if (!(s.variance > 0)) {
    for (std::size_t i = 0; i < k; ++i) s.first[i].lo = s.first[i].hi = s.total[i].lo = s.total[i].hi = s.first[i].value;
    return s;
  }
  Rng rng(o.seed);
  std::vector<std::vector<double>> first(k), total(k);
  std::vector<std::size_t> rows(n);
  for (int r = 0; r < o.resamples; ++r) {
    for (std::size_t& j : rows) j = rng.below(n);
    const SobolIndices b = estimate(v, rows);
    if (!(b.variance > 0)) continue;  // every drawn row alike: no information, skip
    for (std::size_t i = 0; i < k; ++i) {
      first[i].push_back(b.first[i].value);
      total[i].push_back(b.total[i].value);
    }
  }
  const double tail = (1 - o.confidence) / 2;
  for (std::size_t i = 0; i < k; ++i) {
    s.first[i].lo = percentile(first[i], tail);
    s.first[i].hi = percentile(first[i], 1 - tail);
    s.total[i].lo = percentile(total[i], tail);
    s.total[i].hi = percentile(total[i], 1 - tail);
  }
  return s;
}

}  // namespace footbench::sweep
