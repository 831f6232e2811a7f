#include "predict/gait_problem.hpp"

#include <algorithm>
#include <numbers>
#include <atomic>
#include <functional>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <stdexcept>
#include <thread>

#include <ceres/jet.h>

#include "io/input_error.hpp"
#include "multibody/kinematics.hpp"

namespace footbench {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// The limit torques (coordinate-moment indices `which`) at q [N m] and their derivatives in their
// coordinate [N m/rad], for the objective's limit-torque term. The point evaluation sums the same
// moments into the dynamics; this is the one place the objective evaluates them.
void limit_torques_at(const Model& m, const std::vector<int>& which, std::span<const double> q,
                      std::vector<double>& torque, std::vector<double>& torque_dq) {
  torque.resize(which.size());
  torque_dq.resize(which.size());
  for (std::size_t l = 0; l < which.size(); ++l) {
    const CoordinateMoment& cm = m.coordinate_moments[which[l]];
    const ceres::Jet<double, 1> t = coordinate_moment(cm.law, ceres::Jet<double, 1>(q[cm.coordinate], 0));
    torque[l] = t.a;
    torque_dq[l] = t.v[0];
  }
}
}  // namespace

// What one evaluation of the collocation points keeps.
struct GaitOcp::PointCache {
  struct Point {
    GaitPointValues values;
    GaitPointJacobian jacobian;
    std::vector<double> distance;                 // per distance constraint: squared [m^2]
    std::vector<std::vector<double>> distance_dq;  // per distance: d/dq per free coordinate it uses
    std::vector<double> limit_torque, limit_torque_dq;  // per limit torque [N m], d/dq
  };
  std::vector<Point> points;  // kCollocationDegree N, index point(k, j)
};

GaitOcp::GaitOcp(const Model& model, GaitOcpSettings settings)
    : model_(model), settings_(std::move(settings)), radau_(gait_collocation()) {
  N_ = settings_.mesh_intervals;
  if (N_ < 1) throw InputError(settings_.label, "mesh_intervals", std::to_string(N_), "must be >= 1");
  if (!(settings_.speed > 0)) throw InputError(settings_.label, "speed", std::to_string(settings_.speed), "must be > 0 m/s");
  for (const Body& b : model_.bodies) body_mass_ += b.is_frame ? 0.0 : b.mass;
  select_coordinates();
  derive_structure();
  lay_out_variables();
  lay_out_constraints();
  cache_ = std::make_unique<PointCache>();
  cache_->points.resize(static_cast<std::size_t>(kCollocationDegree * N_));
  objective_layout_ = {this,      &model_, &point_model_, scale_, free_slot_, arm_, limit_torques_,
                       body_mass_, nm_,    nq_,           na_};
  terms_ = make_objective_terms(settings_.weights, objective_layout_);
  x0_ = quasi_random_guess();
  if (settings_.differenced_hessian)
    hessian_ = std::make_unique<ocp::DifferencedHessian>(*this, hessian_recovery());
}

void GaitOcp::select_coordinates() {
  const Model& m = model_;
  free_slot_.assign(m.coordinates.size(), -1);
  for (std::size_t c = 0; c < m.coordinates.size(); ++c)
    if (!m.coordinates[c].locked) {
      free_slot_[c] = static_cast<int>(free_.size());
      free_.push_back(static_cast<int>(c));
    }
  for (std::size_t a = 0; a < m.actuators.size(); ++a)
    if (!m.coordinates[m.actuators[a].coordinate].locked) actuators_.push_back(static_cast<int>(a));
  nq_ = static_cast<int>(free_.size());
  nm_ = static_cast<int>(m.muscles.size());
  na_ = static_cast<int>(actuators_.size());
  nd_ = static_cast<int>(settings_.distances.size());
  symmetry_ = classify_symmetry(m, settings_.bounds.forward_coordinate);
  bounds_ = coordinate_bounds(m, settings_.bounds);
  point_model_ = make_gait_point_model(m, settings_.metabolic_smoothing);
  if (m.coordinate_index(settings_.bounds.forward_coordinate) < 0 ||
      m.coordinates[m.coordinate_index(settings_.bounds.forward_coordinate)].locked)
    throw InputError(m.file, "coordinates", settings_.bounds.forward_coordinate,
                     "the forward coordinate of the gait problem must exist and be free");
  // Arm coordinates: actuated limb coordinates (their accelerations are a slack term).
  arm_.assign(nq_, 0);
  for (int a : actuators_) {
    const int c = m.actuators[a].coordinate;
    if (symmetry_.kind[c] == Symmetry::kSwap) arm_[free_slot_[c]] = 1;
  }
  for (std::size_t i = 0; i < m.coordinate_moments.size(); ++i) {
    const CoordinateMoment& cm = m.coordinate_moments[i];
    if (cm.in_gait && cm.law_spec.name == "CoordinateLimitTorque" && free_slot_[cm.coordinate] >= 0)
      limit_torques_.push_back(static_cast<int>(i));
  }
}

void GaitOcp::derive_structure() {
  const Model& m = model_;
  // Coordinates that share a kinematic chain, and the muscles' spans.
  auto moves = [&](int j, int c) {  // does coordinate j move the body of coordinate c's joint?
    const int body = m.joints[m.coordinates[c].joint].child;
    const std::vector<int>& bc = m.body_coordinates[body];
    return std::find(bc.begin(), bc.end(), j) != bc.end();
  };
  related_.assign(nq_, {});
  for (int a = 0; a < nq_; ++a)
    for (int b = 0; b < nq_; ++b)
      if (moves(free_[a], free_[b]) || moves(free_[b], free_[a])) related_[a].push_back(b);
  const std::vector<int>& no_moment = point_model_.all.no_muscle_moment_coordinates;
  dyn_muscles_.assign(nq_, {});
  muscle_free_span_.assign(nm_, {});
  for (int i = 0; i < nm_; ++i)
    for (int c : point_model_.muscle_span[i]) {
      const int f = free_slot_[c];
      if (f < 0) continue;
      muscle_free_span_[i].push_back(f);
      if (std::find(no_moment.begin(), no_moment.end(), c) == no_moment.end()) dyn_muscles_[f].push_back(i);
    }
  // Ligament and fascia spans join the chains' pattern (they are within a chain already).
  fixed_activation_.assign(nm_, 0);
  for (const std::string& name : settings_.fixed_activation_muscles) {
    const int i = m.muscle_index(name);
    if (i < 0) throw InputError(settings_.label, "fixed_activation", "\"" + name + "\"", "no muscle of that name in " + m.file);
    fixed_activation_[i] = 1;
  }
  for (const DistanceConstraint& d : settings_.distances) {
    const int b1 = m.body_index(d.body1), b2 = m.body_index(d.body2);
    if (b1 < 0 || b2 < 0)
      throw InputError(settings_.label, "distances", d.body1 + " - " + d.body2, "no such body in " + m.file);
    if (!(d.lower >= 0 && d.upper > d.lower))
      throw InputError(settings_.label, "distances", d.body1 + " - " + d.body2, "bounds must satisfy 0 <= lower < upper");
    distance_bodies_.push_back({b1, b2});
    std::set<int> cs;
    for (int b : {b1, b2})
      for (int c : m.body_coordinates[b])
        if (free_slot_[c] >= 0) cs.insert(free_slot_[c]);
    distance_coords_.emplace_back(cs.begin(), cs.end());
  }
}

void GaitOcp::lay_out_variables() {
  // t_f, then the blocks of variable_layout().
  int o = 1;
  for (const VariableBlock& b : variable_layout()) {
    this->*b.offset = o;
    o += b.per_mesh_point * (N_ + 1) + b.per_interval * N_;
  }
  n_vars_ = o;
  scale_.assign(n_vars_, 1.0);
  for (int k = 0; k <= N_; ++k) {
    for (int i = 0; i < nm_; ++i) scale_[i_f(i, k)] = settings_.tendon_force_scale;
    for (int c = 0; c < nq_; ++c) {
      scale_[i_q(c, k)] = bounds_[free_[c]].q_scale;
      scale_[i_qd(c, k)] = bounds_[free_[c]].qdot_scale;
    }
    if (k == N_) continue;
    for (int i = 0; i < nm_; ++i) scale_[i_va(i, k)] = settings_.activation_rate_scale;
    for (int j = 1; j <= kCollocationDegree; ++j) {
      for (int i = 0; i < nm_; ++i) {
        scale_[i_fc(i, k, j)] = settings_.tendon_force_scale;
        scale_[i_df(i, k, j)] = settings_.tendon_rate_scale;
      }
      for (int c = 0; c < nq_; ++c) {
        scale_[i_qc(c, k, j)] = bounds_[free_[c]].q_scale;
        scale_[i_qdc(c, k, j)] = bounds_[free_[c]].qdot_scale;
        scale_[i_qdd(c, k, j)] = bounds_[free_[c]].qddot_scale;
      }
    }
  }
}

