// Samplers of a sweep (sweep/sampling.hpp): the generator's output against its definition, the
// Latin hypercube's strata, Saltelli's matrices and the value mappings.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "sweep/sampling.hpp"

namespace footbench::sweep {
namespace {

TEST(SweepSampling, SplitMix64MatchesItsDefinition) {
  // Seed 0: first three outputs of SplitMix64 (Steele, Lea & Flood 2014), computed with an
  // independent Python transcription of the definition (state += 0x9e3779b97f4a7c15, two
  // xor-shift-multiply rounds, final xor-shift); the same values are listed for splitmix64.c.
  Rng r(0);
  EXPECT_EQ(r.next(), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(r.next(), 0x6e789e6aa1b965f4ULL);
  EXPECT_EQ(r.next(), 0x06c45d188009454fULL);
}

TEST(SweepSampling, UniformIsTheTop53BitsAndBelowIsInRange) {
  Rng a(7), b(7);
  for (int i = 0; i < 100; ++i) {
    const double u = a.uniform();
    EXPECT_EQ(u, static_cast<double>(b.next() >> 11) / 9007199254740992.0);
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
  Rng c(3);
  std::set<std::size_t> seen;
  for (int i = 0; i < 1000; ++i) {
    const std::size_t v = c.below(7);
    ASSERT_LT(v, 7u);
    seen.insert(v);
  }
  EXPECT_EQ(seen.size(), 7u);  // 1000 draws: P(a value never drawn) = 7 (6/7)^1000 ~ 1e-66
}

TEST(SweepSampling, LatinHypercubeHasOnePointPerStratumInEveryColumn) {
  Rng r(11);
  const std::size_t n = 37, k = 5;
  const UnitSample s = latin_hypercube(n, k, r);
  ASSERT_EQ(s.rows, n);
  ASSERT_EQ(s.cols, k);
  for (std::size_t c = 0; c < k; ++c) {
    std::vector<int> count(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      const double u = s.at(i, c);
      ASSERT_GE(u, 0.0);
      ASSERT_LT(u, 1.0);
      ++count[static_cast<std::size_t>(u * n)];
    }
    EXPECT_TRUE(std::all_of(count.begin(), count.end(), [](int x) { return x == 1; })) << "column " << c;
  }
}

TEST(SweepSampling, SaltelliRowsAreABAndTheMixedMatrices) {
  Rng r(5);
  const std::size_t n = 6, k = 3;
  const UnitSample s = saltelli(n, k, SaltelliBase::kRandom, r);
  ASSERT_EQ(s.rows, n * (k + 2));
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t a = j * (k + 2), b = a + 1;
    EXPECT_EQ(saltelli_row(a, k).matrix, 0u);
    EXPECT_EQ(saltelli_row(b, k).matrix, 1u);
    EXPECT_EQ(saltelli_row(b, k).base_row, j);
    for (std::size_t c = 0; c < k; ++c) EXPECT_NE(s.at(a, c), s.at(b, c));  // independent draws
    for (std::size_t i = 0; i < k; ++i) {
      const std::size_t ab = a + 2 + i;
      EXPECT_EQ(saltelli_row(ab, k).matrix, 2 + i);
      for (std::size_t c = 0; c < k; ++c) EXPECT_EQ(s.at(ab, c), c == i ? s.at(b, c) : s.at(a, c));
    }
  }
  // The base is one random n x 2k sample: A is its first k columns, B its last k.
  Rng again(5);
  const UnitSample base = random_sample(n, 2 * k, again);
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t c = 0; c < k; ++c) {
      EXPECT_EQ(s.at(j * (k + 2), c), base.at(j, c));
      EXPECT_EQ(s.at(j * (k + 2) + 1, c), base.at(j, k + c));
    }
}

TEST(SweepSampling, MappingsAndGrids) {
  EXPECT_DOUBLE_EQ(map_unit(0.25, 2, 6, Distribution::kUniform), 3.0);
  EXPECT_DOUBLE_EQ(map_unit(0.5, 1e6, 1e8, Distribution::kLogUniform), 1e7);  // geometric middle
  EXPECT_DOUBLE_EQ(map_unit(0.0, 1e6, 1e8, Distribution::kLogUniform), 1e6);
  const std::vector<double> g = grid_levels(3.5e-5, 1.4e-4, 3, Distribution::kLogUniform);
  ASSERT_EQ(g.size(), 3u);
  EXPECT_EQ(g[0], 3.5e-5);
  EXPECT_NEAR(g[1], 7e-5, 1e-18);
  EXPECT_EQ(g[2], 1.4e-4);  // the end exactly, not lo (hi/lo)^1
  EXPECT_EQ(grid_levels(0, 1, 5, Distribution::kUniform), (std::vector<double>{0, 0.25, 0.5, 0.75, 1}));
  const auto idx = grid_indices({2, 3});
  ASSERT_EQ(idx.size(), 6u);
  EXPECT_EQ(idx[0], (std::vector<std::size_t>{0, 0}));
  EXPECT_EQ(idx[1], (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(idx[3], (std::vector<std::size_t>{1, 0}));
  EXPECT_EQ(idx[5], (std::vector<std::size_t>{1, 2}));
}

}  // namespace
}  // namespace footbench::sweep
