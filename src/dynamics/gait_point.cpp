#include "dynamics/gait_point.hpp"

#include <algorithm>
#include <numeric>
#include <set>
#include <stdexcept>

#include <ceres/jet.h>

#include "laws/muscle_degroote2016_dynamics.hpp"
#include "multibody/dynamics.hpp"

namespace footbench {
namespace {

using SJ = ceres::Jet<double, kSkeletonJet>;
using GJ = ceres::Jet<double, kGroupJet>;
using MJ = ceres::Jet<double, 5>;  // (a, fT, dfT, l_MT, v_MT)

// The bodies a path touches: its points' and its wrap cylinders' bodies.
std::vector<int> path_bodies(const Model& m, const Path& p) {
  std::set<int> b;
  for (const PathPoint& pp : p.points) b.insert(pp.body);
  for (const PathWrap& w : p.wraps) b.insert(m.cylinders[w.cylinder].body);
  return {b.begin(), b.end()};
}

// The coordinates a path's length depends on (see the header of gait_point.hpp).
std::vector<int> path_span(const Model& m, const Path& p) {
  const std::vector<int> bodies = path_bodies(m, p);
  std::set<int> all, common;
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    const std::vector<int>& c = m.body_coordinates[bodies[k]];
    std::set<int> here(c.begin(), c.end());
    all.insert(here.begin(), here.end());
    if (k == 0) {
      common = here;
    } else {
      std::set<int> both;
      for (int x : common)
        if (here.count(x)) both.insert(x);
      common = both;
    }
  }
  std::set<int> span;
  for (int c : all)
    if (!common.count(c)) span.insert(c);
  for (const PathPoint& pp : p.points) {
    if (pp.condition_coordinate >= 0) span.insert(pp.condition_coordinate);
    for (int c : pp.moving_coordinate)
      if (c >= 0) span.insert(c);
  }
  std::vector<int> out;
  for (int c : span)
    if (!m.coordinates[c].locked) out.push_back(c);
  return out;
}

template <typename T>
std::span<const T> cspan(const std::vector<T>& v) {
  return std::span<const T>(v);
}

}  // namespace

struct GaitPointWorkspace {
  ForceWorkspace<double> forces;
  BodyMotion<double> motion;
  ForceWorkspace<SJ> forces_j;
  BodyMotion<SJ> motion_j;
  std::vector<SJ> q_j, qd_j, qdd_j, inertial_j;
  Kinematics<GJ> kin_g;
  PathState<GJ> path_g;
  BlendScratch<GJ> blend_g;
  std::vector<GJ> q_g;
  std::vector<double> tendon, inertial, zero;
};
void GaitPointWorkspaceDeleter::operator()(GaitPointWorkspace* w) const { delete w; }
std::unique_ptr<GaitPointWorkspace, GaitPointWorkspaceDeleter> make_gait_point_workspace() {
  return std::unique_ptr<GaitPointWorkspace, GaitPointWorkspaceDeleter>(new GaitPointWorkspace);
}

