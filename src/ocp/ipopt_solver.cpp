#include "ocp/ipopt_solver.hpp"

#include <IpDenseVector.hpp>
#include <IpIpoptApplication.hpp>
#include <IpIpoptCalculatedQuantities.hpp>
#include <IpIpoptData.hpp>
#include <IpOrigIpoptNLP.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <IpTNLPAdapter.hpp>
#include <IpoptConfig.h>
#include <dlfcn.h>
#include <unistd.h>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <mutex>
#include <ostream>
#include <stdexcept>
#include <system_error>

#include "ocp/progress.hpp"

namespace footbench::ocp {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// IPOPT's "infinite" bound (nlp_lower/upper_bound_inf default +-1e19).
constexpr double kIpoptInfinity = 1e19;
double clamp_bound(double b) { return std::clamp(b, -2 * kIpoptInfinity, 2 * kIpoptInfinity); }

// Max over rows and variables of the distance outside their bounds.
double bound_violation(std::span<const double> v, std::span<const double> lo,
                       std::span<const double> hi) {
  double worst = 0;
  for (std::size_t i = 0; i < v.size(); ++i)
    worst = std::max({worst, lo[i] - v[i], v[i] - hi[i]});
  return worst;
}

// An entry of a vector of the solve (a variable's or a row's), by index.
struct IndexedValue {
  bool variable;
  int index;
  double value;
};

// The `count` entries of largest magnitude, largest first, named by `name`.
template <typename Name>
std::vector<SolveResult::NamedValue> largest_named(std::vector<IndexedValue> all, std::size_t count,
                                                   const Name& name) {
  const std::size_t k = std::min(count, all.size());
  std::partial_sort(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(k), all.end(),
                    [](const IndexedValue& a, const IndexedValue& b) { return std::abs(a.value) > std::abs(b.value); });
  std::vector<SolveResult::NamedValue> out;
  for (std::size_t i = 0; i < k; ++i) out.push_back({name(all[i]), all[i].value});
  return out;
}

// The largest distances outside the bounds (rows and variables; below the lower bound negative).
std::vector<SolveResult::NamedValue> largest_violations(const Nlp& nlp, std::span<const double> g,
                                                        std::span<const double> g_lo,
                                                        std::span<const double> g_hi,
                                                        std::span<const double> x,
                                                        std::span<const double> x_lo,
                                                        std::span<const double> x_hi, std::size_t count) {
  std::vector<IndexedValue> all;
  auto collect = [&](bool variable, std::span<const double> v, std::span<const double> lo, std::span<const double> hi) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      const double below = lo[i] - v[i], above = v[i] - hi[i];
      if (below > 0) all.push_back({variable, static_cast<int>(i), -below});
      else if (above > 0) all.push_back({variable, static_cast<int>(i), above});
    }
  };
  collect(false, g, g_lo, g_hi);
  collect(true, x, x_lo, x_hi);
  return largest_named(std::move(all), count, [&](const IndexedValue& e) {
    return e.variable ? "bound of variable " + nlp.variable_name(e.index) : "constraint " + nlp.constraint_name(e.index);
  });
}

// The TNLP over an Nlp: times every call, remembers the last accepted iterate, runs the hooks
// and the progress output, and turns the stop conditions into a false from the callback.
class Adapter : public Ipopt::TNLP {
 public:
  Adapter(Nlp& nlp, const IpoptOptions& options, SolveResult& result, Clock::time_point start)
      : nlp_(nlp), options_(options), result_(result), start_(start) {
    n_ = nlp.num_variables();
    m_ = nlp.num_constraints();
    x_lo_.resize(static_cast<std::size_t>(n_));
    x_hi_.resize(static_cast<std::size_t>(n_));
    g_lo_.resize(static_cast<std::size_t>(m_));
    g_hi_.resize(static_cast<std::size_t>(m_));
    nlp.variable_bounds(x_lo_, x_hi_);
    nlp.constraint_bounds(g_lo_, g_hi_);
    jacobian_ = nlp.jacobian_pattern();
    if (jacobian_.rows.size() != jacobian_.cols.size())
      throw std::invalid_argument("Nlp::jacobian_pattern: rows and cols differ in length");
    if (options.hessian == HessianMode::kExact) {
      if (!nlp.has_hessian())
        throw std::invalid_argument(
            "IPOPT hessian = exact: the problem provides no Hessian (Nlp::has_hessian() is false)");
      hessian_ = nlp.hessian_pattern();
      if (hessian_.rows.size() != hessian_.cols.size())
        throw std::invalid_argument("Nlp::hessian_pattern: rows and cols differ in length");
    }
    if (options.hessian == HessianMode::kLimitedMemoryNonlinear) {
      const std::optional<std::vector<int>> nonlinear = nlp.nonlinear_variables();
      if (!nonlinear)
        throw std::invalid_argument(
            "IPOPT L-BFGS over the nonlinear variables: the problem does not name them (Nlp::nonlinear_variables)");
      for (std::size_t i = 0; i < nonlinear->size(); ++i)
        if ((*nonlinear)[i] < 0 || (*nonlinear)[i] >= n_ || (i > 0 && (*nonlinear)[i] <= (*nonlinear)[i - 1]))
          throw std::invalid_argument("Nlp::nonlinear_variables: entry " + std::to_string(i) + " (" +
                                      std::to_string((*nonlinear)[i]) + ") is not an ascending index below " +
                                      std::to_string(n_));
      nonlinear_ = *nonlinear;
    }
    last_x_.resize(static_cast<std::size_t>(n_));
    nlp.starting_point(last_x_);
    if (const SolverState* r = options.resume_from) {
      if (r->z_lower.size() != last_x_.size() || r->z_upper.size() != last_x_.size() ||
          r->lambda.size() != static_cast<std::size_t>(m_) || r->constraint_scaling.size() != r->lambda.size())
        throw std::invalid_argument("IPOPT resume: the state has " + std::to_string(r->z_lower.size()) + ", " +
                                    std::to_string(r->z_upper.size()) + " bound and " +
                                    std::to_string(r->lambda.size()) + " constraint multipliers and " +
                                    std::to_string(r->constraint_scaling.size()) +
                                    " constraint scaling factors; the problem has " + std::to_string(n_) +
                                    " variables and " + std::to_string(m_) + " constraints");
    }
  }

