// Path geometry of ligaments, the plantar fascia and muscles, templated on the scalar type
// (double, ceres::Jet). Units: m, N, N m, rad.
//
//   calc_path(model, kin, path, geom): the active path points in ground (an OpenSim
//     ConditionalPathPoint is active while its coordinate lies in [min, max], decided on the scalar
//     part of q), the cylinder wraps (wrap_cylinder.hpp: exact geodesic, OpenSim's quadrant and
//     activation rule) and the total length l.
//   add_path_tension(model, kin, geom, F, Q): Q_j += -F dl/dq_j. Each straight piece pulls its two
//     end points towards each other with F; a wrap contributes through its two tangent points,
//     which are attributed to the cylinder's body. This is exact: the tangent points minimise the
//     length over the cylinder surface, so (envelope theorem) dl/dq equals the derivative with the
//     tangent points held fixed in the cylinder body, and the helix length between two points fixed
//     in one body is constant.
//   moment_arms(model, kin, geom): r_j = -dl/dq_j (OpenSim sign convention, OpenSim's conventions).
//
// Lengths are soft norms sqrt(|d|^2 + eps^2), eps = 1e-12 m, so no Jet ever takes sqrt(0).
// Which path segment a wrap acts on follows OpenSim GeometryPath::applyWrapObjects (opensim-core
// OpenSim/Simulation/Model/GeometryPath.cpp): among the segments between consecutive active points
// in the wrap's range [first, last] (trimmed to active points), the first one whose straight line
// crosses the cylinder, else the wrapped one with the smallest length increase. Several wraps on
// the same segment (OpenSim iterates them up to 8 times) are not supported: calc_path throws.
// Wrap on/off is a kink (or jump, see wrap_cylinder.hpp) in l(q); derivatives are those of the
// active branch.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "multibody/kinematics.hpp"
#include "multibody/wrap_cylinder.hpp"
#include "model/model.hpp"

namespace footbench {

namespace path_detail {
template <typename T>
T soft_norm(const Vec3T<T>& d) {
  using std::sqrt;
  return sqrt(d.squaredNorm() + T(1e-24));
}

// Location of a path point in its body: fixed, or (moving path point) functions of coordinates.
template <typename T>
Vec3T<T> location_in_body(const PathPoint& p, const std::vector<T>& q) {
  Vec3T<T> r = to_T<T>(p.location_B);
  if (!p.is_moving()) return r;
  for (int i = 0; i < 3; ++i)
    if (p.moving_coordinate[i] >= 0)
      r[i] = p.moving[i](q.at(static_cast<std::size_t>(p.moving_coordinate[i])));
  return r;
}

inline double scalar(double v) { return v; }
template <typename J>
double scalar(const J& v) {
  return v.a;
}

template <typename T>
bool is_active(const PathPoint& p, const std::vector<T>& q) {
  if (p.condition_coordinate < 0) return true;
  const T& v = q.at(static_cast<std::size_t>(p.condition_coordinate));
  return v >= T(p.condition_min) && v <= T(p.condition_max);
}

// Pose of a wrap cylinder in ground.
template <typename T>
struct CylinderPose {
  Mat3T<T> R_W_C;
  Vec3T<T> o_W;
};
template <typename T>
CylinderPose<T> cylinder_pose(const Kinematics<T>& kin, const WrapCylinder& cyl) {
  const BodyPose<T>& X = kin.X_W[cyl.body];
  return {X.R_W_B * cyl.R_B_C.template cast<T>(), point_in_ground(kin, cyl.body, cyl.translation_B)};
}
}  // namespace path_detail

template <typename T>
struct PathGeometry {
  struct Point {
    int body = kGround;  // the body the point moves with (the cylinder's body for tangent points)
    Vec3T<T> p_W;        // position in ground [m]
    int path_point = -1;        // index into Path::points; -1 for a wrap tangent point
    int wrap = -1;              // index into Path::wraps for a tangent point, else -1
    bool arc_to_next = false;   // the piece to the next point runs over the cylinder
  };
  std::vector<Point> points;  // in path order, tangent points included
  std::vector<bool> wrapped;  // per Path::wraps entry
  std::vector<T> arc_length;  // per Path::wraps entry: length on the cylinder [m] (0 if unwrapped)
  T length = T(0.0);          // total path length [m]
  const Path* path = nullptr;  // the path this geometry is of (moving points need it)

