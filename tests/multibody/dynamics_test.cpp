// The body-tree dynamics of multibody/dynamics.hpp without an external oracle (that is
// simbody_oracle_test.cpp): energy conservation of a passive tree in forward simulation, the
// equations of motion against the Lagrangian through Jets, and Jet derivatives against finite
// differences.
#include <gtest/gtest.h>

#include <ceres/jet.h>

#include <Eigen/Cholesky>

#include <filesystem>
#include <random>

#include "forces/applied_forces.hpp"
#include "model/load_model.hpp"
#include "multibody/dynamics.hpp"
#include "tree_models.hpp"

namespace footbench {
namespace {

// Gravity only (no contact, no damping, no muscles): a passive, conservative tree.
ForceSelection gravity_only(const Model& m) {
  ForceChoice choice;
  choice.kinds = ForceKindSet::only({ForceKind::kGravity});
  return select_forces(m, choice);
}

struct Energies {
  double kinetic, potential;
};

Energies energies(const Model& m, const std::vector<double>& q, const std::vector<double>& qd) {
  Kinematics<double> kin;
  calc_kinematics(m, std::span<const double>(q), kin);
  BodyMotion<double> motion;
  calc_body_motion(m, kin, std::span<const double>(qd), {}, motion);
  return {kinetic_energy(m, kin, motion), potential_energy(m, kin)};
}

// qddot of the passive tree.
std::vector<double> acceleration(const Model& m, const ForceSelection& sel,
                                 const std::vector<double>& q, const std::vector<double>& qd) {
  ForceWorkspace<double> ws;
  calc_applied_forces(m, sel, std::span<const double>(q), std::span<const double>(qd), {}, {}, ws);
  return forward_dynamics(m, ws.kin, std::span<const double>(qd), std::span<const double>(ws.Q));
}

// Classical RK4 over 1 s; returns the largest |E(t) - E(0)| divided by the largest kinetic energy
// reached (the energy exchanged between kinetic and potential). The initial speeds are moderate so
// that the floating base's Euler angles stay away from their singularity (list = +-90 deg).
double rk4_energy_drift(const Model& m, std::vector<double> q, std::vector<double> qd, double dt) {
  const ForceSelection sel = gravity_only(m);
  const std::size_t n = q.size();
  const Energies e0 = energies(m, q, qd);
  const double E0 = e0.kinetic + e0.potential;
  double worst = 0, kinetic_max = e0.kinetic;
  auto axpy = [](const std::vector<double>& x, double a, const std::vector<double>& y) {
    std::vector<double> r(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) r[i] = x[i] + a * y[i];
    return r;
  };
  const int steps = static_cast<int>(std::lround(1.0 / dt));
  for (int s = 0; s < steps; ++s) {
    const std::vector<double> a1 = acceleration(m, sel, q, qd);
    const std::vector<double> q2 = axpy(q, dt / 2, qd), v2 = axpy(qd, dt / 2, a1);
    const std::vector<double> a2 = acceleration(m, sel, q2, v2);
    const std::vector<double> q3 = axpy(q, dt / 2, v2), v3 = axpy(qd, dt / 2, a2);
    const std::vector<double> a3 = acceleration(m, sel, q3, v3);
    const std::vector<double> q4 = axpy(q, dt, v3), v4 = axpy(qd, dt, a3);
    const std::vector<double> a4 = acceleration(m, sel, q4, v4);
    for (std::size_t i = 0; i < n; ++i) {
      q[i] += dt / 6 * (qd[i] + 2 * v2[i] + 2 * v3[i] + v4[i]);
      qd[i] += dt / 6 * (a1[i] + 2 * a2[i] + 2 * a3[i] + a4[i]);
    }
    const Energies e = energies(m, q, qd);
    kinetic_max = std::max(kinetic_max, e.kinetic);
    worst = std::max(worst, std::abs(e.kinetic + e.potential - E0));
    if (!std::isfinite(e.kinetic + e.potential)) return HUGE_VAL;  // not a drift: a failure
  }
  return worst / kinetic_max;
}

std::vector<double> random_vector(std::size_t n, double a, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-a, a);
  std::vector<double> v(n);
  for (double& x : v) x = u(rng);
  return v;
}

TEST(ForwardDynamics, PassiveTreeConservesEnergyOverOneSecond) {
  const Model m = testing::random_body_tree(5);
  std::mt19937 rng(3);
  const double drift = rk4_energy_drift(m, random_vector(m.coordinates.size(), 0.3, rng),
                                        random_vector(m.coordinates.size(), 1.0, rng), 1e-4);
  EXPECT_LT(drift, 1e-6);
}

TEST(ForwardDynamics, PassiveGaitModelConservesEnergyOverOneSecond) {
  const std::filesystem::path file =
      std::filesystem::path(FOOTBENCH_SOURCE_DIR) / "models" / "dhondt2024_4seg_gait.toml";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "no 4-segment gait model yet";
  const Model m = load_model(file);
  std::mt19937 rng(4);
  std::vector<double> q = random_vector(m.coordinates.size(), 0.3, rng);
  const double drift = rk4_energy_drift(m, q, random_vector(m.coordinates.size(), 1.0, rng), 2e-4);
  EXPECT_LT(drift, 1e-6);
}

// Lagrange's equations through nested Jets: with L = T - V,
//   d/dt dL/dqdot - dL/dq = 0 for the passive tree, i.e.
//   M qddot + (dM/dt) qdot - dT/dq + dV/dq = 0; with M from the mass matrix,
//   inertial(q, qdot, qddot) = M qddot + d/dt(M) qdot - dT/dq, and Q_gravity = -dV/dq.
// Checked: inertial - [M qddot + sum_k dM/dq_k qdot_k qdot - dT/dq] = 0, the derivatives of M and
// T by Jets of the kinetic energy (T = 1/2 qdot^T M(q) qdot), and Q_gravity = -dV/dq.
TEST(InverseDynamics, AgreesWithTheLagrangianThroughJets) {
  const Model m = testing::random_body_tree(8);
  const std::size_t n = m.coordinates.size();
  constexpr int N = 16;
  ASSERT_EQ(n, static_cast<std::size_t>(N));
  using J = ceres::Jet<double, N>;
  std::mt19937 rng(9);
  for (int trial = 0; trial < 3; ++trial) {
    const std::vector<double> q = random_vector(n, 0.8, rng), qd = random_vector(n, 2.0, rng),
                              qdd = random_vector(n, 5.0, rng);
    // dT/dq and dV/dq by Jets in q.
    std::vector<J> qj(n), qdj(n);
    for (std::size_t i = 0; i < n; ++i) {
      qj[i] = J(q[i], static_cast<int>(i));
      qdj[i] = J(qd[i]);
    }
    Kinematics<J> kj;
    calc_kinematics(m, std::span<const J>(qj), kj);
    BodyMotion<J> mj;
    calc_body_motion(m, kj, std::span<const J>(qdj), {}, mj);
    const J T = kinetic_energy(m, kj, mj), V = potential_energy(m, kj);
    // d/dt(M) qdot = sum_k dM/dq_k qdot_k qdot, with dM/dq by Jets of the mass matrix.
    const Eigen::Matrix<J, Eigen::Dynamic, Eigen::Dynamic> Mj = mass_matrix(m, kj);
    std::vector<double> lagrange(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      double v = 0;
      for (std::size_t j = 0; j < n; ++j) {
        v += Mj(i, j).a * qdd[j];
        for (std::size_t k = 0; k < n; ++k) v += Mj(i, j).v[k] * qd[k] * qd[j];
      }
      lagrange[i] = v - T.v[i];
    }
    // Ours.
    Kinematics<double> kin;
    calc_kinematics(m, std::span<const double>(q), kin);
    BodyMotion<double> motion;
    calc_body_motion(m, kin, std::span<const double>(qd), std::span<const double>(qdd), motion);
    std::vector<double> inertial(n, 0.0);
    add_inertial_forces(m, kin, motion, std::span<double>(inertial));
    ForceWorkspace<double> ws;
    calc_applied_forces(m, gravity_only(m), std::span<const double>(q), {}, {}, {}, ws);
    double scale = 1;
    for (double x : lagrange) scale = std::max(scale, std::abs(x));
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_NEAR(inertial[i], lagrange[i], 1e-10 * scale) << m.coordinates[i].name;
      EXPECT_NEAR(ws.Q[i], -V.v[i], 1e-10 * std::max(1.0, std::abs(V.v[i]))) << m.coordinates[i].name;
    }
  }
}

