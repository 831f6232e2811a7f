// Test problems for the optimal-control machinery: an ODE xdot = f(x, u) on [0, T] transcribed
// by Radau-3 direct collocation (ocp/radau.hpp, Radau IIA, Hairer & Wanner 1996) into an Nlp, with
// the initial state fixed by variable bounds, some terminal states by equality rows, and the
// objective
//   time_weight T + int_0^T sum_c w_c u_c^2 dt  (quadrature h sum_j B_j, h = T/N).
// T is a variable (index 0) when the final time is free.
//
// Variables: [T], mesh states x_k (k = 0..N, nx each), collocation states x_{k,j} (j = 1..3),
// controls u_{k,j} (nu each). Rows: collocation h f_s(x_{k,j}, u_{k,j}) - sum_i C_{ij} x_{k,i,s}
// per (k, j, s); continuity x_{k+1,s} - sum_i D_i x_{k,i,s} per (k, s); terminal x_{N,s} = value.
// Exact Jacobian and Hessian from the dynamics' first and second derivatives (the problem's
// dynamics() and dynamics_hessian()); both are checked against finite differences by the tests.
#pragma once

#include <cmath>
#include <limits>
#include <numbers>
#include <span>
#include <utility>
#include <vector>

#include "ocp/nlp.hpp"
#include "ocp/radau.hpp"

namespace footbench::ocp::testing {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

class CollocatedOde : public Nlp {
 public:
  struct Setup {
    int nx = 0, nu = 0, intervals = 10;
    bool free_time = false;
    double fixed_time = 1.0;                    // T if not free
    double time_lower = 0.1, time_upper = 10;  // bounds of T if free
    double time_weight = 0;
    std::vector<double> control_weight;          // w_c, nu values
    std::vector<double> initial_state;           // nx values (fixed)
    std::vector<std::pair<int, double>> terminal;  // (state, value)
    std::vector<double> state_lower, state_upper, control_lower, control_upper;
  };

  explicit CollocatedOde(Setup s) : s_(std::move(s)), rc_(radau3()) {}

  // Layout.
  int time_index() const { return 0; }
  int offset() const { return s_.free_time ? 1 : 0; }
  int mesh(int k, int st) const { return offset() + k * s_.nx + st; }
  int collocation(int k, int j, int st) const {
    return offset() + (s_.intervals + 1) * s_.nx + (3 * k + j - 1) * s_.nx + st;
  }
  int state(int k, int i, int st) const { return i == 0 ? mesh(k, st) : collocation(k, i, st); }
  int control(int k, int j, int c) const {
    return offset() + (s_.intervals + 1) * s_.nx + 3 * s_.intervals * s_.nx +
           (3 * k + j - 1) * s_.nu + c;
  }
  double final_time(std::span<const double> x) const {
    return s_.free_time ? x[0] : s_.fixed_time;
  }
  // Time of collocation point (k, j).
  double time_at(std::span<const double> x, int k, int j) const {
    return (k + rc_.tau[static_cast<std::size_t>(j)]) * final_time(x) / s_.intervals;
  }
  const Setup& setup() const { return s_; }

  int num_variables() const override {
    return offset() + (s_.intervals + 1) * s_.nx + 3 * s_.intervals * (s_.nx + s_.nu);
  }
  int num_constraints() const override {
    return 3 * s_.intervals * s_.nx + s_.intervals * s_.nx + static_cast<int>(s_.terminal.size());
  }
  std::vector<Block> constraint_blocks() const override {
    const int coll = 3 * s_.intervals * s_.nx, cont = s_.intervals * s_.nx;
    return {{"collocation", 0, coll},
            {"continuity", coll, cont},
            {"terminal", coll + cont, static_cast<int>(s_.terminal.size())}};
  }
  std::vector<Block> variable_blocks() const override {
    std::vector<Block> b;
    if (s_.free_time) b.push_back({"T", 0, 1});
    b.push_back({"mesh states", mesh(0, 0), (s_.intervals + 1) * s_.nx});
    b.push_back({"collocation states", collocation(0, 1, 0), 3 * s_.intervals * s_.nx});
    b.push_back({"controls", control(0, 1, 0), 3 * s_.intervals * s_.nu});
    return b;
  }

