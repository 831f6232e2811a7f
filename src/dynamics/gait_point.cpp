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
  ForceWorkspace<SJ> forces_j;
  std::vector<SJ> q_j, qd_j, qdd_j, inertial_j;
  ForceWorkspace<double> forces_act;  // the actuators' pass (and the double kinematics)
  ForceWorkspace<GJ> forces_g;        // one path group's pass
  std::vector<GJ> q_g, qd_g, tendon_g;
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
  gm.all = select_forces(m);
  ForceChoice choice;
  choice.measure_inactive_paths = false;
  choice.kinds = ForceKindSet().without(
      {ForceKind::kLigament, ForceKind::kPlantarFascia, ForceKind::kMuscle, ForceKind::kActuator});
  gm.skeleton = select_forces(m, choice);
  choice.kinds = ForceKindSet::only({ForceKind::kActuator});
  gm.actuators = select_forces(m, choice);
  choice.kinds = ForceKindSet::only({ForceKind::kLigament, ForceKind::kPlantarFascia, ForceKind::kMuscle});
  const ForceSelection paths = select_forces(m, choice);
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
      GaitPointModel::Group& g = gm.groups.emplace_back();
      g.slot.assign(n, -1);
      for (int c = 0; c < n; ++c)
        if (!m.coordinates[c].locked && find(c) == r) {
          g.slot[c] = static_cast<int>(g.coordinates.size());
          g.coordinates.push_back(c);
        }
      // The group's path elements (set below) of the gait selection.
      g.forces = paths;
      for (auto* mask : {&g.forces.ligaments, &g.forces.fasciae, &g.forces.muscles})
        std::fill(mask->begin(), mask->end(), 0);
    }
    return group_of_root[r];
  };
  for (std::size_t i = 0; i < m.muscles.size(); ++i) {
    const int g = group_of(gm.muscle_span[i]);
    gm.muscle_group.push_back(g);
    if (g >= 0 && paths.muscles[i]) {
      gm.groups[g].muscles.push_back(static_cast<int>(i));
      gm.groups[g].forces.muscles[i] = 1;
    }
  }
  for (std::size_t i = 0; i < m.ligaments.size(); ++i) {
    const int g = group_of(lig_span[i]);
    if (g >= 0) gm.groups[g].forces.ligaments[i] = paths.ligaments[i];
  }
  for (std::size_t i = 0; i < m.plantar_fasciae.size(); ++i) {
    const int g = group_of(fas_span[i]);
    if (g >= 0) gm.groups[g].forces.fasciae[i] = paths.fasciae[i];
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
  ws.forces.qddot = in.qddot;
  calc_applied_forces(m, gm.all, in.q, in.qdot, cspan(ws.tendon), in.a_act, ws.forces);
  ws.inertial.assign(n, 0.0);
  add_inertial_forces(m, ws.forces.kin, ws.forces.motion, std::span<double>(ws.inertial));
  out.dynamics.resize(n);
  for (std::size_t j = 0; j < n; ++j) out.dynamics[j] = ws.inertial[j] - ws.forces.Q[j];
  out.coordinate_moment = ws.forces.coordinate_moments;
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

namespace {

// Sizes the outputs and zeroes the Jacobian's blocks.
void start_jacobian(const GaitPointModel& gm, GaitPointValues& out, GaitPointJacobian& J) {
  const Model& m = *gm.model;
  const int n = static_cast<int>(m.coordinates.size()), nm = static_cast<int>(m.muscles.size());
  const int na = static_cast<int>(m.actuators.size());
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
}

// 1. Skeleton: inertial - (gravity + contact + coordinate moments), Jets over free (q, qdot).
void skeleton_pass(const GaitPointModel& gm, const GaitPointInput& in, GaitPointValues& out,
                   GaitPointJacobian& J, GaitPointWorkspace& ws) {
  const Model& m = *gm.model;
  const int n = static_cast<int>(m.coordinates.size()), nf = static_cast<int>(gm.free.size());
  ws.q_j.resize(n);
  ws.qd_j.resize(n);
  ws.qdd_j.resize(n);
  for (int c = 0; c < n; ++c) {
    const int k = gm.slot_of[c];
    ws.q_j[c] = k >= 0 ? SJ(in.q[c], k) : SJ(in.q[c]);
    ws.qd_j[c] = k >= 0 ? SJ(in.qdot[c], nf + k) : SJ(in.qdot[c]);
    ws.qdd_j[c] = SJ(in.qddot[c]);
  }
  ws.forces_j.qddot = cspan(ws.qdd_j);
  calc_applied_forces(m, gm.skeleton, cspan(ws.q_j), cspan(ws.qd_j), std::span<const SJ>(),
                      std::span<const SJ>(), ws.forces_j);
  ws.inertial_j.assign(n, SJ(0.0));
  add_inertial_forces(m, ws.forces_j.kin, ws.forces_j.motion, std::span<SJ>(ws.inertial_j));
  for (int j = 0; j < n; ++j) {
    const SJ d = ws.inertial_j[j] - ws.forces_j.Q[j];
    out.dynamics[j] = d.a;
    for (int k = 0; k < nf; ++k) {
      J.dyn_q(j, gm.free[k]) = d.v[k];
      J.dyn_qdot(j, gm.free[k]) = d.v[nf + k];
    }
  }
  const std::size_t ncm = m.coordinate_moments.size();
  out.coordinate_moment.resize(ncm);
  J.coordinate_moment_dq.assign(ncm, 0.0);
  for (std::size_t i = 0; i < ncm; ++i) {
    const SJ& t = ws.forces_j.coordinate_moments[i];
    const int k = gm.slot_of[m.coordinate_moments[i].coordinate];
    out.coordinate_moment[i] = t.a;
    if (k >= 0) J.coordinate_moment_dq[i] = t.v[k];
  }
}

// 2. Actuators: subtracted from the balance so far, in double; linear in a_act. The pass's
// kinematics give the mass matrix, d dynamics / d qddot.
void actuator_pass(const GaitPointModel& gm, const GaitPointInput& in, GaitPointValues& out,
                   GaitPointJacobian& J, GaitPointWorkspace& ws) {
  const Model& m = *gm.model;
  const int n = static_cast<int>(m.coordinates.size()), na = static_cast<int>(m.actuators.size());
  ForceWorkspace<double>& fa = ws.forces_act;
  fa.keep_linear_gains = true;
  fa.Q.assign(out.dynamics.begin(), out.dynamics.end());
  subtract_applied_forces(m, gm.actuators, in.q, in.qdot, std::span<const double>(), in.a_act, fa);
  std::copy(fa.Q.begin(), fa.Q.end(), out.dynamics.begin());
  if (gm.actuators.actuators)
    for (int i = 0; i < na; ++i)
      for (int j = 0; j < n; ++j) J.dyn_act(j, i) = 0.0 - fa.dQ_dactivation(j, i);
  {
    const Eigen::MatrixXd M = mass_matrix(m, fa.kin);
    for (int c : gm.free) J.dyn_qddot.col(c) = M.col(c);
  }

}

// The Hill and metabolic rows of group g's muscles, by a 5-slot Jet chained with l(q), v(q, qdot).
void group_muscle_rows(const GaitPointModel::Group& g, const GaitPointModel& gm, const GaitPointInput& in,
                       GaitPointValues& out, GaitPointJacobian& J, GaitPointWorkspace& ws) {
  const Model& m = *gm.model;
  const int n = static_cast<int>(m.coordinates.size());
  ForceWorkspace<GJ>& fg = ws.forces_g;
  for (int i : g.muscles) {
    const double fmax = m.muscles[i].hill.max_isometric_force;
    for (int j = 0; j < n; ++j) J.dyn_fT(j, i) = 0.0 - fmax * fg.dQ_dtendon_force(j, i);
    const GJ& l = fg.muscles[i].length;
    const GJ& v = fg.muscles[i].speed;
    out.muscle_length[i] = l.a;
    // + 0.0: a speed of exactly 0 as +0 (the assembly's -(dl/dq . qdot) gives -0), as this
    // evaluation has always given it.
    out.muscle_speed[i] = v.a + 0.0;
    // Hill and metabolic rows by a 5-slot Jet, chained with l(q), v(q, qdot).
    MJ h, e;
    muscle_rows(gm, i, MJ(in.a[i], 0), MJ(in.fT[i], 1), MJ(in.dfT[i], 2), MJ(l.a, 3),
                MJ(out.muscle_speed[i], 4), h, e);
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
        const int k = g.slot[span[s]];
        row.d_q[s] = x.v[3] * l.v[k] + x.v[4] * v.v[k];
        row.d_qdot[s] = x.v[4] * fg.dl_dq(span[s], i);
      }
    }
  }
}