  const std::vector<double>& last_x() const { return last_x_; }
  // The largest entries of the dual infeasibility at the last accepted iteration, named.
  std::vector<SolveResult::NamedValue> largest_dual_entries(std::size_t count) const {
    std::vector<IndexedValue> all;
    for (std::size_t i = 0; i < grad_lag_x_.size(); ++i)
      if (grad_lag_x_[i] != 0) all.push_back({true, static_cast<int>(i), grad_lag_x_[i]});
    for (std::size_t i = 0; i < grad_lag_s_.size(); ++i)
      if (grad_lag_s_[i] != 0) all.push_back({false, static_cast<int>(i), grad_lag_s_[i]});
    return largest_named(std::move(all), count, [&](const IndexedValue& e) {
      return e.variable ? "variable " + nlp_.variable_name(e.index) : "inequality " + nlp_.constraint_name(e.index);
    });
  }
  bool have_iterate() const { return have_iterate_; }
  bool finalized() const { return finalized_; }
  int last_iteration() const { return last_iteration_; }
  // IPOPT's state at the last accepted iteration, if capture_state took it there.
  bool state_is_current() const { return state_iteration_ >= 0 && state_iteration_ == last_iteration_; }
  SolverState last_state() const {
    return {last_mu_, z_lower_, z_upper_, lambda_, objective_scaling_, constraint_scaling_};
  }
  double objective_scaling() const { return objective_scaling_; }
  // IPOPT's wall time in its primal-dual linear systems over the whole solve, given its main
  // IpoptData at the end (IpoptApplication::IpoptDataObject; null if there is none).
  double linear_algebra_time(const Ipopt::IpoptData* main_data) const {
    const double main_s = main_data != nullptr ? linear_system_seconds(main_data) : main_linear_algebra_s_;
    return main_s + finished_restoration_s_ + restoration_s_;
  }
  const std::string& stop_reason() const { return stop_reason_; }
  std::exception_ptr error() const { return error_; }
  std::span<const double> x_lower() const { return x_lo_; }
  std::span<const double> x_upper() const { return x_hi_; }
  std::span<const double> g_lower() const { return g_lo_; }
  std::span<const double> g_upper() const { return g_hi_; }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    n = n_;
    m = m_;
    nnz_jac_g = static_cast<Ipopt::Index>(jacobian_.size());
    nnz_h_lag = static_cast<Ipopt::Index>(hessian_.size());
    index_style = C_STYLE;
    return true;
  }

  // The nonlinear variables, for L-BFGS in their space (HessianMode::kLimitedMemoryNonlinear);
  // -1: all variables (IPOPT's default).
  Ipopt::Index get_number_of_nonlinear_variables() override {
    return options_.hessian == HessianMode::kLimitedMemoryNonlinear ? static_cast<Ipopt::Index>(nonlinear_.size())
                                                                     : -1;
  }
  bool get_list_of_nonlinear_variables(Ipopt::Index count, Ipopt::Index* variables) override {
    if (static_cast<std::size_t>(count) != nonlinear_.size()) return false;
    std::copy(nonlinear_.begin(), nonlinear_.end(), variables);
    return true;
  }

  bool get_bounds_info(Ipopt::Index, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override {
    std::transform(x_lo_.begin(), x_lo_.end(), x_l, clamp_bound);
    std::transform(x_hi_.begin(), x_hi_.end(), x_u, clamp_bound);
    std::transform(g_lo_.begin(), g_lo_.end(), g_l, clamp_bound);
    std::transform(g_hi_.begin(), g_hi_.end(), g_u, clamp_bound);
    return true;
  }

  bool get_starting_point(Ipopt::Index, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_l, Ipopt::Number* z_u, Ipopt::Index, bool init_lambda,
                          Ipopt::Number* lambda) override {
    const SolverState* resume = options_.resume_from;
    if ((init_z || init_lambda) && resume == nullptr) return false;  // multipliers only to resume
    if (init_x) std::copy(last_x_.begin(), last_x_.end(), x);
    if (init_z) {
      std::copy(resume->z_lower.begin(), resume->z_lower.end(), z_l);
      std::copy(resume->z_upper.begin(), resume->z_upper.end(), z_u);
    }
    if (init_lambda) std::copy(resume->lambda.begin(), resume->lambda.end(), lambda);
    return true;
  }

  // A resumed solve scales the problem as the stopped one did (nlp_scaling_method user-scaling).
  bool get_scaling_parameters(Ipopt::Number& obj_scaling, bool& use_x_scaling, Ipopt::Index,
                              Ipopt::Number*, bool& use_g_scaling, Ipopt::Index,
                              Ipopt::Number* g_scaling) override {
    const SolverState* resume = options_.resume_from;
    if (resume == nullptr) return false;
    obj_scaling = resume->objective_scaling;
    use_x_scaling = false;
    use_g_scaling = true;
    std::copy(resume->constraint_scaling.begin(), resume->constraint_scaling.end(), g_scaling);
    return true;
  }

  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Number& f) override {
    return call(x, new_x, result_.evaluations.objective, [&](std::span<const double> xs) {
      f = nlp_.objective(xs);
    });
  }

  bool eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool new_x,
                   Ipopt::Number* grad) override {
    return call(x, new_x, result_.evaluations.gradient, [&](std::span<const double> xs) {
      nlp_.objective_gradient(xs, {grad, static_cast<std::size_t>(n_)});
    });
  }

  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Index,
              Ipopt::Number* g) override {
    return call(x, new_x, result_.evaluations.constraints, [&](std::span<const double> xs) {
      nlp_.constraints(xs, {g, static_cast<std::size_t>(m_)});
    });
  }

  bool eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Index,
                  Ipopt::Index nele, Ipopt::Index* rows, Ipopt::Index* cols,
                  Ipopt::Number* values) override {
    if (values == nullptr) {
      std::copy(jacobian_.rows.begin(), jacobian_.rows.end(), rows);
      std::copy(jacobian_.cols.begin(), jacobian_.cols.end(), cols);
      return true;
    }
    return call(x, new_x, result_.evaluations.jacobian, [&](std::span<const double> xs) {
      nlp_.jacobian_values(xs, {values, static_cast<std::size_t>(nele)});
    });
  }

  bool eval_h(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor,
              Ipopt::Index, const Ipopt::Number* lambda, bool, Ipopt::Index nele,
              Ipopt::Index* rows, Ipopt::Index* cols, Ipopt::Number* values) override {
    if (values == nullptr) {
      std::copy(hessian_.rows.begin(), hessian_.rows.end(), rows);
      std::copy(hessian_.cols.begin(), hessian_.cols.end(), cols);
      return true;
    }
    return call(x, new_x, result_.evaluations.hessian, [&](std::span<const double> xs) {
      nlp_.hessian_values(xs, obj_factor, {lambda, static_cast<std::size_t>(m_)},
                          {values, static_cast<std::size_t>(nele)});
    });
  }

  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu,
                             Ipopt::Number d_norm, Ipopt::Number regularization,
                             Ipopt::Number alpha_du, Ipopt::Number alpha_pr,
                             Ipopt::Index ls_trials, const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override {
    const Clock::time_point t0 = Clock::now();
    IterationInfo info;
    info.iteration = iter;
    info.objective = obj;
    info.inf_pr = inf_pr;
    info.inf_du = inf_du;
    info.mu = mu;
    info.d_norm = d_norm;
    info.regularization = regularization;
    info.alpha_pr = alpha_pr;
    info.alpha_du = alpha_du;
    info.line_search_trials = ls_trials;
    info.restoration = mode == Ipopt::RestorationPhaseMode;
    info.elapsed_s = seconds_since(start_);
    info.evaluation_s = result_.evaluations.seconds();
    info.linear_algebra_s = note_linear_algebra_time(mode == Ipopt::RestorationPhaseMode, ip_data);
    last_iteration_ = iter;
    if (Ipopt::OrigIpoptNLP* orig = ipopt_nlp(ip_cq).first; orig != nullptr)
      objective_scaling_ = orig->NLP_scaling()->apply_obj_scaling(1.0);
    if (!info.restoration && fetch_current_x(ip_data, ip_cq)) {
      have_iterate_ = true;
      info.x = last_x_;
      if (options_.capture_state && fetch_current_state(ip_data, ip_cq)) {
        state_iteration_ = iter;
        last_mu_ = mu;
        info.z_lower = z_lower_;
        info.z_upper = z_upper_;
        info.lambda = lambda_;
        info.objective_scaling = objective_scaling_;
        info.constraint_scaling = constraint_scaling_;
      }
      if (!locate_dual_infeasibility(ip_cq)) {  // not known at this iterate
        grad_lag_x_.clear();
        grad_lag_s_.clear();
      }
    }

    bool go_on = true;
    if (error_) {
      go_on = false;
    } else {
      if (options_.progress) *options_.progress << format_progress_line(info) << std::endl;  // a log being followed sees every line
      try {
        if (!nlp_.on_iteration(info)) {
          go_on = false;
          stop_reason_ = "Stopped by the problem (Nlp::on_iteration).";
        } else if (options_.on_iteration && !options_.on_iteration(info)) {
          go_on = false;
          stop_reason_ = "Stopped by the caller (IpoptOptions::on_iteration).";
        }
      } catch (...) {
        error_ = std::current_exception();
        go_on = false;
      }
      if (go_on && options_.stop && options_.stop->load()) {
        go_on = false;
        stop_reason_ = "Stopped by the user.";
      }
      if (go_on && info.elapsed_s > options_.max_wall_time_s) {
        go_on = false;
        char text[96];
        std::snprintf(text, sizeof text, "Stopped: wall-clock budget of %g s reached.",
                      options_.max_wall_time_s);
        stop_reason_ = text;
      }
    }
    result_.callback_time_s += seconds_since(t0);
    return go_on;
  }

  // IPOPT's TimingStatistics::PDSystemSolverTotal of one IpoptData: MUMPS's analysis,
  // factorisations and back-solves, and IPOPT's residual checks of its solutions.
  static double linear_system_seconds(const Ipopt::IpoptData* data) {
    return const_cast<Ipopt::IpoptData*>(data)->TimingStats().PDSystemSolverTotal().TotalWallclockTime();
  }
  // The linear-system time so far, as seen at an iteration. IPOPT 3.11 gives each restoration
  // phase an IpoptData of its own (IpRestoMinC_1Nrm.cpp), so a phase's time is added up as last
  // seen at its own iterations; what it spends after its last iteration is not counted.
  double note_linear_algebra_time(bool restoration, const Ipopt::IpoptData* data) {
    if (data == nullptr) return main_linear_algebra_s_ + finished_restoration_s_ + restoration_s_;
    const double seconds = linear_system_seconds(data);
    if (restoration) {
      // Another phase (or a new one at the old one's address, whose timer starts again from 0).
      if (data != restoration_data_ || seconds < restoration_s_) {
        finished_restoration_s_ += restoration_s_;
        restoration_s_ = 0;
        restoration_data_ = data;
      }
      restoration_s_ = seconds;
    } else {
      main_linear_algebra_s_ = seconds;
      finished_restoration_s_ += restoration_s_;
      restoration_s_ = 0;
      restoration_data_ = nullptr;
    }
    return main_linear_algebra_s_ + finished_restoration_s_ + restoration_s_;
  }

  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index, const Ipopt::Number* x,
                         const Ipopt::Number* z_l, const Ipopt::Number* z_u, Ipopt::Index,
                         const Ipopt::Number* g, const Ipopt::Number* lambda, Ipopt::Number obj,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    if (x == nullptr) return;
    const auto n = static_cast<std::size_t>(n_), m = static_cast<std::size_t>(m_);
    result_.x.assign(x, x + n);
    if (z_l) result_.z_lower.assign(z_l, z_l + n);
    if (z_u) result_.z_upper.assign(z_u, z_u + n);
    if (lambda) result_.lambda.assign(lambda, lambda + m);
    result_.objective = obj;
    double violation = bound_violation(result_.x, x_lo_, x_hi_);
    if (g) violation = std::max(violation, bound_violation({g, m}, g_lo_, g_hi_));
    if (g)
      result_.largest_constraint_violation =
          largest_violations(nlp_, {g, m}, g_lo_, g_hi_, result_.x, x_lo_, x_hi_, 5);
    result_.constraint_violation = violation;
    finalized_ = true;
  }

 private:
  // One timed Nlp evaluation, after new_point when IPOPT moved to another x. EvaluationError
  // tells IPOPT the point cannot be evaluated; any other exception is kept, ends the solve at the
  // next iteration and is rethrown by solve_with_ipopt.
  template <typename F>
  bool call(const Ipopt::Number* x, bool new_x, EvaluationCount& count, F&& evaluate) {
    if (error_) return false;
    const std::span<const double> xs(x, static_cast<std::size_t>(n_));
    try {
      if (new_x) {
        const Clock::time_point t0 = Clock::now();
        nlp_.new_point(xs);
        result_.evaluations.new_point.calls++;
        result_.evaluations.new_point.seconds += seconds_since(t0);
      }
      const Clock::time_point t0 = Clock::now();
      evaluate(xs);
      count.calls++;
      count.seconds += seconds_since(t0);
      return true;
    } catch (const EvaluationError&) {
      return false;
    } catch (...) {
      error_ = std::current_exception();
      return false;
    }
  }

  // IPOPT's view of this problem in the intermediate callback (its scaling, and the adapter that
  // maps its vectors back to ours); nulls if the callback has none.
  static std::pair<Ipopt::OrigIpoptNLP*, Ipopt::TNLPAdapter*> ipopt_nlp(Ipopt::IpoptCalculatedQuantities* ip_cq) {
    if (ip_cq == nullptr) return {nullptr, nullptr};
    auto* orig = dynamic_cast<Ipopt::OrigIpoptNLP*>(Ipopt::GetRawPtr(ip_cq->GetIpoptNLP()));
    if (orig == nullptr) return {nullptr, nullptr};
    return {orig, dynamic_cast<Ipopt::TNLPAdapter*>(Ipopt::GetRawPtr(orig->nlp()))};
  }

  // The current iterate in the problem's variables: IPOPT 3.11 keeps it in its own (scaled,
  // fixed variables removed) space; its TNLPAdapter maps it back.
  bool fetch_current_x(const Ipopt::IpoptData* ip_data, Ipopt::IpoptCalculatedQuantities* ip_cq) {
    if (ip_data == nullptr || !Ipopt::IsValid(ip_data->curr())) return false;
    const auto [orig, adapter] = ipopt_nlp(ip_cq);
    if (adapter == nullptr) return false;
    Ipopt::SmartPtr<const Ipopt::Vector> x = ip_data->curr()->x();
    x = orig->NLP_scaling()->unapply_vector_scaling_x(x);
    adapter->ResortX(*x, last_x_.data());
    return true;
  }

  // A copy of an IPOPT vector whose values are stored element by element: IPOPT keeps a vector
  // of equal entries as one number (a homogeneous DenseVector), which the adapter's Resort
  // functions of IPOPT 3.11 do not all expand.
  static Ipopt::SmartPtr<const Ipopt::Vector> expanded(const Ipopt::SmartPtr<const Ipopt::Vector>& v) {
    const auto* dense = dynamic_cast<const Ipopt::DenseVector*>(Ipopt::GetRawPtr(v));
    if (dense == nullptr || !dense->IsHomogeneous()) return v;
    Ipopt::SmartPtr<Ipopt::Vector> copy = v->MakeNew();
    auto* dense_copy = dynamic_cast<Ipopt::DenseVector*>(Ipopt::GetRawPtr(copy));
    if (dense_copy == nullptr) return v;
    Ipopt::Number* values = dense_copy->Values();
    std::fill(values, values + dense_copy->Dim(), dense->Scalar());
    return Ipopt::ConstPtr(copy);
  }

  // IPOPT's multipliers at the current iterate, in the problem's unscaled terms: the inverse of
  // what IPOPT 3.11 does to the multipliers a warm start hands it (OrigIpoptNLP::
  // InitializeStructures: constraint multipliers by the constraints' scaling, all by the
  // objective's), then the adapter's map back to the problem's variables and rows (fixed
  // variables, which IPOPT turns into parameters, get 0); and IPOPT's scaling factors of the
  // objective and the rows. False if IPOPT scales the variables themselves (its gradient-based
  // scaling does not), which this does not undo.
  bool fetch_current_state(const Ipopt::IpoptData* ip_data, Ipopt::IpoptCalculatedQuantities* ip_cq) {
    const auto [orig, adapter] = ipopt_nlp(ip_cq);
    if (adapter == nullptr || !Ipopt::IsValid(ip_data->curr())) return false;
    Ipopt::NLPScalingObject& scaling = *orig->NLP_scaling();
    if (scaling.have_x_scaling()) return false;
    const Ipopt::IteratesVector& it = *ip_data->curr();
    const double objective_scale = scaling.apply_obj_scaling(1.0);
    if (!(objective_scale != 0)) return false;
    z_lower_.assign(static_cast<std::size_t>(n_), 0.0);
    z_upper_.assign(static_cast<std::size_t>(n_), 0.0);
    adapter->ResortBnds(*expanded(it.z_L()), z_lower_.data(), *expanded(it.z_U()), z_upper_.data());
    Ipopt::SmartPtr<const Ipopt::Vector> y_c = it.y_c(), y_d = it.y_d();
    if (scaling.have_c_scaling()) y_c = scaling.apply_vector_scaling_c(y_c);
    if (scaling.have_d_scaling()) y_d = scaling.apply_vector_scaling_d(y_d);
    lambda_.assign(static_cast<std::size_t>(m_), 0.0);
    adapter->ResortG(*expanded(y_c), *expanded(y_d), lambda_.data());
    for (std::vector<double>* v : {&z_lower_, &z_upper_, &lambda_})
      for (double& e : *v) e /= objective_scale;  // objective_scaling_: set by the callback
    if (!constraint_scaling_.empty()) return true;  // fixed for the solve: taken once
    Ipopt::SmartPtr<Ipopt::Vector> ones_c = ip_cq->curr_c()->MakeNew(), ones_d = ip_cq->curr_d()->MakeNew();
    ones_c->Set(1.0);
    ones_d->Set(1.0);
    constraint_scaling_.assign(static_cast<std::size_t>(m_), 1.0);
    adapter->ResortG(*expanded(scaling.apply_vector_scaling_c(Ipopt::ConstPtr(ones_c))),
                     *expanded(scaling.apply_vector_scaling_d(Ipopt::ConstPtr(ones_d))), constraint_scaling_.data());
    return true;
  }

  // The gradient of the Lagrangian in IPOPT's scaled problem, by variable, and its slack part by
  // constraint row (inequalities only; 0 for equalities and fixed variables): the entries of
  // inf_du. IPOPT 3.11 keeps them in its own spaces; the TNLPAdapter maps them back.
  bool locate_dual_infeasibility(Ipopt::IpoptCalculatedQuantities* ip_cq) {
    Ipopt::TNLPAdapter* adapter = ipopt_nlp(ip_cq).second;
    if (adapter == nullptr) return false;
    grad_lag_x_.resize(static_cast<std::size_t>(n_));
    adapter->ResortX(*ip_cq->curr_grad_lag_x(), grad_lag_x_.data());
    for (std::size_t i = 0; i < grad_lag_x_.size(); ++i)
      if (x_lo_[i] == x_hi_[i]) grad_lag_x_[i] = 0;  // fixed: a parameter to IPOPT (ResortX gives its value)
    Ipopt::SmartPtr<Ipopt::Vector> no_c = ip_cq->curr_c()->MakeNew();
    no_c->Set(0.0);
    grad_lag_s_.resize(static_cast<std::size_t>(m_));
    adapter->ResortG(*expanded(Ipopt::ConstPtr(no_c)), *expanded(ip_cq->curr_grad_lag_s()), grad_lag_s_.data());
    for (std::size_t i = 0; i < grad_lag_s_.size(); ++i)
      if (g_lo_[i] == g_hi_[i]) grad_lag_s_[i] = 0;  // equalities have no slack
    return true;
  }
  Nlp& nlp_;
  const IpoptOptions& options_;
  SolveResult& result_;
  Clock::time_point start_;
  Ipopt::Index n_ = 0, m_ = 0;
  std::vector<double> x_lo_, x_hi_, g_lo_, g_hi_;
  SparsityPattern jacobian_, hessian_;
  std::vector<int> nonlinear_;  // Nlp::nonlinear_variables() for kLimitedMemoryNonlinear
  std::vector<double> last_x_;  // the starting point, then the last accepted iterate
  std::vector<double> grad_lag_x_, grad_lag_s_;  // at the last accepted iterate
  std::vector<double> z_lower_, z_upper_, lambda_;  // at the last accepted iterate (capture_state)
  double objective_scaling_ = 1;
  std::vector<double> constraint_scaling_;
  bool have_iterate_ = false;
  bool finalized_ = false;
  int last_iteration_ = -1;
  int state_iteration_ = -1;  // the iteration z_lower_, z_upper_, lambda_ and last_mu_ belong to
  double last_mu_ = 0;
  // Seconds in IPOPT's linear systems, as last seen (note_linear_algebra_time): the main
  // problem's, the finished restoration phases', the current restoration phase's.
  double main_linear_algebra_s_ = 0, finished_restoration_s_ = 0, restoration_s_ = 0;
  const Ipopt::IpoptData* restoration_data_ = nullptr;  // the current restoration phase's
  std::string stop_reason_;
  std::exception_ptr error_;
};