void GaitOcp::lay_out_constraints() {
  // Per point: 2 nm collocations (a, fT), 2 nq (q, qdot), na (a_act), nq dynamics, nm Hill, 2 nm
  // activation-rate inequalities, the distances; per interval also the continuity rows.
  rows_per_point_ = 5 * nm_ + 3 * nq_ + na_ + nd_;
  rows_per_interval_ = kCollocationDegree * rows_per_point_ + 2 * nm_ + 2 * nq_ + na_;
  off_sym_ = N_ * rows_per_interval_;
  int sym = 0;
  for (int c : free_) sym += symmetry_.kind[c] == Symmetry::kForward ? 1 : 2;
  sym += 2 * nm_ + na_;
  row_speed_ = off_sym_ + sym;
  n_cons_ = row_speed_ + 1;
}

GaitOcp::~GaitOcp() = default;

int GaitOcp::num_inequalities() const { return N_ * kCollocationDegree * (2 * nm_ + nd_); }
int GaitOcp::num_equalities() const { return n_cons_ - num_inequalities(); }

void GaitOcp::variable_bounds(std::span<double> lo, std::span<double> hi) const {
  const Model& m = model_;
  auto set = [&](int v, double l, double h) {
    lo[v] = l / scale_of(v);
    hi[v] = h / scale_of(v);
  };
  set(i_tf(), settings_.final_time_lower, settings_.final_time_upper / 2);
  for (int k = 0; k <= N_; ++k) {
    for (int i = 0; i < nm_; ++i) {
      const double a_hi = fixed_activation_[i] ? settings_.activation_lower : settings_.activation_upper;
      set(i_a(i, k), settings_.activation_lower, a_hi);
      set(i_f(i, k), 0.0, settings_.tendon_force_upper);
      if (k < N_) {
        const double tau_a = m.muscles[i].activation.activation, tau_d = m.muscles[i].activation.deactivation;
        if (fixed_activation_[i])
          set(i_va(i, k), 0.0, 0.0);
        else
          set(i_va(i, k), -1.0 / tau_d, 1.0 / tau_a);
        for (int j = 1; j <= kCollocationDegree; ++j) {
          set(i_ac(i, k, j), settings_.activation_lower, a_hi);
          set(i_fc(i, k, j), 0.0, settings_.tendon_force_upper);
          set(i_df(i, k, j), -settings_.tendon_rate_bound, settings_.tendon_rate_bound);
        }
      }
    }
    for (int c = 0; c < nq_; ++c) {
      const OcpCoordinateBounds& b = bounds_[free_[c]];
      set(i_q(c, k), b.q_lo, b.q_hi);
      set(i_qd(c, k), b.qdot_lo, b.qdot_hi);
      if (k < N_)
        for (int j = 1; j <= kCollocationDegree; ++j) {
          set(i_qc(c, k, j), b.q_lo, b.q_hi);
          set(i_qdc(c, k, j), b.qdot_lo, b.qdot_hi);
          set(i_qdd(c, k, j), b.qddot_lo, b.qddot_hi);
        }
    }
    for (int a = 0; a < na_; ++a) {
      const CoordinateActuator& act = m.actuators[actuators_[a]];
      set(i_aa(a, k), act.min_control, act.max_control);
      if (k < N_) {
        set(i_ea(a, k), act.min_control, act.max_control);
        for (int j = 1; j <= kCollocationDegree; ++j) set(i_aac(a, k, j), act.min_control, act.max_control);
      }
    }
  }
  // The forward coordinate starts at 0.
  const int tx = free_slot_[m.coordinate_index(settings_.bounds.forward_coordinate)];
  lo[i_q(tx, 0)] = hi[i_q(tx, 0)] = 0.0;
}

void GaitOcp::constraint_bounds(std::span<double> lo, std::span<double> hi) const {
  std::fill(lo.begin(), lo.end(), 0.0);
  std::fill(hi.begin(), hi.end(), 0.0);
  for (int k = 0; k < N_; ++k)
    for (int j = 1; j <= kCollocationDegree; ++j) {
      const int r0 = k * rows_per_interval_ + (j - 1) * rows_per_point_ + 3 * nm_ + 3 * nq_ + na_;
      for (int i = 0; i < nm_; ++i) {
        lo[r0 + i] = 0.0;  // v_A + a / tau_deact >= 0
        hi[r0 + i] = kInf;
        lo[r0 + nm_ + i] = -kInf;  // v_A + a / tau_act <= 1 / tau_act
        hi[r0 + nm_ + i] = 1.0 / model_.muscles[i].activation.activation;
      }
      for (int d = 0; d < nd_; ++d) {
        lo[r0 + 2 * nm_ + d] = settings_.distances[d].lower * settings_.distances[d].lower;
        hi[r0 + 2 * nm_ + d] = settings_.distances[d].upper * settings_.distances[d].upper;
      }
    }
}

void GaitOcp::starting_point(std::span<double> x) const { std::copy(x0_.begin(), x0_.end(), x.begin()); }

void GaitOcp::set_starting_point(std::vector<double> x) {
  if (static_cast<int>(x.size()) != n_vars_)
    throw std::invalid_argument("gait problem: a starting point of " + std::to_string(x.size()) +
                                " values for " + std::to_string(n_vars_) + " variables");
  x0_ = std::move(x);
}

double GaitOcp::quasi_random_final_time(double v) {
  // PS getGuess_QR_opti.m: speeds 0.73 .. 4.93 (43 values, step 0.1) with t_f 0.70 .. 0.35.
  for (int i = 0; i < 43; ++i) {
    const double vi = 0.73 + 0.1 * i;
    const double ti = 0.70 - 0.35 / 42.0 * i;
    if (vi == v || vi > v) return std::max(0.15, ti);
  }
  return std::max(0.15, -0.1750 * v + 0.8277);
}

std::vector<double> GaitOcp::quasi_random_guess() const {
  const Model& m = model_;
  std::vector<double> x(n_vars_, 0.0);
  const double tf = quasi_random_final_time(settings_.speed), v = settings_.speed;
  const int tx = free_slot_[m.coordinate_index(settings_.bounds.forward_coordinate)];
  const int ty_model = m.coordinate_index(settings_.bounds.vertical_coordinate);
  const int ty = ty_model >= 0 ? free_slot_[ty_model] : -1;
  const double h_pelvis = settings_.bounds.pelvis_height_guess > 0 ? settings_.bounds.pelvis_height_guess
                                                                   : pelvis_height_rule(m);
  x[i_tf()] = tf;
  std::vector<std::vector<double>> q(N_ + 1, std::vector<double>(nq_, 0.0)), qd = q;
  for (int k = 0; k < N_; ++k) {
    q[k][tx] = k * tf * v / (N_ - 1 > 0 ? N_ - 1 : 1);
    if (ty >= 0) q[k][ty] = h_pelvis;
    qd[k][tx] = v;
  }
  // Mesh point N from the symmetry map of mesh point 0.
  for (int c = 0; c < nq_; ++c) {
    const int mc = free_[c];
    const int p = free_slot_[symmetry_.partner[mc]];
    switch (symmetry_.kind[mc]) {
      case Symmetry::kSwap:
      case Symmetry::kSame:
        q[N_][c] = q[0][p < 0 ? c : p];
        qd[N_][c] = settings_.guess_velocity_quirk ? q[0][p < 0 ? c : p] : qd[0][p < 0 ? c : p];
        break;
      case Symmetry::kOpposite:
        q[N_][c] = -q[0][c];
        qd[N_][c] = -qd[0][c];
        break;
      case Symmetry::kForward:
        q[N_][c] = q[N_ - 1][c] + tf * v / (N_ - 1 > 0 ? N_ - 1 : 1);
        qd[N_][c] = settings_.guess_velocity_quirk ? q[0][c] : qd[0][c];
        break;
    }
  }
  for (int k = 0; k <= N_; ++k) {
    for (int i = 0; i < nm_; ++i) {
      x[i_a(i, k)] = 0.1;
      x[i_f(i, k)] = 0.1;
    }
    for (int c = 0; c < nq_; ++c) {
      x[i_q(c, k)] = q[k][c];
      x[i_qd(c, k)] = qd[k][c];
    }
    for (int a = 0; a < na_; ++a) x[i_aa(a, k)] = 0.1;
    if (k == N_) continue;
    for (int i = 0; i < nm_; ++i) x[i_va(i, k)] = 0.01;
    for (int a = 0; a < na_; ++a) x[i_ea(a, k)] = 0.1;
    for (int j = 1; j <= kCollocationDegree; ++j) {
      for (int i = 0; i < nm_; ++i) {
        x[i_ac(i, k, j)] = 0.1;
        x[i_fc(i, k, j)] = 0.1;
        x[i_df(i, k, j)] = 0.01;
      }
      for (int c = 0; c < nq_; ++c) {
        x[i_qc(c, k, j)] = q[k][c];
        x[i_qdc(c, k, j)] = qd[k][c];
        x[i_qdd(c, k, j)] = 0.0;
      }
      for (int a = 0; a < na_; ++a) x[i_aac(a, k, j)] = 0.1;
    }
  }
  for (int v_i = 0; v_i < n_vars_; ++v_i) x[v_i] /= scale_of(v_i);
  return x;
}

