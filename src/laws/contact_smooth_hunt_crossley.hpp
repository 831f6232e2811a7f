// Smooth Hunt-Crossley sphere-plane contact (Serrancoli et al. 2019; Falisse et al. 2019), as in
// Simbody SmoothSphereHalfSpaceForceImpl::calcForce and OpenSim SmoothSphereHalfSpaceForce.
//   indentation d [m] (> 0 when penetrating), normal velocity v_n [m/s] (> 0 into the floor),
//   sphere radius R [m], plane stiffness E [N/m^2], dissipation c [s/m]:
//   k    = E^(2/3) / 2
//   f_H  = 4/3 k sqrt(R k) (d^2 + cf)^(3/4) * 1/2 (1 + tanh(bd d))                  [N]
//   f_HC = f_H (1 + 3/2 c v_n) * 1/2 (1 + tanh(bv (v_n + 2/(3 c))))                 [N]
//   friction magnitude, slip speed v_s = sqrt(|v_t|^2 + cf) [m/s], v_r = v_s / v_t0:
//   f_f  = f_HC [s(v_r) (mu_d + 2 (mu_s - mu_d) / (1 + v_r^2)) + mu_v v_s]            [N]
// with the saturation s(v_r) chosen by the text parameter friction_saturation (Simbody's smooth
// sphere contact, Sherman et al. 2011; docs/laws.md; docs/decisions.md):
//   "simbody_source" (default)  s = min(v_r, 1)  (SB SmoothSphereHalfSpaceForce.cpp @f312d0dd);
//   "as_compiled"               s = v_r, no saturation: the function PredSim's generator records
//                               at all-zero inputs (AD writeCppFile.m), where v_r < 1 picks the
//                               first branch of the min. With mu_s = mu_d this is
//                               f_f = f_HC (mu_d / v_t0 + mu_v) v_s;
//   "smooth"                    s = v_r + (1 - v_r) S(b (v_r - 1)), S(z) = (1 + tanh z) / 2,
//                               b = 20: the min with its corner rounded over |v_r - 1| ~ 1/b
//                               (1 cm/s of slip at v_t0 = 0.2 m/s), as PredSim smooths its
//                               switches (smoothIf); s(1) = 1 exactly, s >= 0, and it departs
//                               from min(v_r, 1) by at most 0.007 (at |v_r - 1| = 0.032). For
//                               gradient-based gait optimisation: the min's slope jump at
//                               heel strike, where the heel lands sliding faster than v_t0,
//                               stalls IPOPT (docs/gait-paper/README.md).
// The two agree for v_s <= v_t0. The min is a branch on the scalar part (ad::value), so under a
// ceres::Jet the law differentiates as its active branch: with mu_s = mu_d, d f_f / d v_s jumps
// at v_r = 1 from f_HC (mu_d / v_t0 + mu_v) to f_HC mu_v, as in the Simbody source (f_f itself
// is continuous).
// Why a text parameter and not a second law name: the saturation is a variant of one law, the
// flag is part of the law's recorded LawSpec (manifests say which was used), and the registry
// already carries enumerated text parameters (the table laws' extrapolation rules).
// Defaults: E = 1e7 N/m^2, c = 2 s/m, mu_s = mu_d = 0.8, mu_v = 0.5 s/m, v_t0 = 0.2 m/s
// [PredSim DHondt_et_al_2024_4seg.osim]; cf = 1e-5, bd = 300 1/m, bv = 50 s/m [OpenSim
// SmoothSphereHalfSpaceForce defaults]. The law divides by c: c <= 0 is rejected.
// With v = 0 the friction is exactly 0 and the dissipation factor is 1 to 1e-14 (Hunt & Crossley
// 1975; Serrancolí et al. 2019).
#pragma once

#include <string>

#include "laws/law_common.hpp"

