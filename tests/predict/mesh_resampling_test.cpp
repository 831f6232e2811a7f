// Carrying a half cycle's trajectories to another mesh (predict/mesh_resampling.hpp), for warm
// starts across meshes: exact for what the collocation polynomials hold exactly (states cubic in
// time within an interval, controls at the collocation points quadratic), the identity on the same
// mesh, and GaitOcp::mesh_with_variables, which tells an iterate's mesh from its size.
#include "predict/mesh_resampling.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <initializer_list>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

#include "model/load_model.hpp"
#include "ocp/radau.hpp"
#include "predict/gait_study.hpp"

namespace footbench {
namespace {

// Trajectories on N intervals whose every entry is f(t, column) at its time (t in [0, 1] of the
// half cycle): states at the mesh and collocation points, controls at the collocation points, and
// per-interval controls at the interval's midpoint.
GaitTrajectories sampled(int N, int columns, const std::function<double(double, int)>& f,
                         const std::function<double(double, int)>& per_interval) {
  const std::vector<double>& tau = ocp::radau3().tau;
  GaitTrajectories t;
  t.N = N;
  t.final_time = 0.55;
  const auto mesh = [&] {
    Eigen::MatrixXd m(N + 1, columns);
    for (int k = 0; k <= N; ++k)
      for (int c = 0; c < columns; ++c) m(k, c) = f(static_cast<double>(k) / N, c);
    return m;
  };
  const auto col = [&] {
    Eigen::MatrixXd m(3 * N, columns);
    for (int k = 0; k < N; ++k)
      for (int j = 1; j <= 3; ++j)
        for (int c = 0; c < columns; ++c) m(3 * k + j - 1, c) = f((k + tau[static_cast<std::size_t>(j)]) / N, c);
    return m;
  };
  const auto interval = [&] {
    Eigen::MatrixXd m(N, columns);
    for (int k = 0; k < N; ++k)
      for (int c = 0; c < columns; ++c) m(k, c) = per_interval((k + 0.5) / N, c);
    return m;
  };
  t.q_mesh = t.qdot_mesh = t.a_mesh = t.fT_mesh = t.a_act_mesh = mesh();
  t.q_col = t.qdot_col = t.a_col = t.fT_col = t.a_act_col = t.qddot_col = t.dfT_col = col();
  t.vA = t.e_act = interval();
  return t;
}

double largest_difference(const GaitTrajectories& a, const GaitTrajectories& b) {
  double d = std::abs(a.final_time - b.final_time);
  using Pair = std::pair<const Eigen::MatrixXd*, const Eigen::MatrixXd*>;
  for (auto [x, y] : std::initializer_list<Pair>{{&a.q_mesh, &b.q_mesh}, {&a.qdot_mesh, &b.qdot_mesh}, {&a.a_mesh, &b.a_mesh},
                      {&a.fT_mesh, &b.fT_mesh}, {&a.a_act_mesh, &b.a_act_mesh}, {&a.vA, &b.vA},
                      {&a.e_act, &b.e_act}, {&a.q_col, &b.q_col}, {&a.qdot_col, &b.qdot_col},
                      {&a.qddot_col, &b.qddot_col}, {&a.a_col, &b.a_col}, {&a.fT_col, &b.fT_col},
                      {&a.dfT_col, &b.dfT_col}, {&a.a_act_col, &b.a_act_col}}) {
    EXPECT_EQ(x->rows(), y->rows());
    EXPECT_EQ(x->cols(), y->cols());
    if (x->rows() == y->rows() && x->cols() == y->cols()) d = std::max(d, (*x - *y).cwiseAbs().maxCoeff());
  }
  return d;
}

// A quadratic in t is held exactly both by the states' cubics and by the collocation controls'
// quadratics, and a piecewise-constant control by the per-interval ones where the new intervals
// nest in the old (10 -> 20); so the trajectories sampled on 20 intervals come out of those on 10,
// to rounding (1e-12 against values of order 1). The same mesh gives the same trajectories.
TEST(MeshResampling, WhatThePolynomialsHoldExactlyIsCarriedExactly) {
  const auto quadratic = [](double t, int c) { return 0.3 + (c + 1) * t - 0.7 * t * t; };
  const auto steps = [](double t, int c) { return std::floor(10 * t) + c; };
  const GaitTrajectories coarse = sampled(10, 3, quadratic, steps);
  EXPECT_LT(largest_difference(resample_mesh(coarse, 20), sampled(20, 3, quadratic, steps)), 1e-12);
  EXPECT_LT(largest_difference(resample_mesh(coarse, 10), coarse), 1e-12);
}

// The states' cubics hold a cubic in t too (the controls' quadratics do not: only the states are
// compared), on a mesh that does not nest in the old one (7 -> 12).
TEST(MeshResampling, StatesCubicInTimeAreCarriedExactlyToAnyMesh) {
  const auto cubic = [](double t, int c) { return 1 - t + (2 + c) * t * t * t; };
  const auto zero = [](double, int) { return 0.0; };
  const GaitTrajectories fine = resample_mesh(sampled(7, 2, cubic, zero), 12);
  const GaitTrajectories exact = sampled(12, 2, cubic, zero);
  EXPECT_LT((fine.q_mesh - exact.q_mesh).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((fine.a_col - exact.a_col).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((fine.fT_mesh - exact.fT_mesh).cwiseAbs().maxCoeff(), 1e-12);
  // The control of the check: a cubic is not a quadratic, so the collocation controls differ.
  EXPECT_GT((fine.qddot_col - exact.qddot_col).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(MeshResampling, NoMeshIsRefused) {
  const GaitTrajectories four = sampled(4, 1, [](double t, int) { return t; }, [](double, int) { return 0.0; });
  EXPECT_THROW((void)resample_mesh(four, 0), std::invalid_argument);
  GaitTrajectories none;
  EXPECT_THROW((void)resample_mesh(none, 4), std::invalid_argument);
}

// An iterate's size tells its mesh: the sagittal problem at 3 intervals knows the size of its
// problem at 3, 5 and 8 intervals, and no other size.
TEST(MeshResampling, TheMeshOfAnIterateIsKnownFromItsSize) {
  const GaitStudy study = read_gait_study(gait_study_path("gait2024"));
  GaitCase c = study.at("sagittal_4seg");
  const Model model = load_case_model(c);
  const auto problem = [&](int mesh) {
    GaitOcpSettings s = c.ocp;
    s.mesh_intervals = mesh;
    s.threads = 1;
    return std::make_unique<GaitOcp>(model, s);
  };
  const std::unique_ptr<GaitOcp> at3 = problem(3);
  for (int mesh : {3, 5, 8}) EXPECT_EQ(at3->mesh_with_variables(problem(mesh)->num_variables()), mesh);
  EXPECT_EQ(at3->mesh_with_variables(problem(5)->num_variables() + 1), -1);
  EXPECT_EQ(at3->mesh_with_variables(10), -1);
}

}  // namespace
}  // namespace footbench
