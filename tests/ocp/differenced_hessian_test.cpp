// The Hessian by differences of exact first derivatives (ocp/differenced_hessian.hpp): hand values
// on a small problem whose directions group variables, agreement with the exact Hessian of the
// brachistochrone, and the recovery builder's rules.
#include "ocp/differenced_hessian.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "collocated_ode.hpp"

namespace footbench::ocp {
namespace {

// f = sum x_i^4 / 4, g_0 = x_0 x_1, g_1 = sin(x_2) + x_3: the Hessian of sigma f + lambda^T g is
//   H_ii = 3 sigma x_i^2, H_10 = lambda_0, H_22 += -lambda_1 sin(x_2).
class Quartic : public Nlp {
 public:
  int num_variables() const override { return 4; }
  int num_constraints() const override { return 2; }
  void variable_bounds(std::span<double> lo, std::span<double> hi) const override {
    for (int i = 0; i < 4; ++i) lo[i] = -10, hi[i] = 10;
    hi[3] = 0.5;  // x_3 = 0.5 below: the step must go down
  }
  void constraint_bounds(std::span<double> lo, std::span<double> hi) const override {
    lo[0] = hi[0] = lo[1] = hi[1] = 0;
  }
  void starting_point(std::span<double> x) const override {
    for (double& v : x) v = 0;
  }
  void new_point(std::span<const double>) override { ++new_points; }
  double objective(std::span<const double> x) override {
    double f = 0;
    for (double v : x) f += v * v * v * v / 4;
    return f;
  }
  void objective_gradient(std::span<const double> x, std::span<double> g) override {
    for (int i = 0; i < 4; ++i) g[i] = x[i] * x[i] * x[i];
  }
  void constraints(std::span<const double> x, std::span<double> g) override {
    g[0] = x[0] * x[1];
    g[1] = std::sin(x[2]) + x[3];
  }
  SparsityPattern jacobian_pattern() const override {
    SparsityPattern p;
    p.add(0, 0), p.add(0, 1), p.add(1, 2), p.add(1, 3);
    return p;
  }
  void jacobian_values(std::span<const double> x, std::span<double> v) override {
    if (x[3] > 0.5) throw std::logic_error("evaluated above the upper bound of x_3");
    v[0] = x[1], v[1] = x[0], v[2] = std::cos(x[2]), v[3] = 1;
  }
  int new_points = 0;
};

TEST(DifferencedHessian, GroupedDirectionsGiveTheHandValues) {
  Quartic nlp;
  HessianRecoveryBuilder b(4);
  // x_0, x_2, x_3 together (no row pairs two of them); x_1 alone (it pairs with x_0).
  const int d0 = b.add_direction({0, 2, 3}), d1 = b.add_direction({1});
  b.add(0, 0, d0), b.add(2, 2, d0), b.add(3, 3, d0), b.add(1, 1, d1), b.add(0, 1, d1);
  b.add(1, 0, d0);  // the pair (1, 0) again: kept once, from the first source
  const HessianRecovery r = b.finish();
  ASSERT_EQ(r.pattern.size(), 5u);
  DifferencedHessian h(nlp, r);
  EXPECT_EQ(h.num_directions(), 2);
  const std::vector<double> x{0.7, -1.3, 0.4, 0.5}, lambda{2.5, -0.8};
  const double sigma = 1.5;
  std::vector<double> v(5);
  const int before = nlp.new_points;
  h.values(x, sigma, lambda, v);
  EXPECT_EQ(nlp.new_points - before, 3);  // two directions, then back at x
  const std::vector<double> expected{3 * sigma * 0.49, 3 * sigma * 0.16 + 0.8 * std::sin(0.4),
                                     3 * sigma * 0.25, 3 * sigma * 1.69, 2.5};
  for (std::size_t e = 0; e < 5; ++e) {
    EXPECT_EQ(r.pattern.rows[e] >= r.pattern.cols[e], true);
    // Forward differences, h = 1e-7 max(1, |x|): error ~ h |d3 L| ~ 1e-6.
    EXPECT_NEAR(v[e], expected[e], 1e-5) << "entry " << e;
  }
}

TEST(DifferencedHessian, AgreesWithTheExactHessianOfTheBrachistochrone) {
  testing::Brachistochrone br(4, 10.0, 10.0, 9.81);
  const SparsityPattern exact = br.hessian_pattern();
  const int n = br.num_variables(), m = br.num_constraints();
  HessianRecoveryBuilder b(n);
  std::vector<int> dir(n);
  for (int i = 0; i < n; ++i) dir[i] = b.add_direction({i});
  for (std::size_t e = 0; e < exact.size(); ++e) b.add(exact.rows[e], exact.cols[e], dir[exact.cols[e]]);
  const HessianRecovery r = b.finish();
  DifferencedHessian h(br, r);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> lo(n), hi(n), x(n), lambda(m);
  br.variable_bounds(lo, hi);
  for (int i = 0; i < n; ++i) x[i] = std::clamp(u(rng), lo[i], hi[i]);
  x[0] = 2.0;  // T
  for (double& l : lambda) l = u(rng);
  br.new_point(x);
  std::vector<double> want(exact.size()), got(r.pattern.size());
  br.hessian_values(x, 0.7, lambda, want);
  h.values(x, 0.7, lambda, got);
  // Sum the exact values per (row, col) pair (the pattern may repeat a pair).
  int compared = 0;
  for (std::size_t e = 0; e < r.pattern.size(); ++e) {
    double w = 0;
    for (std::size_t f = 0; f < exact.size(); ++f)
      if (std::max(exact.rows[f], exact.cols[f]) == r.pattern.rows[e] &&
          std::min(exact.rows[f], exact.cols[f]) == r.pattern.cols[e])
        w += want[f];
    EXPECT_NEAR(got[e], w, 1e-5 * std::max(1.0, std::abs(w))) << "entry " << e;
    ++compared;
  }
  EXPECT_GT(compared, 10);
}

TEST(DifferencedHessian, TheBuilderRefusesAColumnOutsideItsDirection) {
  HessianRecoveryBuilder b(3);
  const int d = b.add_direction({0, 1});
  b.add(2, 2, d);  // 2 is not perturbed by d
  EXPECT_THROW(b.finish(), std::logic_error);
  HessianRecoveryBuilder c(3);
  EXPECT_THROW(c.add_direction({3}), std::logic_error);
}

}  // namespace
}  // namespace footbench::ocp
