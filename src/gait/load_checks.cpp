#include "gait/load_checks.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "io/input_error.hpp"

namespace footbench {
namespace {

std::string number(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

double mean_vertical_grf(const Model& model, const CoordinateTrajectory& t) {
  return analyze_gait(model, t).mean_vertical_grf_N;
}

}  // namespace

std::vector<LoadCheck> check_gait_loads(const Model& m, const CoordinateTrajectory& t, const GaitAnalysis& a,
                                        const LoadCheckLimits& lim) {
  std::vector<LoadCheck> out;
  const double bw = a.body_weight_N;
  LoadCheck grf{"mean_vertical_grf", std::abs(a.mean_vertical_grf_N / bw - 1.0), lim.mean_vertical_grf_tolerance_bw,
                "BW", "over one cycle the mean vertical GRF equals body weight (abs(mean / BW - 1))"};
  grf.applies = t.periodic;
  if (!grf.applies) grf.rule += "; not checked: the trajectory is not one periodic cycle";
  out.push_back(grf);
  out.push_back({"pelvis_residual_force_rms", a.pelvis_residual_rms_N / bw, lim.residual_force_rms_bw, "BW",
                 "RMS pelvis residual force (the force on the floating base that neither the ground nor "
                 "gravity supplies)"});
  out.push_back({"pelvis_residual_moment_rms", a.pelvis_residual_moment_rms_Nm / bw, lim.residual_moment_rms_bw_m,
                 "BW m", "RMS pelvis residual moment"});
  double deepest = 0;
  std::string where;
  double peak_foot = 0;
  for (const GaitSample& g : a.samples) {
    for (std::size_t k = 0; k < g.sphere_indentation.size(); ++k) {
      const double r = g.sphere_indentation[k] / m.contact_spheres[k].radius;
      if (r > deepest) {
        deepest = r;
        where = m.contact_spheres[k].name + " at t = " + number(g.time) + " s";
      }
    }
    for (const FootLoad& f : g.feet) peak_foot = std::max(peak_foot, f.force.norm() / bw);
  }
  out.push_back({"contact_indentation", deepest, lim.indentation_over_radius, "sphere radii",
                 "deepest contact-sphere indentation over its radius (at 2 the sphere's centre is a radius "
                 "below the floor: a foot sunk through it)" + (where.empty() ? std::string() : "; deepest: " + where)});
  out.push_back({"peak_foot_force", peak_foot, lim.peak_foot_force_bw, "BW", "largest GRF of either foot"});
  for (LoadCheck& c : out) c.passed = !c.applies || (std::isfinite(c.value) && c.value <= c.limit);
  return out;
}

Shortfalls load_check_shortfalls(const std::vector<LoadCheck>& checks) {
  Shortfalls s;
  for (const LoadCheck& c : checks)
    if (!c.passed)
      s.push_back({"load check " + c.name, number(c.value) + " " + c.unit + " exceeds the limit " + number(c.limit) +
                                               " " + c.unit + " (" + c.rule + "): the computed loads cannot be trusted"});
  return s;
}

int vertical_base_coordinate(const Model& m) {
  for (const Joint& j : m.joints) {
    if (j.parent != kGround) continue;
    for (const TransformAxis& ax : j.transform)
      if (!ax.is_rotation && ax.coordinate >= 0 && (j.R_parent_F * ax.axis).y() > 0.999) return ax.coordinate;
  }
  throw InputError(m.file, "joints", "(floating base)",
                   "--ground-offset needs a vertical translation of the body on ground (pelvis_ty)");
}

void apply_ground_offset(const Model& m, CoordinateTrajectory& t, double offset_m) {
  t.q.col(vertical_base_coordinate(m)).array() += offset_m;
}

double fit_ground_offset(const Model& m, const CoordinateTrajectory& t0) {
  const int c = vertical_base_coordinate(m);
  double bw = 0;
  for (const Body& b : m.bodies) bw += b.is_frame ? 0.0 : b.mass;
  bw *= -m.gravity.y();
  CoordinateTrajectory t = t0;
  auto excess = [&](double d) {  // mean vertical GRF - BW, falls as the pelvis is raised
    t.q.col(c) = t0.q.col(c).array() + d;
    return mean_vertical_grf(m, t) - bw;
  };
  double lo = -0.5, hi = 0.5;
  const double f_lo = excess(lo), f_hi = excess(hi);
  if (!(f_lo >= 0 && f_hi <= 0))
    throw InputError(t0.file, "--ground-offset", "auto",
                     "no vertical offset within 0.5 m of the file's pelvis height makes the mean vertical GRF "
                     "equal body weight (mean GRF " + number((f_lo + bw) / bw) + " BW at -0.5 m, " +
                         number((f_hi + bw) / bw) + " BW at +0.5 m)");
  while (hi - lo > 1e-6) {
    const double mid = 0.5 * (lo + hi);
    (excess(mid) > 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace footbench