  // Scratch of calc_path, kept to avoid allocations in solver loops.
  std::vector<int> active_;   // indices of the active path points
  std::vector<Vec3T<T>> p_W_;  // their positions in ground
  std::vector<int> seg_wrap_;  // per active segment: the wrap acting on it, or -1
  std::vector<CylinderWrap<T>> seg_result_;
  std::vector<path_detail::CylinderPose<T>> seg_pose_;
  // Scratch of add_path_tension (mutable: it takes the geometry as const): per body, the summed
  // force and its moment about the origin.
  mutable std::vector<Vec3T<T>> body_force_, body_torque_;
  mutable std::vector<int> touched_;
};

// Computes the active points, wraps and length of `path` at the pose in `kin` (from
// calc_kinematics). Returns the length [m] (also in geom.length).
// `forced` (optional, one entry per path point): -1 decide by the condition, 0 inactive, 1 active.
template <typename T>
T calc_path(const Model& model, const Kinematics<T>& kin, const Path& path, PathGeometry<T>& geom,
            const std::vector<signed char>* forced = nullptr) {
  using P = typename PathGeometry<T>::Point;
  const int np = static_cast<int>(path.points.size());
  const int nw = static_cast<int>(path.wraps.size());

  // Active points, in ground.
  std::vector<int>& active = geom.active_;  // indices into path.points
  std::vector<Vec3T<T>>& p_W = geom.p_W_;
  active.clear();
  p_W.clear();
  for (int i = 0; i < np; ++i) {
    const PathPoint& pp = path.points[i];
    const signed char f = forced ? (*forced)[static_cast<std::size_t>(i)] : -1;
    if (f == 0 || (f < 0 && !path_detail::is_active(pp, kin.q))) continue;
    active.push_back(i);
    p_W.push_back(point_in_ground(kin, pp.body, path_detail::location_in_body(pp, kin.q)));
  }
  const int na = static_cast<int>(active.size());
  if (na < 2)
    throw std::invalid_argument("calc_path: fewer than 2 active path points (" +
                                std::to_string(na) + " of " + std::to_string(np) + ")");

  // Wraps: per active segment k (active[k] -> active[k+1]) the wrap acting on it, if any.
  std::vector<int>& seg_wrap = geom.seg_wrap_;
  std::vector<CylinderWrap<T>>& seg_result = geom.seg_result_;
  std::vector<path_detail::CylinderPose<T>>& seg_pose = geom.seg_pose_;
  seg_wrap.assign(na - 1, -1);
  if (nw > 0) {
    seg_result.resize(na - 1);
    seg_pose.resize(na - 1);
  }
  geom.wrapped.assign(nw, false);
  geom.arc_length.assign(nw, T(0.0));
  for (int w = 0; w < nw; ++w) {
    const PathWrap& pw = path.wraps[w];
    const WrapCylinder& cyl = model.cylinders.at(pw.cylinder);
    const path_detail::CylinderPose<T> pose = path_detail::cylinder_pose(kin, cyl);
    int best = -1;
    CylinderWrap<T> best_result;
    T best_change = T(0.0);
    for (int k = 0; k + 1 < na; ++k) {
      if (active[k] < pw.first_point || active[k + 1] > pw.last_point) continue;
      const Vec3T<T> p1_C = pose.R_W_C.transpose() * (p_W[k] - pose.o_W);
      const Vec3T<T> p2_C = pose.R_W_C.transpose() * (p_W[k + 1] - pose.o_W);
      CylinderWrap<T> res = wrap_cylinder(p1_C, p2_C, cyl.radius, cyl.length, cyl.quadrant);
      if (!res.wrapped()) continue;
      if (res.status == WrapStatus::kMandatory) {
        best = k;
        best_result = res;
        break;
      }
      const T change = res.length() - path_detail::soft_norm<T>(p_W[k + 1] - p_W[k]);
      if (best < 0 || change < best_change) {
        best = k;
        best_result = res;
        best_change = change;
      }
    }
    if (best < 0) continue;
    if (seg_wrap[best] >= 0)
      throw std::invalid_argument("calc_path: two wraps (" + std::to_string(seg_wrap[best]) +
                                  ", " + std::to_string(w) +
                                  ") act on one path segment; not supported");
    seg_wrap[best] = w;
    seg_result[best] = best_result;
    seg_pose[best] = pose;
    geom.wrapped[w] = true;
    geom.arc_length[w] = best_result.arc;
  }

  // Points in order, tangent points inserted, and the length.
  geom.path = &path;
  geom.points.clear();
  geom.length = T(0.0);
  for (int k = 0; k < na; ++k) {
    const PathPoint& pp = path.points[active[k]];
    P pt;
    pt.body = pp.body;
    pt.p_W = p_W[k];
    pt.path_point = active[k];
    geom.points.push_back(pt);
    if (k + 1 == na) break;
    if (seg_wrap[k] < 0) {
      geom.length += path_detail::soft_norm<T>(p_W[k + 1] - p_W[k]);
      continue;
    }
    const int w = seg_wrap[k];
    const CylinderWrap<T>& res = seg_result[k];
    const path_detail::CylinderPose<T>& pose = seg_pose[k];
    const int cyl_body = model.cylinders[path.wraps[w].cylinder].body;
    P t1, t2;
    t1.body = t2.body = cyl_body;
    t1.wrap = t2.wrap = w;
    t1.p_W = pose.o_W + pose.R_W_C * res.t1_C;
    t2.p_W = pose.o_W + pose.R_W_C * res.t2_C;
    t1.arc_to_next = true;
    geom.length += path_detail::soft_norm<T>(t1.p_W - p_W[k]) + res.arc +
                   path_detail::soft_norm<T>(p_W[k + 1] - t2.p_W);
    geom.points.push_back(t1);
    geom.points.push_back(t2);
  }
  return geom.length;
}

// Q_j += -F dl/dq_j for a tension F [N] along the path in `geom` (from calc_path at the same pose).
// The forces of each straight piece are summed per body into one wrench (force and moment about
// the origin) before they are mapped to Q (kinematics.hpp add_wrench).
template <typename T>
void add_path_tension(const Model& model, const Kinematics<T>& kin, const PathGeometry<T>& geom,
                      const T& tension, std::span<T> Q) {
  const PathGeometry<T>& g = geom;
  const std::size_t nb = model.bodies.size();
  if (g.body_force_.size() != nb) {
    g.body_force_.assign(nb, Vec3T<T>::Zero());
    g.body_torque_.assign(nb, Vec3T<T>::Zero());
  }
  g.touched_.clear();
  auto add = [&](int b, const Vec3T<T>& p, const Vec3T<T>& f) {
    if (std::find(g.touched_.begin(), g.touched_.end(), b) == g.touched_.end()) {
      g.touched_.push_back(b);
      g.body_force_[b].setZero();
      g.body_torque_[b].setZero();
    }
    g.body_force_[b] += f;
    g.body_torque_[b] += p.cross(f);
  };
  const auto& pts = geom.points;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    if (pts[i].arc_to_next) continue;  // internal to the cylinder body
    if (pts[i].body == pts[i + 1].body) continue;  // no relative motion: no work
    const Vec3T<T> d = pts[i + 1].p_W - pts[i].p_W;
    const Vec3T<T> f = d * (tension / path_detail::soft_norm<T>(d));  // on point i, towards i+1
    add(pts[i].body, pts[i].p_W, f);
    add(pts[i + 1].body, pts[i + 1].p_W, Vec3T<T>(-f));
  }
  for (int b : g.touched_) add_wrench(model, kin, b, g.body_torque_[b], g.body_force_[b], Q);
  // A moving path point also moves in its body with its coordinates: the force on it does work
  // f . R_W_B dp_B/dq_c on each coordinate c of its location functions.
  if (!geom.path) return;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (pts[i].path_point < 0) continue;
    const PathPoint& pp = geom.path->points[static_cast<std::size_t>(pts[i].path_point)];
    if (!pp.is_moving()) continue;
    // The pull of the two neighbouring pieces on point i (also from a point on the same body:
    // the moving point moves relative to it).
    Vec3T<T> f = Vec3T<T>::Zero();
    if (i + 1 < pts.size()) {
      const Vec3T<T> d = pts[i + 1].p_W - pts[i].p_W;
      f += d * (tension / path_detail::soft_norm<T>(d));
    }
    if (i > 0) {
      const Vec3T<T> d = pts[i - 1].p_W - pts[i].p_W;
      f += d * (tension / path_detail::soft_norm<T>(d));
    }
    const Vec3T<T> f_B = kin.X_W[pp.body].R_W_B.transpose() * f;
    for (int k = 0; k < 3; ++k) {
      const int c = pp.moving_coordinate[k];
      if (c >= 0) Q[c] += f_B[k] * pp.moving[k].derivative(kin.q[static_cast<std::size_t>(c)]);
    }
  }
}