std::vector<double> GaitOcp::antiphase_guess(double amplitude) const {
  // The quasi-random guess with the hips swinging in antiphase over the half cycle:
  //   hip_flexion_r = A cos(pi t / t_f),  hip_flexion_l = -A cos(pi t / t_f),
  // which meets the swap symmetry (hip_l(t_f) = A = hip_r(0)). From PredSim's guess, where both
  // legs are identical, the NLP (symmetric under left-right exchange) keeps every iterate
  // symmetric and converges to a two-legged hop; this one starts a walk.
  std::vector<double> x = quasi_random_guess();
  const Model& m = model_;
  const double tf = x[i_tf()] * scale_of(i_tf());
  const std::pair<const char*, double> hips[] = {{"hip_flexion_r", 1.0}, {"hip_flexion_l", -1.0}};
  for (const auto& [name, sign] : hips) {
    const int mc = m.coordinate_index(name);
    if (mc < 0 || free_slot_[mc] < 0) continue;
    const int c = free_slot_[mc];
    const double w = std::numbers::pi / tf;
    for (int k = 0; k <= N_; ++k)
      for (int i = 0; i <= (k < N_ ? kCollocationDegree : 0); ++i) {
        const double t = tf * (k + radau_.tau[static_cast<std::size_t>(i)]) / N_;
        const int iq = i_q_at(c, k, i), iqd = i_qd_at(c, k, i);
        x[iq] = sign * amplitude * std::cos(w * t) / scale_of(iq);
        x[iqd] = -sign * amplitude * w * std::sin(w * t) / scale_of(iqd);
        if (i > 0) x[i_qdd(c, k, i)] = -sign * amplitude * w * w * std::cos(w * t) / scale_of(i_qdd(c, k, i));
      }
  }
  return x;
}

GaitPointInput GaitOcp::point_input(std::span<const double> x, int k, int j,
                                    std::vector<double>& s) const {
  const Model& m = model_;
  const std::size_t n = m.coordinates.size(), nm = m.muscles.size(), na = m.actuators.size();
  s.assign(3 * n + 3 * nm + na, 0.0);
  double* q = s.data();
  double* qd = q + n;
  double* qdd = qd + n;
  double* fT = qdd + n;
  double* dfT = fT + nm;
  double* a = dfT + nm;
  double* aa = a + nm;
  for (std::size_t c = 0; c < n; ++c) q[c] = m.coordinates[c].default_value;
  for (int c = 0; c < nq_; ++c) {
    const int mc = free_[c];
    q[mc] = x[i_qc(c, k, j)] * scale_of(i_qc(c, k, j));
    qd[mc] = x[i_qdc(c, k, j)] * scale_of(i_qdc(c, k, j));
    qdd[mc] = x[i_qdd(c, k, j)] * scale_of(i_qdd(c, k, j));
  }
  for (int i = 0; i < nm_; ++i) {
    fT[i] = x[i_fc(i, k, j)] * scale_of(i_fc(i, k, j));
    dfT[i] = x[i_df(i, k, j)] * scale_of(i_df(i, k, j));
    a[i] = x[i_ac(i, k, j)];
  }
  for (int i = 0; i < na_; ++i) aa[actuators_[i]] = x[i_aac(i, k, j)];
  return {std::span<const double>(q, n),       std::span<const double>(qd, n),
          std::span<const double>(qdd, n),     std::span<const double>(fT, nm),
          std::span<const double>(dfT, nm),    std::span<const double>(a, nm),
          std::span<const double>(aa, na)};
}

void GaitOcp::new_point(std::span<const double> x) {
  x_cached_.assign(x.begin(), x.end());
  values_ok_ = jacobian_ok_ = false;
}

void GaitOcp::evaluate_points(std::span<const double> x, bool jacobian) {
  if (x_cached_.size() != x.size() || !std::equal(x.begin(), x.end(), x_cached_.begin())) new_point(x);
  if (jacobian ? jacobian_ok_ : values_ok_) return;
  const Model& m = model_;
  const int points = kCollocationDegree * N_;
  std::atomic<int> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&] {
    auto ws = make_gait_point_workspace();
    std::vector<double> store;
    Kinematics<double> kin;
    for (int p = next++; p < points; p = next++) {
      try {
        const int k = p / kCollocationDegree, j = p % kCollocationDegree + 1;
        PointCache::Point& pt = cache_->points[p];
        const GaitPointInput in = point_input(x, k, j, store);
        if (jacobian)
          evaluate_gait_point_jacobian(point_model_, in, pt.values, pt.jacobian, *ws);
        else
          evaluate_gait_point(point_model_, in, pt.values, *ws);
        // Distances between body origins in the ground x-z plane (squared) and d/dq.
        calc_kinematics(m, in.q, kin);
        pt.distance.assign(nd_, 0.0);
        pt.distance_dq.assign(nd_, {});
        for (int d = 0; d < nd_; ++d) {
          const auto [b1, b2] = distance_bodies_[d];
          const Vec3 p1 = kin.X_W[b1].p_W_B, p2 = kin.X_W[b2].p_W_B, dp = p1 - p2;
          pt.distance[d] = dp.x() * dp.x() + dp.z() * dp.z();
          if (!jacobian) continue;
          for (int f : distance_coords_[d]) {
            const int c = free_[f];
            Vec3 dd = Vec3::Zero();
            const auto& bc1 = m.body_coordinates[b1];
            const auto& bc2 = m.body_coordinates[b2];
            if (std::find(bc1.begin(), bc1.end(), c) != bc1.end()) dd += point_jacobian(kin, c, p1);
            if (std::find(bc2.begin(), bc2.end(), c) != bc2.end()) dd -= point_jacobian(kin, c, p2);
            pt.distance_dq[d].push_back(2 * dp.x() * dd.x() + 2 * dp.z() * dd.z());
          }
        }
        limit_torques_at(m, limit_torques_, in.q, pt.limit_torque, pt.limit_torque_dq);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
      }
    }
  };
  int threads = settings_.threads > 0 ? settings_.threads : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::max(1, std::min(threads, points));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (error) {
    try {
      std::rethrow_exception(error);
    } catch (const std::exception& e) {
      throw ocp::EvaluationError(std::string("gait point: ") + e.what());
    }
  }
  values_ok_ = true;
  if (jacobian) jacobian_ok_ = true;
}

// ---- objective -------------------------------------------------------------------------------

double GaitOcp::distance_walked(std::span<const double> x) const {
  const int tx = free_slot_[model_.coordinate_index(settings_.bounds.forward_coordinate)];
  return (x[i_q(tx, N_)] - x[i_q(tx, 0)]) * scale_of(i_q(tx, 0));
}

ObjectivePoint GaitOcp::objective_point(std::span<const double> x, int k, int j, double h, double d,
                                        bool jacobian) const {
  const PointCache::Point& pt = cache_->points[point(k, j)];
  return {objective_layout_, x, k, j, h * radau_.B[j] / d, pt.values,
          jacobian ? &pt.jacobian : nullptr, pt.limit_torque, pt.limit_torque_dq};
}

ObjectiveTerms GaitOcp::objective_terms(std::span<const double> x) {
  evaluate_points(x, false);
  ObjectiveTerms t;
  for (const auto& term : terms_) t.terms.push_back({term->name(), 0.0});
  const double h = x[i_tf()] / N_, d = distance_walked(x);
  for (int k = 0; k < N_; ++k)
    for (int j = 1; j <= kCollocationDegree; ++j) {
      const ObjectivePoint p = objective_point(x, k, j, h, d, false);
      for (std::size_t i = 0; i < terms_.size(); ++i) t.terms[i].value += terms_[i]->value(p);
    }
  return t;
}

