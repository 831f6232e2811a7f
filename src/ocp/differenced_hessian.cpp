#include "ocp/differenced_hessian.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace footbench::ocp {

int HessianRecoveryBuilder::add_direction(std::vector<int> variables) {
  for (int v : variables)
    if (v < 0 || v >= n_)
      throw std::logic_error("HessianRecoveryBuilder: direction variable " + std::to_string(v) +
                             " out of range");
  r_.directions.push_back(std::move(variables));
  return static_cast<int>(r_.directions.size()) - 1;
}

void HessianRecoveryBuilder::add(int v, int u, int d) {
  if (v < 0 || v >= n_ || u < 0 || u >= n_ || d < 0 || d >= static_cast<int>(r_.directions.size()))
    throw std::logic_error("HessianRecoveryBuilder::add: index out of range");
  const int row = std::max(v, u), col = std::min(v, u);
  const std::uint64_t key = (static_cast<std::uint64_t>(row) << 32) | static_cast<std::uint32_t>(col);
  if (!seen_.insert(key).second) return;
  r_.pattern.add(row, col);
  r_.sources.push_back({d, v, u});
}

HessianRecovery HessianRecoveryBuilder::finish() {
  std::vector<std::vector<char>> member(r_.directions.size());
  for (std::size_t d = 0; d < r_.directions.size(); ++d) {
    member[d].assign(static_cast<std::size_t>(n_), 0);
    for (int v : r_.directions[d]) member[d][static_cast<std::size_t>(v)] = 1;
  }
  for (const HessianRecovery::Source& s : r_.sources)
    if (!member[static_cast<std::size_t>(s.direction)][static_cast<std::size_t>(s.column)])
      throw std::logic_error("HessianRecoveryBuilder: column " + std::to_string(s.column) +
                             " is not perturbed by direction " + std::to_string(s.direction));
  seen_.clear();
  return std::move(r_);
}

DifferencedHessian::DifferencedHessian(Nlp& nlp, HessianRecovery recovery, double relative_step)
    : nlp_(nlp), recovery_(std::move(recovery)), relative_step_(relative_step) {
  const int n = nlp_.num_variables();
  if (recovery_.sources.size() != recovery_.pattern.size())
    throw std::logic_error("DifferencedHessian: one source per pattern entry");
  jacobian_ = nlp_.jacobian_pattern();
  std::vector<double> lower(static_cast<std::size_t>(n));
  upper_.resize(static_cast<std::size_t>(n));
  nlp_.variable_bounds(lower, upper_);
  entries_of_direction_.resize(recovery_.directions.size());
  for (std::size_t e = 0; e < recovery_.sources.size(); ++e)
    entries_of_direction_[static_cast<std::size_t>(recovery_.sources[e].direction)].push_back(
        static_cast<int>(e));
  step_.assign(static_cast<std::size_t>(n), 0.0);
}

void DifferencedHessian::lagrangian_gradient(std::span<const double> x, double sigma,
                                             std::span<const double> lambda,
                                             std::vector<double>& out) {
  const std::size_t n = x.size();
  gradient_.resize(n);
  nlp_.objective_gradient(x, gradient_);
  out.resize(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = sigma * gradient_[i];
  jac_values_.resize(jacobian_.size());
  nlp_.jacobian_values(x, jac_values_);
  for (std::size_t t = 0; t < jacobian_.size(); ++t)
    out[static_cast<std::size_t>(jacobian_.cols[t])] +=
        jac_values_[t] * lambda[static_cast<std::size_t>(jacobian_.rows[t])];
}

void DifferencedHessian::values(std::span<const double> x, double sigma,
                                std::span<const double> lambda, std::span<double> out) {
  if (out.size() != recovery_.pattern.size())
    throw std::invalid_argument("DifferencedHessian::values: output size differs from the pattern");
  // The base point: the caller has announced x (its last evaluations there are cached).
  lagrangian_gradient(x, sigma, lambda, base_);
  x_shifted_.assign(x.begin(), x.end());
  for (std::size_t d = 0; d < recovery_.directions.size(); ++d) {
    const std::vector<int>& vars = recovery_.directions[d];
    for (int v : vars) {
      const std::size_t i = static_cast<std::size_t>(v);
      double h = relative_step_ * std::max(1.0, std::abs(x[i]));
      if (x[i] + h > upper_[i]) h = -h;
      step_[i] = h;
      x_shifted_[i] = x[i] + h;
    }
    nlp_.new_point(x_shifted_);
    lagrangian_gradient(x_shifted_, sigma, lambda, shifted_);
    for (int e : entries_of_direction_[d]) {
      const HessianRecovery::Source& s = recovery_.sources[static_cast<std::size_t>(e)];
      const std::size_t row = static_cast<std::size_t>(s.row);
      out[static_cast<std::size_t>(e)] =
          (shifted_[row] - base_[row]) / step_[static_cast<std::size_t>(s.column)];
    }
    for (int v : vars) x_shifted_[static_cast<std::size_t>(v)] = x[static_cast<std::size_t>(v)];
  }
  nlp_.new_point(x);
}

}  // namespace footbench::ocp
