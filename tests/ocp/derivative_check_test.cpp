// The derivative checker (ocp/derivative_check.hpp): (c) the test problems' Jacobians, gradients
// and Hessians agree with finite differences at random points, and the checker finds a wrong
// value, a missing pattern entry and a wrong Hessian entry, naming the block, row and variable.
#include "ocp/derivative_check.hpp"

#include <gtest/gtest.h>

#include <iostream>
#include <random>
#include <stdexcept>
#include <vector>

#include "collocated_ode.hpp"

namespace footbench::ocp {
namespace {

using testing::Brachistochrone;
using testing::DoubleIntegrator;
using testing::ForwardingNlp;

// A random point inside the bounds (within [-2, 2] where unbounded), T in [1, 3].
std::vector<double> random_point(const Nlp& nlp, unsigned seed) {
  const auto n = static_cast<std::size_t>(nlp.num_variables());
  std::vector<double> lo(n), hi(n), x(n);
  nlp.variable_bounds(lo, hi);
  std::mt19937 rng(seed);
  for (std::size_t i = 0; i < n; ++i) {
    const double a = std::max(lo[i], -2.0), b = std::min(hi[i], 2.0);
    x[i] = a == b ? a : std::uniform_real_distribution<double>(a, b)(rng);
  }
  return x;
}

// Central differences with h = 1e-6 max(1, |x|): truncation h^2 |f'''| / 6 ~ 1e-12 and rounding
// ~ 1e-16 |g| / h ~ 1e-9 for these O(1..100) constraints, so 1e-6 leaves margin; the errors seen
// are ~1e-9.
TEST(DerivativeCheck, CollocationProblemsAgreeWithFiniteDifferences) {
  DoubleIntegrator di(4);
  Brachistochrone br(4, 10.0, 10.0, 9.81);
  for (Nlp* nlp : {static_cast<Nlp*>(&di), static_cast<Nlp*>(&br)})
    for (unsigned seed : {1u, 2u}) {
      std::vector<double> x = random_point(*nlp, seed);
      if (nlp == &br) x[0] = 1.0 + seed;  // T
      const DerivativeCheck check = check_derivatives(*nlp, x);
      std::cout << format_derivative_check(check);
      EXPECT_EQ(check.columns_checked + check.columns_skipped, nlp->num_variables());
      // Blocks: collocation, continuity, terminal, objective gradient, Hessian x 4.
      ASSERT_EQ(check.blocks.size(), 8u);
      for (const BlockCheck& b : check.blocks) {
        EXPECT_EQ(b.failures, 0) << b.name;
        EXPECT_LT(b.worst_error, 1e-6) << b.name;
        if (b.name != "Hessian: continuity" && b.name != "Hessian: terminal") {
          EXPECT_GT(b.entries, 0) << b.name;
        }
      }
    }
}

// A problem with one wrong Jacobian value (x 1.01) and one Jacobian entry dropped from the
// pattern, or one wrong Hessian value (+ 0.1; kNone: no change).
constexpr std::size_t kNone = static_cast<std::size_t>(-1);
class Corrupted : public ForwardingNlp {
 public:
  Corrupted(Nlp& inner, std::size_t wrong, std::size_t dropped, std::size_t wrong_hessian)
      : ForwardingNlp(inner), wrong_(wrong), dropped_(dropped), wrong_hessian_(wrong_hessian) {}
  SparsityPattern jacobian_pattern() const override {
    SparsityPattern p = inner_.jacobian_pattern();
    if (dropped_ != kNone) {
      p.rows.erase(p.rows.begin() + static_cast<long>(dropped_));
      p.cols.erase(p.cols.begin() + static_cast<long>(dropped_));
    }
    return p;
  }
  void jacobian_values(std::span<const double> x, std::span<double> v) override {
    std::vector<double> all(v.size() + (dropped_ != kNone ? 1 : 0));
    inner_.jacobian_values(x, all);
    if (wrong_ != kNone) all[wrong_] *= 1.01;
    if (dropped_ != kNone) all.erase(all.begin() + static_cast<long>(dropped_));
    std::copy(all.begin(), all.end(), v.begin());
  }
  void hessian_values(std::span<const double> x, double sigma, std::span<const double> lambda,
                      std::span<double> v) override {
    inner_.hessian_values(x, sigma, lambda, v);
    if (wrong_hessian_ != kNone) v[wrong_hessian_] += 0.1;
  }

