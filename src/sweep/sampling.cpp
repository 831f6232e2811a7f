#include "sweep/sampling.hpp"

#include <cmath>
#include <numeric>
#include <utility>

namespace footbench::sweep {

std::uint64_t Rng::next() {
  std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

double Rng::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

std::size_t Rng::below(std::size_t n) {
  const std::uint64_t bound = static_cast<std::uint64_t>(n);
  const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % bound);  // multiple of n
  std::uint64_t x;
  do x = next();
  while (x >= limit);
  return static_cast<std::size_t>(x % bound);
}

UnitSample random_sample(std::size_t n, std::size_t k, Rng& rng) {
  UnitSample s{n, k, std::vector<double>(n * k)};
  for (double& v : s.u) v = rng.uniform();
  return s;
}

UnitSample latin_hypercube(std::size_t n, std::size_t k, Rng& rng) {
  UnitSample s{n, k, std::vector<double>(n * k)};
  std::vector<std::size_t> perm(n);
  for (std::size_t c = 0; c < k; ++c) {
    std::iota(perm.begin(), perm.end(), std::size_t{0});
    for (std::size_t i = n; i > 1; --i) std::swap(perm[i - 1], perm[rng.below(i)]);
    for (std::size_t r = 0; r < n; ++r)
      s.at(r, c) = (static_cast<double>(perm[r]) + rng.uniform()) / static_cast<double>(n);
  }
  return s;
}

UnitSample saltelli(std::size_t n, std::size_t k, SaltelliBase base, Rng& rng) {
  const UnitSample ab = base == SaltelliBase::kRandom ? random_sample(n, 2 * k, rng)
                                                      : latin_hypercube(n, 2 * k, rng);
  UnitSample s{n * (k + 2), k, std::vector<double>(n * (k + 2) * k)};
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t m = 0; m < k + 2; ++m) {
      const std::size_t r = j * (k + 2) + m;
      for (std::size_t c = 0; c < k; ++c) {
        const bool from_b = m == 1 || (m >= 2 && c == m - 2);
        s.at(r, c) = ab.at(j, from_b ? k + c : c);
      }
    }
  }
  return s;
}

double map_unit(double u, double lo, double hi, Distribution d) {
  if (d == Distribution::kLogUniform) return lo * std::pow(hi / lo, u);
  return lo + u * (hi - lo);
}

std::vector<double> grid_levels(double lo, double hi, std::size_t levels, Distribution d) {
  std::vector<double> out;
  if (levels == 1) return {lo};
  for (std::size_t i = 0; i < levels; ++i) {
    const double u = static_cast<double>(i) / static_cast<double>(levels - 1);
    out.push_back(i + 1 == levels ? hi : map_unit(u, lo, hi, d));
  }
  return out;
}

std::vector<std::vector<std::size_t>> grid_indices(const std::vector<std::size_t>& sizes) {
  std::vector<std::vector<std::size_t>> out;
  std::size_t total = 1;
  for (std::size_t s : sizes) total *= s;
  if (sizes.empty() || total == 0) return out;
  std::vector<std::size_t> idx(sizes.size(), 0);
  for (std::size_t t = 0; t < total; ++t) {
    out.push_back(idx);
    for (std::size_t p = sizes.size(); p-- > 0;) {
      if (++idx[p] < sizes[p]) break;
      idx[p] = 0;
    }
  }
  return out;
}

}  // namespace footbench::sweep