double GaitOcp::objective(std::span<const double> x) { return objective_terms(x).total(); }

void GaitOcp::objective_gradient(std::span<const double> x, std::span<double> g) {
  evaluate_points(x, true);
  std::fill(g.begin(), g.end(), 0.0);
  const double J = objective_terms(x).total();
  const int tx = free_slot_[model_.coordinate_index(settings_.bounds.forward_coordinate)];
  const double tf = x[i_tf()], h = tf / N_;
  const double s_tx = scale_of(i_q(tx, 0));
  const double d = distance_walked(x);
  // J = (h / d) sum B L: through t_f and d.
  g[i_tf()] += J / tf;
  g[i_q(tx, N_)] += -J / d * s_tx;
  g[i_q(tx, 0)] += J / d * s_tx;
  // Through the points' variables, point by point, each entry summed in the terms' order.
  for (int k = 0; k < N_; ++k)
    for (int j = 1; j <= kCollocationDegree; ++j) {
      const ObjectivePoint p = objective_point(x, k, j, h, d, true);
      for (const auto& term : terms_) term->add_gradient(p, g);
    }
}

void GaitOcp::term_gradient(std::span<const double> x, int term, std::span<double> g) {
  evaluate_points(x, true);
  std::fill(g.begin(), g.end(), 0.0);
  const double h = x[i_tf()] / N_, d = distance_walked(x);
  for (int k = 0; k < N_; ++k)
    for (int j = 1; j <= kCollocationDegree; ++j)
      terms_.at(static_cast<std::size_t>(term))->add_gradient(objective_point(x, k, j, h, d, true), g);
}

// ---- constraints -----------------------------------------------------------------------------

void GaitOcp::constraints(std::span<const double> x, std::span<double> g) {
  evaluate_points(x, false);
  const Model& m = model_;
  const Eigen::MatrixXd& C = radau_.C;
  const double tf = x[i_tf()], h = tf / N_;
  for (int k = 0; k < N_; ++k) {
    for (int j = 1; j <= kCollocationDegree; ++j) {
      const PointCache::Point& pt = cache_->points[point(k, j)];
      int r = k * rows_per_interval_ + (j - 1) * rows_per_point_;
      for (int i = 0; i < nm_; ++i) {  // activation collocation
        double s = h * x[i_va(i, k)] * scale_of(i_va(i, k));
        for (int p = 0; p <= kCollocationDegree; ++p) s -= C(p, j) * x[i_a_at(i, k, p)];
        g[r++] = s;
      }
      for (int i = 0; i < nm_; ++i) {  // tendon force collocation, / 5
        double s = h * x[i_df(i, k, j)] * scale_of(i_df(i, k, j));
        for (int p = 0; p <= kCollocationDegree; ++p) s -= C(p, j) * x[i_f_at(i, k, p)] * scale_of(i_f(i, k));
        g[r++] = s / settings_.tendon_force_scale;
      }
      for (int c = 0; c < nq_; ++c) {  // position collocation, / s_q
        const double sq = scale_of(i_q(c, k));
        double s = h * x[i_qdc(c, k, j)] * scale_of(i_qdc(c, k, j));
        for (int p = 0; p <= kCollocationDegree; ++p) s -= C(p, j) * x[i_q_at(c, k, p)] * sq;
        g[r++] = s / sq;
      }
      for (int c = 0; c < nq_; ++c) {  // velocity collocation, / s_qdot
        const double sv = scale_of(i_qd(c, k));
        double s = h * x[i_qdd(c, k, j)] * scale_of(i_qdd(c, k, j));
        for (int p = 0; p <= kCollocationDegree; ++p) s -= C(p, j) * x[i_qd_at(c, k, p)] * sv;
        g[r++] = s / sv;
      }
      for (int a = 0; a < na_; ++a) {  // actuator activation collocation
        const double tau = m.actuators[actuators_[a]].activation_time;
        double s = h * (x[i_ea(a, k)] - x[i_aac(a, k, j)]) / tau;
        for (int p = 0; p <= kCollocationDegree; ++p) s -= C(p, j) * x[i_aa_at(a, k, p)];
        g[r++] = s;
      }
      for (int c = 0; c < nq_; ++c) g[r++] = pt.values.dynamics[free_[c]];
      for (int i = 0; i < nm_; ++i) g[r++] = pt.values.hill[i];
      for (int i = 0; i < nm_; ++i)
        g[r++] = x[i_va(i, k)] * scale_of(i_va(i, k)) + x[i_ac(i, k, j)] / m.muscles[i].activation.deactivation;
      for (int i = 0; i < nm_; ++i)
        g[r++] = x[i_va(i, k)] * scale_of(i_va(i, k)) + x[i_ac(i, k, j)] / m.muscles[i].activation.activation;
      for (int d = 0; d < nd_; ++d) g[r++] = pt.distance[d];
    }
    int r = k * rows_per_interval_ + kCollocationDegree * rows_per_point_;  // continuity (scaled)
    for (int i = 0; i < nm_; ++i) g[r++] = x[i_a(i, k + 1)] - x[i_ac(i, k, kCollocationDegree)];
    for (int i = 0; i < nm_; ++i) g[r++] = x[i_f(i, k + 1)] - x[i_fc(i, k, kCollocationDegree)];
    for (int c = 0; c < nq_; ++c) g[r++] = x[i_q(c, k + 1)] - x[i_qc(c, k, kCollocationDegree)];
    for (int c = 0; c < nq_; ++c) g[r++] = x[i_qd(c, k + 1)] - x[i_qdc(c, k, kCollocationDegree)];
    for (int a = 0; a < na_; ++a) g[r++] = x[i_aa(a, k + 1)] - x[i_aac(a, k, kCollocationDegree)];
  }
  // Symmetry (scaled): q rows, then qdot rows, muscles, actuators.
  int r = off_sym_;
  for (int pass = 0; pass < 2; ++pass)
    for (int c = 0; c < nq_; ++c) {
      const int mc = free_[c];
      const Symmetry kind = symmetry_.kind[mc];
      if (pass == 0 && kind == Symmetry::kForward) continue;
      auto v = [&](int cc, int k) { return pass == 0 ? x[i_q(cc, k)] : x[i_qd(cc, k)]; };
      const int p = free_slot_[symmetry_.partner[mc]];
      switch (kind) {
        case Symmetry::kSwap: g[r++] = v(p, N_) - v(c, 0); break;
        case Symmetry::kSame:
        case Symmetry::kForward: g[r++] = v(c, N_) - v(c, 0); break;
        case Symmetry::kOpposite: g[r++] = v(c, N_) + v(c, 0); break;
      }
    }
  for (int i = 0; i < nm_; ++i) g[r++] = x[i_a(i, N_)] - x[i_a(symmetry_.muscle_partner[i], 0)];
  for (int i = 0; i < nm_; ++i) g[r++] = x[i_f(i, N_)] - x[i_f(symmetry_.muscle_partner[i], 0)];
  for (int a = 0; a < na_; ++a) {
    const int pa = symmetry_.actuator_partner[actuators_[a]];
    const auto it = std::find(actuators_.begin(), actuators_.end(), pa);
    const int pl = it == actuators_.end() ? a : static_cast<int>(it - actuators_.begin());
    g[r++] = x[i_aa(a, N_)] - x[i_aa(pl, 0)];
  }
  // Average speed.
  const int tx = free_slot_[m.coordinate_index(settings_.bounds.forward_coordinate)];
  g[row_speed_] = (x[i_q(tx, N_)] - x[i_q(tx, 0)]) * scale_of(i_q(tx, 0)) / tf - settings_.speed;
}

// The Jacobian, row by row, in one fixed order: emit(row, col, value) is called for the same
// (row, col) sequence whether the values are wanted or not (the pattern depends only on the
// structure).
template <typename Emit>
void GaitOcp::walk_jacobian(Emit& emit, std::span<const double> x) const {
  for (int k = 0; k < N_; ++k) {
    for (int j = 1; j <= kCollocationDegree; ++j) {
      walk_collocation_rows(emit, x, k, j);
      walk_point_rows(emit, x, k, j);
    }
    int r = k * rows_per_interval_ + kCollocationDegree * rows_per_point_;
    auto continuity = [&](int next, int end) {
      emit(r, next, 1.0);
      emit(r, end, -1.0);
      ++r;
    };
    for (int i = 0; i < nm_; ++i) continuity(i_a(i, k + 1), i_ac(i, k, kCollocationDegree));
    for (int i = 0; i < nm_; ++i) continuity(i_f(i, k + 1), i_fc(i, k, kCollocationDegree));
    for (int c = 0; c < nq_; ++c) continuity(i_q(c, k + 1), i_qc(c, k, kCollocationDegree));
    for (int c = 0; c < nq_; ++c) continuity(i_qd(c, k + 1), i_qdc(c, k, kCollocationDegree));
    for (int a = 0; a < na_; ++a) continuity(i_aa(a, k + 1), i_aac(a, k, kCollocationDegree));
  }
  walk_cycle_rows(emit, x);
}

