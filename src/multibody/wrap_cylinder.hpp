// Wrapping of one straight path segment P1-P2 over a cylinder (OpenSim WrapCylinder), templated on
// the scalar type (double, ceres::Jet). Everything here is in the cylinder frame C: axis = z,
// centred at the origin, radius r, length L (the cylinder spans z in [-L/2, L/2]). Units: m, rad.
//
// Geometry (exact geodesic; own derivation):
//   In the plane normal to the axis each end point P_i (radial distance rho_i > r) has two tangent
//   points at angles phi_i +- beta_i, phi_i = atan2(y_i, x_i), beta_i = atan2(a_i, r), where
//   a_i = sqrt(rho_i^2 - r^2) is the projected length of the straight piece. A path that leaves P1
//   at phi1 + beta1 runs counter-clockwise about +z (CCW) and arrives at P2's phi2 - beta2; the
//   clockwise (CW) path uses phi1 - beta1 and phi2 + beta2. theta (> 0) is the arc angle travelled
//   in the chosen sense. Unrolling the cylinder surface (and the two tangent planes) turns the
//   shortest path into a straight line, so with s = a1 + r theta + a2 (projected length) and
//   dz = z2 - z1:
//     length = sqrt(s^2 + dz^2),  z_T1 = z1 + dz a1 / s,  z_T2 = z1 + dz (a1 + r theta) / s,
//   i.e. the axial coordinate varies linearly with arc length (a helix on the cylinder) and the
//   three pieces are a_1 length/s, r theta length/s, a_2 length/s. The tangent points minimise the
//   length over all points of the surface (for the chosen sense), which is what makes the envelope
//   theorem exact in paths.hpp (the cylinder body receives the tension at both tangent points).
//
// When does the segment wrap, and on which side: OpenSim's rule, read in opensim-core
// OpenSim/Simulation/Wrap/WrapCylinder.cpp (WrapCylinder::wrapLine, commit 009c343) and
// WrapObject.cpp (WrapObject::extendFinalizeFromProperties: quadrant "-y" means wrap axis y, sign
// -1), with sgn(v) = +1 for v >= 0 and -1 otherwise (OpenSim/Common/SimmMacros.h DSIGN):
//   1. If P1 or P2 lies inside the (infinite) cylinder, rho < r: no wrap (OpenSim "insideRadius").
//   2. "crosses": the closest point N of the infinite line P1P2 to the axis is nearer than r and lies
//      strictly between P1 and P2 (parameter 0 < t < 1).
//   3. Unrestricted ("all"): wrap iff crosses.
//   4. Restricted to side sign s of axis k (x or y): if P1 or P2 is on the active side
//      (sgn(P[k]) == s): wrap iff crosses, or if P1 and P2 are on opposite sides and
//      sgn(N[k]) != s (the straight line passes the cylinder on the forbidden side, so the path is
//      pulled round the active side); otherwise no wrap. If neither end point is on the active side
//      the segment wraps (over the active side) — OpenSim has no early exit for that case.
//   5. Sense of the restricted wrap (OpenSim's candidate table): with a = CCW start point,
//      b = CW start point at P1 and a', b' the corresponding points at P2 ("a" = phi + beta):
//        both P1 candidates active:  CW if P2's "+" candidate is active, else CCW;
//        only the "+" one active: CCW;  only the "-" one active: CW;
//        none active: CW if P2's "+" candidate is active, else CCW if P2's "-" one is active,
//        else the pair with the larger unsigned angle (OpenSim alpha > beta test).
//      Unrestricted: the shorter of the two senses.
//   6. Finite length: no wrap if both tangent points lie outside |z| <= L/2.
// Where this differs from OpenSim:
//   * OpenSim places the tangent points axially by intersecting their axis-parallel lines with the
//     plane through P1, P2 and an "apex" point, and for a path with a single wrap object does not
//     iterate towards tangency (_make_spiral_path: the adjustment runs only if !singleWrap). Its
//     length |P1 T1| + sqrt((r theta)^2 + dz_T^2) + |T2 P2| is therefore >= the geodesic length
//     here, the difference being second order in the axial slope. The in-plane tangent angles, and
//     hence theta, are the same.
//   * OpenSim takes theta = acos(.) in [0, pi] and a "long wrap" flag; here theta is the angle
//     travelled in the chosen sense, in [0, 2 pi), which is the same in every regular case.
//   * In step 6 OpenSim tests its own (plane-slid) tangent points; here the geodesic ones.
//   * A segment parallel to the axis never "crosses" (OpenSim: IntersectLines fails, NaN compares
//     false); its N is taken as P1.
//   * Unrestricted sense: OpenSim picks the largest dot product among all four candidate pairs;
//     here the shorter of the two consistent senses (the same when the line crosses the cylinder).
// The reference tables (D'Hondt et al. 2024 plantar fascia; De Groote et al. 2016, static solution)
// were computed with the same geodesic and "wrapping
// only on the -y side", without OpenSim's rule (docs/decisions.md). On the nominal model they agree
// with
// this implementation to their printed precision (PF grid of D'Hondt et al. 2024 plantar fascia:
// max 4.8e-6 m, identical
// wrapped/unwrapped cells; flex_hal and FDB rows of De Groote et al. 2016, static solution: 4.4e-6
// m), see tests/multibody/nominal_model_test.cpp. Re-doing OpenSim's plane construction of the
// tangent points on the same inputs (a throw-away check, not part of the code) adds at most 2.5e-7
// m to the
// PF length on the D'Hondt et al. 2024 plantar fascia grid and 3.4e-6 m over q_mtj in [-30, 30]
// deg, q_mtp in [-40, 60] deg; In that range the PF's status turns from "mandatory" to "wrapped"
// (step 4, neither end point on the active side) once both end points are above the cylinder's x-z
// plane (q_mtj >~ 17 deg with q_mtp >~ 23 deg); the sense and the length do not change at that
// switch.
//
// Transitions: the decisions are taken on the scalar part (comparisons of ceres::Jet look at the
// value only), so derivatives are those of the active branch. At the tangency switch (a crossing
// line becomes tangent) theta -> 0 and the length is continuous with a continuous first
// derivative; at the quadrant switches of step 4 (and at step 1 and 6) the length can jump.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <type_traits>

