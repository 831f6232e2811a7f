#include "equilibrium/nlopt_crosscheck.hpp"

#include <ceres/jet.h>

#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace footbench {
namespace {

constexpr int kJetSize = 24;  // >= every layout size (the Ceres solver pads to the same)
using Jet = ceres::Jet<double, kJetSize>;

constexpr double kObjectiveScale = 1.0e6;   // m^2 -> mm^2
constexpr double kForceRowScale = 100.0;    // N
constexpr double kMomentRowScale = 1.0;     // N m
constexpr double kToeTorqueScale = 10.0;    // N m per unit of the scaled T_toe

// One evaluation of the residuals and their Jacobian with respect to the scaled unknowns.
struct Evaluation {
  std::vector<double> y;  // scaled unknowns it was computed at
  std::vector<double> r;  // residuals (StaticLayout rows)
  std::vector<double> J;  // dr_i / dy_k, row-major size x size
};

struct Context {
  const StaticSolver* solver;
  const std::vector<double>* scale;
  const std::vector<int>* rows;
  const std::vector<double>* row_scale;
  double load;
  Evaluation cache;
  StaticWorkspace<Jet> ws;
  int evaluations = 0;

  const Evaluation& evaluate(const double* y) {
    const StaticLayout& L = solver->layout();
    const int n = L.size;
    if (static_cast<int>(cache.y.size()) == n && std::equal(y, y + n, cache.y.begin())) return cache;
    std::vector<Jet> xj(n), rj(n);
    for (int k = 0; k < n; ++k) xj[k] = Jet(y[k] * (*scale)[k], k);
    static_residuals(solver->model(), solver->static_case(), L, load, xj.data(), rj.data(), ws);
    cache.y.assign(y, y + n);
    cache.r.resize(n);
    cache.J.resize(static_cast<std::size_t>(n) * n);
    for (int i = 0; i < n; ++i) {
      cache.r[i] = rj[i].a;
      for (int k = 0; k < n; ++k) cache.J[i * n + k] = rj[i].v[k] * (*scale)[k];
    }
    return cache;
  }
};

// f = offset^2 in mm^2 from the two horizontal rows (each = offset * kHorizontalScale).
double objective(unsigned n, const double* y, double* grad, void* data) {
  Context& c = *static_cast<Context*>(data);
  ++c.evaluations;
  const Evaluation& e = c.evaluate(y);
  const int h = c.solver->layout().horizontal_row;
  const double s = kObjectiveScale / (kHorizontalScale * kHorizontalScale);
  double f = 0;
  for (int i = h; i < h + 2; ++i) f += s * e.r[i] * e.r[i];
  if (grad) {
    for (unsigned k = 0; k < n; ++k) {
      grad[k] = 0;
      for (int i = h; i < h + 2; ++i) grad[k] += 2.0 * s * e.r[i] * e.J[i * n + k];
    }
  }
  return f;
}

void constraints(unsigned m, double* result, unsigned n, const double* y, double* grad, void* data) {
  Context& c = *static_cast<Context*>(data);
  const Evaluation& e = c.evaluate(y);
  for (unsigned j = 0; j < m; ++j) {
    const int i = (*c.rows)[j];
    const double s = (*c.row_scale)[j];
    result[j] = e.r[i] / s;
    if (grad)
      for (unsigned k = 0; k < n; ++k) grad[j * n + k] = e.J[i * n + k] / s;
  }
}

}  // namespace

NloptCrossCheck::NloptCrossCheck(const StaticSolver& solver, CrossCheckOptions options)
    : solver_(solver), options_(options) {
  const StaticLayout& L = solver_.layout();
  const Model& m = solver_.model();
  if (L.size > kJetSize)
    throw std::invalid_argument("NLopt cross-check: " + std::to_string(L.size) +
                                " unknowns; at most " + std::to_string(kJetSize));
  // The same bounds as StaticSolver::solve.
  lower_ = solver_.lower_bounds();
  upper_ = solver_.upper_bounds();
  scale_.assign(L.size, 1.0);
  for (std::size_t k = 0; k < L.free_coordinates.size(); ++k) {
    scale_[k] = std::max(std::abs(lower_[k]), std::abs(upper_[k]));
    if (!(scale_[k] > 0) || !std::isfinite(scale_[k])) scale_[k] = 1.0;
  }
  scale_[L.toe_torque] = kToeTorqueScale;
  // Every residual row but the two horizontal ones is an equality constraint.
  for (int i = 0; i < L.size; ++i) {
    if (i == L.horizontal_row || i == L.horizontal_row + 1) continue;
    double s;
    if (i < L.first_hill_row)
      s = L.balance_coordinates[i] == L.c.ty ? kForceRowScale : kMomentRowScale;
    else if (i < L.horizontal_row)
      s = m.muscles[L.muscles[i - L.first_hill_row]].hill.max_isometric_force;
    else
      s = kAngleScale;  // toe row: (pitch - theta) * kAngleScale -> rad
    constraint_rows_.push_back(i);
    constraint_scale_.push_back(s);
  }
}