 private:
  std::size_t wrong_, dropped_, wrong_hessian_;
};

TEST(DerivativeCheck, FindsWrongValueAndMissingEntry) {
  Brachistochrone br(3, 10.0, 10.0, 9.81);
  const SparsityPattern jp = br.jacobian_pattern();
  // Wrong: a collocation row's d/dtheta; dropped: a continuity row's entry.
  std::size_t wrong = kNone, dropped = kNone;
  const int theta = br.control(1, 2, 0), continuity_first = 3 * 3 * 3;
  for (std::size_t k = 0; k < jp.size(); ++k) {
    if (jp.cols[k] == theta && jp.rows[k] < continuity_first && wrong == kNone) wrong = k;
    if (jp.rows[k] >= continuity_first && dropped == kNone) dropped = k;
  }
  ASSERT_NE(wrong, kNone);
  ASSERT_NE(dropped, kNone);
  ASSERT_GT(dropped, wrong);

  Corrupted bad(br, wrong, dropped, kNone);
  std::vector<double> x = random_point(br, 3);
  x[0] = 1.5;
  DerivativeCheckOptions o;
  o.check_hessian = false;
  const DerivativeCheck check = check_derivatives(bad, x, o);
  std::cout << format_derivative_check(check);
  ASSERT_EQ(check.blocks.size(), 4u);  // collocation, continuity, terminal, objective gradient
  const BlockCheck& coll = check.blocks[0];
  const BlockCheck& cont = check.blocks[1];
  EXPECT_EQ(coll.name, "collocation");
  EXPECT_EQ(coll.failures, 1);
  EXPECT_EQ(coll.outside_pattern, 0);
  EXPECT_EQ(coll.worst_row, jp.rows[wrong]);
  EXPECT_EQ(coll.worst_col, theta);
  EXPECT_NEAR(coll.worst_analytic / coll.worst_fd, 1.01, 1e-6);
  EXPECT_EQ(coll.worst_col_name, "controls[" + std::to_string(theta - br.control(0, 1, 0)) + "]");
  EXPECT_EQ(cont.name, "continuity");
  EXPECT_EQ(cont.failures, 1);
  EXPECT_EQ(cont.outside_pattern, 1);
  EXPECT_EQ(cont.worst_row, jp.rows[dropped]);
  EXPECT_EQ(cont.worst_col, jp.cols[dropped]);
  EXPECT_EQ(cont.worst_analytic, 0.0);
  EXPECT_EQ(check.blocks[2].failures + check.blocks[3].failures, 0);
}

// The wrong Hessian value shows up in every Hessian part (the corruption ignores sigma and
// lambda) at its (row, column), and nowhere else.
TEST(DerivativeCheck, FindsWrongHessianEntry) {
  Brachistochrone br(3, 10.0, 10.0, 9.81);
  const SparsityPattern hp = br.hessian_pattern();
  const int theta = br.control(1, 2, 0), v = br.collocation(1, 2, 2);
  std::size_t wrong = kNone;  // (theta, v) of point (1, 2)
  for (std::size_t k = 0; k < hp.size(); ++k)
    if (hp.rows[k] == theta && hp.cols[k] == v) wrong = k;
  ASSERT_NE(wrong, kNone);
  Corrupted bad(br, kNone, kNone, wrong);
  std::vector<double> x = random_point(br, 5);
  x[0] = 2.0;
  const DerivativeCheck check = check_derivatives(bad, x);
  std::cout << format_derivative_check(check);
  ASSERT_EQ(check.blocks.size(), 8u);
  for (const BlockCheck& b : check.blocks) {
    if (b.name.rfind("Hessian", 0) != 0) {
      EXPECT_EQ(b.failures, 0) << b.name;
      continue;
    }
    EXPECT_EQ(b.failures, 2) << b.name;  // (theta, v) and its mirror (v, theta)
    EXPECT_TRUE((b.worst_row == theta && b.worst_col == v) || (b.worst_row == v && b.worst_col == theta))
        << b.name << " " << b.worst_row << " " << b.worst_col;
  }
}

// Sampling: columns_per_block picks that many per variable block; explicit columns are checked
// as given; a column out of range or a point of the wrong size is rejected.
TEST(DerivativeCheck, SamplesColumnsAndRejectsBadInput) {
  DoubleIntegrator di(5);
  const std::vector<double> x = random_point(di, 4);
  DerivativeCheckOptions o;
  o.columns_per_block = 2;
  const DerivativeCheck sampled = check_derivatives(di, x, o);
  // Three variable blocks, 2 each; the 2 fixed initial states have equal bounds: skipped if drawn.
  EXPECT_EQ(sampled.columns_checked + sampled.columns_skipped, 6);
  EXPECT_EQ(sampled.failures(), 0);
  o.columns_per_block = 0;
  o.columns = {di.control(2, 3, 0)};
  const DerivativeCheck one = check_derivatives(di, x, o);
  EXPECT_EQ(one.columns_checked, 1);
  o.columns = {di.num_variables()};
  EXPECT_THROW(check_derivatives(di, x, o), std::invalid_argument);
  EXPECT_THROW(check_derivatives(di, std::vector<double>(3), {}), std::invalid_argument);
}

}  // namespace
}  // namespace footbench::ocp
