// Smooth Hunt-Crossley sphere-plane contact (Serrancoli et al. 2019; Falisse et al. 2019), as in
// Simbody SmoothSphereHalfSpaceForceImpl::calcForce and OpenSim SmoothSphereHalfSpaceForce.
//   indentation d [m] (> 0 when penetrating), normal velocity v_n [m/s] (> 0 into the floor),
//   sphere radius R [m], plane stiffness E [N/m^2], dissipation c [s/m]:
//   k    = E^(2/3) / 2
//   f_H  = 4/3 k sqrt(R k) (d^2 + cf)^(3/4) * 1/2 (1 + tanh(bd d))                  [N]
//   f_HC = f_H (1 + 3/2 c v_n) * 1/2 (1 + tanh(bv (v_n + 2/(3 c))))                 [N]
//   friction magnitude, slip speed v_s = sqrt(|v_t|^2 + cf), v_r = v_s / v_t0:
//   f_f  = f_HC [min(v_r, 1) (mu_d + 2 (mu_s - mu_d) / (1 + v_r^2)) + mu_v v_s]        [N]
// Defaults: E = 1e7 N/m^2, c = 2 s/m, mu_s = mu_d = 0.8, mu_v = 0.5 s/m, v_t0 = 0.2 m/s
// [PredSim DHondt_et_al_2024_4seg.osim]; cf = 1e-5, bd = 300 1/m, bv = 50 s/m [OpenSim
// SmoothSphereHalfSpaceForce defaults]. The law divides by c: c <= 0 is rejected.
// With v = 0 the friction is exactly 0 and the dissipation factor is 1 to 1e-14 (spec §4.2).
#pragma once

#include "laws/law_common.hpp"

namespace footbench {

struct SmoothHuntCrossleyContact {
  static constexpr const char* kName = "SmoothHuntCrossleyContact";
  static constexpr const char* kSummary = "smooth Hunt-Crossley sphere-plane contact (Simbody)";
  static constexpr ParamSpec kParams[] = {
      {"stiffness", 1.0e7, "N/m^2", 0.0, HUGE_VAL, true},
      {"dissipation", 2.0, "s/m", 0.0, HUGE_VAL, true},
      {"static_friction", 0.8, "1", 0.0},
      {"dynamic_friction", 0.8, "1", 0.0},
      {"viscous_friction", 0.5, "s/m", 0.0},
      {"transition_velocity", 0.2, "m/s", 0.0, HUGE_VAL, true},
      {"constant_contact_force", 1.0e-5, "m^2 (and m^2/s^2)", 0.0, HUGE_VAL, true},
      {"hertz_smoothing", 300.0, "1/m", 0.0, HUGE_VAL, true},
      {"hunt_crossley_smoothing", 50.0, "s/m", 0.0, HUGE_VAL, true},
  };

  double stiffness, dissipation, static_friction, dynamic_friction, viscous_friction,
      transition_velocity, cf, bd, bv;

  explicit SmoothHuntCrossleyContact(const ParamValues& p)
      : stiffness(p[0]), dissipation(p[1]), static_friction(p[2]), dynamic_friction(p[3]),
        viscous_friction(p[4]), transition_velocity(p[5]), cf(p[6]), bd(p[7]), bv(p[8]) {}

  // Hertz part f_H [N] at indentation d [m] for a sphere of radius R [m].
  template <typename T>
  T hertz_force(const T& d, double radius) const {
    using std::pow;
    using std::sqrt;
    const double k = 0.5 * std::pow(stiffness, 2.0 / 3.0);
    const double gain = 4.0 / 3.0 * k * std::sqrt(radius * k);
    return T(gain) * pow(d * d + T(cf), 0.75) * ad::smooth_step(T(bd) * d);
  }

  // Normal force f_HC [N] (pushes the sphere out of the floor), velocity v_n [m/s] into it.
  template <typename T>
  T normal_force(const T& d, const T& normal_velocity, double radius) const {
    return hertz_force(d, radius) * (T(1.0) + T(1.5 * dissipation) * normal_velocity) *
           ad::smooth_step(T(bv) * (normal_velocity + T(2.0 / (3.0 * dissipation))));
  }

  // Regularised slip speed v_s = sqrt(|v_t|^2 + cf) [m/s]; the friction force on the floor points
  // along v_t / v_s.
  template <typename T>
  T slip_speed(const T& tangential_speed_sq) const {
    using ad::sqrt;
    return sqrt(tangential_speed_sq + T(cf));
  }

  // Friction magnitude [N] for normal force f_HC and tangential speed squared |v_t|^2.
  template <typename T>
  T friction_force(const T& f_hc, const T& tangential_speed_sq) const {
    using ad::sqrt;
    const T v_slip = sqrt(tangential_speed_sq + T(cf));
    const T v_rel = v_slip / T(transition_velocity);
    const T capped = v_rel < T(1.0) ? v_rel : T(1.0);
    return f_hc * (capped * (T(dynamic_friction) +
                             T(2.0 * (static_friction - dynamic_friction)) / (T(1.0) + v_rel * v_rel)) +
                   T(viscous_friction) * v_slip);
  }
};

}  // namespace footbench
