#include "predict/mesh_resampling.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "ocp/radau.hpp"

namespace footbench {
namespace {

// Where normalised time s in [0, 1] falls on a mesh of n intervals: the interval and the local
// time in it, tau in [0, 1].
struct MeshPlace {
  int interval = 0;
  double tau = 0;
};
MeshPlace place(double s, int n) {
  const double u = std::clamp(s, 0.0, 1.0) * n;
  const int k = std::min(static_cast<int>(std::floor(u)), n - 1);
  return {k, u - k};
}

class Resampler {
 public:
  Resampler(const GaitTrajectories& from, int N) : from_(from), N_(N) {
    const std::vector<double>& tau = gait_collocation().tau;
    collocation_tau_.assign(tau.begin() + 1, tau.end());
  }

  // A state at normalised time s: the old interval's polynomial through its mesh point (row k of
  // `mesh`) and its collocation points (rows GaitOcp::point(k, 1 .. kCollocationDegree) of `col`).
  Eigen::RowVectorXd state(const Eigen::MatrixXd& mesh, const Eigen::MatrixXd& col, double s) const {
    if (s >= 1.0) return mesh.row(from_.N);
    const MeshPlace p = place(s, from_.N);
    const std::vector<double> w = ocp::lagrange_weights(gait_collocation().tau, p.tau);
    Eigen::RowVectorXd v = w[0] * mesh.row(p.interval);
    for (int j = 1; j <= kCollocationDegree; ++j) v += w[static_cast<std::size_t>(j)] * col.row(GaitOcp::point(p.interval, j));
    return v;
  }
  // A control at the collocation points, at normalised time s (the old interval's ones).
  Eigen::RowVectorXd collocated(const Eigen::MatrixXd& col, double s) const {
    const MeshPlace p = place(s, from_.N);
    const std::vector<double> w = ocp::lagrange_weights(collocation_tau_, p.tau);
    Eigen::RowVectorXd v = Eigen::RowVectorXd::Zero(col.cols());
    for (int j = 1; j <= kCollocationDegree; ++j) v += w[static_cast<std::size_t>(j - 1)] * col.row(GaitOcp::point(p.interval, j));
    return v;
  }
  // A control per interval, for the new interval k (its midpoint's old interval).
  Eigen::RowVectorXd per_interval(const Eigen::MatrixXd& m, int k) const {
    return m.row(place((k + 0.5) / N_, from_.N).interval);
  }

 private:
  const GaitTrajectories& from_;
  int N_;
  std::vector<double> collocation_tau_;  // tau_1 .. tau_kCollocationDegree
};

}  // namespace

GaitTrajectories resample_mesh(const GaitTrajectories& from, int N) {
  if (N < 1) throw std::invalid_argument("resample_mesh: " + std::to_string(N) + " mesh intervals (at least 1)");
  if (from.N < 1) throw std::invalid_argument("resample_mesh: the solution has no mesh intervals");
  const Resampler r(from, N);
  GaitTrajectories t;
  t.final_time = from.final_time;
  t.N = N;
  const auto sized = [](const Eigen::MatrixXd& like, int rows) { return Eigen::MatrixXd(rows, like.cols()); };
  t.q_mesh = sized(from.q_mesh, N + 1);
  t.qdot_mesh = sized(from.qdot_mesh, N + 1);
  t.a_mesh = sized(from.a_mesh, N + 1);
  t.fT_mesh = sized(from.fT_mesh, N + 1);
  t.a_act_mesh = sized(from.a_act_mesh, N + 1);
  t.vA = sized(from.vA, N);
  t.e_act = sized(from.e_act, N);
  t.q_col = sized(from.q_col, kCollocationDegree * N);
  t.qdot_col = sized(from.qdot_col, kCollocationDegree * N);
  t.qddot_col = sized(from.qddot_col, kCollocationDegree * N);
  t.a_col = sized(from.a_col, kCollocationDegree * N);
  t.fT_col = sized(from.fT_col, kCollocationDegree * N);
  t.dfT_col = sized(from.dfT_col, kCollocationDegree * N);
  t.a_act_col = sized(from.a_act_col, kCollocationDegree * N);
  const std::vector<double>& tau = gait_collocation().tau;
  for (int k = 0; k <= N; ++k) {
    const double s = static_cast<double>(k) / N;
    t.q_mesh.row(k) = r.state(from.q_mesh, from.q_col, s);
    t.qdot_mesh.row(k) = r.state(from.qdot_mesh, from.qdot_col, s);
    t.a_mesh.row(k) = r.state(from.a_mesh, from.a_col, s);
    t.fT_mesh.row(k) = r.state(from.fT_mesh, from.fT_col, s);
    t.a_act_mesh.row(k) = r.state(from.a_act_mesh, from.a_act_col, s);
    if (k == N) break;
    t.vA.row(k) = r.per_interval(from.vA, k);
    t.e_act.row(k) = r.per_interval(from.e_act, k);
    for (int j = 1; j <= kCollocationDegree; ++j) {
      const int row = GaitOcp::point(k, j);
      const double sc = (k + tau[static_cast<std::size_t>(j)]) / N;
      t.q_col.row(row) = r.state(from.q_mesh, from.q_col, sc);
      t.qdot_col.row(row) = r.state(from.qdot_mesh, from.qdot_col, sc);
      t.a_col.row(row) = r.state(from.a_mesh, from.a_col, sc);
      t.fT_col.row(row) = r.state(from.fT_mesh, from.fT_col, sc);
      t.a_act_col.row(row) = r.state(from.a_act_mesh, from.a_act_col, sc);
      t.qddot_col.row(row) = r.collocated(from.qddot_col, sc);
      t.dfT_col.row(row) = r.collocated(from.dfT_col, sc);
    }
  }
  return t;
}

}  // namespace footbench