// The five collocations of point (k, j): rows from its first.
template <typename Emit>
void GaitOcp::walk_collocation_rows(Emit& emit, std::span<const double> x, int k, int j) const {
  const Eigen::MatrixXd& C = radau_.C;
  const bool values = !x.empty();
  const double tf = values ? x[i_tf()] : 1.0, h = tf / N_;
  auto X = [&](int v) { return values ? x[v] : 0.0; };
  int r = k * rows_per_interval_ + (j - 1) * rows_per_point_;
  for (int i = 0; i < nm_; ++i, ++r) {
    const double sv = scale_of(i_va(i, k));
    emit(r, i_tf(), X(i_va(i, k)) * sv / N_);
    emit(r, i_va(i, k), h * sv);
    for (int p = 0; p <= kCollocationDegree; ++p) emit(r, i_a_at(i, k, p), -C(p, j));
  }
  for (int i = 0; i < nm_; ++i, ++r) {
    const double sd = scale_of(i_df(i, k, j)), sf = settings_.tendon_force_scale;
    emit(r, i_tf(), X(i_df(i, k, j)) * sd / N_ / sf);
    emit(r, i_df(i, k, j), h * sd / sf);
    for (int p = 0; p <= kCollocationDegree; ++p) emit(r, i_f_at(i, k, p), -C(p, j) * scale_of(i_f(i, k)) / sf);
  }
  for (int c = 0; c < nq_; ++c, ++r) {
    const double sq = scale_of(i_q(c, k)), sv = scale_of(i_qdc(c, k, j));
    emit(r, i_tf(), X(i_qdc(c, k, j)) * sv / N_ / sq);
    emit(r, i_qdc(c, k, j), h * sv / sq);
    for (int p = 0; p <= kCollocationDegree; ++p) emit(r, i_q_at(c, k, p), -C(p, j));
  }
  for (int c = 0; c < nq_; ++c, ++r) {
    const double sv = scale_of(i_qd(c, k)), sa = scale_of(i_qdd(c, k, j));
    emit(r, i_tf(), X(i_qdd(c, k, j)) * sa / N_ / sv);
    emit(r, i_qdd(c, k, j), h * sa / sv);
    for (int p = 0; p <= kCollocationDegree; ++p) emit(r, i_qd_at(c, k, p), -C(p, j));
  }
  for (int a = 0; a < na_; ++a, ++r) {
    const double tau = model_.actuators[actuators_[a]].activation_time;
    emit(r, i_tf(), (X(i_ea(a, k)) - X(i_aac(a, k, j))) / tau / N_);
    emit(r, i_ea(a, k), h / tau);
    for (int p = 0; p <= kCollocationDegree; ++p) emit(r, i_aa_at(a, k, p), -C(p, j) - (p == j ? h / tau : 0.0));
  }
}

// The rows the point evaluation gives (dynamics, Hill), the activation-rate inequalities and the
// distances of point (k, j): rows after its collocations.
template <typename Emit>
void GaitOcp::walk_point_rows(Emit& emit, std::span<const double> x, int k, int j) const {
  const Model& m = model_;
  const bool values = !x.empty();
  const PointCache::Point* pt = values ? &cache_->points[point(k, j)] : nullptr;
  int r = k * rows_per_interval_ + (j - 1) * rows_per_point_ + 2 * nm_ + 2 * nq_ + na_;
  // Generalized-force balance of each free coordinate.
  for (int c = 0; c < nq_; ++c, ++r) {
    const int mc = free_[c];
    for (int b : related_[c]) {
      const int mb = free_[b];
      emit(r, i_qc(b, k, j), values ? pt->jacobian.dyn_q(mc, mb) * scale_of(i_qc(b, k, j)) : 0.0);
      emit(r, i_qdc(b, k, j), values ? pt->jacobian.dyn_qdot(mc, mb) * scale_of(i_qdc(b, k, j)) : 0.0);
      emit(r, i_qdd(b, k, j), values ? pt->jacobian.dyn_qddot(mc, mb) * scale_of(i_qdd(b, k, j)) : 0.0);
    }
    for (int i : dyn_muscles_[c])
      emit(r, i_fc(i, k, j), values ? pt->jacobian.dyn_fT(mc, i) * scale_of(i_fc(i, k, j)) : 0.0);
    for (int a = 0; a < na_; ++a)
      if (m.actuators[actuators_[a]].coordinate == mc)
        emit(r, i_aac(a, k, j), values ? pt->jacobian.dyn_act(mc, actuators_[a]) : 0.0);
  }
  // Hill residuals.
  for (int i = 0; i < nm_; ++i, ++r) {
    const GaitPointJacobian::MuscleRow* row = values ? &pt->jacobian.hill[i] : nullptr;
    const std::vector<int>& span = point_model_.muscle_span[i];
    for (std::size_t s = 0; s < span.size(); ++s) {
      const int c = free_slot_[span[s]];
      if (c < 0) continue;
      emit(r, i_qc(c, k, j), values ? row->d_q[s] * scale_of(i_qc(c, k, j)) : 0.0);
      emit(r, i_qdc(c, k, j), values ? row->d_qdot[s] * scale_of(i_qdc(c, k, j)) : 0.0);
    }
    emit(r, i_fc(i, k, j), values ? row->d_fT * scale_of(i_fc(i, k, j)) : 0.0);
    emit(r, i_df(i, k, j), values ? row->d_dfT * scale_of(i_df(i, k, j)) : 0.0);
    emit(r, i_ac(i, k, j), values ? row->d_a : 0.0);
  }
  for (int pass = 0; pass < 2; ++pass)
    for (int i = 0; i < nm_; ++i, ++r) {
      const ActivationTimes& t = m.muscles[i].activation;
      emit(r, i_va(i, k), scale_of(i_va(i, k)));
      emit(r, i_ac(i, k, j), 1.0 / (pass == 0 ? t.deactivation : t.activation));
    }
  for (int d = 0; d < nd_; ++d, ++r)
    for (std::size_t f = 0; f < distance_coords_[d].size(); ++f) {
      const int c = distance_coords_[d][f];
      emit(r, i_qc(c, k, j), values ? pt->distance_dq[d][f] * scale_of(i_qc(c, k, j)) : 0.0);
    }
}

// The symmetry and average-speed rows.
template <typename Emit>
void GaitOcp::walk_cycle_rows(Emit& emit, std::span<const double> x) const {
  const Model& m = model_;
  const bool values = !x.empty();
  const double tf = values ? x[i_tf()] : 1.0;
  auto X = [&](int v) { return values ? x[v] : 0.0; };
  int r = off_sym_;
  for (int pass = 0; pass < 2; ++pass)
    for (int c = 0; c < nq_; ++c) {
      const int mc = free_[c];
      const Symmetry kind = symmetry_.kind[mc];
      if (pass == 0 && kind == Symmetry::kForward) continue;
      auto var = [&](int cc, int kk) { return pass == 0 ? i_q(cc, kk) : i_qd(cc, kk); };
      const int p = free_slot_[symmetry_.partner[mc]];
      emit(r, var(kind == Symmetry::kSwap ? p : c, N_), 1.0);
      emit(r, var(c, 0), kind == Symmetry::kOpposite ? 1.0 : -1.0);
      ++r;
    }
  for (int i = 0; i < nm_; ++i, ++r) {
    emit(r, i_a(i, N_), 1.0);
    emit(r, i_a(symmetry_.muscle_partner[i], 0), -1.0);
  }
  for (int i = 0; i < nm_; ++i, ++r) {
    emit(r, i_f(i, N_), 1.0);
    emit(r, i_f(symmetry_.muscle_partner[i], 0), -1.0);
  }
  for (int a = 0; a < na_; ++a, ++r) {
    const int pa = symmetry_.actuator_partner[actuators_[a]];
    const auto it = std::find(actuators_.begin(), actuators_.end(), pa);
    const int pl = it == actuators_.end() ? a : static_cast<int>(it - actuators_.begin());
    emit(r, i_aa(a, N_), 1.0);
    emit(r, i_aa(pl, 0), -1.0);
  }
  const int tx = free_slot_[m.coordinate_index(settings_.bounds.forward_coordinate)];
  const double s = scale_of(i_q(tx, 0));
  emit(row_speed_, i_q(tx, N_), s / tf);
  emit(row_speed_, i_q(tx, 0), -s / tf);
  emit(row_speed_, i_tf(), -(X(i_q(tx, N_)) - X(i_q(tx, 0))) * s / (tf * tf));
}

