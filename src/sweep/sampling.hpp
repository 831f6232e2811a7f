// Samples of the unit hypercube [0, 1)^k for a sweep, and their mapping to parameter values.
//
// Every generator draws from Rng (SplitMix64, Steele, Lea & Flood 2014, "Fast splittable
// pseudorandom number generators", OOPSLA), whose output for a seed is fixed by its definition,
// so a study file with a seed gives the same tasks on every machine and compiler (the standard
// library's distributions are not specified bit for bit, so none is used).
//
//   random_sample(n, k)       n independent uniform points
//   latin_hypercube(n, k)     n points, each column with exactly one point in each stratum
//                             [i/n, (i+1)/n): u = (pi(i) + v) / n, pi a random permutation per
//                             column (Fisher-Yates), v uniform in [0, 1) (McKay, Beckman & Conover
//                             1979, Technometrics 21:239)
//   saltelli(n, k)            Saltelli's scheme for Sobol indices (Saltelli et al. 2010, Comput
//                             Phys Commun 181:259, section 3): two independent n x k matrices A and
//                             B, cut from one n x 2k base sample (random or Latin hypercube: A =
//                             its first k columns, B the last k), and for each parameter i the
//                             matrix AB_i = A with column i taken from B. Rows are ordered by base
//                             row j: A_j, B_j, AB_1j, ..., AB_kj, i.e. n (k + 2) rows.
//
// Mapping u in [0, 1) to a value on [lo, hi]:
//   uniform      x = lo + u (hi - lo)
//   log_uniform  x = lo (hi / lo)^u           (lo > 0; log x uniform on [log lo, log hi])
// Grids use the same mapping at u = i / (levels - 1), ends included (geometric for log_uniform).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace footbench::sweep {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next();        // SplitMix64
  double uniform();            // [0, 1), 53 bits
  std::size_t below(std::size_t n);  // uniform integer in [0, n), n >= 1 (rejection, no bias)

 private:
  std::uint64_t state_;
};

// Row-major n x k matrix of unit samples.
struct UnitSample {
  std::size_t rows = 0, cols = 0;
  std::vector<double> u;
  double at(std::size_t r, std::size_t c) const { return u[r * cols + c]; }
  double& at(std::size_t r, std::size_t c) { return u[r * cols + c]; }
};

UnitSample random_sample(std::size_t n, std::size_t k, Rng& rng);
UnitSample latin_hypercube(std::size_t n, std::size_t k, Rng& rng);

enum class SaltelliBase { kRandom, kLatinHypercube };

// The Saltelli rows, n (k + 2) x k, ordered as in the header comment.
UnitSample saltelli(std::size_t n, std::size_t k, SaltelliBase base, Rng& rng);

// What row r of a Saltelli sample with k parameters is: base row j and matrix
// (0 = A, 1 = B, 2 + i = AB_i).
struct SaltelliRow {
  std::size_t base_row = 0, matrix = 0;
};
inline SaltelliRow saltelli_row(std::size_t r, std::size_t k) { return {r / (k + 2), r % (k + 2)}; }

enum class Distribution { kUniform, kLogUniform };

double map_unit(double u, double lo, double hi, Distribution d);

// levels >= 2 values from lo to hi, ends included (levels == 1: lo).
std::vector<double> grid_levels(double lo, double hi, std::size_t levels, Distribution d);

// Every combination of the index lists' sizes, the first list varying slowest:
// sizes {2, 3} -> {0,0} {0,1} {0,2} {1,0} {1,1} {1,2}.
std::vector<std::vector<std::size_t>> grid_indices(const std::vector<std::size_t>& sizes);

}  // namespace footbench::sweep