  void variable_bounds(std::span<double> lo, std::span<double> hi) const override {
    if (s_.free_time) {
      lo[0] = s_.time_lower;
      hi[0] = s_.time_upper;
    }
    for (int k = 0; k < s_.intervals; ++k)
      for (int i = 0; i <= 3; ++i)
        for (int st = 0; st < s_.nx; ++st) {
          lo[idx(state(k, i, st))] = s_.state_lower[idx(st)];
          hi[idx(state(k, i, st))] = s_.state_upper[idx(st)];
        }
    for (int st = 0; st < s_.nx; ++st) {
      lo[idx(mesh(0, st))] = hi[idx(mesh(0, st))] = s_.initial_state[idx(st)];
      lo[idx(mesh(s_.intervals, st))] = s_.state_lower[idx(st)];
      hi[idx(mesh(s_.intervals, st))] = s_.state_upper[idx(st)];
    }
    for (int k = 0; k < s_.intervals; ++k)
      for (int j = 1; j <= 3; ++j)
        for (int c = 0; c < s_.nu; ++c) {
          lo[idx(control(k, j, c))] = s_.control_lower[idx(c)];
          hi[idx(control(k, j, c))] = s_.control_upper[idx(c)];
        }
  }
  void constraint_bounds(std::span<double> lo, std::span<double> hi) const override {
    std::fill(lo.begin(), lo.end(), 0.0);
    std::fill(hi.begin(), hi.end(), 0.0);
    const int first = 4 * s_.intervals * s_.nx;
    for (std::size_t t = 0; t < s_.terminal.size(); ++t)
      lo[idx(first) + t] = hi[idx(first) + t] = s_.terminal[t].second;
  }

  double objective(std::span<const double> x) override {
    const double h = final_time(x) / s_.intervals;
    double f = s_.time_weight * final_time(x);
    for (int k = 0; k < s_.intervals; ++k)
      for (int j = 1; j <= 3; ++j)
        for (int c = 0; c < s_.nu; ++c) {
          const double u = x[idx(control(k, j, c))];
          f += h * rc_.B(j) * s_.control_weight[idx(c)] * u * u;
        }
    return f;
  }
  void objective_gradient(std::span<const double> x, std::span<double> g) override {
    std::fill(g.begin(), g.end(), 0.0);
    const double h = final_time(x) / s_.intervals;
    if (s_.free_time) g[0] = s_.time_weight;
    for (int k = 0; k < s_.intervals; ++k)
      for (int j = 1; j <= 3; ++j)
        for (int c = 0; c < s_.nu; ++c) {
          const double u = x[idx(control(k, j, c))], w = rc_.B(j) * s_.control_weight[idx(c)];
          g[idx(control(k, j, c))] = 2 * h * w * u;
          if (s_.free_time) g[0] += w * u * u / s_.intervals;
        }
  }

  void constraints(std::span<const double> x, std::span<double> g) override {
    const double h = final_time(x) / s_.intervals;
    std::vector<double> f(idx(s_.nx)), fz(idx(s_.nx * nz()));
    int row = 0;
    for (int k = 0; k < s_.intervals; ++k)
      for (int j = 1; j <= 3; ++j) {
        point_dynamics(x, k, j, f, fz);
        for (int st = 0; st < s_.nx; ++st) {
          double r = h * f[idx(st)];
          for (int i = 0; i <= 3; ++i) r -= rc_.C(i, j) * x[idx(state(k, i, st))];
          g[idx(row++)] = r;
        }
      }
    for (int k = 0; k < s_.intervals; ++k)
      for (int st = 0; st < s_.nx; ++st) {
        double r = x[idx(mesh(k + 1, st))];
        for (int i = 0; i <= 3; ++i) r -= rc_.D(i) * x[idx(state(k, i, st))];
        g[idx(row++)] = r;
      }
    for (const auto& [st, value] : s_.terminal) g[idx(row++)] = x[idx(mesh(s_.intervals, st))];
  }

  SparsityPattern jacobian_pattern() const override {
    SparsityPattern p;
    walk_jacobian({}, &p, {});
    return p;
  }
  void jacobian_values(std::span<const double> x, std::span<double> values) override {
    walk_jacobian(x, nullptr, values);
  }

  bool has_hessian() const override { return true; }
  SparsityPattern hessian_pattern() const override {
    SparsityPattern p;
    walk_hessian({}, 0, {}, &p, {});
    return p;
  }
  void hessian_values(std::span<const double> x, double sigma, std::span<const double> lambda,
                      std::span<double> values) override {
    walk_hessian(x, sigma, lambda, nullptr, values);
  }

 protected:
  int nz() const { return s_.nx + s_.nu; }
  // f (nx) and df/dz (nx x nz, row-major, z = (x, u)) at a point.
  virtual void dynamics(std::span<const double> x, std::span<const double> u, std::span<double> f,
                        std::span<double> fz) const = 0;
  // sum_s lambda_s d2 f_s / dz2 (nz x nz, row-major).
  virtual void dynamics_hessian(std::span<const double> x, std::span<const double> u,
                                std::span<const double> lambda, std::span<double> hzz) const = 0;

