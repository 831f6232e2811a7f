// Metabolic energy rate of one muscle, Bhargava et al. (2004), J Biomech 37:81, smoothed with tanh
// as PredSim evaluates it [PS CasadiFunctions/getMetabolicEnergySmooth2004all.m @a50fb31, with
// includeStrengthInEnergetics; Bhargava et al. 2004]. All rates in W.
// Inputs: excitation e (PS passes the activation), activation a, normalised fibre length lM~,
// fibre velocity v_M [m/s] (+ lengthening), contractile force F_ce [N] (incl. the damping term),
// passive fibre force F_pass [N], F_iso = fL(lM~) [1], and per muscle F_max [N], mass m [kg],
// slow-twitch ratio r [1], strength s [1]; smoothing b (100 for the D'Hondt models, 10 for
// gait1018; S.metabolicE.tanh_b). With S+(x) = 1/2 + 1/2 tanh(b x) and m <- s m:
//   1. u_st = r sin(pi e / 2),  u_ft = (1 - r)(1 - cos(pi e / 2))
//   2. activation heat   Adot = m (40 u_st + 133 u_ft)
//   3. maintenance heat  Mdot = m lM~ (74 u_st + 111 u_ft)   (lM~ itself as the length factor)
//   4. shortening heat   F_isoN = a F_iso F_max s, F_fib = F_ce + F_pass,
//                        alpha = (1 - S+(v_M)) (0.16 F_isoN + 0.18 F_fib) + S+(v_M) 0.157 F_fib,
//                        Sdot = -alpha v_M
//   5. work rate         Wdot = -F_ce v_M (1 - S+(v_M))   (positive work only)
//   6. non-negative total: E0 = Adot + Mdot + Sdot + Wdot;  Sdot <- Sdot - E0 S+(-E0)
//   7. heat floor 1 W/kg: q = (Adot + Mdot + Sdot) / m;  q <- q + (1 - q) S+(1 - q);  H = q m
//   8. muscle rate       Edot = H + Wdot
// Constants [W/kg]: 40/133 activation, 74/111 maintenance (slow/fast), shortening 0.16 (F_iso),
// 0.18 (F_fib), lengthening 0.157 (F_fib), floor 1 W/kg [Bhargava 2004 via PS]. Whole body:
// basal_metabolic_rate(M) = 1.2 W/kg * M (exponent 1, OpenSim default) plus the sum of Edot
// (Bhargava et al. 2004). Muscle mass: density * F_max * l_opt / specific tension (model.hpp
// Muscle::mass, Falisse et al. 2019, muscle mass).
// The smoothing leaves small deviations from the unsmoothed model near the switches: the floor
// lets H fall to m (1 - 0.139/b W/kg) at most (max of x (1 - tanh(b x))/2 over x > 0), and
// Wdot is slightly negative for small lengthening velocities (F_ce v_M (1 - S+(v_M)) > 0).
#pragma once

#include <cmath>
#include <numbers>

#include "laws/law_common.hpp"

namespace footbench {

// Per-muscle constants of the metabolic model.
struct Bhargava2004Muscle {
  double max_isometric_force = 0;  // F_max [N]
  double mass = 0;                 // m [kg], before the strength scaling
  double slow_twitch_ratio = 0.5;  // r [1] (PS default 0.5, e.g. FDB)
  double strength = 1.0;           // s [1]
};

// The rates of one muscle [W] (Sdot after the non-negative-total correction of item 6).
template <typename T>
struct MetabolicRates {
  T activation_heat;   // Adot
  T maintenance_heat;  // Mdot
  T shortening_heat;   // Sdot
  T work_rate;         // Wdot
  T total;             // Edot = H + Wdot (H floored at 1 W/kg)
};

namespace bhargava2004 {
inline constexpr double kActivationSlow = 40.0, kActivationFast = 133.0;    // W/kg
inline constexpr double kMaintenanceSlow = 74.0, kMaintenanceFast = 111.0;  // W/kg
inline constexpr double kShorteningIso = 0.16, kShorteningFiber = 0.18, kLengthening = 0.157;
inline constexpr double kHeatFloor = 1.0;  // W/kg
inline constexpr double kBasal = 1.2;      // W/kg of model mass
}  // namespace bhargava2004

// Items 1-8 above. b: tanh smoothing [1/(m/s) for v_M, 1/W for the totals, as PS uses one b].
template <typename T>
MetabolicRates<T> bhargava2004_metabolic_rate(const Bhargava2004Muscle& muscle, double b,
                                              const T& excitation, const T& activation,
                                              const T& fiber_length_norm, const T& fiber_velocity,
                                              const T& active_fiber_force,
                                              const T& passive_fiber_force,
                                              const T& isometric_force_norm) {
  using std::cos;
  using std::sin;
  namespace k = bhargava2004;
  auto step = [b](const T& x) { return ad::smooth_step(T(b) * x); };
  const double m = muscle.mass * muscle.strength;
  const double r = muscle.slow_twitch_ratio;
  MetabolicRates<T> out;
  // 1. Recruitment of slow- and fast-twitch fibres.
  const T half_pi_e = T(0.5 * std::numbers::pi) * excitation;
  const T u_st = T(r) * sin(half_pi_e);
  const T u_ft = T(1.0 - r) * (T(1.0) - cos(half_pi_e));
  // 2.-3. Activation and maintenance heat.
  out.activation_heat = T(m) * (T(k::kActivationSlow) * u_st + T(k::kActivationFast) * u_ft);
  out.maintenance_heat = T(m) * fiber_length_norm *
                         (T(k::kMaintenanceSlow) * u_st + T(k::kMaintenanceFast) * u_ft);
  // 4. Shortening (and lengthening) heat.
  const T f_iso = activation * isometric_force_norm * T(muscle.max_isometric_force * muscle.strength);
  const T f_fib = active_fiber_force + passive_fiber_force;
  const T lengthening = step(fiber_velocity);
  const T alpha = (T(1.0) - lengthening) * (T(k::kShorteningIso) * f_iso + T(k::kShorteningFiber) * f_fib) +
                  lengthening * T(k::kLengthening) * f_fib;
  out.shortening_heat = -alpha * fiber_velocity;
  // 5. Positive mechanical work only.
  out.work_rate = -active_fiber_force * fiber_velocity * (T(1.0) - lengthening);
  // 6. Raise the shortening heat where the total would be negative.
  const T e0 = out.activation_heat + out.maintenance_heat + out.shortening_heat + out.work_rate;
  out.shortening_heat -= e0 * step(-e0);
  // 7. Heat rate floor of 1 W/kg.
  T q = (out.activation_heat + out.maintenance_heat + out.shortening_heat) / T(m);
  q += (T(k::kHeatFloor) - q) * step(T(k::kHeatFloor) - q);
  // 8. The muscle's rate.
  out.total = q * T(m) + out.work_rate;
  return out;
}

// Basal rate of the whole body [W] for model mass M [kg]: 1.2 W/kg * M^1 (Bhargava et al. 2004).
inline double basal_metabolic_rate(double model_mass) { return bhargava2004::kBasal * model_mass; }

}  // namespace footbench