std::vector<double> NloptCrossCheck::perturbed(const std::vector<double>& x, double dy, double da,
                                               double df, double dt) const {
  const StaticLayout& L = solver_.layout();
  std::vector<double> p = x;
  for (std::size_t k = 0; k < L.free_coordinates.size(); ++k) {
    if (L.free_coordinates[k] == L.c.ty) p[k] += dy;
    else p[k] += (k % 2 == 0 ? da : -da);
  }
  for (std::size_t k = 0; k < L.muscles.size(); ++k) p[L.first_muscle + k] *= 1.0 + df;
  p[L.toe_torque] += dt;
  for (int i = 0; i < L.size; ++i) p[i] = std::clamp(p[i], lower_[i], upper_[i]);
  return p;
}

CrossCheckResult NloptCrossCheck::solve(double load, const std::vector<double>& x0) const {
  const auto t0 = std::chrono::steady_clock::now();
  const StaticLayout& L = solver_.layout();
  const unsigned n = static_cast<unsigned>(L.size);
  if (x0.size() != n) throw std::invalid_argument("NLopt cross-check: x0 has the wrong size");

  Context ctx{&solver_, &scale_, &constraint_rows_, &constraint_scale_, load, {}, {}, 0};
  nlopt::opt opt(nlopt::LD_SLSQP, n);
  std::vector<double> lo(n), hi(n), y(n);
  for (unsigned k = 0; k < n; ++k) {
    lo[k] = lower_[k] / scale_[k];
    hi[k] = upper_[k] / scale_[k];
    y[k] = std::clamp(x0[k], lower_[k], upper_[k]) / scale_[k];
  }
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  opt.set_min_objective(objective, &ctx);
  opt.add_equality_mconstraint(constraints, &ctx,
                               std::vector<double>(constraint_rows_.size(), options_.constraint_tolerance));
  opt.set_xtol_rel(options_.xtol_rel);
  opt.set_ftol_abs(options_.ftol_abs);
  opt.set_maxeval(options_.max_evaluations);

  CrossCheckResult out;
  out.load = load;
  double f = 0;
  try {
    opt.optimize(y, f);
    out.status = nlopt_result_to_string(static_cast<nlopt_result>(opt.last_optimize_result()));
  } catch (const std::exception& e) {
    out.status = std::string("exception: ") + e.what() + " (" +
                 nlopt_result_to_string(static_cast<nlopt_result>(opt.last_optimize_result())) + ")";
  }
  out.success = opt.last_optimize_result() > 0;
  out.evaluations = ctx.evaluations;
  out.x.resize(n);
  for (unsigned k = 0; k < n; ++k) out.x[k] = y[k] * scale_[k];
  // Final residuals in physical units.
  const std::vector<double> r = solver_.residuals(load, out.x);
  const int h = L.horizontal_row;
  out.objective_m2 = (r[h] * r[h] + r[h + 1] * r[h + 1]) / (kHorizontalScale * kHorizontalScale);
  for (int i = 0; i < L.size; ++i) {
    if (i == h || i == h + 1) continue;
    const double a = std::abs(r[i]);
    if (i == L.toe_row) out.toe_residual_rad = a / kAngleScale;
    else if (i < L.first_hill_row && L.balance_coordinates[i] != L.c.ty)
      out.residual_max_Nm = std::max(out.residual_max_Nm, a);
    else
      out.residual_max_N = std::max(out.residual_max_N, a);
  }
  out.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace footbench
