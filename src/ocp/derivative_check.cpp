#include "ocp/derivative_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

namespace footbench::ocp {
namespace {

// Block of every index, and "block[i]" names; indices in no block go to a last "(no block)".
class BlockMap {
 public:
  BlockMap(std::vector<Block> blocks, int size) : blocks_(std::move(blocks)) {
    of_.assign(static_cast<std::size_t>(size), -1);
    for (std::size_t b = 0; b < blocks_.size(); ++b)
      for (int i = std::max(0, blocks_[b].first);
           i < std::min(size, blocks_[b].first + blocks_[b].count); ++i)
        of_[static_cast<std::size_t>(i)] = static_cast<int>(b);
    for (int& b : of_)
      if (b < 0) {
        if (blocks_.empty() || blocks_.back().name != "(no block)") blocks_.push_back({"(no block)", 0, size});
        b = static_cast<int>(blocks_.size()) - 1;
      }
  }
  int size() const { return static_cast<int>(blocks_.size()); }
  int of(int i) const { return of_[static_cast<std::size_t>(i)]; }
  const Block& block(int b) const { return blocks_[static_cast<std::size_t>(b)]; }
  std::string name(int i) const {
    const Block& b = block(of(i));
    return b.name + "[" + std::to_string(b.name == "(no block)" ? i : i - b.first) + "]";
  }