void set_option(Ipopt::OptionsList& list, const std::string& name,
                const IpoptOptionValue& value) {
  bool ok = false;
  std::string text;
  if (const auto* s = std::get_if<std::string>(&value)) {
    ok = list.SetStringValue(name, *s);
    text = *s;
  } else if (const auto* i = std::get_if<int>(&value)) {
    ok = list.SetIntegerValue(name, *i);
    text = std::to_string(*i);
  } else {
    const double d = std::get<double>(value);
    ok = list.SetNumericValue(name, d);
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", d);
    text = buffer;
  }
  if (!ok)
    throw std::invalid_argument("IPOPT option " + name + " = " + text +
                                ": rejected by IPOPT (unknown option, wrong type or out of range)");
}

// A number as written: the shortest text that reads back as the same double ("2.5", "1e-08").
std::string shortest_text(double d) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, d);
  return ec == std::errc() ? std::string(buffer, end) : std::to_string(d);
}

// Why IPOPT could not take `value` in the type it registered the option with, or "": a number
// given for an Integer option must be a whole number within 32 bits.
std::string registered_type_problem(Ipopt::IpoptApplication& app, const std::string& name,
                                    const IpoptOptionValue& value) {
  const Ipopt::SmartPtr<const Ipopt::RegisteredOption> o = app.RegOptions()->GetOption(name);
  const auto* d = std::get_if<double>(&value);
  if (!Ipopt::IsValid(o) || !d || o->Type() != Ipopt::OT_Integer) return "";
  if (std::trunc(*d) != *d) return "is an Integer option of IPOPT: " + shortest_text(*d) + " is not a whole number";
  if (std::abs(*d) > 2147483647.0)
    return "is an Integer option of IPOPT: " + shortest_text(*d) + " does not fit in 32 bits";
  return "";
}