  static std::size_t idx(int i) { return static_cast<std::size_t>(i); }

 private:
  // States and controls of point (k, j), gathered.
  void gather(std::span<const double> x, int k, int j, std::vector<double>& xs,
              std::vector<double>& us) const {
    xs.resize(idx(s_.nx));
    us.resize(idx(s_.nu));
    for (int st = 0; st < s_.nx; ++st) xs[idx(st)] = x[idx(collocation(k, j, st))];
    for (int c = 0; c < s_.nu; ++c) us[idx(c)] = x[idx(control(k, j, c))];
  }
  void point_dynamics(std::span<const double> x, int k, int j, std::vector<double>& f,
                      std::vector<double>& fz) const {
    std::vector<double> xs, us;
    gather(x, k, j, xs, us);
    dynamics(xs, us, f, fz);
  }

  // The Jacobian's pattern (p) or values (at x), in one order.
  void walk_jacobian(std::span<const double> x, SparsityPattern* p,
                     std::span<double> values) const {
    std::size_t e = 0;
    auto put = [&](int row, int col, double v) {
      if (p) p->add(row, col);
      else values[e++] = v;
    };
    const double h = p ? 0 : final_time(x) / s_.intervals;
    std::vector<double> f(idx(s_.nx)), fz(idx(s_.nx * nz()));
    int row = 0;
    for (int k = 0; k < s_.intervals; ++k)
      for (int j = 1; j <= 3; ++j) {
        if (!p) point_dynamics(x, k, j, f, fz);
        for (int st = 0; st < s_.nx; ++st, ++row) {
          if (s_.free_time) put(row, time_index(), f[idx(st)] / s_.intervals);
          for (int a = 0; a < nz(); ++a)
            put(row, a < s_.nx ? collocation(k, j, a) : control(k, j, a - s_.nx),
                h * fz[idx(st * nz() + a)]);
          for (int i = 0; i <= 3; ++i) put(row, state(k, i, st), -rc_.C(i, j));
        }
      }
    for (int k = 0; k < s_.intervals; ++k)
      for (int st = 0; st < s_.nx; ++st, ++row) {
        put(row, mesh(k + 1, st), 1.0);
        for (int i = 0; i <= 3; ++i)
          if (rc_.D(i) != 0) put(row, state(k, i, st), -rc_.D(i));
      }
    for (const auto& [st, value] : s_.terminal) put(row++, mesh(s_.intervals, st), 1.0);
  }

  // The Hessian's lower triangle: pattern (p) or values at (x, sigma, lambda), in one order.
  // Per point (k, j): (z_a, T) and (z_a, z_b), a >= b, z = (x_{k,j}, u_{k,j}); states come
  // before controls in the layout and T is variable 0, so these are all below the diagonal.
  void walk_hessian(std::span<const double> x, double sigma, std::span<const double> lambda,
                    SparsityPattern* p, std::span<double> values) const {
    std::size_t e = 0;
    auto put = [&](int row, int col, double v) {
      if (p) p->add(row, col);
      else values[e++] = v;
    };
    const int n_int = s_.intervals;
    const double h = p ? 0 : final_time(x) / n_int;
    std::vector<double> xs, us, f(idx(s_.nx)), fz(idx(s_.nx * nz())), hzz(idx(nz() * nz())),
        lam(idx(s_.nx));
    auto z_index = [&](int k, int j, int a) {
      return a < s_.nx ? collocation(k, j, a) : control(k, j, a - s_.nx);
    };
    for (int k = 0; k < n_int; ++k)
      for (int j = 1; j <= 3; ++j) {
        if (!p) {
          gather(x, k, j, xs, us);
          dynamics(xs, us, f, fz);
          for (int st = 0; st < s_.nx; ++st) lam[idx(st)] = lambda[idx((3 * k + j - 1) * s_.nx + st)];
          dynamics_hessian(xs, us, lam, hzz);
        }
        const double bw = rc_.B(j);
        for (int a = 0; a < nz(); ++a) {
          if (s_.free_time) {  // d2/dT dz_a: (1/N) sum_s lambda_s df_s/dz_a + objective part
            double v = 0;
            if (!p) {
              for (int st = 0; st < s_.nx; ++st) v += lam[idx(st)] * fz[idx(st * nz() + a)];
              v /= n_int;
              if (a >= s_.nx)
                v += sigma * 2 * bw * s_.control_weight[idx(a - s_.nx)] * us[idx(a - s_.nx)] / n_int;
            }
            put(z_index(k, j, a), time_index(), v);
          }
          for (int b = 0; b <= a; ++b) {
            double v = 0;
            if (!p) {
              v = h * hzz[idx(a * nz() + b)];
              if (a == b && a >= s_.nx) v += sigma * 2 * h * bw * s_.control_weight[idx(a - s_.nx)];
            }
            put(z_index(k, j, a), z_index(k, j, b), v);
          }
        }
      }
  }