ocp::SparsityPattern GaitOcp::jacobian_pattern() const {
  ocp::SparsityPattern p;
  auto emit = [&](int r, int c, double) { p.add(r, c); };
  walk_jacobian(emit, std::span<const double>());
  return p;
}

void GaitOcp::jacobian_values(std::span<const double> x, std::span<double> values) {
  evaluate_points(x, true);
  std::size_t k = 0;
  auto emit = [&](int, int, double v) { values[k++] = v; };
  walk_jacobian(emit, x);
}

// ---- Hessian ---------------------------------------------------------------------------------

// Which second derivatives are not zero, from the structure of the rows and the objective:
//   * every nonlinear row belongs to one collocation point (dynamics, Hill, distances) or is an
//     NLP-level term in t_f (h = t_f / N times the rates in the collocation rows), the speed row
//     d / t_f, and the objective (h / d) sum B_j L_j, with d from pelvis_tx at mesh points 0, N;
//   * at a point, the dynamics pair every q, qdot with every q, qdot (mass matrix, velocity
//     products, contact) and q with every qddot (M(q) qddot); a muscle's Hill and metabolic
//     terms pair its own a, fT, dfT with each other and with the q, qdot of its span; its tendon
//     force pairs with those q in the dynamics rows (the moment arms); the objective adds the
//     squares of qddot, v_A and e_act (diagonal);
//   * no nonlinear term holds variables of two collocation points, or of two muscles.
// Directions (each across every collocation point at once, since points do not pair):
//   q_c and qdot_c for each free coordinate c: read the point's q, qdot, qddot and its muscles'
//     a, fT, dfT rows (each pairs with only the one perturbed q_c of its point);
//   all a, all fT, all dfT: read the muscles' own rows (muscles do not pair);
//   all qddot, all v_A, all e_act: read the diagonal;
//   t_f, pelvis_tx at mesh 0 and at mesh N, one each: read every row (they pair with anything).
ocp::HessianRecovery GaitOcp::hessian_recovery() const {
  ocp::HessianRecoveryBuilder b(n_vars_);
  std::vector<int> direction_of(static_cast<std::size_t>(n_vars_), -1);  // per variable
  auto add_direction = [&](std::vector<int> variables) {
    const int d = b.add_direction(variables);
    for (int v : variables) direction_of[static_cast<std::size_t>(v)] = d;
    return d;
  };
  const int tx = free_slot_[model_.coordinate_index(settings_.bounds.forward_coordinate)];
  auto per_point = [&](auto index) {
    std::vector<int> v;
    for (int k = 0; k < N_; ++k)
      for (int j = 1; j <= kCollocationDegree; ++j) index(v, k, j);
    return v;
  };
  std::vector<int> dq(nq_), dqd(nq_);
  for (int c = 0; c < nq_; ++c) {
    dq[c] = add_direction(per_point([&](std::vector<int>& v, int k, int j) { v.push_back(i_qc(c, k, j)); }));
    dqd[c] = add_direction(per_point([&](std::vector<int>& v, int k, int j) { v.push_back(i_qdc(c, k, j)); }));
  }
  auto all_muscles = [&](auto index) {
    return per_point([&](std::vector<int>& v, int k, int j) {
      for (int i = 0; i < nm_; ++i) v.push_back(index(i, k, j));
    });
  };
  const int da = add_direction(all_muscles([&](int i, int k, int j) { return i_ac(i, k, j); }));
  const int df = add_direction(all_muscles([&](int i, int k, int j) { return i_fc(i, k, j); }));
  const int ddf = add_direction(all_muscles([&](int i, int k, int j) { return i_df(i, k, j); }));
  const int dqdd = add_direction(per_point([&](std::vector<int>& v, int k, int j) {
    for (int c = 0; c < nq_; ++c) v.push_back(i_qdd(c, k, j));
  }));
  std::vector<int> va, ea;
  for (int k = 0; k < N_; ++k) {
    for (int i = 0; i < nm_; ++i) va.push_back(i_va(i, k));
    for (int a = 0; a < na_; ++a) ea.push_back(i_ea(a, k));
  }
  const int dva = add_direction(va);
  const int dea = na_ ? add_direction(ea) : -1;
  const std::vector<int> globals{i_tf(), i_q(tx, 0), i_q(tx, N_)};
  std::vector<int> dglobal;
  for (int g : globals) dglobal.push_back(add_direction({g}));

  for (int k = 0; k < N_; ++k)
    for (int j = 1; j <= kCollocationDegree; ++j) {
      for (int c = 0; c < nq_; ++c) {
        for (int c2 = 0; c2 < nq_; ++c2) {
          b.add(i_qc(c2, k, j), i_qc(c, k, j), dq[c]);
          b.add(i_qdc(c2, k, j), i_qc(c, k, j), dq[c]);
          b.add(i_qdd(c2, k, j), i_qc(c, k, j), dq[c]);
          b.add(i_qdc(c2, k, j), i_qdc(c, k, j), dqd[c]);
        }
      }
      for (int i = 0; i < nm_; ++i) {
        const int a = i_ac(i, k, j), f = i_fc(i, k, j), d = i_df(i, k, j);
        for (int c : muscle_free_span_[i])
          for (int u : {a, f, d}) {
            b.add(u, i_qc(c, k, j), dq[c]);
            b.add(u, i_qdc(c, k, j), dqd[c]);
          }
        b.add(a, a, da);
        b.add(f, a, da);
        b.add(d, a, da);
        b.add(f, f, df);
        b.add(d, f, df);
        b.add(d, d, ddf);
      }
      for (int c = 0; c < nq_; ++c) b.add(i_qdd(c, k, j), i_qdd(c, k, j), dqdd);
    }
  for (int v : va) b.add(v, v, dva);
  for (int v : ea) b.add(v, v, dea);
  for (std::size_t g = 0; g < globals.size(); ++g)
    for (int v = 0; v < n_vars_; ++v) b.add(v, globals[g], dglobal[g]);
  // The objective terms' pairs (predict/gait_objective.hpp), each read in the direction of its
  // column: today all among the pairs above, so they add nothing; a term coupling two variables
  // of one direction would need a direction of its own.
  for (const auto& term : terms_)
    for (int k = 0; k < N_; ++k)
      for (int j = 1; j <= kCollocationDegree; ++j)
        term->hessian_pairs(objective_layout_, k, j,
                            [&](int u, int v) { b.add(u, v, direction_of[static_cast<std::size_t>(v)]); });
  return b.finish();
}

// The variables after t_f, block by block in their order: a block holds per_mesh_point values at
// each of the N + 1 mesh points and per_interval values in each of the N intervals (its
// kCollocationDegree collocation points, or one value for the interval). The constructor lays the vector out from this list, and
// mesh_with_variables inverts it.
std::array<GaitOcp::VariableBlock, 14> GaitOcp::variable_layout() const {
  return {{{&GaitOcp::off_a_, nm_, 0},
           {&GaitOcp::off_ac_, 0, kCollocationDegree * nm_},
           {&GaitOcp::off_f_, nm_, 0},
           {&GaitOcp::off_fc_, 0, kCollocationDegree * nm_},
           {&GaitOcp::off_q_, nq_, 0},
           {&GaitOcp::off_qc_, 0, kCollocationDegree * nq_},
           {&GaitOcp::off_qd_, nq_, 0},
           {&GaitOcp::off_qdc_, 0, kCollocationDegree * nq_},
           {&GaitOcp::off_aa_, na_, 0},
           {&GaitOcp::off_aac_, 0, kCollocationDegree * na_},
           {&GaitOcp::off_va_, 0, nm_},
           {&GaitOcp::off_ea_, 0, na_},
           {&GaitOcp::off_df_, 0, kCollocationDegree * nm_},
           {&GaitOcp::off_qdd_, 0, kCollocationDegree * nq_}}};
}