// The value in the type IPOPT registered the option with: an integer given for a Number option
// (--ipopt mu_init=1) is that number, a whole number given for an Integer option (max_soc = 4.0)
// that integer; a number that is not whole for an Integer option (max_iter = 2.5) is refused here,
// by name and value (std::invalid_argument). Other values are left for IPOPT to refuse.
IpoptOptionValue as_registered_type(Ipopt::IpoptApplication& app, const std::string& name,
                                    const IpoptOptionValue& value) {
  if (const std::string why = registered_type_problem(app, name, value); !why.empty())
    throw std::invalid_argument("IPOPT option " + name + " = " + shortest_text(std::get<double>(value)) + ": " + why);
  const Ipopt::SmartPtr<const Ipopt::RegisteredOption> o = app.RegOptions()->GetOption(name);
  if (!Ipopt::IsValid(o)) return value;
  if (const auto* i = std::get_if<int>(&value); i && o->Type() == Ipopt::OT_Number) return static_cast<double>(*i);
  if (const auto* d = std::get_if<double>(&value); d && o->Type() == Ipopt::OT_Integer) return static_cast<int>(*d);
  return value;
}

// An output_file IPOPT could not open (its Initialize would fail): why, or "".
std::string output_file_problem(const std::string& file) {
  namespace fs = std::filesystem;
  if (file.empty()) return "must name a file";
  std::error_code ec;
  const fs::path p(file);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  if (fs::is_directory(p, ec)) return "cannot be opened for writing: it is a folder";
  if (!fs::is_directory(dir, ec)) return "cannot be opened for writing: no folder " + dir.string();
  if (::access(dir.c_str(), W_OK) != 0) return "cannot be opened for writing: the folder " + dir.string() + " is not writable";
  if (fs::exists(p, ec) && (!fs::is_regular_file(p, ec) || ::access(p.c_str(), W_OK) != 0))
    return "cannot be opened for writing: not a writable regular file";
  return "";
}

}  // namespace