GaitPointModel make_gait_point_model(const Model& m, double metabolic_smoothing) {
  GaitPointModel gm;
  gm.model = &m;
  gm.metabolic_smoothing = metabolic_smoothing;
  gm.all = gait_force_selection(m);
  gm.skeleton = gm.all;
  for (auto* mask : {&gm.skeleton.ligaments, &gm.skeleton.fasciae, &gm.skeleton.muscles})
    std::fill(mask->begin(), mask->end(), 0);
  gm.skeleton.actuators = false;
  gm.skeleton.measure_inactive_paths = false;
  const int n = static_cast<int>(m.coordinates.size());
  gm.slot_of.assign(n, -1);
  for (int c = 0; c < n; ++c)
    if (!m.coordinates[c].locked) {
      gm.slot_of[c] = static_cast<int>(gm.free.size());
      gm.free.push_back(c);
    }
  if (2 * static_cast<int>(gm.free.size()) > kSkeletonJet)
    throw std::invalid_argument(m.file + ": " + std::to_string(gm.free.size()) +
                                " free coordinates; the gait point Jacobian handles at most " +
                                std::to_string(kSkeletonJet / 2));
  // Spans, then groups by union-find over coordinates that share a path.
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<std::vector<int>> lig_span, fas_span;
  auto unite = [&](const std::vector<int>& span) {
    for (std::size_t k = 1; k < span.size(); ++k) parent[find(span[k])] = find(span[0]);
  };
  for (const Muscle& mu : m.muscles) gm.muscle_span.push_back(path_span(m, mu.path));
  for (const PathForceElement& e : m.ligaments) lig_span.push_back(path_span(m, e.path));
  for (const PathForceElement& e : m.plantar_fasciae) fas_span.push_back(path_span(m, e.path));
  for (const auto* spans : {&gm.muscle_span, &lig_span, &fas_span})
    for (const auto& s : *spans) unite(s);
  std::vector<int> group_of_root(n, -1);
  auto group_of = [&](const std::vector<int>& span) {
    if (span.empty()) return -1;
    const int r = find(span[0]);
    if (group_of_root[r] < 0) {
      group_of_root[r] = static_cast<int>(gm.groups.size());
      gm.groups.emplace_back();
      for (int c = 0; c < n; ++c)
        if (!m.coordinates[c].locked && find(c) == r) gm.groups.back().coordinates.push_back(c);
    }
    return group_of_root[r];
  };
  for (std::size_t i = 0; i < m.muscles.size(); ++i) {
    const int g = group_of(gm.muscle_span[i]);
    gm.muscle_group.push_back(g);
    if (g >= 0) gm.groups[g].muscles.push_back(static_cast<int>(i));
  }
  for (std::size_t i = 0; i < m.ligaments.size(); ++i) {
    const int g = group_of(lig_span[i]);
    if (g >= 0) gm.groups[g].ligaments.push_back(static_cast<int>(i));
  }
  for (std::size_t i = 0; i < m.plantar_fasciae.size(); ++i) {
    const int g = group_of(fas_span[i]);
    if (g >= 0) gm.groups[g].fasciae.push_back(static_cast<int>(i));
  }
  for (const auto& g : gm.groups)
    if (static_cast<int>(g.coordinates.size()) > kGroupJet) {
      std::string names;
      for (int c : g.coordinates) names += (names.empty() ? "" : ", ") + m.coordinates[c].name;
      throw std::invalid_argument(m.file + ": the paths couple " + std::to_string(g.coordinates.size()) +
                                  " coordinates (" + names + "); the gait point Jacobian handles " +
                                  std::to_string(kGroupJet) + " per group");
    }
  for (const Muscle& mu : m.muscles)
    gm.metabolics.push_back({mu.hill.max_isometric_force, mu.mass(), mu.metabolics.slow_twitch_ratio,
                             mu.hill.strength});
  return gm;
}

namespace {

// Muscle outputs from the contraction dynamics at (a, fT, dfT, l, v), any scalar.
template <typename T>
void muscle_rows(const GaitPointModel& gm, int m, const T& a, const T& fT, const T& dfT, const T& l,
                 const T& v, T& hill, T& metabolic) {
  const Muscle& mu = gm.model->muscles[m];
  const hill::ContractionState<T> s = hill::contraction_dynamics(mu.hill, a, fT, dfT, l, v);
  hill = s.residual;
  metabolic = bhargava2004_metabolic_rate(gm.metabolics[m], gm.metabolic_smoothing, a, a,
                                          s.fiber_length_norm, s.fiber_velocity,
                                          s.active_fiber_force, s.passive_fiber_force,
                                          s.isometric_force_norm)
                  .total;
}

void check_sizes(const GaitPointModel& gm, const GaitPointInput& in) {
  const Model& m = *gm.model;
  const std::size_t n = m.coordinates.size(), nm = m.muscles.size(), na = m.actuators.size();
  if (in.q.size() != n || in.qdot.size() != n || in.qddot.size() != n || in.fT.size() != nm ||
      in.dfT.size() != nm || in.a.size() != nm || in.a_act.size() != na)
    throw std::invalid_argument("gait point: input sizes do not match the model");
}

}  // namespace

void evaluate_gait_point(const GaitPointModel& gm, const GaitPointInput& in, GaitPointValues& out,
                         GaitPointWorkspace& ws) {
  check_sizes(gm, in);
  const Model& m = *gm.model;
  const std::size_t n = m.coordinates.size(), nm = m.muscles.size();
  ws.tendon.resize(nm);
  for (std::size_t i = 0; i < nm; ++i) ws.tendon[i] = in.fT[i] * m.muscles[i].hill.max_isometric_force;
  calc_applied_forces(m, gm.all, in.q, in.qdot, cspan(ws.tendon), in.a_act, ws.forces);
  calc_body_motion(m, ws.forces.kin, in.qdot, in.qddot, ws.motion);
  ws.inertial.assign(n, 0.0);
  add_inertial_forces(m, ws.forces.kin, ws.motion, std::span<double>(ws.inertial));
  out.dynamics.resize(n);
  for (std::size_t j = 0; j < n; ++j) out.dynamics[j] = ws.inertial[j] - ws.forces.Q[j];
  out.hill.resize(nm);
  out.metabolic.resize(nm);
  out.muscle_length.resize(nm);
  out.muscle_speed.resize(nm);
  for (std::size_t i = 0; i < nm; ++i) {
    out.muscle_length[i] = ws.forces.muscles[i].length;
    out.muscle_speed[i] = ws.forces.muscles[i].speed;
    muscle_rows(gm, static_cast<int>(i), in.a[i], in.fT[i], in.dfT[i], out.muscle_length[i],
                out.muscle_speed[i], out.hill[i], out.metabolic[i]);
  }
}