 private:
  std::vector<Block> blocks_;
  std::vector<int> of_;
};

// Column-wise view of a triplet pattern: the (row, value index) pairs of each column; a symmetric
// (lower-triangle) pattern gives each off-diagonal entry to both its column and its row.
struct ColumnIndex {
  std::vector<std::vector<std::pair<int, int>>> entries;
  ColumnIndex(const SparsityPattern& p, int n, int m, bool symmetric, const char* what) {
    entries.resize(static_cast<std::size_t>(n));
    for (std::size_t k = 0; k < p.size(); ++k) {
      const int r = p.rows[k], c = p.cols[k];
      if (r < 0 || r >= m || c < 0 || c >= n || (symmetric && r < c))
        throw std::invalid_argument(std::string(what) + " entry " + std::to_string(k) + " (" +
                                    std::to_string(r) + ", " + std::to_string(c) +
                                    ") is out of range" + (symmetric ? " or above the diagonal" : ""));
      entries[static_cast<std::size_t>(c)].push_back({r, static_cast<int>(k)});
      if (symmetric && r != c) entries[static_cast<std::size_t>(r)].push_back({c, static_cast<int>(k)});
    }
  }
};

// One column of an analytic matrix (dense, with the rows it touches) next to its finite
// difference; every compared entry goes to the block of its row.
void compare_column(int col, std::span<const double> fd, const ColumnIndex& index,
                    std::span<const double> values, const BlockMap& rows, int block_offset,
                    const DerivativeCheckOptions& opt, std::vector<double>& scratch,
                    std::vector<char>& touched, std::vector<BlockCheck>& out,
                    const BlockMap& variables, bool rows_are_variables, int only_block = -1) {
  for (const auto& [r, k] : index.entries[static_cast<std::size_t>(col)]) {
    scratch[static_cast<std::size_t>(r)] += values[static_cast<std::size_t>(k)];
    touched[static_cast<std::size_t>(r)] = 1;
  }
  auto record = [&](int r, double a, double f, bool in_pattern) {
    const double err = std::abs(a - f) / std::max({std::abs(a), std::abs(f), opt.floor});
    const int b = only_block >= 0 ? only_block : block_offset + rows.of(r);
    BlockCheck& bc = out[static_cast<std::size_t>(b)];
    if (in_pattern) bc.entries++;
    if (err > opt.tolerance) {
      bc.failures++;
      if (!in_pattern) bc.outside_pattern++;
    } else if (!in_pattern) {
      return;
    }
    if (err > bc.worst_error) {
      bc.worst_error = err;
      bc.worst_row = r;
      bc.worst_col = col;
      bc.worst_row_name = rows_are_variables ? variables.name(r) : rows.name(r);
      bc.worst_col_name = variables.name(col);
      bc.worst_analytic = a;
      bc.worst_fd = f;
    }
  };
  for (std::size_t r = 0; r < fd.size(); ++r) {
    if (touched[r]) {
      record(static_cast<int>(r), scratch[r], fd[r], true);
      scratch[r] = 0;
      touched[r] = 0;
    } else if (fd[r] != 0) {
      record(static_cast<int>(r), 0.0, fd[r], false);
    }
  }
}

BlockCheck named(std::string name) {
  BlockCheck b;
  b.name = std::move(name);
  return b;
}

// What one point contributes: f, g, and for the Hessian check grad f and J^T lambda_b per block.
struct Sample {
  double f = 0;
  std::vector<double> g, grad, jt_lambda;  // jt_lambda: block-major, n per block
};

// Evaluates the problem at x for the differences (jvalues: scratch of the Jacobian's size).
Sample sample_at(Nlp& nlp, std::span<const double> x, bool hessian, const SparsityPattern& jp,
                 const BlockMap& rows, std::span<const double> lambda, std::vector<double>& jvalues) {
  const std::size_t un = x.size(), um = lambda.size();
  Sample s;
  s.g.resize(um);
  nlp.new_point(x);
  s.f = nlp.objective(x);
  nlp.constraints(x, s.g);
  if (hessian) {
    s.grad.resize(un);
    nlp.objective_gradient(x, s.grad);
    nlp.jacobian_values(x, jvalues);
    s.jt_lambda.assign(static_cast<std::size_t>(rows.size()) * un, 0.0);
    for (std::size_t k = 0; k < jp.size(); ++k) {
      const auto r = static_cast<std::size_t>(jp.rows[k]);
      const auto b = static_cast<std::size_t>(rows.of(jp.rows[k]));
      s.jt_lambda[b * un + static_cast<std::size_t>(jp.cols[k])] += lambda[r] * jvalues[k];
    }
  }
  return s;
}

// The columns to difference: the options' list, else every variable or a sample spread evenly
// over each block (and every variable in none); each checked to be a variable.
std::vector<int> columns_to_difference(const DerivativeCheckOptions& opt, const BlockMap& variables, int n) {
  std::vector<int> columns = opt.columns;
  if (columns.empty()) {
    for (int j = 0; j < n; ++j)
      if (opt.columns_per_block <= 0 || variables.block(variables.of(j)).name == "(no block)")
        columns.push_back(j);
    if (opt.columns_per_block > 0)
      for (int b = 0; b < variables.size(); ++b) {
        const Block& blk = variables.block(b);
        if (blk.name == "(no block)") continue;
        const int k = std::min(blk.count, opt.columns_per_block);
        for (int i = 0; i < k; ++i)
          columns.push_back(blk.first + static_cast<int>(static_cast<long long>(i) * blk.count / k));
      }
    std::sort(columns.begin(), columns.end());
    columns.erase(std::unique(columns.begin(), columns.end()), columns.end());
  }
  for (int j : columns)
    if (j < 0 || j >= n)
      throw std::invalid_argument("check_derivatives: column " + std::to_string(j) +
                                  " is not a variable (n = " + std::to_string(n) + ")");
  return columns;
}

// The analytic derivatives at x: Jacobian values, gradient, and with the Hessian its objective
// part, then one part per constraint block (the multipliers on that block's rows only).
struct Analytic {
  std::vector<double> jac, grad;
  std::vector<std::vector<double>> hess;
};
Analytic analytic_at(Nlp& nlp, std::span<const double> x0, std::size_t jacobian_size,
                     std::size_t hessian_size, bool hessian, const BlockMap& rows,
                     std::span<const double> lambda) {
  const std::size_t un = x0.size(), um = lambda.size();
  Analytic a;
  nlp.new_point(x0);
  a.jac.resize(jacobian_size);
  a.grad.resize(un);
  nlp.jacobian_values(x0, a.jac);
  nlp.objective_gradient(x0, a.grad);
  if (!hessian) return a;
  std::vector<double> zero(um, 0.0), v(hessian_size);
  nlp.hessian_values(x0, 1.0, zero, v);
  a.hess.push_back(v);
  for (int b = 0; b < rows.size(); ++b) {
    std::vector<double> lb(um, 0.0);
    for (std::size_t r = 0; r < um; ++r)
      if (rows.of(static_cast<int>(r)) == b) lb[r] = lambda[r];
    nlp.hessian_values(x0, 0.0, lb, v);
    a.hess.push_back(v);
  }
  return a;
}

// The result's blocks: the constraint blocks, the objective gradient, the Hessian's parts.
DerivativeCheck result_blocks(const BlockMap& rows, bool hessian) {
  DerivativeCheck check;
  for (int b = 0; b < rows.size(); ++b) check.blocks.push_back(named(rows.block(b).name));
  check.blocks.push_back(named("objective gradient"));
  if (hessian) {
    check.blocks.push_back(named("Hessian: objective"));
    for (int b = 0; b < rows.size(); ++b) check.blocks.push_back(named("Hessian: " + rows.block(b).name));
  }
  return check;
}

}  // namespace

double DerivativeCheck::worst_error() const {
  double w = 0;
  for (const BlockCheck& b : blocks) w = std::max(w, b.worst_error);
  return w;
}

int DerivativeCheck::failures() const {
  int f = 0;
  for (const BlockCheck& b : blocks) f += b.failures;
  return f;
}

DerivativeCheck check_derivatives(Nlp& nlp, std::span<const double> x0,
                                  const DerivativeCheckOptions& opt) {
  const int n = nlp.num_variables(), m = nlp.num_constraints();
  const auto un = static_cast<std::size_t>(n), um = static_cast<std::size_t>(m);
  if (x0.size() != un)
    throw std::invalid_argument("check_derivatives: the point has " + std::to_string(x0.size()) +
                                " values, the problem " + std::to_string(n) + " variables");
  const BlockMap rows(nlp.constraint_blocks(), m), variables(nlp.variable_blocks(), n);
  const bool hessian = opt.check_hessian && nlp.has_hessian();
  const std::vector<int> columns = columns_to_difference(opt, variables, n);
  std::vector<double> lo(un), hi(un);
  nlp.variable_bounds(lo, hi);

  // Random multipliers for the Hessian check.
  std::vector<double> lambda(um);
  std::mt19937 rng(opt.seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (double& l : lambda) l = uniform(rng);

  const SparsityPattern jp = nlp.jacobian_pattern();
  const ColumnIndex jcols(jp, n, m, false, "Jacobian pattern");
  SparsityPattern hp;
  if (hessian) hp = nlp.hessian_pattern();
  const ColumnIndex hcols(hp, n, n, true, "Hessian pattern");
  std::vector<double> jvalues(jp.size());
  const Analytic an = analytic_at(nlp, x0, jp.size(), hp.size(), hessian, rows, lambda);
  DerivativeCheck check = result_blocks(rows, hessian);
  const int gradient_block = rows.size(), hessian_block = rows.size() + 1;

  std::vector<double> scratch(std::max(um, un), 0.0), fd(std::max(um, un));
  std::vector<char> touched(std::max(um, un), 0);
  const ColumnIndex gcols = [&] {  // the gradient as a 1 x n "matrix"
    SparsityPattern p;
    for (int j = 0; j < n; ++j) p.add(0, j);
    return ColumnIndex(p, n, 1, false, "gradient");
  }();
  const BlockMap one_row({{"objective", 0, 1}}, 1);

  std::vector<double> x(x0.begin(), x0.end());
  for (int j : columns) {
    const auto uj = static_cast<std::size_t>(j);
    const double h = opt.relative_step * std::max(1.0, std::abs(x0[uj]));
    if (hi[uj] - lo[uj] < 2 * h) {
      check.columns_skipped++;
      continue;
    }
    const double xp = x0[uj] + h <= hi[uj] ? x0[uj] + h : x0[uj];
    const double xm = x0[uj] - h >= lo[uj] ? x0[uj] - h : x0[uj];
    x[uj] = xp;
    const Sample sp = sample_at(nlp, x, hessian, jp, rows, lambda, jvalues);
    x[uj] = xm;
    const Sample sm = sample_at(nlp, x, hessian, jp, rows, lambda, jvalues);
    x[uj] = x0[uj];
    const double dx = xp - xm;
    check.columns_checked++;

    // Jacobian column.
    for (std::size_t r = 0; r < um; ++r) fd[r] = (sp.g[r] - sm.g[r]) / dx;
    compare_column(j, std::span(fd).first(um), jcols, an.jac, rows, 0, opt, scratch, touched,
                   check.blocks, variables, false);
    // Gradient entry.
    fd[0] = (sp.f - sm.f) / dx;
    compare_column(j, std::span(fd).first(1), gcols, an.grad, one_row, 0, opt, scratch, touched,
                   check.blocks, variables, false, gradient_block);
    // Hessian columns: objective part and each block's part.
    if (hessian) {
      for (std::size_t i = 0; i < un; ++i) fd[i] = (sp.grad[i] - sm.grad[i]) / dx;
      compare_column(j, std::span(fd).first(un), hcols, an.hess[0], variables, 0, opt, scratch,
                     touched, check.blocks, variables, true, hessian_block);
      for (int b = 0; b < rows.size(); ++b) {
        const std::size_t off = static_cast<std::size_t>(b) * un;
        for (std::size_t i = 0; i < un; ++i)
          fd[i] = (sp.jt_lambda[off + i] - sm.jt_lambda[off + i]) / dx;
        compare_column(j, std::span(fd).first(un), hcols, an.hess[static_cast<std::size_t>(b) + 1],
                       variables, 0, opt, scratch, touched, check.blocks, variables, true,
                       hessian_block + 1 + b);
      }
    }
  }
  nlp.new_point(x0);
  return check;
}

std::string format_derivative_check(const DerivativeCheck& check) {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "%-28s %9s %8s %8s %11s  %-40s %13s %13s\n", "block", "entries",
                "failures", "outside", "worst_error", "at (row, variable)", "analytic",
                "finite_diff");
  out += line;
  for (const BlockCheck& b : check.blocks) {
    const std::string at = b.worst_row < 0 ? "-" : b.worst_row_name + ", " + b.worst_col_name;
    std::snprintf(line, sizeof line, "%-28s %9d %8d %8d %11.3e  %-40s %13.6e %13.6e\n",
                  b.name.c_str(), b.entries, b.failures, b.outside_pattern, b.worst_error,
                  at.c_str(), b.worst_analytic, b.worst_fd);
    out += line;
  }
  std::snprintf(line, sizeof line, "%d variables differenced, %d skipped (bounds closer than 2 h)\n",
                check.columns_checked, check.columns_skipped);
  out += line;
  return out;
}

}  // namespace footbench::ocp
