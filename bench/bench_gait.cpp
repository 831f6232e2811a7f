// Speed of the gait module's evaluations at one time point of the 33-coordinate model with contact
// and all 94 muscles (issue 9 targets: inverse dynamics in double < 20 us; everything one
// collocation point needs with its full Jacobian < 0.5 ms on one core).
// Usage: build/footbench_bench_gait [--model FILE] [--repeat N]
//   inverse dynamics: tau = inertial(q, qdot, qddot) - gravity - contact (double)
//   point values:     every row of the point (dynamics with all forces, Hill, metabolics)
//   point Jacobian:   the values and their exact Jacobian w.r.t. (q, qdot, qddot, fT, dfT, a, a_act)
#include <chrono>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "dynamics/gait_point.hpp"
#include "forces/applied_forces.hpp"
#include "model/load_model.hpp"
#include "multibody/dynamics.hpp"

using namespace footbench;

namespace {

template <typename F>
double median_us(F&& f, int repeat) {
  std::vector<double> t;
  for (int r = 0; r < repeat; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  std::string model_file = std::string(FOOTBENCH_SOURCE_DIR) + "/models/dhondt2024_4seg_gait.toml";
  int repeat = 200;
  for (int i = 1; i + 1 < argc; ++i) {
    if (!std::strcmp(argv[i], "--model")) model_file = argv[i + 1];
    if (!std::strcmp(argv[i], "--repeat")) repeat = std::atoi(argv[i + 1]);
  }
  const Model m = load_model(model_file);
  const std::size_t n = m.coordinates.size(), nm = m.muscles.size(), na = m.actuators.size();
  // A mid-stance-like state: feet near the floor, moving.
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> q(n), qd(n), qdd(n), fT(nm), dfT(nm), a(nm), aa(na);
  for (std::size_t c = 0; c < n; ++c) {
    q[c] = 0.1 * u(rng);
    qd[c] = 0.5 * u(rng);
    qdd[c] = 2.0 * u(rng);
  }
  q[m.require_coordinate("pelvis_ty")] = 0.9;
  for (std::size_t i = 0; i < nm; ++i) {
    fT[i] = 0.3 + 0.2 * u(rng);
    dfT[i] = u(rng);
    a[i] = 0.3 + 0.2 * u(rng);
  }
  for (std::size_t i = 0; i < na; ++i) aa[i] = 0.1 * u(rng);

  // Inverse dynamics in double: gravity and contact, body motion, inertial forces.
  ForceSelection sel = gait_force_selection(m);
  for (auto* mask : {&sel.ligaments, &sel.fasciae, &sel.muscles, &sel.coordinate_moments})
    std::fill(mask->begin(), mask->end(), 0);
  sel.actuators = false;
  sel.measure_inactive_paths = false;
  ForceWorkspace<double> ws;
  BodyMotion<double> motion;
  std::vector<double> tau(n);
  const double id_us = median_us([&] {
    calc_applied_forces(m, sel, std::span<const double>(q), std::span<const double>(qd), {}, {}, ws);
    calc_body_motion(m, ws.kin, std::span<const double>(qd), std::span<const double>(qdd), motion);
    std::fill(tau.begin(), tau.end(), 0.0);
    add_inertial_forces(m, ws.kin, motion, std::span<double>(tau));
    for (std::size_t j = 0; j < n; ++j) tau[j] -= ws.Q[j];
  }, repeat);

  const GaitPointModel gm = make_gait_point_model(m, 100.0);
  auto gws = make_gait_point_workspace();
  const GaitPointInput in{q, qd, qdd, fT, dfT, a, aa};
  GaitPointValues values;
  GaitPointJacobian J;
  const double values_us = median_us([&] { evaluate_gait_point(gm, in, values, *gws); }, repeat);
  const double jac_us = median_us([&] { evaluate_gait_point_jacobian(gm, in, values, J, *gws); }, repeat);
  std::printf("model %s: %zu coordinates, %zu muscles, %zu contact spheres, %zu path groups\n",
              m.file.c_str(), n, nm, m.contact_spheres.size(), gm.groups.size());
  std::printf("inverse dynamics (double, gravity + contact): %.1f us\n", id_us);
  std::printf("point values (dynamics with all forces, Hill, metabolics): %.1f us\n", values_us);
  std::printf("point values + Jacobian (q, qdot, qddot, fT, dfT, a, a_act): %.1f us\n", jac_us);
  std::printf("(median of %d; one thread)\n", repeat);
  return 0;
}