void evaluate_gait_point_jacobian(const GaitPointModel& gm, const GaitPointInput& in,
                                  GaitPointValues& out, GaitPointJacobian& J, GaitPointWorkspace& ws) {
  check_sizes(gm, in);
  const Model& m = *gm.model;
  const int n = static_cast<int>(m.coordinates.size()), nm = static_cast<int>(m.muscles.size());
  const int na = static_cast<int>(m.actuators.size()), nf = static_cast<int>(gm.free.size());
  out.dynamics.assign(n, 0.0);
  out.hill.assign(nm, 0.0);
  out.metabolic.assign(nm, 0.0);
  out.muscle_length.assign(nm, 0.0);
  out.muscle_speed.assign(nm, 0.0);
  J.dyn_q.setZero(n, n);
  J.dyn_qdot.setZero(n, n);
  J.dyn_qddot.setZero(n, n);
  J.dyn_fT.setZero(n, nm);
  J.dyn_act.setZero(n, na);
  J.hill.resize(nm);
  J.metabolic.resize(nm);

  // 1. Skeleton: inertial - (gravity + contact + coordinate moments), Jets over free (q, qdot).
  ws.q_j.resize(n);
  ws.qd_j.resize(n);
  ws.qdd_j.resize(n);
  for (int c = 0; c < n; ++c) {
    const int k = gm.slot_of[c];
    ws.q_j[c] = k >= 0 ? SJ(in.q[c], k) : SJ(in.q[c]);
    ws.qd_j[c] = k >= 0 ? SJ(in.qdot[c], nf + k) : SJ(in.qdot[c]);
    ws.qdd_j[c] = SJ(in.qddot[c]);
  }
  calc_applied_forces(m, gm.skeleton, cspan(ws.q_j), cspan(ws.qd_j), std::span<const SJ>(),
                      std::span<const SJ>(), ws.forces_j);
  calc_body_motion(m, ws.forces_j.kin, cspan(ws.qd_j), cspan(ws.qdd_j), ws.motion_j);
  ws.inertial_j.assign(n, SJ(0.0));
  add_inertial_forces(m, ws.forces_j.kin, ws.motion_j, std::span<SJ>(ws.inertial_j));
  for (int j = 0; j < n; ++j) {
    const SJ d = ws.inertial_j[j] - ws.forces_j.Q[j];
    out.dynamics[j] = d.a;
    for (int k = 0; k < nf; ++k) {
      J.dyn_q(j, gm.free[k]) = d.v[k];
      J.dyn_qdot(j, gm.free[k]) = d.v[nf + k];
    }
  }
  {
    Kinematics<double> kin;
    calc_kinematics(m, in.q, kin);
    const Eigen::MatrixXd M = mass_matrix(m, kin);
    for (int c : gm.free) J.dyn_qddot.col(c) = M.col(c);
  }
  // Actuators.
  for (int i = 0; i < na; ++i) {
    const CoordinateActuator& a = m.actuators[i];
    out.dynamics[a.coordinate] -= a.optimal_force * in.a_act[i];
    J.dyn_act(a.coordinate, i) = -a.optimal_force;
  }

  // 2. Paths per group: Jets over the group's coordinates.
  const double w = gm.all.conditional_point_blend_width;
  const std::vector<int>& no_moment = gm.all.no_muscle_moment_coordinates;
  auto muscle_moment_on = [&](int c) {
    return std::find(no_moment.begin(), no_moment.end(), c) == no_moment.end();
  };
  ws.q_g.resize(n);
  for (const GaitPointModel::Group& g : gm.groups) {
    const int ng = static_cast<int>(g.coordinates.size());
    std::vector<int> slot(n, -1);
    for (int k = 0; k < ng; ++k) slot[g.coordinates[k]] = k;
    for (int c = 0; c < n; ++c) ws.q_g[c] = slot[c] >= 0 ? GJ(in.q[c], slot[c]) : GJ(in.q[c]);
    calc_kinematics(m, cspan(ws.q_g), ws.kin_g);
    // Ligaments and fasciae: -F(l) (-dl/dq) ... i.e. Q_j = F unit_Q_j, dynamics -= Q.
    auto passive = [&](const PathForceElement& e) {
      calc_path_state(m, ws.kin_g, e.path, w, ws.path_g, ws.blend_g);
      const GJ F = path_force(e.law, ws.path_g.length, e.slack_length, e.area);
      for (int j = 0; j < n; ++j) {
        const GJ Qj = F * ws.path_g.unit_Q[j];
        if (Qj.a == 0.0 && Qj.v.isZero()) continue;
        out.dynamics[j] -= Qj.a;
        for (int k = 0; k < ng; ++k) J.dyn_q(j, g.coordinates[k]) -= Qj.v[k];
      }
    };
    for (int i : g.ligaments)
      if (gm.all.ligaments[i]) passive(m.ligaments[i]);
    for (int i : g.fasciae)
      if (gm.all.fasciae[i]) passive(m.plantar_fasciae[i]);
    for (int i : g.muscles) {
      const Muscle& mu = m.muscles[i];
      calc_path_state(m, ws.kin_g, mu.path, w, ws.path_g, ws.blend_g);
      const GJ& l = ws.path_g.length;
      GJ v(0.0);
      for (int j = 0; j < n; ++j) v -= ws.path_g.unit_Q[j] * in.qdot[j];
      const double fmax = mu.hill.max_isometric_force, F = in.fT[i] * fmax;
      for (int j = 0; j < n; ++j) {
        if (!muscle_moment_on(j)) continue;
        const GJ& u = ws.path_g.unit_Q[j];
        if (u.a == 0.0 && u.v.isZero()) continue;
        out.dynamics[j] -= F * u.a;
        J.dyn_fT(j, i) -= fmax * u.a;
        for (int k = 0; k < ng; ++k) J.dyn_q(j, g.coordinates[k]) -= F * u.v[k];
      }
      out.muscle_length[i] = l.a;
      out.muscle_speed[i] = v.a;
      // Hill and metabolic rows by a 5-slot Jet, chained with l(q), v(q, qdot).
      MJ h, e;
      muscle_rows(gm, i, MJ(in.a[i], 0), MJ(in.fT[i], 1), MJ(in.dfT[i], 2), MJ(l.a, 3), MJ(v.a, 4), h, e);
      out.hill[i] = h.a;
      out.metabolic[i] = e.a;
      const std::vector<int>& span = gm.muscle_span[i];
      for (const auto& row_and_jet : {std::pair{&J.hill[i], &h}, std::pair{&J.metabolic[i], &e}}) {
        GaitPointJacobian::MuscleRow& row = *row_and_jet.first;
        const MJ& x = *row_and_jet.second;
        row.d_a = x.v[0];
        row.d_fT = x.v[1];
        row.d_dfT = x.v[2];
        row.d_q.assign(span.size(), 0.0);
        row.d_qdot.assign(span.size(), 0.0);
        for (std::size_t s = 0; s < span.size(); ++s) {
          const int k = slot[span[s]];
          row.d_q[s] = x.v[3] * l.v[k] + x.v[4] * v.v[k];
          row.d_qdot[s] = x.v[4] * -ws.path_g.unit_Q[span[s]].a;
        }
      }
    }
  }
  // Muscles whose length depends on no free coordinate.
  for (int i = 0; i < nm; ++i) {
    if (gm.muscle_group[i] >= 0) continue;
    Kinematics<double> kin;
    calc_kinematics(m, in.q, kin);
    PathState<double> ps;
    BlendScratch<double> bs;
    calc_path_state(m, kin, m.muscles[i].path, w, ps, bs);
    MJ h, e;
    muscle_rows(gm, i, MJ(in.a[i], 0), MJ(in.fT[i], 1), MJ(in.dfT[i], 2), MJ(ps.length), MJ(0.0), h, e);
    out.muscle_length[i] = ps.length;
    out.hill[i] = h.a;
    out.metabolic[i] = e.a;
    J.hill[i] = {{}, {}, h.v[1], h.v[2], h.v[0]};
    J.metabolic[i] = {{}, {}, e.v[1], e.v[2], e.v[0]};
  }
}

}  // namespace footbench
