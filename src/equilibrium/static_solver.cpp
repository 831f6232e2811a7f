#include "equilibrium/static_solver.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include <time.h>

namespace footbench {
namespace {

constexpr int kMaxUnknowns = 24;  // padded size of the parameter block (JacobianMethod::kAutoDiff)

// Ceres reports through glog: a rejected evaluation (a NaN residual of a failing point) is a
// LOG(WARNING) with a dump of the parameter block, "-nan" and all, on stderr, and the end of such
// a solve a LOG(ERROR) ("Terminating: Residual and Jacobian evaluation failed"), although the
// point's status already says why it failed (from Ceres's summary). Only fatal messages are
// logged (glog's minloglevel), set once when the program starts, before any solve or thread.
[[maybe_unused]] const bool kCeresWarningsSilenced = [] {
  FLAGS_minloglevel = google::GLOG_FATAL;
  return true;
}();

// CPU time of the calling thread [ms].
double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

// Why the last residual evaluation of this thread failed (a path that cannot be computed at a
// pose, a table asked outside its range): the cost functions return false, Ceres rejects the
// step, and the point's status says why if it fails.
thread_local std::string t_evaluation_error;

// Ceres functor: the static residuals, padded to kMaxUnknowns with r_i = x_i for unused slots.
struct StaticResidualFunctor {
  const Model* model;
  const StaticCase* c;
  const StaticLayout* layout;
  double load;

  template <typename T>
  bool operator()(const T* x, T* r) const {
    thread_local StaticWorkspace<T> ws;
    try {
      static_residuals(*model, *c, *layout, load, x, r, ws);
    } catch (const std::exception& e) {
      t_evaluation_error = e.what();
      return false;
    }
    for (int i = layout->size; i < kMaxUnknowns; ++i) r[i] = x[i];
    return true;
  }
};

// Ceres cost with the structured Jacobian (static_problem.hpp static_residuals_and_jacobian);
// residuals only: the double evaluation of the same templated code.
class StaticCostFunction : public ceres::CostFunction {
 public:
  StaticCostFunction(const Model& m, const StaticCase& c, const StaticLayout& L, double load)
      : m_(m), c_(c), L_(L), load_(load) {
    set_num_residuals(L.size);
    mutable_parameter_block_sizes()->push_back(L.size);
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    try {
      if (jacobians && jacobians[0]) {
        thread_local StaticWorkspace<PoseJet> ws;
        static_residuals_and_jacobian(m_, c_, L_, load_, parameters[0], residuals, jacobians[0], ws);
      } else {
        thread_local StaticWorkspace<double> ws;
        static_residuals(m_, c_, L_, load_, parameters[0], residuals, ws);
      }
    } catch (const std::exception& e) {
      t_evaluation_error = e.what();
      return false;
    }
    return true;
  }

 private:
  const Model& m_;
  const StaticCase& c_;
  const StaticLayout& L_;
  double load_;
};

// Stops LM once the residual norm is below a threshold (cost = |r|^2 / 2).
class ResidualNormStop : public ceres::IterationCallback {
 public:
  explicit ResidualNormStop(double norm) : cost_(0.5 * norm * norm) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    return s.cost < cost_ ? ceres::SOLVER_TERMINATE_SUCCESSFULLY : ceres::SOLVER_CONTINUE;
  }

 private:
  double cost_;
};

bool is_moment_row(const StaticLayout& L, int row) {
  return row < L.first_hill_row && L.balance_coordinates[row] != L.c.ty;
}

}  // namespace