std::string ipopt_status_text(int ipopt_status) {
  switch (static_cast<Ipopt::ApplicationReturnStatus>(ipopt_status)) {
    case Ipopt::Solve_Succeeded: return "Optimal Solution Found.";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved To Acceptable Level.";
    case Ipopt::Infeasible_Problem_Detected:
      return "Converged to a point of local infeasibility. Problem may be infeasible.";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search Direction is becoming Too Small.";
    case Ipopt::Diverging_Iterates: return "Iterates diverging; problem might be unbounded.";
    case Ipopt::User_Requested_Stop: return "Stopping optimization at current point as requested by user.";
    case Ipopt::Feasible_Point_Found: return "Feasible point for square problem found.";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum Number of Iterations Exceeded.";
    case Ipopt::Restoration_Failed: return "Restoration Failed!";
    case Ipopt::Error_In_Step_Computation:
      return "Error in step computation (regularization becomes too large?)!";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum CPU time exceeded.";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Problem has too few degrees of freedom.";
    case Ipopt::Invalid_Problem_Definition:
      return "Problem has inconsistent variable bounds or constraint sides.";
    case Ipopt::Invalid_Option: return "Invalid option encountered.";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid number in NLP function or derivative detected.";
    case Ipopt::Unrecoverable_Exception: return "Some uncaught Ipopt exception encountered.";
    case Ipopt::NonIpopt_Exception_Thrown: return "Unknown Exception caught in Ipopt.";
    case Ipopt::Insufficient_Memory: return "Not enough memory.";
    case Ipopt::Internal_Error: return "Internal error in Ipopt.";
  }
  return "Unknown IPOPT return status " + std::to_string(ipopt_status) + ".";
}

