// Sobol indices from a Saltelli sample (sweep/sobol.hpp): the estimators against a hand-computed
// case, and the Ishigami function, whose indices are known in closed form, within the bootstrap
// intervals; the intervals cover the true values about as often as they claim.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "sweep/sampling.hpp"
#include "sweep/sobol.hpp"

namespace footbench::sweep {
namespace {

constexpr double kPi = std::numbers::pi;

// Evaluates f on a Saltelli sample of [-pi, pi]^k.
SaltelliValues evaluate(const std::function<double(const std::vector<double>&)>& f, std::size_t n, std::size_t k,
                        SaltelliBase base, std::uint64_t seed) {
  Rng rng(seed);
  const UnitSample s = saltelli(n, k, base, rng);
  SaltelliValues v;
  v.ab.resize(k);
  for (std::size_t r = 0; r < s.rows; ++r) {
    std::vector<double> x(k);
    for (std::size_t c = 0; c < k; ++c) x[c] = map_unit(s.at(r, c), -kPi, kPi, Distribution::kUniform);
    const double y = f(x);
    const SaltelliRow row = saltelli_row(r, k);
    if (row.matrix == 0) v.a.push_back(y);
    else if (row.matrix == 1) v.b.push_back(y);
    else v.ab[row.matrix - 2].push_back(y);
  }
  return v;
}

// Ishigami & Homma (1990): f = sin x1 + a sin^2 x2 + b x3^4 sin x1 on [-pi, pi]^3, a = 7, b = 0.1.
// Variances (Sobol' & Levitan 1999; Saltelli et al. 2008, Global Sensitivity Analysis: The
// Primer, section 4.9): V1 = (1 + b pi^4 / 5)^2 / 2, V2 = a^2 / 8, V3 = 0,
// V13 = b^2 pi^8 (1/18 - 1/50), V = a^2/8 + b pi^4/5 + b^2 pi^8/18 + 1/2.
constexpr double kA = 7, kB = 0.1;
double ishigami(const std::vector<double>& x) {
  return std::sin(x[0]) + kA * std::sin(x[1]) * std::sin(x[1]) + kB * std::pow(x[2], 4) * std::sin(x[0]);
}
struct Known {
  double first[3], total[3];
};
Known ishigami_indices() {
  const double p4 = std::pow(kPi, 4), p8 = std::pow(kPi, 8);
  const double v1 = 0.5 * std::pow(1 + kB * p4 / 5, 2), v2 = kA * kA / 8, v13 = kB * kB * p8 * (1.0 / 18 - 1.0 / 50);
  const double v = kA * kA / 8 + kB * p4 / 5 + kB * kB * p8 / 18 + 0.5;
  return {{v1 / v, v2 / v, 0.0}, {(v1 + v13) / v, v2 / v, v13 / v}};
}

TEST(SweepSobol, EstimatorsMatchAHandComputedCase) {
  // One parameter, two base rows: f_A = {1, 3}, f_B = {2, 4}, f_AB = {2, 5}.
  // m = 2.5, V = variance of {1, 3, 2, 4} = (2.25 + 0.25 + 0.25 + 2.25) / 4 = 1.25
  // S  = (1/2) [(2 - 2.5)(2 - 1) + (4 - 2.5)(5 - 3)] / V = (1/2)(2.5) / 1.25 = 1
  // ST = (1/4) [(1 - 2)^2 + (3 - 5)^2] / V = 1.25 / 1.25 = 1
  SaltelliValues v{{1, 3}, {2, 4}, {{2, 5}}};
  const SobolIndices s = sobol_point_estimates(v);
  EXPECT_DOUBLE_EQ(s.variance, 1.25);
  EXPECT_DOUBLE_EQ(s.first[0].value, 1.0);
  EXPECT_DOUBLE_EQ(s.total[0].value, 1.0);
}

TEST(SweepSobol, KnownIshigamiValues) {
  // The closed forms give the published values (S1 0.3139, S2 0.4424, ST1 0.5576, ST3 0.2437).
  const Known k = ishigami_indices();
  EXPECT_NEAR(k.first[0], 0.3139, 5e-5);
  EXPECT_NEAR(k.first[1], 0.4424, 5e-5);
  EXPECT_NEAR(k.total[0], 0.5576, 5e-5);
  EXPECT_NEAR(k.total[2], 0.2437, 5e-5);
}

TEST(SweepSobol, IshigamiIndicesLieInTheirBootstrapIntervals) {
  const Known known = ishigami_indices();
  const SaltelliValues v = evaluate(ishigami, 4096, 3, SaltelliBase::kLatinHypercube, 2024);
  BootstrapOptions o;
  o.resamples = 1000;
  o.confidence = 0.95;
  o.seed = 9;
  const SobolIndices s = sobol_indices(v, o);
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE("parameter x" + std::to_string(i + 1));
    EXPECT_LE(s.first[i].lo, known.first[i]);
    EXPECT_GE(s.first[i].hi, known.first[i]);
    EXPECT_LE(s.total[i].lo, known.total[i]);
    EXPECT_GE(s.total[i].hi, known.total[i]);
    // Not vacuous: at 4096 base rows the intervals are 0.03 to 0.09 wide.
    EXPECT_LT(s.first[i].hi - s.first[i].lo, 0.12);
    EXPECT_LT(s.total[i].hi - s.total[i].lo, 0.12);
    EXPECT_LE(s.first[i].lo, s.first[i].value);
    EXPECT_GE(s.first[i].hi, s.first[i].value);
  }
}

TEST(SweepSobol, IntervalsCoverTheTrueValuesAsOftenAsClaimed) {
  // 40 independent random Saltelli samples of 2048 base rows, 6 indices each: a 90 % interval
  // should cover about 216 of the 240 true values (binomial sd 4.6); the bounds are 3.5 sd either
  // side. (At 512 base rows the percentile bootstrap undercovers, about 85 %: the x3^4 term makes
  // the first-order estimator heavy-tailed; seen while writing this test.)
  const Known known = ishigami_indices();
  int covered = 0, total = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const SaltelliValues v = evaluate(ishigami, 2048, 3, SaltelliBase::kRandom, 1000 + seed);
    BootstrapOptions o;
    o.resamples = 300;
    o.confidence = 0.90;
    o.seed = seed;
    const SobolIndices s = sobol_indices(v, o);
    for (int i = 0; i < 3; ++i) {
      covered += s.first[i].lo <= known.first[i] && known.first[i] <= s.first[i].hi;
      covered += s.total[i].lo <= known.total[i] && known.total[i] <= s.total[i].hi;
      total += 2;
    }
  }
  EXPECT_EQ(total, 240);
  EXPECT_GE(covered, 200);
  EXPECT_LE(covered, 232);
}