StaticSolver::StaticSolver(const Model& model, StaticCase c, SolveOptions options)
    : model_(model), case_(std::move(c)), options_(options) {
  if (model_.static_test.midtarsal_ligaments == "table" &&
      model_.coordinate_index("mtj_angle_r") >= 0 &&
      !model_.coordinates[model_.coordinate_index("mtj_angle_r")].locked)
    ligament_table_ =
        std::make_unique<MonotoneCubicTable>(make_midtarsal_ligament_table(model_, case_));
  layout_ = make_static_layout(model_, case_, ligament_table_.get());
  if (layout_.size > kMaxUnknowns)
    throw std::invalid_argument("static problem has " + std::to_string(layout_.size) +
                                " unknowns; at most " + std::to_string(kMaxUnknowns));
  const StaticLayout& L = layout_;
  lower_.assign(L.size, -HUGE_VAL);
  upper_.assign(L.size, HUGE_VAL);
  for (std::size_t k = 0; k < L.free_coordinates.size(); ++k) {
    const int j = L.free_coordinates[k];
    const auto it = model_.static_test.bounds.find(j);
    const auto [lo, hi] = it != model_.static_test.bounds.end()
                              ? it->second
                              : std::pair{model_.coordinates[j].range_min, model_.coordinates[j].range_max};
    lower_[k] = lo;
    upper_[k] = hi;
  }
  for (std::size_t k = 0; k < L.muscles.size(); ++k) {
    const Muscle& mu = model_.muscles[L.muscles[k]];
    lower_[L.first_muscle + k] =
        case_.tendon_bound == TendonForceBound::kZero
            ? 0.0
            : hill::min_tendon_force_norm(hill::tendon_shift(mu.hill.tendon_stiffness)) + 1e-6;
    upper_[L.first_muscle + k] = 5.0;
  }
}

StaticSolver::~StaticSolver() = default;

std::vector<double> StaticSolver::initial_guess() const {
  const StaticLayout& L = layout_;
  std::vector<double> x(L.size, 0.0);
  x[0] = model_.coordinates[L.c.ty].default_value;
  // Tendon forces from the static Hill equilibrium at the initial pose.
  StaticWorkspace<double> ws;
  fill_coordinates(model_, case_, L, x.data(), ws.q);
  ws.tendon.assign(model_.muscles.size(), 0.0);
  add_static_forces(model_, L, ws);
  for (std::size_t k = 0; k < L.muscles.size(); ++k) {
    const Muscle& mu = model_.muscles[L.muscles[k]];
    const auto f = hill::solve_static_equilibrium(mu.hill, ws.lmt[k], case_.activation);
    x[L.first_muscle + k] = f ? *f : 0.0;
  }
  return x;
}

std::vector<double> StaticSolver::residuals(double load, const std::vector<double>& x) const {
  std::vector<double> r(layout_.size);
  StaticWorkspace<double> ws;
  static_residuals(model_, case_, layout_, load, x.data(), r.data(), ws);
  return r;
}

PointResult StaticSolver::check(double load, std::vector<double> x, const std::string& ceres_status,
                                bool ceres_usable, int iterations) const {
  const StaticLayout& L = layout_;
  PointResult p;
  p.load = load;
  p.iterations = iterations;
  std::vector<double> r;
  try {
    r = residuals(load, x);
  } catch (const std::exception& e) {
    p.status = std::string("the residuals cannot be evaluated at the last iterate: ") + e.what();
    std::replace(p.status.begin(), p.status.end(), ',', ';');
    p.x = std::move(x);
    return p;
  }
  int worst_row = -1;
  double worst_ratio = 0;
  bool finite = true;
  for (int i = 0; i < L.size; ++i) {
    if (!std::isfinite(r[i])) finite = false;
    const double a = std::abs(r[i]);
    double tol;
    if (i >= L.horizontal_row) {
      p.offset_max_m = std::max(p.offset_max_m, a / (i == L.toe_row ? kAngleScale : kHorizontalScale));
      tol = options_.offset_tolerance * (i == L.toe_row ? kAngleScale : kHorizontalScale);
    } else if (is_moment_row(L, i)) {
      p.residual_max_Nm = std::max(p.residual_max_Nm, a);
      tol = options_.moment_tolerance;
    } else {
      p.residual_max_N = std::max(p.residual_max_N, a);
      tol = options_.force_tolerance * std::max(1.0, load / 1000.0);
    }
    if (a / tol > worst_ratio) worst_ratio = a / tol, worst_row = i;
  }
  for (double v : x) finite = finite && std::isfinite(v);
  std::ostringstream why;
  if (!finite) {
    why << "non-finite residual or unknown";
  } else if (!ceres_usable) {
    why << "solver stopped: " << ceres_status;
  } else if (worst_ratio > 1.0) {
    why << "residual above tolerance: row " << worst_row << " = " << r[worst_row] << " ("
        << ceres_status << ")";
  }
  p.status = why.str();
  p.converged = p.status.empty();
  if (p.converged) p.status = "converged";
  // Keep the status one CSV field.
  std::replace(p.status.begin(), p.status.end(), ',', ';');
  std::replace(p.status.begin(), p.status.end(), '\n', ' ');
  p.x = std::move(x);
  return p;
}