  Setup s_;
  const CollocationScheme& rc_;
};

// x'' = u on [0, 1], x(0) = x'(0) = 0, x(1) = 1, x'(1) = 0, minimise int u^2. Optimum u = 6 - 12 t,
// x = 3 t^2 - 2 t^3, J = 12 (Euler-Lagrange: u'' = 0; the four boundary conditions fix u).
class DoubleIntegrator : public CollocatedOde {
 public:
  explicit DoubleIntegrator(int intervals) : CollocatedOde(make(intervals)) {}
  void starting_point(std::span<double> x) const override { std::fill(x.begin(), x.end(), 0.0); }

 protected:
  void dynamics(std::span<const double> x, std::span<const double> u, std::span<double> f,
                std::span<double> fz) const override {
    f[0] = x[1];
    f[1] = u[0];
    std::fill(fz.begin(), fz.end(), 0.0);
    fz[0 * 3 + 1] = 1;  // dx/dt = v
    fz[1 * 3 + 2] = 1;  // dv/dt = u
  }
  void dynamics_hessian(std::span<const double>, std::span<const double>, std::span<const double>,
                        std::span<double> hzz) const override {
    std::fill(hzz.begin(), hzz.end(), 0.0);
  }

 private:
  static Setup make(int intervals) {
    Setup s;
    s.nx = 2;
    s.nu = 1;
    s.intervals = intervals;
    s.fixed_time = 1;
    s.control_weight = {1};
    s.initial_state = {0, 0};
    s.terminal = {{0, 1.0}, {1, 0.0}};
    s.state_lower = {-kInf, -kInf};
    s.state_upper = {kInf, kInf};
    s.control_lower = {-kInf};
    s.control_upper = {kInf};
    return s;
  }
};

// Brachistochrone: a bead slides without friction from rest at the origin to (x_f, y_f), y
// downwards, gravity g. States (x, y, v), control theta (the direction of motion from the
// vertical): x' = v sin(theta), y' = v cos(theta), v' = g cos(theta); minimise T. The optimum is
// the cycloid x = r (phi - sin phi), y = r (1 - cos phi), phi = omega t, omega = sqrt(g / r), with
// theta = phi / 2 (tan theta = x'/y' = (1 - cos phi)/sin phi) and v = sqrt(2 g y); phi_f solves
// (phi - sin phi)/(1 - cos phi) = x_f / y_f, r = y_f / (1 - cos phi_f), T = phi_f / omega.
class Brachistochrone : public CollocatedOde {
 public:
  Brachistochrone(int intervals, double xf, double yf, double g)
      : CollocatedOde(make(intervals, xf, yf)), xf_(xf), yf_(yf), g_(g) {}

  struct Cycloid {
    double phi_f, r, omega, time;
  };
  Cycloid cycloid() const {
    // Bisection on (phi - sin phi)/(1 - cos phi) - x_f/y_f, increasing on (0, 2 pi).
    double a = 1e-6, b = 2 * std::numbers::pi - 1e-6;
    for (int it = 0; it < 200; ++it) {
      const double m = 0.5 * (a + b);
      ((m - std::sin(m)) / (1 - std::cos(m)) < xf_ / yf_ ? a : b) = m;
    }
    Cycloid c;
    c.phi_f = 0.5 * (a + b);
    c.r = yf_ / (1 - std::cos(c.phi_f));
    c.omega = std::sqrt(g_ / c.r);
    c.time = c.phi_f / c.omega;
    return c;
  }

  // Straight line at constant acceleration as a guess: T = 2 s, theta = atan(x_f / y_f).
  void starting_point(std::span<double> x) const override {
    const int n_int = setup().intervals;
    const double t_guess = 2.0, theta = std::atan2(xf_, yf_);
    const double speed_f = std::sqrt(2 * g_ * yf_);
    x[0] = t_guess;
    for (int k = 0; k < n_int; ++k)
      for (int i = 0; i <= 3; ++i) {
        const double s = (k + (i == 0 ? 0.0 : radau3().tau[static_cast<std::size_t>(i)])) / n_int;
        const double p = s * s;  // distance grows with t^2 at constant acceleration
        x[idx(state(k, i, 0))] = p * xf_;
        x[idx(state(k, i, 1))] = p * yf_;
        x[idx(state(k, i, 2))] = s * speed_f;
        if (i > 0) x[idx(control(k, i, 0))] = theta;
      }
    x[idx(mesh(n_int, 0))] = xf_;
    x[idx(mesh(n_int, 1))] = yf_;
    x[idx(mesh(n_int, 2))] = speed_f;
  }

