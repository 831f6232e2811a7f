// The Hessian of the Lagrangian of an Nlp (ocp/nlp.hpp) by forward differences of its exact
// first derivatives, along a few grouped directions that the problem's structure provides.
//
//   grad L(x) = sigma grad f(x) + J(x)^T lambda,
//   H e_D ~ (grad L(x + h_D) - grad L(x)) / h,   h_D: a step in every variable of direction D,
//
// where a direction D perturbs several variables at once that no row of H pairs with two of
// them ("structurally orthogonal" columns, as in a coloring of the Hessian graph; Curtis, Powell
// and Reid 1974, Powell and Toint 1979). Each entry H_vu of the pattern names its direction and
// the row v of grad L read there; u is the one variable of that direction v pairs with, so
// H_vu = (grad L_v(x + h_D) - grad L_v(x)) / h_u. Entries a direction cannot separate (a row
// paired with several of its variables) are read from another direction: the problem chooses.
//
// Steps: h_u = relative_step * max(1, |x_u|), negative where x_u + h_u would cross the upper
// bound. Forward differences of exact gradients have an error ~ h |d3 L| + eps |terms| / h; the
// default 1e-7 suits scaled variables of order 1 (checked against central differences of the
// exact gradient in tests/ocp/ and tests/predict/).
//
// Cost: one gradient and Jacobian evaluation per direction (the base point's are the caller's
// last ones; the problem's cache answers them). The problem is left at x (new_point(x) last).
#pragma once

#include <cstdint>
#include <span>
#include <unordered_set>
#include <vector>

#include "ocp/nlp.hpp"

namespace footbench::ocp {

// Where each Hessian entry comes from.
struct HessianRecovery {
  SparsityPattern pattern;                   // lower triangle, row >= col, no repeats
  std::vector<std::vector<int>> directions;  // the variables each direction perturbs
  struct Source {
    int direction = 0;  // read in this direction
    int row = 0;        // this entry of grad L
    int column = 0;     // divided by this variable's step (a member of the direction)
  };
  std::vector<Source> sources;  // one per pattern entry, in its order
};

// Builds a HessianRecovery entry by entry, keeping the first source of a pair.
class HessianRecoveryBuilder {
 public:
  explicit HessianRecoveryBuilder(int num_variables) : n_(num_variables) {}
  // A new direction perturbing `variables`; returns its index.
  int add_direction(std::vector<int> variables);
  // The entry (v, u), u a variable of direction d, read at row v of grad L; the pair (v, u) in
  // either order is stored once (lower triangle), the first time it is added.
  void add(int v, int u, int d);
  // Throws std::logic_error if a source's column is not in its direction.
  HessianRecovery finish();

 private:
  int n_;
  HessianRecovery r_;
  std::unordered_set<std::uint64_t> seen_;  // (row, col) pairs already added
};

class DifferencedHessian {
 public:
  // `nlp` must outlive this object. Reads the Jacobian pattern and variable bounds once.
  DifferencedHessian(Nlp& nlp, HessianRecovery recovery, double relative_step = 1e-7);

  const SparsityPattern& pattern() const { return recovery_.pattern; }
  int num_directions() const { return static_cast<int>(recovery_.directions.size()); }
  // Values in the pattern's order (the Nlp::hessian_values contract).
  void values(std::span<const double> x, double sigma, std::span<const double> lambda,
              std::span<double> out);

 private:
  void lagrangian_gradient(std::span<const double> x, double sigma, std::span<const double> lambda,
                           std::vector<double>& out);

  Nlp& nlp_;
  HessianRecovery recovery_;
  double relative_step_;
  SparsityPattern jacobian_;
  std::vector<double> upper_;
  std::vector<std::vector<int>> entries_of_direction_;  // pattern entries read per direction
  std::vector<double> jac_values_, gradient_, base_, shifted_, x_shifted_, step_;
};

}  // namespace footbench::ocp