#include "model/model.hpp"

namespace footbench {

enum class WrapStatus {
  kNoWrap,     // the segment stays straight
  kInside,     // an end point is inside the cylinder: no wrap (OpenSim insideRadius)
  kWrapped,    // wrapped because of the quadrant rule although the line misses the cylinder
  kMandatory,  // wrapped: the straight line crosses the cylinder (OpenSim mandatoryWrap)
};

template <typename T>
struct CylinderWrap {
  WrapStatus status = WrapStatus::kNoWrap;
  int sense = 0;  // +1: counter-clockwise about +z (cylinder axis), -1: clockwise
  Eigen::Matrix<T, 3, 1> t1_C = Eigen::Matrix<T, 3, 1>::Zero();  // tangent points, cylinder
  Eigen::Matrix<T, 3, 1> t2_C = Eigen::Matrix<T, 3, 1>::Zero();  // frame [m]
  T theta = T(0.0);                   // arc angle travelled [rad]
  T straight1 = T(0.0), arc = T(0.0), straight2 = T(0.0);  // |P1 T1|, helix T1..T2, |T2 P2| [m]

  bool wrapped() const { return status == WrapStatus::kWrapped || status == WrapStatus::kMandatory; }
  T length() const { return straight1 + arc + straight2; }
};

namespace wrap_detail {
// OpenSim DSIGN: +1 for v >= 0, -1 otherwise (decided on the scalar part).
template <typename T>
int side(const T& v) {
  return v >= T(0.0) ? 1 : -1;
}
// Coordinate along axis k (0 = x, 1 = y) of the point at angle ang on a circle of radius r.
template <typename T>
T circle_coordinate(int k, const T& ang, double r) {
  using std::cos;
  using std::sin;
  return k == 0 ? T(r) * cos(ang) : T(r) * sin(ang);
}
// Unsigned angle between directions at angles u and v, in [0, pi].
inline double unsigned_angle(double u, double v) {
  return std::abs(std::remainder(u - v, 2.0 * std::numbers::pi));
}
template <typename T>
double value(const T& x) {
  // Scalar part, for the one decision that needs a number (step 5, "none active").
  if constexpr (std::is_arithmetic_v<T>) {
    return static_cast<double>(x);
  } else {
    return value(x.a);
  }
}
// Brings an angle into [-1e-9, 2 pi - 1e-9): a tangency (theta -> 0) stays near 0 on both sides
// instead of jumping to 2 pi. Whole turns are removed at once (a loop of 2 pi steps never ends
// for a huge angle, where a + 2 pi == a); a non-finite angle is returned as it is (the point's
// check reports it).
template <typename T>
T wrap_angle(T a) {
  const double two_pi = 2.0 * std::numbers::pi, tol = 1e-9;
  const double v = value(a);
  if (!std::isfinite(v)) return a;
  const double turns = std::floor((v + tol) / two_pi);
  if (turns != 0) a -= T(turns * two_pi);
  if (a < T(-tol)) a += T(two_pi);  // rounding of the line above
  if (a >= T(two_pi - tol)) a -= T(two_pi);
  return a;
}
}  // namespace wrap_detail

// Wraps segment p1_C -> p2_C (cylinder frame) over the cylinder; see the header comment.
template <typename T>
CylinderWrap<T> wrap_cylinder(const Eigen::Matrix<T, 3, 1>& p1_C,
                              const Eigen::Matrix<T, 3, 1>& p2_C, double radius, double length,
                              const WrapQuadrant& quadrant) {
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  using wrap_detail::side;
  CylinderWrap<T> w;
  const double r2 = radius * radius;
  const T rho1_sq = p1_C.x() * p1_C.x() + p1_C.y() * p1_C.y();
  const T rho2_sq = p2_C.x() * p2_C.x() + p2_C.y() * p2_C.y();

  // 1. An end point inside the cylinder: no wrap.
  if (rho1_sq < T(r2) || rho2_sq < T(r2)) {
    w.status = WrapStatus::kInside;
    return w;
  }

  // 2. Closest approach N of the infinite line P1P2 to the axis (projected on the x-y plane).
  const T dx = p2_C.x() - p1_C.x(), dy = p2_C.y() - p1_C.y();
  const T d2 = dx * dx + dy * dy;
  T nx = p1_C.x(), ny = p1_C.y();
  bool crosses = false;
  if (d2 > T(1e-24)) {
    const T t = -(p1_C.x() * dx + p1_C.y() * dy) / d2;
    nx = p1_C.x() + t * dx;
    ny = p1_C.y() + t * dy;
    crosses = nx * nx + ny * ny < T(r2) && t > T(0.0) && t < T(1.0);
  }

  // 3./4. Does it wrap?
  const bool restricted = quadrant.axis >= 0;
  const int k = quadrant.axis, s = quadrant.sign;
  if (!restricted) {
    if (!crosses) return w;
    w.status = WrapStatus::kMandatory;
  } else {
    const T n_k = k == 0 ? nx : ny;
    const int s1 = side(p1_C[k]), s2 = side(p2_C[k]);
    if (s1 == s || s2 == s) {
      if (crosses) {
        w.status = WrapStatus::kMandatory;
      } else if (s1 != s2 && side(n_k) != s) {
        w.status = WrapStatus::kWrapped;
      } else {
        return w;
      }
    } else {
      w.status = WrapStatus::kWrapped;  // both ends on the inactive side: OpenSim wraps
    }
  }

  // Tangent candidates in the plane normal to the axis. a_i: projected straight lengths (soft
  // square root: rho = r exactly would otherwise be sqrt(0) under a Jet).
  const T a1 = sqrt(rho1_sq - T(r2) + T(1e-24));
  const T a2 = sqrt(rho2_sq - T(r2) + T(1e-24));
  const T phi1 = atan2(p1_C.y(), p1_C.x()), phi2 = atan2(p2_C.y(), p2_C.x());
  const T beta1 = atan2(a1, T(radius)), beta2 = atan2(a2, T(radius));
  const T ang1_plus = phi1 + beta1, ang1_minus = phi1 - beta1;  // P1: CCW start / CW start
  const T ang2_plus = phi2 + beta2, ang2_minus = phi2 - beta2;  // P2: CW end / CCW end
  const T theta_ccw = wrap_detail::wrap_angle(T(ang2_minus - ang1_plus));
  const T theta_cw = wrap_detail::wrap_angle(T(ang1_minus - ang2_plus));

  // 5. Sense of the wrap.
  int sense;
  if (!restricted) {
    sense = theta_ccw <= theta_cw ? +1 : -1;
  } else {
    auto active = [&](const T& ang) { return side(wrap_detail::circle_coordinate(k, ang, radius)) == s; };
    const bool a1p = active(ang1_plus), a1m = active(ang1_minus);
    const bool a2p = active(ang2_plus), a2m = active(ang2_minus);
    if (a1p && a1m) {
      sense = a2p ? -1 : +1;
    } else if (a1p) {
      sense = +1;
    } else if (a1m) {
      sense = -1;
    } else if (a2p) {
      sense = -1;
    } else if (a2m) {
      sense = +1;
    } else {
      using wrap_detail::value;
      const double alpha = wrap_detail::unsigned_angle(value(ang1_plus), value(ang2_minus));
      const double beta = wrap_detail::unsigned_angle(value(ang1_minus), value(ang2_plus));
      sense = alpha > beta ? +1 : -1;
    }
  }
  w.sense = sense;
  const T ang1 = sense > 0 ? ang1_plus : ang1_minus;
  const T ang2 = sense > 0 ? ang2_minus : ang2_plus;
  w.theta = sense > 0 ? theta_ccw : theta_cw;

  // Geodesic: the unrolled path is a straight line of projected length s_proj and rise dz.
  const T arc_proj = T(radius) * w.theta;
  const T s_proj = a1 + arc_proj + a2;
  const T dz = p2_C.z() - p1_C.z();
  const T total = sqrt(s_proj * s_proj + dz * dz + T(1e-24));
  const T z_t1 = p1_C.z() + dz * a1 / s_proj;
  const T z_t2 = p1_C.z() + dz * (a1 + arc_proj) / s_proj;

  // 6. Finite cylinder: no wrap if both tangent points are beyond its ends.
  const T half = T(0.5 * length);
  if ((z_t1 < -half || z_t1 > half) && (z_t2 < -half || z_t2 > half)) {
    CylinderWrap<T> none;
    return none;
  }

  w.t1_C = Eigen::Matrix<T, 3, 1>(T(radius) * cos(ang1), T(radius) * sin(ang1), z_t1);
  w.t2_C = Eigen::Matrix<T, 3, 1>(T(radius) * cos(ang2), T(radius) * sin(ang2), z_t2);
  w.straight1 = a1 * total / s_proj;
  w.arc = arc_proj * total / s_proj;
  w.straight2 = a2 * total / s_proj;
  return w;
}

}  // namespace footbench
