// Collocation schemes on the unit interval, computed from their definition (Radau IIA, Hairer &
// Wanner 1996).
//
// Given points tau_0 = 0 < tau_1 < ... < tau_d = 1 (the mesh point and d collocation points), the
// state on an interval [t_k, t_k + h] is the polynomial through its values x_{k,i} at t_k + h tau_i,
// written in the Lagrange basis l_i(tau) = prod_{j != i} (tau - tau_j) / (tau_i - tau_j):
//   C_{i r} = l_i'(tau_r)       derivative matrix: h xdot(tau_r) = sum_i C_{i r} x_{k,i}
//   D_i     = l_i(1)            continuity weights: x_{k+1} = sum_i D_i x_{k,i}
//   B_i     = int_0^1 l_i       quadrature weights: int_{t_k}^{t_k+h} f = h sum_i B_i f(tau_i)
// The collocation equation at point (k, r), r = 1..d, is h f(x_{k,r}, u_{k,r}) - sum_i C_{i r}
// x_{k,i} = 0. Each l_i is expanded into monomial coefficients (a product of d linear factors), so
// C, D and B are exact to rounding.
//
// Radau IIA of degree 3 (three collocation points, order 5 at the mesh points): tau_1,2 =
// (4 -+ sqrt 6)/10, tau_3 = 1, with tau_0 = 0 [Radau IIA, Hairer & Wanner 1996; PredSim
// OCP/CollocationScheme.m defines the same matrices]. Because tau_3 = 1, D = (0, 0, 0, 1) and
// B_0 = 0: the mesh value enters only the derivatives.
#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>

namespace footbench::ocp {

struct CollocationScheme {
  std::vector<double> tau;  // tau_0 = 0 .. tau_d = 1
  Eigen::MatrixXd C;        // (d+1) x (d+1): C(i, r) = l_i'(tau_r); column r = 0 unused
  Eigen::VectorXd D;        // d+1: l_i(1)
  Eigen::VectorXd B;        // d+1: int_0^1 l_i

  int degree() const { return static_cast<int>(tau.size()) - 1; }
};

// The scheme of the given points, which must start at 0, end at 1 and increase strictly, with at
// least two points (std::invalid_argument otherwise).
CollocationScheme make_collocation_scheme(std::span<const double> tau);

// Radau IIA of degree kRadau3Degree = 3 (computed once). The constant is its degree for layouts
// that need it at compile time (predict/gait_problem.hpp takes its collocation degree from it).
inline constexpr int kRadau3Degree = 3;
const CollocationScheme& radau3();

// The Lagrange basis through the points tau at t: l_i(t) for each i (they sum to 1; at a point
// tau_j, exactly the unit vector j). For evaluating a collocation polynomial between its points.
std::vector<double> lagrange_weights(std::span<const double> tau, double t);

}  // namespace footbench::ocp