// 3. Paths per group: Jets over the group's coordinates, subtracted from the balance so far
// (its values and its derivatives by the group's coordinates); the tendon forces F = fT Fmax
// enter linearly (dQ/dF), the muscle speeds linearly in qdot (dl/dq).
void group_passes(const GaitPointModel& gm, const GaitPointInput& in, GaitPointValues& out,
                  GaitPointJacobian& J, GaitPointWorkspace& ws) {
  const Model& m = *gm.model;
  const int n = static_cast<int>(m.coordinates.size()), nm = static_cast<int>(m.muscles.size());
  ForceWorkspace<GJ>& fg = ws.forces_g;
  fg.keep_linear_gains = true;
  fg.skip_negligible_path_terms = true;
  ws.qd_g.resize(n);
  ws.q_g.resize(n);
  ws.tendon_g.resize(nm);
  for (int c = 0; c < n; ++c) ws.qd_g[c] = GJ(in.qdot[c]);
  for (int i = 0; i < nm; ++i) ws.tendon_g[i] = GJ(in.fT[i] * m.muscles[i].hill.max_isometric_force);
  for (const GaitPointModel::Group& g : gm.groups) {
    const int ng = static_cast<int>(g.coordinates.size());
    for (int c = 0; c < n; ++c) ws.q_g[c] = g.slot[c] >= 0 ? GJ(in.q[c], g.slot[c]) : GJ(in.q[c]);
    fg.Q.resize(n);
    for (int j = 0; j < n; ++j) {
      fg.Q[j] = GJ(out.dynamics[j]);
      for (int k = 0; k < ng; ++k) fg.Q[j].v[k] = J.dyn_q(j, g.coordinates[k]);
    }
    subtract_applied_forces(m, g.forces, cspan(ws.q_g), cspan(ws.qd_g), cspan(ws.tendon_g),
                            std::span<const GJ>(), fg);
    for (int j = 0; j < n; ++j) {
      out.dynamics[j] = fg.Q[j].a;
      for (int k = 0; k < ng; ++k) J.dyn_q(j, g.coordinates[k]) = fg.Q[j].v[k];
    }
    group_muscle_rows(g, gm, in, out, J, ws);
  }
}

