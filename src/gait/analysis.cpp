#include "gait/analysis.hpp"

#include <algorithm>
#include <cmath>

#include "forces/applied_forces.hpp"
#include "io/input_error.hpp"
#include "multibody/dynamics.hpp"

namespace footbench {
namespace {

// 0 = right, 1 = left, -1 = neither: by the suffix of the sphere's body name.
int foot_of(const Model& m, const ContactSphere& s) {
  const std::string& b = m.bodies[s.body].name;
  if (b.size() > 2 && b.compare(b.size() - 2, 2, "_r") == 0) return 0;
  if (b.size() > 2 && b.compare(b.size() - 2, 2, "_l") == 0) return 1;
  return -1;
}

}  // namespace

GaitAnalysis analyze_gait(const Model& m, const CoordinateTrajectory& t) {
  GaitAnalysis out;
  for (std::size_t i = 0; i < m.contact_spheres.size(); ++i) {
    const int f = foot_of(m, m.contact_spheres[i]);
    if (f >= 0) out.foot_spheres[f].push_back(static_cast<int>(i));
  }
  if (out.foot_spheres[0].empty() || out.foot_spheres[1].empty())
    throw InputError(m.file, "contact_spheres", std::to_string(m.contact_spheres.size()) + " spheres",
                     "gait analysis needs contact spheres on both feet (bodies named *_r and *_l)");
  for (const Body& b : m.bodies) out.body_mass_kg += b.is_frame ? 0.0 : b.mass;
  out.body_weight_N = out.body_mass_kg * -m.gravity.y();
  for (const Joint& j : m.joints)  // the floating base: the joint(s) on ground
    if (j.parent == kGround)
      for (int c : j.coordinates)
        (m.coordinates[c].is_translation ? out.pelvis_translations : out.pelvis_rotations).push_back(c);

  // Everything but the muscles (their forces are unknown) and the actuators.
  ForceChoice choice;
  choice.kinds = ForceKindSet().without({ForceKind::kMuscle, ForceKind::kActuator});
  const ForceSelection sel = select_forces(m, choice);
  ForceWorkspace<double> ws;
  ws.keep_parts = true;
  BodyMotion<double> motion;
  const std::size_t nc = m.coordinates.size();
  const Eigen::Index n = t.time.size();
  std::vector<double> q(nc), qd(nc), qdd(nc), inertial(nc);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (std::size_t c = 0; c < nc; ++c) {
      q[c] = t.q(i, static_cast<Eigen::Index>(c));
      qd[c] = t.qdot(i, static_cast<Eigen::Index>(c));
      qdd[c] = t.qddot(i, static_cast<Eigen::Index>(c));
    }
    calc_applied_forces(m, sel, std::span<const double>(q), std::span<const double>(qd), {}, {}, ws);
    calc_body_motion(m, ws.kin, std::span<const double>(qd), std::span<const double>(qdd), motion);
    std::fill(inertial.begin(), inertial.end(), 0.0);
    add_inertial_forces(m, ws.kin, motion, std::span<double>(inertial));
    GaitSample s;
    s.time = t.time[i];
    s.tau_id.resize(nc);
    const auto& Qg = ws.Q_part[static_cast<int>(ForceKind::kGravity)];
    const auto& Qc = ws.Q_part[static_cast<int>(ForceKind::kContact)];
    for (std::size_t c = 0; c < nc; ++c) s.tau_id[c] = inertial[c] - Qg[c] - Qc[c];
    for (std::size_t k = 0; k < m.contact_spheres.size(); ++k) {
      s.sphere_force.push_back(ws.contact[k].force);
      s.sphere_point.push_back(ws.contact[k].point);
      s.sphere_indentation.push_back(ws.contact[k].indentation);
    }
    for (int f = 0; f < 2; ++f)
      for (int k : out.foot_spheres[f]) {
        s.feet[f].force += ws.contact[k].force;
        s.feet[f].moment += ws.contact[k].point.cross(ws.contact[k].force);
      }
    for (std::size_t k = 0; k < m.plantar_fasciae.size(); ++k) {
      s.fascia_force.push_back(ws.fasciae[k].tension);
      s.fascia_strain.push_back(ws.fasciae[k].length / m.plantar_fasciae[k].slack_length - 1.0);
      out.peak_plantar_fascia_force_N = std::max(out.peak_plantar_fascia_force_N, ws.fasciae[k].tension);
    }
    for (std::size_t k = 0; k < m.ligaments.size(); ++k) {
      s.ligament_force.push_back(ws.ligaments[k].tension);
      s.ligament_strain.push_back(ws.ligaments[k].length / m.ligaments[k].slack_length - 1.0);
    }
    s.coordinate_moment = ws.coordinate_moments;
    out.samples.push_back(std::move(s));
  }

  // Stance threshold (PredSim getStancePhaseSimulation.m): mass/3 "N", raised while no sample of
  // either foot falls below it.
  double thr = out.body_mass_kg / 3.0;
  const double start = thr;
  auto any_below = [&](double level) {
    for (const GaitSample& s : out.samples)
      if (s.feet[0].force.y() < level || s.feet[1].force.y() < level) return true;
    return false;
  };
  while (!any_below(thr)) {
    thr += 1.0;
    if (thr > start + 200.0) {
      out.threshold_capped = true;
      break;
    }
  }
  out.stance_threshold_N = thr;
  // COP, free torque, stance, summaries.
  // Means over the cycle weighted by the time each sample stands for (samples need not be evenly
  // spaced, e.g. the collocation points of a prediction).
  const Eigen::VectorXd weight = sample_weights(t);
  std::array<double, 2> stance{0, 0};
  double vertical = 0, res_f = 0, res_m = 0;
  for (std::size_t i = 0; i < out.samples.size(); ++i) {
    GaitSample& s = out.samples[i];
    const double w = weight[static_cast<Eigen::Index>(i)];
    for (int f = 0; f < 2; ++f) {
      FootLoad& L = s.feet[f];
      if (L.force.y() > thr) {
        stance[f] += w;
        const double x = L.moment.z() / L.force.y(), z = -L.moment.x() / L.force.y();
        L.cop = Vec3(x, m.floor.height, z);
        L.free_torque = Vec3(0, L.moment.y() - z * L.force.x() + x * L.force.z(), 0);
      }
      vertical += w * L.force.y();
    }
    double f2 = 0, m2 = 0;
    for (int j : out.pelvis_translations) f2 += s.tau_id[j] * s.tau_id[j];
    for (int j : out.pelvis_rotations) m2 += s.tau_id[j] * s.tau_id[j];
    res_f += w * f2;
    res_m += w * m2;
  }
  out.mean_vertical_grf_N = vertical;
  for (int f = 0; f < 2; ++f) out.stance_percent[f] = 100.0 * stance[f];
  out.pelvis_residual_rms_N = std::sqrt(res_f);
  out.pelvis_residual_moment_rms_Nm = std::sqrt(res_m);
  return out;
}

}  // namespace footbench