std::string ipopt_version() { return IPOPT_VERSION; }

const std::vector<std::string>& ipopt_options_set_by_fields() {
  // Those with a footbench setting of their own (a study key or a command-line option), and the
  // linear solver: the build has MUMPS.
  static const std::vector<std::string> names = {"tol", "max_iter", "hessian_approximation",
                                                 "hessian_approximation_space", "mumps_pivot_order",
                                                 "linear_solver", "sb"};
  return names;
}

std::string ipopt_option_problem(const std::string& name, const IpoptOptionValue& value) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(false);
  if (const std::string why = registered_type_problem(*app, name, value); !why.empty()) return why;
  try {
    set_option(*app->Options(), name, as_registered_type(*app, name, value));
  } catch (const std::invalid_argument&) {
    return "IPOPT does not take it (an unknown option, a value of the wrong type or out of range)";
  }
  if (name == "output_file") return output_file_problem(std::get<std::string>(value));
  return "";
}

namespace {

// The orderings: name, IPOPT mumps_pivot_order, deterministic in Debian's builds (scotch with one
// SCOTCH thread, below; metis and auto are SCOTCH there too, but that depends on MUMPS's build).
struct MumpsOrdering {
  const char* name;
  int code;
  bool deterministic;
};
constexpr MumpsOrdering kMumpsOrderings[] = {{"amd", 0, true},    {"amf", 2, true},  {"scotch", 3, true},
                                             {"pord", 4, true},   {"metis", 5, false}, {"qamd", 6, true},
                                             {"auto", 7, false}};

// SCOTCH, which MUMPS calls for the "scotch" ordering, orders with several threads by default, and
// their work is shared differently from run to run: two processes can then get different
// orderings, so different rounding in every factorisation, and different iterates
// (docs/decisions.md). SCOTCH's pseudo-random generator is not the cause: with one thread the
// iterates are identical to the last bit with or without a fixed seed. SCOTCH takes its thread
// count from the environment variable SCOTCH_PTHREAD_NUMBER when it orders; the first solve sets
// it to 1 unless the user has set it, and the ordering counts as reproducible only if it is 1.
constexpr const char* kScotchThreads = "SCOTCH_PTHREAD_NUMBER";

void make_scotch_single_threaded() {
  static std::once_flag once;
  std::call_once(once, [] { setenv(kScotchThreads, "1", /*overwrite=*/0); });
}

// SCOTCH's nested dissection draws from one pseudo-random generator per process, seeded once: a
// second solve in the same process (validate --gait's candidate after its nominal, the fine stage
// of --coarse-mesh) would go on with the first solve's sequence, get another ordering and so other
// rounding than the same solve alone (docs/decisions.md). Each solve therefore starts
// the generator afresh (SCOTCH_randomReset, looked up in the running process: nothing to do
// without SCOTCH), and every solve orders as the first one of a process does.
void reset_scotch_random_state() {
  if (void* reset = dlsym(RTLD_DEFAULT, "SCOTCH_randomReset")) reinterpret_cast<void (*)()>(reset)();
}

bool scotch_is_single_threaded() {
  const char* n = std::getenv(kScotchThreads);
  return n == nullptr || std::string(n) == "1";  // unset: the first solve will set it
}

// OpenBLAS, which does MUMPS's dense work, starts one thread per core, and its idle threads wait by
// spinning. On a machine where anything else runs (the evaluation threads, another job) they take
// the cores from the work; alone, one thread is as fast as two (docs/decisions.md). The thread
// count also changes MUMPS's rounding, so with one thread the iterates no longer depend on the
// machine's core count. The solves therefore ask OpenBLAS for one thread
// (openblas_set_num_threads, looked up in the running process: a BLAS other than OpenBLAS is left
// as it is), unless the user has set OPENBLAS_NUM_THREADS.
constexpr const char* kOpenBlasThreads = "OPENBLAS_NUM_THREADS";

void make_openblas_single_threaded() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (std::getenv(kOpenBlasThreads) != nullptr) return;  // the user's choice
    if (void* set = dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))
      reinterpret_cast<void (*)(int)>(set)(1);
  });
}