int GaitOcp::mesh_with_variables(int n) const {
  // n = fixed + N * per_interval: t_f and the values at mesh point 0, then as many per interval.
  int fixed = 1, per_interval = 0;
  for (const VariableBlock& b : variable_layout()) {
    fixed += b.per_mesh_point;
    per_interval += b.per_mesh_point + b.per_interval;
  }
  if (n <= fixed || (n - fixed) % per_interval != 0) return -1;
  return (n - fixed) / per_interval;
}

// Every variable enters nonlinearly except the states at the mesh points (q, qdot, a, F~_T and the
// arm activations at k = 0..N): those appear only in the collocation rows' polynomial sums, the
// continuity and the periodicity rows, all linear; the dynamics, Hill, distance and metabolic
// terms, and t_f times the rates, are evaluated at the collocation points. The exceptions are
// pelvis_tx at mesh points 0 and N, the distance walked: the speed row and the objective divide by
// it. (hessian_recovery() pairs the globals with every variable, which is more than there is, for
// one direction each; tests/predict/gait_problem_test.cpp differences the Lagrangian's gradient
// along every mesh state to check that its column of the Hessian is zero.)
std::optional<std::vector<int>> GaitOcp::nonlinear_variables() const {
  std::vector<char> linear(static_cast<std::size_t>(n_vars_), 0);
  for (int k = 0; k <= N_; ++k) {
    for (int c = 0; c < nq_; ++c) linear[static_cast<std::size_t>(i_q(c, k))] = linear[static_cast<std::size_t>(i_qd(c, k))] = 1;
    for (int m = 0; m < nm_; ++m) linear[static_cast<std::size_t>(i_a(m, k))] = linear[static_cast<std::size_t>(i_f(m, k))] = 1;
    for (int a = 0; a < na_; ++a) linear[static_cast<std::size_t>(i_aa(a, k))] = 1;
  }
  const int tx = free_slot_[model_.coordinate_index(settings_.bounds.forward_coordinate)];
  linear[static_cast<std::size_t>(i_q(tx, 0))] = linear[static_cast<std::size_t>(i_q(tx, N_))] = 0;
  std::vector<int> list;
  for (int i = 0; i < n_vars_; ++i)
    if (!linear[static_cast<std::size_t>(i)]) list.push_back(i);
  return list;
}

ocp::SparsityPattern GaitOcp::hessian_pattern() const {
  if (!hessian_) throw std::logic_error("GaitOcp::hessian_pattern: the settings ask for no Hessian");
  return hessian_->pattern();
}

void GaitOcp::hessian_values(std::span<const double> x, double objective_factor,
                             std::span<const double> multipliers, std::span<double> values) {
  if (!hessian_) throw std::logic_error("GaitOcp::hessian_values: the settings ask for no Hessian");
  hessian_->values(x, objective_factor, multipliers, values);
}

std::vector<ocp::Block> GaitOcp::constraint_blocks() const {
  return {{"collocation points and continuity", 0, off_sym_},
          {"symmetry", off_sym_, row_speed_ - off_sym_},
          {"average speed", row_speed_, 1}};
}

std::vector<ocp::Block> GaitOcp::variable_blocks() const {
  return {{"final time", 0, 1},          {"a", off_a_, off_f_ - off_a_},
          {"fT", off_f_, off_q_ - off_f_}, {"q", off_q_, off_qd_ - off_q_},
          {"qdot", off_qd_, off_aa_ - off_qd_}, {"a_act", off_aa_, off_va_ - off_aa_},
          {"v_A", off_va_, off_ea_ - off_va_}, {"e_act", off_ea_, off_df_ - off_ea_},
          {"dfT", off_df_, off_qdd_ - off_df_}, {"qddot", off_qdd_, n_vars_ - off_qdd_}};
}

namespace {
std::string at_mesh(int k) { return " at mesh point " + std::to_string(k); }
std::string at_interval(int k) { return " in interval " + std::to_string(k); }
std::string at_point(int k, int j) {
  return " at collocation point " + std::to_string(j) + " of interval " + std::to_string(k);
}
}  // namespace

std::string GaitOcp::variable_name(int i) const {
  auto coordinate = [&](int c) { return model_.coordinates[static_cast<std::size_t>(free_[c])].name; };
  auto muscle = [&](int m) { return model_.muscles[static_cast<std::size_t>(m)].name; };
  auto actuator = [&](int a) { return model_.actuators[static_cast<std::size_t>(actuators_[a])].name; };
  // A block of per-row entries: its offset, entries per row, what a row is, the entry names.
  enum class Rows { kMesh, kPoints, kIntervals };
  struct Layout {
    int offset, width;
    Rows rows;
    const char* label;
    std::function<std::string(int)> entry;
  };
  const Layout layout[] = {
      {off_a_, nm_, Rows::kMesh, "a", muscle},           {off_ac_, nm_, Rows::kPoints, "a", muscle},
      {off_f_, nm_, Rows::kMesh, "fT", muscle},          {off_fc_, nm_, Rows::kPoints, "fT", muscle},
      {off_q_, nq_, Rows::kMesh, "q", coordinate},       {off_qc_, nq_, Rows::kPoints, "q", coordinate},
      {off_qd_, nq_, Rows::kMesh, "qdot", coordinate},   {off_qdc_, nq_, Rows::kPoints, "qdot", coordinate},
      {off_aa_, na_, Rows::kMesh, "a_act", actuator},    {off_aac_, na_, Rows::kPoints, "a_act", actuator},
      {off_va_, nm_, Rows::kIntervals, "v_A", muscle},   {off_ea_, na_, Rows::kIntervals, "e_act", actuator},
      {off_df_, nm_, Rows::kPoints, "dfT", muscle},      {off_qdd_, nq_, Rows::kPoints, "qddot", coordinate}};
  if (i == i_tf()) return "final time";
  for (const Layout& b : layout) {
    const int rows = b.rows == Rows::kMesh ? N_ + 1 : b.rows == Rows::kPoints ? kCollocationDegree * N_ : N_;
    if (b.width == 0 || i < b.offset || i >= b.offset + rows * b.width) continue;
    const int row = (i - b.offset) / b.width, e = (i - b.offset) % b.width;
    const std::string where = b.rows == Rows::kMesh      ? at_mesh(row)
                              : b.rows == Rows::kPoints ? at_point(row / kCollocationDegree, row % kCollocationDegree + 1)
                                                        : at_interval(row);
    return std::string(b.label) + "[" + b.entry(e) + "]" + where;
  }
  return ocp::Nlp::variable_name(i);
}

std::string GaitOcp::constraint_name(int row) const {
  auto coordinate = [&](int c) { return model_.coordinates[static_cast<std::size_t>(free_[c])].name; };
  auto muscle = [&](int m) { return model_.muscles[static_cast<std::size_t>(m)].name; };
  auto actuator = [&](int a) { return model_.actuators[static_cast<std::size_t>(actuators_[a])].name; };
  auto distance = [&](int d) {
    const DistanceConstraint& dc = settings_.distances[static_cast<std::size_t>(d)];
    return dc.body1 + "-" + dc.body2;
  };
  struct Part {
    int count;
    const char* label;
    std::function<std::string(int)> entry;
  };
  auto find = [](const std::vector<Part>& parts, int r, std::string& out) {
    for (const Part& p : parts) {
      if (r < p.count) {
        out = std::string(p.label) + "[" + p.entry(r) + "]";
        return true;
      }
      r -= p.count;
    }
    return false;
  };
  if (row >= 0 && row < off_sym_) {
    const int k = row / rows_per_interval_, r = row % rows_per_interval_;
    std::string name;
    if (r < kCollocationDegree * rows_per_point_) {
      const std::vector<Part> point = {{nm_, "activation collocation", muscle},
                                       {nm_, "tendon force collocation", muscle},
                                       {nq_, "position collocation", coordinate},
                                       {nq_, "velocity collocation", coordinate},
                                       {na_, "actuator collocation", actuator},
                                       {nq_, "dynamics", coordinate},
                                       {nm_, "Hill residual", muscle},
                                       {nm_, "deactivation rate", muscle},
                                       {nm_, "activation rate", muscle},
                                       {nd_, "distance", distance}};
      if (find(point, r % rows_per_point_, name)) return name + at_point(k, r / rows_per_point_ + 1);
    } else {
      const std::vector<Part> continuity = {{nm_, "continuity of a", muscle},
                                            {nm_, "continuity of fT", muscle},
                                            {nq_, "continuity of q", coordinate},
                                            {nq_, "continuity of qdot", coordinate},
                                            {na_, "continuity of a_act", actuator}};
      if (find(continuity, r - kCollocationDegree * rows_per_point_, name)) return name + at_mesh(k + 1);
    }
  }
  if (row == row_speed_) return "average speed";
  return ocp::Nlp::constraint_name(row);
}