 protected:
  void dynamics(std::span<const double> x, std::span<const double> u, std::span<double> f,
                std::span<double> fz) const override {
    const double v = x[2], s = std::sin(u[0]), c = std::cos(u[0]);
    f[0] = v * s;
    f[1] = v * c;
    f[2] = g_ * c;
    std::fill(fz.begin(), fz.end(), 0.0);  // z = (x, y, v, theta)
    fz[0 * 4 + 2] = s;
    fz[0 * 4 + 3] = v * c;
    fz[1 * 4 + 2] = c;
    fz[1 * 4 + 3] = -v * s;
    fz[2 * 4 + 3] = -g_ * s;
  }
  void dynamics_hessian(std::span<const double> x, std::span<const double> u,
                        std::span<const double> l, std::span<double> hzz) const override {
    const double v = x[2], s = std::sin(u[0]), c = std::cos(u[0]);
    std::fill(hzz.begin(), hzz.end(), 0.0);
    const double v_theta = l[0] * c - l[1] * s;
    hzz[2 * 4 + 3] = hzz[3 * 4 + 2] = v_theta;
    hzz[3 * 4 + 3] = -l[0] * v * s - l[1] * v * c - l[2] * g_ * c;
  }

 private:
  static Setup make(int intervals, double xf, double yf) {
    Setup s;
    s.nx = 3;
    s.nu = 1;
    s.intervals = intervals;
    s.free_time = true;
    s.time_lower = 0.1;
    s.time_upper = 10;
    s.time_weight = 1;
    s.control_weight = {0};
    s.initial_state = {0, 0, 0};
    s.terminal = {{0, xf}, {1, yf}};
    s.state_lower = {-kInf, -kInf, -kInf};
    s.state_upper = {kInf, kInf, kInf};
    // The heading from the vertical, towards +x: [0, pi]. (On [-pi, pi] L-BFGS found a local
    // optimum 0.05 s slower, with the first controls, where v = 0 makes them free, on the
    // mirror branch.)
    s.control_lower = {0.0};
    s.control_upper = {std::numbers::pi};
    return s;
  }
  double xf_, yf_, g_;
};

// Forwards every call to another problem; tests override what they change.
class ForwardingNlp : public Nlp {
 public:
  explicit ForwardingNlp(Nlp& inner) : inner_(inner) {}
  int num_variables() const override { return inner_.num_variables(); }
  int num_constraints() const override { return inner_.num_constraints(); }
  void variable_bounds(std::span<double> lo, std::span<double> hi) const override {
    inner_.variable_bounds(lo, hi);
  }
  void constraint_bounds(std::span<double> lo, std::span<double> hi) const override {
    inner_.constraint_bounds(lo, hi);
  }
  void starting_point(std::span<double> x) const override { inner_.starting_point(x); }
  void new_point(std::span<const double> x) override { inner_.new_point(x); }
  double objective(std::span<const double> x) override { return inner_.objective(x); }
  void objective_gradient(std::span<const double> x, std::span<double> g) override {
    inner_.objective_gradient(x, g);
  }
  void constraints(std::span<const double> x, std::span<double> g) override {
    inner_.constraints(x, g);
  }
  SparsityPattern jacobian_pattern() const override { return inner_.jacobian_pattern(); }
  void jacobian_values(std::span<const double> x, std::span<double> v) override {
    inner_.jacobian_values(x, v);
  }
  bool has_hessian() const override { return inner_.has_hessian(); }
  SparsityPattern hessian_pattern() const override { return inner_.hessian_pattern(); }
  void hessian_values(std::span<const double> x, double sigma, std::span<const double> lambda,
                      std::span<double> v) override {
    inner_.hessian_values(x, sigma, lambda, v);
  }
  bool on_iteration(const IterationInfo& info) override { return inner_.on_iteration(info); }
  std::vector<Block> constraint_blocks() const override { return inner_.constraint_blocks(); }
  std::vector<Block> variable_blocks() const override { return inner_.variable_blocks(); }

 protected:
  Nlp& inner_;
};

}  // namespace footbench::ocp::testing