// MUMPS takes its factorisation workspace from malloc at every factorisation and gives it back
// after. glibc serves blocks that large with mmap and returns them with munmap, and it trims the
// heap's top once more than 128 kB to 64 MB (it adapts) is free there, so every factorisation
// faulted its workspace back in page by page, pages the kernel zeroes first. Served from the heap
// (no mmap) and never trimmed, the workspace is reused from one factorisation to the next, with
// the same iterates to the bit and much less time in the kernel (docs/decisions.md). The price is
// a peak resident memory that stays at its high-water mark (about a tenth more). The solves set
// this once per
// process (glibc only), unless the user tunes glibc's malloc (GLIBC_TUNABLES with glibc.malloc.*,
// MALLOC_MMAP_MAX_, MALLOC_TRIM_THRESHOLD_).
bool heap_reuse_applied = false;

bool user_tunes_malloc() {
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  return (tunables != nullptr && std::string(tunables).find("glibc.malloc.") != std::string::npos) ||
         std::getenv("MALLOC_MMAP_MAX_") != nullptr || std::getenv("MALLOC_TRIM_THRESHOLD_") != nullptr;
}

void keep_freed_memory_for_reuse() {
  static std::once_flag once;
  std::call_once(once, [] {
#if defined(__GLIBC__)
    if (user_tunes_malloc()) return;
    // M_TRIM_THRESHOLD takes an int: 2 GB, far above any workspace here.
    heap_reuse_applied = mallopt(M_MMAP_MAX, 0) == 1 && mallopt(M_TRIM_THRESHOLD, 2147483647) == 1;
#endif
  });
}

const MumpsOrdering& mumps_ordering(const std::string& o) {
  for (const MumpsOrdering& m : kMumpsOrderings)
    if (o == m.name) return m;
  throw std::invalid_argument("unknown MUMPS ordering \"" + o + "\"");
}

}  // namespace

const std::vector<std::string>& mumps_orderings() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const MumpsOrdering& m : kMumpsOrderings) n.emplace_back(m.name);
    return n;
  }();
  return names;
}

bool heap_keeps_freed_memory() { return heap_reuse_applied; }

int blas_threads() {
  void* get = dlsym(RTLD_DEFAULT, "openblas_get_num_threads");
  return get == nullptr ? 0 : reinterpret_cast<int (*)()>(get)();
}

bool mumps_ordering_is_deterministic(const std::string& o) {
  for (const MumpsOrdering& m : kMumpsOrderings)
    if (o == m.name) return m.deterministic && (o != "scotch" || scotch_is_single_threaded());
  return false;
}