PointResult StaticSolver::solve(double load, const std::vector<double>& x0, int max_iterations,
                                double max_seconds) const {
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = thread_cpu_ms();
  const StaticLayout& L = layout_;
  double x[kMaxUnknowns] = {};
  std::copy(x0.begin(), x0.end(), x);

  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  ceres::CostFunction* cost;
  if (options_.jacobian == JacobianMethod::kStructured)
    cost = new StaticCostFunction(model_, case_, L, load);
  else
    cost = new ceres::AutoDiffCostFunction<StaticResidualFunctor, kMaxUnknowns, kMaxUnknowns>(
        new StaticResidualFunctor{&model_, &case_, &L, load});
  problem.AddResidualBlock(cost, nullptr, x);
  // Bounds (D'Hondt et al. 2024 static tests; see lower_bounds()).
  for (int i = 0; i < L.size; ++i) {
    if (std::isfinite(lower_[i])) problem.SetParameterLowerBound(x, i, lower_[i]);
    if (std::isfinite(upper_[i])) problem.SetParameterUpperBound(x, i, upper_[i]);
  }

  ceres::Solver::Options opt;
  opt.minimizer_type = ceres::TRUST_REGION;
  opt.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  opt.linear_solver_type = ceres::DENSE_QR;
  opt.max_num_iterations = max_iterations > 0 ? max_iterations : options_.max_iterations;
  opt.max_num_line_search_step_size_iterations = options_.max_line_search_steps;
  if (max_seconds > 0) opt.max_solver_time_in_seconds = max_seconds;
  opt.initial_trust_region_radius = options_.initial_trust_region_radius;
  opt.function_tolerance = 1e-16;
  opt.gradient_tolerance = 1e-20;
  opt.parameter_tolerance = 1e-14;
  opt.num_threads = 1;
  opt.logging_type = ceres::SILENT;
  opt.minimizer_progress_to_stdout = false;
  ResidualNormStop stop(options_.stop_residual_norm);
  if (options_.stop_residual_norm > 0) opt.callbacks.push_back(&stop);
  ceres::Solver::Summary summary;
  t_evaluation_error.clear();
  ceres::Solve(opt, &problem, &summary);

  const bool usable = summary.termination_type == ceres::CONVERGENCE ||
                      summary.termination_type == ceres::NO_CONVERGENCE ||
                      summary.termination_type == ceres::USER_SUCCESS;
  std::string status = ceres::TerminationTypeToString(summary.termination_type);
  if (summary.termination_type != ceres::CONVERGENCE) status += ": " + summary.message;
  if (!t_evaluation_error.empty()) status += " (a residual evaluation failed: " + t_evaluation_error + ")";
  PointResult p = check(load, std::vector<double>(x, x + L.size), status, usable,
                        static_cast<int>(summary.iterations.size()));
  p.solve_time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  p.solve_cpu_ms = thread_cpu_ms() - c0;
  return p;
}

namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// A failed point that was not solved, at the last converged state.
PointResult not_attempted(double load, const std::vector<double>& x, const std::string& why) {
  PointResult p;
  p.load = load;
  p.status = "not attempted: " + why;
  p.x = x;
  return p;
}

}  // namespace