namespace footbench {

// How the friction coefficient saturates above the transition velocity (Simbody's smooth sphere
// contact, Sherman et al. 2011; docs/laws.md).
enum class FrictionSaturation {
  kSimbodySource,  // min(v_rel, 1): Simbody's source (default)
  kAsCompiled,     // v_rel: no saturation, as PredSim's recorded function
  kSmooth,         // min(v_rel, 1) with its corner rounded (see the header comment)
};

// The sharpness b of the "smooth" saturation [1] (per unit v_rel).
inline constexpr double kFrictionSaturationSharpness = 20.0;

struct SmoothHuntCrossleyContact {
  static constexpr const char* kName = "SmoothHuntCrossleyContact";
  static constexpr const char* kSummary = "smooth Hunt-Crossley sphere-plane contact (Simbody)";
  static constexpr ParamSpec kParams[] = {
      {"stiffness", 1.0e7, "N/m^2", 1e10, 0.0, HUGE_VAL, true},
      {"dissipation", 2.0, "s/m", 100.0, 0.0, HUGE_VAL, true},
      {"static_friction", 0.8, "1", 10.0, 0.0},
      {"dynamic_friction", 0.8, "1", 10.0, 0.0},
      {"viscous_friction", 0.5, "s/m", 100.0, 0.0},
      {"transition_velocity", 0.2, "m/s", 10.0, 0.0, HUGE_VAL, true},
      {"constant_contact_force", 1.0e-5, "m^2 (and m^2/s^2)", 1.0, 0.0, HUGE_VAL, true},
      {"hertz_smoothing", 300.0, "1/m", 1e6, 0.0, HUGE_VAL, true},
      {"hunt_crossley_smoothing", 50.0, "s/m", 1e6, 0.0, HUGE_VAL, true},
  };
  static constexpr TextParamSpec kTextParams[] = {
      {"friction_saturation", "simbody_source",
       "\"simbody_source\" (min(v_rel, 1), Simbody), \"as_compiled\" (no saturation, as "
       "PredSim evaluates it) or \"smooth\" (min(v_rel, 1) with its corner rounded over 0.05 v_rel)"},
  };

  double stiffness, dissipation, static_friction, dynamic_friction, viscous_friction,
      transition_velocity, cf, bd, bv;
  FrictionSaturation friction_saturation = FrictionSaturation::kSimbodySource;

  explicit SmoothHuntCrossleyContact(
      const ParamValues& p, FrictionSaturation saturation = FrictionSaturation::kSimbodySource)
      : stiffness(p[0]), dissipation(p[1]), static_friction(p[2]), dynamic_friction(p[3]),
        viscous_friction(p[4]), transition_velocity(p[5]), cf(p[6]), bd(p[7]), bv(p[8]),
        friction_saturation(saturation) {}

  // For the registry: the text parameter friction_saturation (already defaulted) names the
  // saturation; any other value is an InputError at key + ".friction_saturation".
  static SmoothHuntCrossleyContact make(const ParamValues& p, const TextValues& text,
                                        const std::string& file, const std::string& key) {
    const std::string& s = text.at("friction_saturation");
    if (s == "simbody_source") return SmoothHuntCrossleyContact(p, FrictionSaturation::kSimbodySource);
    if (s == "as_compiled") return SmoothHuntCrossleyContact(p, FrictionSaturation::kAsCompiled);
    if (s == "smooth") return SmoothHuntCrossleyContact(p, FrictionSaturation::kSmooth);
    throw InputError(file, key + ".friction_saturation", "\"" + s + "\"",
                     "must be \"simbody_source\", \"as_compiled\" or \"smooth\"");
  }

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

  // Friction magnitude [N] for normal force f_HC [N] and tangential speed squared |v_t|^2
  // [m^2/s^2]; it acts along -v_t / v_slip on the sphere.
  template <typename T>
  T friction_force(const T& f_hc, const T& tangential_speed_sq) const {
    using ad::sqrt;
    const T v_slip = sqrt(tangential_speed_sq + T(cf));
    const T v_rel = v_slip / T(transition_velocity);
    // Saturation: a branch on the scalar part (the active branch's derivative under Jets).
    const bool saturated =
        friction_saturation == FrictionSaturation::kSimbodySource && ad::value(v_rel) >= 1.0;
    const T s = friction_saturation == FrictionSaturation::kSmooth
                    ? v_rel + (T(1.0) - v_rel) *
                                  ad::smooth_step(T(kFrictionSaturationSharpness) * (v_rel - T(1.0)))
                : saturated ? T(1.0)
                            : v_rel;
    return f_hc * (s * (T(dynamic_friction) +
                        T(2.0 * (static_friction - dynamic_friction)) / (T(1.0) + v_rel * v_rel)) +
                   T(viscous_friction) * v_slip);
  }
};

}  // namespace footbench