// Moment arms r_j = -dl/dq_j [m] (rotational coordinates) or [-] (translations), one per coordinate.
template <typename T>
std::vector<T> moment_arms(const Model& model, const Kinematics<T>& kin,
                           const PathGeometry<T>& geom) {
  std::vector<T> r(model.coordinates.size(), T(0.0));
  add_path_tension(model, kin, geom, T(1.0), std::span<T>(r));
  return r;
}

// Length and generalized forces of a unit tension of a path, with the conditional points blended
// in and out of their ranges (De Groote et al. 2016; docs/gait.md): each group of conditional
// points with the same coordinate and range has the weight S(q) = s((q - min)/w) s((max - q)/w),
// s(x) = (1 + tanh x)/2, and
//   l = sum over the on/off combinations A of the groups of w_A(q) l_A(q),
//   w_A = prod_{g in A} S_g prod_{g not in A} (1 - S_g),
//   unit_Q_j = -dl/dq_j = sum_A (w_A unit_Q_A,j - l_A dw_A/dq_j).
// A group is blended only while its coordinate lies within 20 w of a range end; farther away
// S is 0 or 1 to double precision and the point switches as OpenSim's. w = 0: OpenSim's sharp
// switch everywhere. At most 3 groups may be in transition at once (8 combinations).
template <typename T>
struct PathState {
  T length = T(0.0);     // m
  std::vector<T> unit_Q;  // per coordinate: -dl/dq_j (m or 1): generalized force of a 1 N tension
  int combinations = 1;  // path evaluations the blend needed
};

