// Radau IIA collocation of degree 3 (ocp/radau.hpp) against the table of Radau IIA, Hairer & Wanner
// 1996 and the exactness properties that define it.
#include "ocp/radau.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace footbench::ocp {
namespace {

// The reference table (12 decimals, so equal to 1e-12).
TEST(Radau3, MatchesSpecTable) {
  const CollocationScheme& s = radau3();
  ASSERT_EQ(s.degree(), 3);
  EXPECT_EQ(s.tau[0], 0.0);
  EXPECT_NEAR(s.tau[1], 0.155051025721682, 1e-15);
  EXPECT_NEAR(s.tau[2], 0.644948974278318, 1e-15);
  EXPECT_EQ(s.tau[3], 1.0);
  const double C[4][3] = {{-4.139387691340, 1.739387691340, -3.000000000000},
                          {3.224744871392, -3.567840084690, 5.531972647422},
                          {1.167840084690, 0.775255128608, -7.531972647422},
                          {-0.253197264742, 1.053197264742, 5.000000000000}};
  const double D[4] = {0, 0, 0, 1};
  const double B[4] = {0, 0.376403062700, 0.512485826188, 0.111111111111};
  for (int i = 0; i < 4; ++i) {
    for (int r = 1; r <= 3; ++r) EXPECT_NEAR(s.C(i, r), C[i][r - 1], 1e-12) << i << " " << r;
    EXPECT_EQ(s.D(i), D[i]) << i;  // exact: the product form has the factor (1 - tau_3) = 0
    EXPECT_NEAR(s.B(i), B[i], 1e-12) << i;
  }
}

// sum_i C_{ir} p(tau_i) = p'(tau_r) for p = t^q, q <= 3 (q = 0: every column sums to 0); not for
// q = 4 (the basis is cubic).
TEST(Radau3, DifferentiatesCubicsExactly) {
  const CollocationScheme& s = radau3();
  for (int q = 0; q <= 4; ++q)
    for (int r = 1; r <= 3; ++r) {
      double d = 0;
      for (int i = 0; i <= 3; ++i) d += s.C(i, r) * std::pow(s.tau[static_cast<std::size_t>(i)], q);
      const double t = s.tau[static_cast<std::size_t>(r)];
      const double exact = q == 0 ? 0.0 : q * std::pow(t, q - 1);
      if (q <= 3)
        EXPECT_NEAR(d, exact, 1e-13 * 10) << "degree " << q << " point " << r;
      else
        EXPECT_GT(std::abs(d - exact), 1e-3) << "degree 4 is not differentiated exactly";
    }
}

// sum_i B_i tau_i^q = 1/(q + 1) for q <= 4 (Radau with 3 points: order 2*3 - 1 = 5); not for
// q = 5 (which a Gauss rule would integrate); sum B = 1.
TEST(Radau3, IntegratesQuarticsExactly) {
  const CollocationScheme& s = radau3();
  EXPECT_NEAR(s.B.sum(), 1.0, 1e-15);
  for (int q = 0; q <= 5; ++q) {
    double integral = 0;
    for (int i = 0; i <= 3; ++i) integral += s.B(i) * std::pow(s.tau[static_cast<std::size_t>(i)], q);
    if (q <= 4)
      EXPECT_NEAR(integral, 1.0 / (q + 1), 1e-15) << "degree " << q;
    else
      EXPECT_GT(std::abs(integral - 1.0 / 6.0), 1e-5) << "degree 5 is not integrated exactly";
  }
}

// Any point set: the trapezoid scheme {0, 1} gives C = [[-1, -1], [1, 1]], D = (0, 1), B = (1/2,
// 1/2); bad point sets are rejected.
TEST(CollocationScheme, TwoPointsGiveTrapezoid) {
  const std::vector<double> tau = {0.0, 1.0};
  const CollocationScheme s = make_collocation_scheme(tau);
  EXPECT_DOUBLE_EQ(s.C(0, 1), -1.0);
  EXPECT_DOUBLE_EQ(s.C(1, 1), 1.0);
  EXPECT_DOUBLE_EQ(s.D(0), 0.0);
  EXPECT_DOUBLE_EQ(s.D(1), 1.0);
  EXPECT_DOUBLE_EQ(s.B(0), 0.5);
  EXPECT_DOUBLE_EQ(s.B(1), 0.5);
  for (const std::vector<double>& bad : std::vector<std::vector<double>>{
           {0.0}, {0.1, 1.0}, {0.0, 0.9}, {0.0, 0.5, 0.5, 1.0}, {0.0, 0.6, 0.4, 1.0}})
    EXPECT_THROW(make_collocation_scheme(bad), std::invalid_argument);
}

}  // namespace
}  // namespace footbench::ocp