// ---- decoding --------------------------------------------------------------------------------

GaitTrajectories GaitOcp::trajectories(std::span<const double> x) const {
  const Model& m = model_;
  const int n = static_cast<int>(m.coordinates.size());
  const int nma = static_cast<int>(m.actuators.size());
  GaitTrajectories t;
  t.final_time = x[i_tf()];
  t.N = N_;
  auto coords = [&](int rows) {
    Eigen::MatrixXd M(rows, n);
    for (int c = 0; c < n; ++c) M.col(c).setConstant(m.coordinates[c].locked ? m.coordinates[c].default_value : 0.0);
    return M;
  };
  t.q_mesh = coords(N_ + 1);
  t.qdot_mesh = Eigen::MatrixXd::Zero(N_ + 1, n);
  t.a_mesh.resize(N_ + 1, nm_);
  t.fT_mesh.resize(N_ + 1, nm_);
  t.a_act_mesh = Eigen::MatrixXd::Zero(N_ + 1, nma);
  t.vA.resize(N_, nm_);
  t.e_act = Eigen::MatrixXd::Zero(N_, nma);
  t.q_col = coords(kCollocationDegree * N_);
  t.qdot_col = Eigen::MatrixXd::Zero(kCollocationDegree * N_, n);
  t.qddot_col = Eigen::MatrixXd::Zero(kCollocationDegree * N_, n);
  t.a_col.resize(kCollocationDegree * N_, nm_);
  t.fT_col.resize(kCollocationDegree * N_, nm_);
  t.dfT_col.resize(kCollocationDegree * N_, nm_);
  t.a_act_col = Eigen::MatrixXd::Zero(kCollocationDegree * N_, nma);
  auto val = [&](int v) { return x[v] * scale_of(v); };
  for (int k = 0; k <= N_; ++k) {
    for (int c = 0; c < nq_; ++c) {
      t.q_mesh(k, free_[c]) = val(i_q(c, k));
      t.qdot_mesh(k, free_[c]) = val(i_qd(c, k));
    }
    for (int i = 0; i < nm_; ++i) {
      t.a_mesh(k, i) = val(i_a(i, k));
      t.fT_mesh(k, i) = val(i_f(i, k));
    }
    for (int a = 0; a < na_; ++a) t.a_act_mesh(k, actuators_[a]) = val(i_aa(a, k));
    if (k == N_) continue;
    for (int i = 0; i < nm_; ++i) t.vA(k, i) = val(i_va(i, k));
    for (int a = 0; a < na_; ++a) t.e_act(k, actuators_[a]) = val(i_ea(a, k));
    for (int j = 1; j <= kCollocationDegree; ++j) {
      const int row = point(k, j);
      for (int c = 0; c < nq_; ++c) {
        t.q_col(row, free_[c]) = val(i_qc(c, k, j));
        t.qdot_col(row, free_[c]) = val(i_qdc(c, k, j));
        t.qddot_col(row, free_[c]) = val(i_qdd(c, k, j));
      }
      for (int i = 0; i < nm_; ++i) {
        t.a_col(row, i) = val(i_ac(i, k, j));
        t.fT_col(row, i) = val(i_fc(i, k, j));
        t.dfT_col(row, i) = val(i_df(i, k, j));
      }
      for (int a = 0; a < na_; ++a) t.a_act_col(row, actuators_[a]) = val(i_aac(a, k, j));
    }
  }
  return t;
}

std::vector<double> GaitOcp::scaled_from(const GaitTrajectories& t) const {
  if (t.N != N_) throw InputError("warm start", "mesh_intervals", std::to_string(t.N),
                                  "the solution has a different mesh than the problem (" + std::to_string(N_) + ")");
  std::vector<double> x(n_vars_, 0.0);
  auto set = [&](int v, double value) { x[v] = value / scale_of(v); };
  set(i_tf(), t.final_time);
  for (int k = 0; k <= N_; ++k) {
    for (int c = 0; c < nq_; ++c) {
      set(i_q(c, k), t.q_mesh(k, free_[c]));
      set(i_qd(c, k), t.qdot_mesh(k, free_[c]));
    }
    for (int i = 0; i < nm_; ++i) {
      set(i_a(i, k), t.a_mesh(k, i));
      set(i_f(i, k), t.fT_mesh(k, i));
    }
    for (int a = 0; a < na_; ++a) set(i_aa(a, k), t.a_act_mesh(k, actuators_[a]));
    if (k == N_) continue;
    for (int i = 0; i < nm_; ++i) set(i_va(i, k), t.vA(k, i));
    for (int a = 0; a < na_; ++a) set(i_ea(a, k), t.e_act(k, actuators_[a]));
    for (int j = 1; j <= kCollocationDegree; ++j) {
      const int row = point(k, j);
      for (int c = 0; c < nq_; ++c) {
        set(i_qc(c, k, j), t.q_col(row, free_[c]));
        set(i_qdc(c, k, j), t.qdot_col(row, free_[c]));
        set(i_qdd(c, k, j), t.qddot_col(row, free_[c]));
      }
      for (int i = 0; i < nm_; ++i) {
        set(i_ac(i, k, j), t.a_col(row, i));
        set(i_fc(i, k, j), t.fT_col(row, i));
        set(i_df(i, k, j), t.dfT_col(row, i));
      }
      for (int a = 0; a < na_; ++a) set(i_aac(a, k, j), t.a_act_col(row, actuators_[a]));
    }
  }
  return x;
}

std::vector<double> GaitOcp::guess_from_trajectory(const CoordinateTrajectory& tr) const {
  // Falisse et al. 2019, data-informed guess: coordinates from the data (already filtered and
  // differentiated), the first half of the samples resampled on the N mesh points, pelvis_tx
  // shifted to start at 0; muscles, actuators, t_f and mesh point N as the quasi-random guess (mesh
  // point N with the proper velocities); collocation points copy their interval's mesh point.
  std::vector<double> x = quasi_random_guess();
  const Model& m = model_;
  const Eigen::Index n_keep = std::max<Eigen::Index>(2, tr.time.size() / 2);
  const double t0 = tr.time[0], t1 = tr.time[n_keep - 1];
  const int tx_model = m.coordinate_index(settings_.bounds.forward_coordinate);
  Eigen::MatrixXd q(N_ + 1, m.coordinates.size()), qd(N_ + 1, m.coordinates.size());
  for (int k = 0; k < N_; ++k) {
    const double t = t0 + (t1 - t0) * k / std::max(1, N_ - 1);
    Eigen::Index i = 0;
    while (i + 2 < n_keep && tr.time[i + 1] < t) ++i;
    const double w = (t - tr.time[i]) / (tr.time[i + 1] - tr.time[i]);
    q.row(k) = (1 - w) * tr.q.row(i) + w * tr.q.row(i + 1);
    qd.row(k) = (1 - w) * tr.qdot.row(i) + w * tr.qdot.row(i + 1);
  }
  const double tx0 = q(0, tx_model);
  q.col(tx_model).array() -= tx0;
  for (std::size_t c = 0; c < m.coordinates.size(); ++c) {
    const int p = symmetry_.partner[c];
    switch (symmetry_.kind[c]) {
      case Symmetry::kSwap:
      case Symmetry::kSame: q(N_, c) = q(0, p); qd(N_, c) = qd(0, p); break;
      case Symmetry::kOpposite: q(N_, c) = -q(0, c); qd(N_, c) = -qd(0, c); break;
      case Symmetry::kForward:
        q(N_, c) = q(N_ - 1, c) + (q(N_ - 1, c) - q(std::max(0, N_ - 2), c));
        qd(N_, c) = qd(0, c);
        break;
    }
  }
  for (int k = 0; k <= N_; ++k)
    for (int c = 0; c < nq_; ++c) {
      const int mc = free_[c];
      x[i_q(c, k)] = q(k, mc) / scale_of(i_q(c, k));
      x[i_qd(c, k)] = qd(k, mc) / scale_of(i_qd(c, k));
      if (k < N_)
        for (int j = 1; j <= kCollocationDegree; ++j) {
          x[i_qc(c, k, j)] = q(k, mc) / scale_of(i_qc(c, k, j));
          x[i_qdc(c, k, j)] = qd(k, mc) / scale_of(i_qdc(c, k, j));
        }
    }
  return x;
}

}  // namespace footbench