TEST(SweepSobol, AdditiveFunctionHasEqualFirstAndTotalIndices) {
  // f = x1 + 2 x2 + 3 x3 on [-pi, pi]^3: S_i = ST_i = c_i^2 / sum c^2 = 1/14, 4/14, 9/14.
  const auto f = [](const std::vector<double>& x) { return x[0] + 2 * x[1] + 3 * x[2]; };
  const SaltelliValues v = evaluate(f, 2048, 3, SaltelliBase::kLatinHypercube, 77);
  BootstrapOptions o;
  o.seed = 3;
  const SobolIndices s = sobol_indices(v, o);
  const double want[3] = {1.0 / 14, 4.0 / 14, 9.0 / 14};
  for (int i = 0; i < 3; ++i) {
    EXPECT_LE(s.first[i].lo, want[i]);
    EXPECT_GE(s.first[i].hi, want[i]);
    EXPECT_LE(s.total[i].lo, want[i]);
    EXPECT_GE(s.total[i].hi, want[i]);
    EXPECT_NEAR(s.total[i].value, want[i], 0.03);
  }
}

TEST(SweepSobol, ConstantResultHasNoIndicesAndBadInputIsRefused) {
  const SobolIndices s = sobol_indices(SaltelliValues{{2, 2, 2}, {2, 2, 2}, {{2, 2, 2}}}, {});
  EXPECT_EQ(s.variance, 0.0);
  EXPECT_TRUE(std::isnan(s.first[0].value));
  EXPECT_THROW(sobol_indices(SaltelliValues{{1}, {2}, {{3}}}, {}), std::invalid_argument);
  EXPECT_THROW(sobol_indices(SaltelliValues{{1, NAN}, {2, 3}, {{3, 4}}}, {}), std::invalid_argument);
  EXPECT_THROW(sobol_indices(SaltelliValues{{1, 2}, {2, 3}, {{3}}}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace footbench::sweep
