// footbench_bench: speed of the static equilibrium, measured (never asserted in a test).
//   per-point solve time (median, 90th percentile, worst), LM iterations, residual and Jacobian
//   evaluation cost, and the wall time of `run all` on one thread and on all cores.
// Usage: build/footbench_bench [--repeat N]
#include <ceres/jet.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <numeric>
#include <thread>
#include <vector>

#include "experiments/runner.hpp"
#include "model/load_model.hpp"

using namespace footbench;
using Clock = std::chrono::steady_clock;

namespace {
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}
double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * (v.size() - 1) + 0.5)];
}
}  // namespace

int main(int argc, char** argv) {
  int repeat = 3;
  for (int i = 1; i + 1 < argc; ++i)
    if (!std::strcmp(argv[i], "--repeat")) repeat = std::atoi(argv[i + 1]);
  const std::vector<std::string> names = {"ker1987", "yawar2021", "welte2018"};

  // 1. Residual and Jacobian evaluation at a solved point (Ker intact, 1000 N).
  {
    const Model m = load_model(default_model_path());
    const StaticSolver solver(m, StaticCase::all_present(m));
    const PointResult p = solver.solve(1000.0, solver.initial_guess());
    const StaticLayout& L = solver.layout();
    StaticWorkspace<double> wd;
    std::vector<double> r(L.size);
    const int n = 2000;
    auto t0 = Clock::now();
    for (int k = 0; k < n; ++k) static_residuals(m, solver.static_case(), L, 1000.0, p.x.data(), r.data(), wd);
    const double t_res = ms_since(t0) / n;
    using J = ceres::Jet<double, 24>;
    StaticWorkspace<J> wj;
    std::vector<J> xj(L.size), rj(L.size);
    for (int i = 0; i < L.size; ++i) xj[i] = J(p.x[i], i);
    t0 = Clock::now();
    for (int k = 0; k < n / 4; ++k) static_residuals(m, solver.static_case(), L, 1000.0, xj.data(), rj.data(), wj);
    const double t_jac = ms_since(t0) / (n / 4);
    StaticWorkspace<PoseJet> ws;
    std::vector<double> Jm(static_cast<std::size_t>(L.size) * L.size);
    t0 = Clock::now();
    for (int k = 0; k < n; ++k)
      static_residuals_and_jacobian(m, solver.static_case(), L, 1000.0, p.x.data(), r.data(), Jm.data(), ws);
    const double t_struct = ms_since(t0) / n;
    std::printf("evaluation at Ker intact 1000 N (%d unknowns): residual %.4f ms, residual+Jacobian: "
                "structured (solver's, Jet<%d> + analytic tendon columns) %.4f ms, full autodiff "
                "(Jet<24>) %.4f ms\n",
                L.size, t_res, kPoseJetSize, t_struct, t_jac);
  }

  // 2. Every experiment on one thread: per-point times and iterations.
  std::vector<double> point_ms, point_cpu_ms, iterations;
  double best_serial = 1e300, best_parallel = 1e300;
  int points = 0, failed = 0;
  for (int rep = 0; rep < repeat; ++rep) {
    RunSettings s;
    s.model_file = default_model_path();
    s.threads = 1;
    auto t0 = Clock::now();
    for (const auto& name : names) {
      const ExperimentResult r = run_experiment(load_experiment(experiment_path(name)), s);
      if (rep == 0)
        for (const CaseResult& c : r.cases)
          for (const PointResult& p : c.points) {
            point_ms.push_back(p.solve_time_ms);
            point_cpu_ms.push_back(p.solve_cpu_ms);
            iterations.push_back(p.iterations);
            ++points;
            failed += !p.converged;
          }
    }
    best_serial = std::min(best_serial, ms_since(t0));
    s.threads = 0;
    t0 = Clock::now();
    for (const auto& name : names) run_experiment(load_experiment(experiment_path(name)), s);
    best_parallel = std::min(best_parallel, ms_since(t0));
  }
  std::printf("load points: %d (%d failed)\n", points, failed);
  std::printf("per-point solve time [ms]: median %.3f, p90 %.3f, worst %.3f, mean %.3f\n",
              percentile(point_ms, 0.5), percentile(point_ms, 0.9), percentile(point_ms, 1.0),
              std::accumulate(point_ms.begin(), point_ms.end(), 0.0) / point_ms.size());
  std::printf("per-point solve CPU time [ms]: median %.3f, p90 %.3f, worst %.3f\n",
              percentile(point_cpu_ms, 0.5), percentile(point_cpu_ms, 0.9), percentile(point_cpu_ms, 1.0));
  std::printf("LM iterations per point: median %.0f, p90 %.0f, worst %.0f\n", percentile(iterations, 0.5),
              percentile(iterations, 0.9), percentile(iterations, 1.0));
  std::printf("run all (3 experiments, all cases, outputs, no files), best of %d: %.1f ms on 1 thread, %.1f ms on %u threads\n",
              repeat, best_serial, best_parallel, std::max(1u, std::thread::hardware_concurrency()));
  return 0;
}