template <typename T>
struct BlendScratch {
  PathGeometry<T> geom;
  std::vector<signed char> forced;
  std::vector<T> unit_Q;
  struct Group {
    int coordinate;
    double lo, hi;
    T S, dS;  // weight and dS/dq
  };
  std::vector<Group> groups;
  std::vector<int> group_of_point;
};

namespace path_detail {
template <typename T>
[[gnu::noinline]] void calc_blended_path_state(const Model& model, const Kinematics<T>& kin,
                                               const Path& path, double blend_width,
                                               PathState<T>& out, BlendScratch<T>& scratch);
}  // namespace path_detail

template <typename T>
void calc_path_state(const Model& model, const Kinematics<T>& kin, const Path& path,
                     double blend_width, PathState<T>& out, BlendScratch<T>& scratch) {
  out.unit_Q.assign(model.coordinates.size(), T(0.0));
  out.combinations = 1;
  if (blend_width > 0) {
    path_detail::calc_blended_path_state(model, kin, path, blend_width, out, scratch);
    return;
  }
  out.length = calc_path(model, kin, path, scratch.geom);
  add_path_tension(model, kin, scratch.geom, T(1.0), std::span<T>(out.unit_Q));
}

namespace path_detail {
// The blend of calc_path_state (out.unit_Q is zero on entry).
template <typename T>
[[gnu::noinline]] void calc_blended_path_state(const Model& model, const Kinematics<T>& kin,
                                               const Path& path, double blend_width,
                                               PathState<T>& out, BlendScratch<T>& scratch) {
  using std::tanh;
  const std::size_t n = model.coordinates.size();
  // Groups in transition.
  scratch.groups.clear();
  scratch.group_of_point.assign(path.points.size(), -1);
  {
    for (std::size_t i = 0; i < path.points.size(); ++i) {
      const PathPoint& pp = path.points[i];
      if (pp.condition_coordinate < 0) continue;
      const T& x = kin.q[static_cast<std::size_t>(pp.condition_coordinate)];
      const double xv = scalar(x);
      const bool near = std::abs(xv - pp.condition_min) < 20 * blend_width ||
                        std::abs(pp.condition_max - xv) < 20 * blend_width;
      if (!near) continue;
      int g = -1;
      for (std::size_t k = 0; k < scratch.groups.size(); ++k)
        if (scratch.groups[k].coordinate == pp.condition_coordinate &&
            scratch.groups[k].lo == pp.condition_min && scratch.groups[k].hi == pp.condition_max)
          g = static_cast<int>(k);
      if (g < 0) {
        const T z1 = (x - T(pp.condition_min)) / T(blend_width);
        const T z2 = (T(pp.condition_max) - x) / T(blend_width);
        const T s1 = T(0.5) * (T(1.0) + tanh(z1)), s2 = T(0.5) * (T(1.0) + tanh(z2));
        // ds/dz = (1 - tanh^2)/2; dz1/dq = 1/w, dz2/dq = -1/w.
        const T d1 = T(0.5) * (T(1.0) - tanh(z1) * tanh(z1)) / T(blend_width);
        const T d2 = -T(0.5) * (T(1.0) - tanh(z2) * tanh(z2)) / T(blend_width);
        scratch.groups.push_back({pp.condition_coordinate, pp.condition_min, pp.condition_max,
                                  s1 * s2, d1 * s2 + s1 * d2});
        g = static_cast<int>(scratch.groups.size()) - 1;
      }
      scratch.group_of_point[i] = g;
    }
  }
  const int ng = static_cast<int>(scratch.groups.size());
  if (ng == 0) {
    out.length = calc_path(model, kin, path, scratch.geom);
    add_path_tension(model, kin, scratch.geom, T(1.0), std::span<T>(out.unit_Q));
    return;
  }
  if (ng > 3)
    throw std::invalid_argument("calc_path_state: " + std::to_string(ng) +
                                " conditional point groups in transition at once (at most 3)");
  out.length = T(0.0);
  out.combinations = 1 << ng;
  scratch.forced.assign(path.points.size(), -1);
  for (int A = 0; A < (1 << ng); ++A) {
    for (std::size_t i = 0; i < path.points.size(); ++i) {
      const int g = scratch.group_of_point[i];
      scratch.forced[i] = g < 0 ? -1 : static_cast<signed char>((A >> g) & 1);
    }
    // Weight and its derivative per group coordinate.
    T w = T(1.0);
    for (int g = 0; g < ng; ++g) w *= ((A >> g) & 1) ? scratch.groups[g].S : T(1.0) - scratch.groups[g].S;
    const T l = calc_path(model, kin, path, scratch.geom, &scratch.forced);
    scratch.unit_Q.assign(n, T(0.0));
    add_path_tension(model, kin, scratch.geom, T(1.0), std::span<T>(scratch.unit_Q));
    out.length += w * l;
    for (std::size_t j = 0; j < n; ++j) out.unit_Q[j] += w * scratch.unit_Q[j];
    for (int g = 0; g < ng; ++g) {
      // dw/dq_c for the group's coordinate: the product rule over the groups.
      T dw = ((A >> g) & 1) ? scratch.groups[g].dS : -scratch.groups[g].dS;
      for (int h = 0; h < ng; ++h)
        if (h != g) dw *= ((A >> h) & 1) ? scratch.groups[h].S : T(1.0) - scratch.groups[h].S;
      out.unit_Q[static_cast<std::size_t>(scratch.groups[g].coordinate)] -= l * dw;
    }
  }
}
}  // namespace path_detail

}  // namespace footbench
