// Sobol sensitivity indices from a Saltelli sample (sweep/sampling.hpp), with bootstrap
// confidence intervals.
//
// For one result Y with values f_A[j], f_B[j] and f_ABi[j] (j = 0..n-1 base rows, i = parameter)
// the estimators of Saltelli et al. (2010, Comput Phys Commun 181:259, Table 2, items (b) and (f))
// are
//   V     = variance of the 2n values f_A, f_B (divided by 2n)
//   S_i   = (1/n)  sum_j (f_B[j] - m) (f_ABi[j] - f_A[j]) / V    first order   (Saltelli 2010)
//   ST_i  = (1/2n) sum_j (f_A[j] - f_ABi[j])^2 / V               total         (Jansen 1999)
// with m the mean of the 2n values. Saltelli's estimator has f_B[j] where this has f_B[j] - m;
// since E[f_ABi - f_A] = 0 the expectation is the same, but the variance of the plain form grows
// with m^2: for a result of mean 2 mm and spread 0.4 mm (Ker's elongation) its 95 % interval of a
// dominant S was [-0.3, 2.5] at 128 base rows, centred it is a tenth as wide. (SALib centres the
// outputs the same way before estimating.)
// S_i is the share of V explained by parameter i alone, ST_i the share in which parameter i takes
// part (alone or with others); sum_i S_i <= 1 <= sum_i ST_i for an exact model.
//
// Bootstrap: `resamples` times, n base rows are drawn with replacement (the A, B and AB_i values
// of a row stay together) and every index is recomputed; the interval is the percentile interval
// of these values at the given confidence (linear interpolation between order statistics).
// Deterministic for a seed (Rng of sampling.hpp).
#pragma once

#include <cstdint>
#include <vector>

namespace footbench::sweep {

struct SaltelliValues {
  std::vector<double> a, b;              // f_A[j], f_B[j]
  std::vector<std::vector<double>> ab;   // ab[i][j] = f_ABi[j]
};

struct IndexEstimate {
  double value = 0;          // from the whole sample
  double lo = 0, hi = 0;     // bootstrap percentile interval
};

struct SobolIndices {
  double variance = 0;                 // V of the whole sample
  std::vector<IndexEstimate> first;    // S_i
  std::vector<IndexEstimate> total;    // ST_i
};

struct BootstrapOptions {
  int resamples = 1000;
  double confidence = 0.95;
  std::uint64_t seed = 1;
};

// Point estimates only (no interval). V == 0 gives NaN indices.
SobolIndices sobol_point_estimates(const SaltelliValues& v);

// Point estimates and bootstrap intervals. Values must be finite and the lists of equal length
// n >= 2 (std::invalid_argument otherwise).
SobolIndices sobol_indices(const SaltelliValues& v, const BootstrapOptions& options);

// Percentile q in [0, 1] of values (sorted in place), linear between order statistics.
double percentile(std::vector<double>& values, double q);

}  // namespace footbench::sweep