// Muscles whose length depends on no free coordinate.
void fixed_length_muscle_rows(const GaitPointModel& gm, const GaitPointInput& in, GaitPointValues& out,
                              GaitPointJacobian& J, GaitPointWorkspace& ws) {
  const Model& m = *gm.model;
  const int nm = static_cast<int>(m.muscles.size());
  ForceWorkspace<double>& fa = ws.forces_act;
  for (int i = 0; i < nm; ++i) {
    if (gm.muscle_group[i] >= 0) continue;
    PathState<double> ps;
    BlendScratch<double> bs;
    calc_path_state(m, fa.kin, m.muscles[i].path, gm.all.conditional_point_blend_width, ps, bs);
    MJ h, e;
    muscle_rows(gm, i, MJ(in.a[i], 0), MJ(in.fT[i], 1), MJ(in.dfT[i], 2), MJ(ps.length), MJ(0.0), h, e);
    out.muscle_length[i] = ps.length;
    out.hill[i] = h.a;
    out.metabolic[i] = e.a;
    J.hill[i] = {{}, {}, h.v[1], h.v[2], h.v[0]};
    J.metabolic[i] = {{}, {}, e.v[1], e.v[2], e.v[0]};
  }
}

}  // namespace

void evaluate_gait_point_jacobian(const GaitPointModel& gm, const GaitPointInput& in,
                                  GaitPointValues& out, GaitPointJacobian& J, GaitPointWorkspace& ws) {
  check_sizes(gm, in);
  start_jacobian(gm, out, J);
  skeleton_pass(gm, in, out, J, ws);
  actuator_pass(gm, in, out, J, ws);
  group_passes(gm, in, out, J, ws);
  fixed_length_muscle_rows(gm, in, out, J, ws);
}

}  // namespace footbench