// Jet derivatives of the inverse dynamics with respect to q, qdot and qddot against central
// differences.
TEST(InverseDynamics, JetDerivativesMatchFiniteDifferences) {
  const Model m = testing::random_body_tree(12);
  const std::size_t n = m.coordinates.size();
  constexpr int W = 48;
  ASSERT_EQ(3 * n, static_cast<std::size_t>(W));
  using J = ceres::Jet<double, W>;
  std::mt19937 rng(13);
  const std::vector<double> x = random_vector(3 * n, 1.0, rng);
  auto id = [&](const auto* v, auto* out) {
    using T = std::decay_t<decltype(*v)>;
    std::vector<T> q(v, v + n), qd(v + n, v + 2 * n), qdd(v + 2 * n, v + 3 * n);
    ForceWorkspace<T> ws;
    calc_applied_forces(m, gravity_only(m), std::span<const T>(q), std::span<const T>(qd), {}, {}, ws);
    BodyMotion<T> motion;
    calc_body_motion(m, ws.kin, std::span<const T>(qd), std::span<const T>(qdd), motion);
    std::vector<T> tau(n, T(0.0));
    add_inertial_forces(m, ws.kin, motion, std::span<T>(tau));
    for (std::size_t i = 0; i < n; ++i) out[i] = tau[i] - ws.Q[i];
  };
  std::vector<J> xj(3 * n), rj(n);
  for (std::size_t i = 0; i < 3 * n; ++i) xj[i] = J(x[i], static_cast<int>(i));
  id(xj.data(), rj.data());
  const double h = 1e-6;
  for (std::size_t k = 0; k < 3 * n; ++k) {
    std::vector<double> xp = x, xm = x, rp(n), rm(n);
    xp[k] += h;
    xm[k] -= h;
    id(xp.data(), rp.data());
    id(xm.data(), rm.data());
    for (std::size_t i = 0; i < n; ++i) {
      const double fd = (rp[i] - rm[i]) / (2 * h);
      EXPECT_NEAR(rj[i].v[k], fd, 1e-6 * std::max(1.0, std::abs(fd))) << "d tau_" << i << " / d x_" << k;
    }
  }
}