namespace {

// The options of `options` on IPOPT's list: footbench's fields, a resumed solve's, then `extra`
// (in the type IPOPT registered each with).
void set_solver_options(Ipopt::IpoptApplication& app, const IpoptOptions& options) {
  Ipopt::OptionsList& list = *app.Options();
  list.SetStringValue("sb", "yes");  // no banner
  set_option(list, "hessian_approximation",
             std::string(options.hessian == HessianMode::kExact ? "exact" : "limited-memory"));
  if (options.hessian == HessianMode::kLimitedMemoryNonlinear)
    set_option(list, "hessian_approximation_space", std::string("nonlinear-variables"));
  if (options.hessian != HessianMode::kExact)
    set_option(list, "limited_memory_aug_solver", options.limited_memory_aug_solver);
  set_option(list, "mu_strategy", options.mu_strategy);
  set_option(list, "linear_solver", options.linear_solver);
  if (options.linear_solver == "mumps") set_option(list, "mumps_pivot_order", mumps_ordering(options.ordering).code);
  set_option(list, "tol", options.tol);
  set_option(list, "constr_viol_tol", options.constr_viol_tol);
  set_option(list, "max_iter", options.max_iter);
  set_option(list, "max_cpu_time", options.max_cpu_time_s);
  set_option(list, "print_level", std::clamp(options.print_level, 0, 12));
  if (!options.output_file.empty()) {
    set_option(list, "output_file", options.output_file);
    set_option(list, "file_print_level", options.file_print_level);
  }
  if (options.resume_from != nullptr) {
    // Start from the saved multipliers and barrier parameter, pushed into their bounds by as
    // little as IPOPT's warm start allows for (its defaults, 1e-3, move a converging iterate).
    set_option(list, "warm_start_init_point", std::string("yes"));
    set_option(list, "nlp_scaling_method", std::string("user-scaling"));
    set_option(list, "mu_init", options.resume_from->mu);
    for (const char* push : {"warm_start_bound_push", "warm_start_bound_frac", "warm_start_slack_bound_push",
                             "warm_start_slack_bound_frac", "warm_start_mult_bound_push"})
      set_option(list, push, 1e-9);
  }
  for (const auto& [name, value] : options.extra) set_option(list, name, as_registered_type(app, name, value));
}

// IPOPT's four termination tests at the returned iterate (SolveResult::termination_tests).
void add_termination_tests(Ipopt::IpoptApplication& app, SolveResult& result) {
  Ipopt::OptionsList& list = *app.Options();
  if (Ipopt::IsValid(app.Statistics())) {
    double dual = 0, constr = 0, compl_ = 0, overall_unscaled = 0;
    double dual_scaled = 0, constr_scaled = 0, compl_scaled = 0, overall = 0;
    app.Statistics()->Infeasibilities(dual, constr, compl_, overall_unscaled);
    app.Statistics()->ScaledInfeasibilities(dual_scaled, constr_scaled, compl_scaled, overall);
    const auto test = [&](const char* option, const char* measure, double value) {
      double tolerance = 0;
      list.GetNumericValue(option, tolerance, "");  // IPOPT's default if not set
      result.termination_tests.push_back({option, measure, value, tolerance, value <= tolerance});
    };
    test("tol", "overall NLP error (scaled)", overall);
    test("dual_inf_tol", "dual infeasibility (unscaled)", dual);
    test("constr_viol_tol", "constraint violation (unscaled)", constr);
    test("compl_inf_tol", "complementarity (unscaled)", compl_);
  }
}

// No final point from IPOPT: the last accepted iterate (or the start), evaluated here.
void take_last_iterate(Nlp& nlp, Adapter& adapter_ref, SolveResult& result) {
  Adapter* adapter = &adapter_ref;
  result.x = adapter->last_x();
  result.x_source = adapter->have_iterate() ? "last iteration" : "starting point";
  std::vector<double> g(static_cast<std::size_t>(nlp.num_constraints()));
  try {
    nlp.new_point(result.x);
    result.objective = nlp.objective(result.x);
    nlp.constraints(result.x, g);
    result.constraint_violation =
        std::max(bound_violation(result.x, adapter->x_lower(), adapter->x_upper()),
                 bound_violation(g, adapter->g_lower(), adapter->g_upper()));
    result.largest_constraint_violation =
        largest_violations(nlp, g, adapter->g_lower(), adapter->g_upper(), result.x,
                           adapter->x_lower(), adapter->x_upper(), 5);
  } catch (const EvaluationError& e) {
    result.objective = result.constraint_violation = std::numeric_limits<double>::quiet_NaN();
    result.status += std::string(" (the iterate cannot be evaluated: ") + e.what() + ")";
  }
}

}  // namespace

SolveResult solve_with_ipopt(Nlp& nlp, const IpoptOptions& options) {
  const Clock::time_point start = Clock::now();
  SolveResult result;
  result.hessian = options.hessian;
  result.ordering = options.linear_solver == "mumps" ? options.ordering : "";

  // IPOPT's console journal exists only if its output is wanted (print_level > 0).
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(options.print_level > 0);
  Ipopt::OptionsList& list = *app->Options();
  set_solver_options(*app, options);
  if (options.hessian != HessianMode::kExact)
    list.GetStringValue("limited_memory_aug_solver", result.limited_memory_aug_solver, "");
  if (app->Initialize("") != Ipopt::Solve_Succeeded)
    throw std::invalid_argument("IPOPT: initialisation failed (options or output file " +
                                options.output_file + ")");

  if (options.linear_solver == "mumps") {
    make_scotch_single_threaded();
    reset_scotch_random_state();
  }
  make_openblas_single_threaded();
  keep_freed_memory_for_reuse();
  Ipopt::SmartPtr<Adapter> adapter = new Adapter(nlp, options, result, start);
  if (options.progress) *options.progress << progress_header() << '\n';
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(GetRawPtr(adapter));
  result.solve_time_s = seconds_since(start);
  if (adapter->error()) std::rethrow_exception(adapter->error());

  result.ipopt_status = static_cast<int>(status);
  result.converged =
      status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  result.stopped = status == Ipopt::User_Requested_Stop || status == Ipopt::Maximum_Iterations_Exceeded ||
                   status == Ipopt::Maximum_CpuTime_Exceeded;
  result.status = status == Ipopt::User_Requested_Stop && !adapter->stop_reason().empty()
                      ? adapter->stop_reason()
                      : ipopt_status_text(status);
  if (Ipopt::IsValid(app->Statistics()))
    result.iterations = app->Statistics()->IterationCount();
  else
    result.iterations = std::max(0, adapter->last_iteration());

  result.largest_dual_infeasibility = adapter->largest_dual_entries(5);
  result.objective_scaling = adapter->objective_scaling();
  add_termination_tests(*app, result);
  if (adapter->finalized()) {
    result.x_source = "final";
  } else {
    take_last_iterate(nlp, *adapter, result);
  }
  // IPOPT's final x is that iterate's, moved into the original bounds (honor_original_bounds).
  if (adapter->state_is_current() && result.x.size() == adapter->last_x().size()) {
    result.has_final_state = true;
    result.final_state = adapter->last_state();
  }

  result.evaluation_time_s = result.evaluations.seconds();
  result.ipopt_time_s =
      std::max(0.0, result.solve_time_s - result.evaluation_time_s - result.callback_time_s);
  result.linear_algebra_time_s =
      adapter->linear_algebra_time(Ipopt::IsValid(app->IpoptDataObject()) ? GetRawPtr(app->IpoptDataObject()) : nullptr);
  return result;
}

}  // namespace footbench::ocp