std::vector<PointResult> StaticSolver::sweep(const std::vector<double>& loads) const {
  const auto sweep_start = std::chrono::steady_clock::now();
  std::vector<PointResult> out;
  std::vector<double> x = initial_guess();
  bool have_previous = false, have_two = false;
  double previous_load = 0, second_load = 0;
  std::vector<double> second_x;  // the converged point before `x`
  int failures_in_a_row = 0;
  for (double load : loads) {
    if (failures_in_a_row >= options_.max_consecutive_failures) {
      out.push_back(not_attempted(load, x, "the " + std::to_string(failures_in_a_row) +
                                               " loads before it failed"));
      continue;
    }
    if (seconds_since(sweep_start) >= options_.sweep_time_budget_s) {
      std::ostringstream why;
      why << "the sweep's time budget of " << options_.sweep_time_budget_s << " s was used up";
      out.push_back(not_attempted(load, x, why.str()));
      continue;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = thread_cpu_ms();
    const double seconds_left = std::min(options_.point_time_budget_s,
                                         options_.sweep_time_budget_s - seconds_since(sweep_start));
    int iterations = 0, substeps = 0;
    // One bounded solve: what is left of the point's iterations and time.
    auto attempt = [&](double target, const std::vector<double>& start) {
      const int it = std::min(options_.max_iterations, options_.max_point_iterations - iterations);
      PointResult r = solve(target, start, std::max(it, 1), std::max(seconds_left - seconds_since(t0), 1e-3));
      iterations += r.iterations;
      return r;
    };
    auto budget_left = [&] {
      return iterations < options_.max_point_iterations && seconds_since(t0) < seconds_left &&
             substeps < options_.max_substeps;
    };
    PointResult p = not_attempted(load, x, "no solve");
    if (options_.extrapolate && have_two && previous_load != second_load) {
      // Secant predictor: x + (x - x_before) (load - l) / (l - l_before), inside the bounds.
      const double s = (load - previous_load) / (previous_load - second_load);
      std::vector<double> guess(x.size());
      for (std::size_t i = 0; i < x.size(); ++i)
        guess[i] = std::clamp(x[i] + s * (x[i] - second_x[i]), lower_[i], upper_[i]);
      p = attempt(load, guess);
    }
    if (!p.converged && budget_left()) p = attempt(load, x);
    // Sub-step: bisect from the last converged load towards this one.
    if (!p.converged && have_previous) {
      std::vector<double> xs = x;
      double reached = previous_load;
      double step = (load - previous_load) / 2.0;
      int depth = 0;
      while (!p.converged && depth <= options_.max_substep_depth && budget_left()) {
        const double target = reached + step;
        PointResult mid = attempt(target, xs);
        ++substeps;
        if (mid.converged) {
          xs = mid.x;
          reached = target;
          if (!budget_left()) break;
          p = attempt(load, xs);
          step = std::min(step, load - reached);
        } else {
          step /= 2.0;
          ++depth;
        }
        if (std::abs(load - reached) < 1e-12) break;
      }
    }
    if (!p.converged) {
      std::ostringstream why;
      if (iterations >= options_.max_point_iterations)
        why << "gave up after " << iterations << " LM iterations (the point's budget): ";
      else if (seconds_since(t0) >= seconds_left)
        why << "gave up after " << seconds_left << " s (the point's time budget): ";
      else if (substeps >= options_.max_substeps)
        why << "gave up after " << substeps << " sub-steps: ";
      p.status = why.str() + p.status;
    }
    p.iterations = iterations;
    p.substeps = substeps;
    p.solve_time_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    p.solve_cpu_ms = thread_cpu_ms() - c0;
    if (p.converged) {
      failures_in_a_row = 0;
      if (have_previous) {
        second_x = x;
        second_load = previous_load;
        have_two = true;
      }
      x = p.x;
      have_previous = true;
      previous_load = load;
    } else {
      ++failures_in_a_row;
    }
    out.push_back(std::move(p));
  }
  return out;
}

MonotoneCubicTable make_midtarsal_ligament_table(const Model& m, const StaticCase& c, double q_min,
                                                 double q_max, int points) {
  const int mtj = m.require_coordinate("mtj_angle_r");
  std::vector<double> q(m.coordinates.size(), 0.0);
  for (std::size_t i = 0; i < q.size(); ++i) q[i] = m.coordinates[i].default_value;
  // Only the present ligament bundles act.
  ForceChoice choice = static_force_choice(c, nullptr);
  choice.kinds = ForceKindSet::only({ForceKind::kLigament});
  const ForceSelection only_ligaments = select_forces(m, choice);
  ForceWorkspace<double> ws;
  std::vector<double> xs(points), ys(points);
  for (int k = 0; k < points; ++k) {
    q[mtj] = q_min + (q_max - q_min) * k / (points - 1);
    calc_applied_forces(m, only_ligaments, std::span<const double>(q), {}, {}, {}, ws);
    xs[k] = q[mtj];
    ys[k] = ws.Q[mtj];
  }
  return MonotoneCubicTable(std::move(xs), std::move(ys), Extrapolation::kLinear,
                            Extrapolation::kLinear, "midtarsal ligament moment table");
}

}  // namespace footbench