TEST(MassMatrix, IsSymmetricPositiveDefiniteAndGivesTheInertialForces) {
  const Model m = testing::random_body_tree(21);
  const std::size_t n = m.coordinates.size();
  std::mt19937 rng(22);
  const std::vector<double> q = random_vector(n, 1.0, rng), qdd = random_vector(n, 3.0, rng);
  Kinematics<double> kin;
  calc_kinematics(m, std::span<const double>(q), kin);
  const Eigen::MatrixXd M = mass_matrix(m, kin);
  EXPECT_NEAR((M - M.transpose()).norm(), 0.0, 1e-12 * M.norm());
  EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(M).info(), Eigen::Success) << "not positive definite";
  // At qdot = 0 the inertial forces are M qddot.
  const std::vector<double> zero(n, 0.0);
  BodyMotion<double> motion;
  calc_body_motion(m, kin, std::span<const double>(zero), std::span<const double>(qdd), motion);
  std::vector<double> inertial(n, 0.0);
  add_inertial_forces(m, kin, motion, std::span<double>(inertial));
  const Eigen::VectorXd Mq = M * Eigen::Map<const Eigen::VectorXd>(qdd.data(), static_cast<int>(n));
  for (std::size_t i = 0; i < n; ++i) EXPECT_NEAR(inertial[i], Mq[i], 1e-12 * (1 + Mq.norm()));
}

}  // namespace
}  // namespace footbench
