// Contraction dynamics of the De Groote et al. (2016) Hill muscle with the normalised tendon force
// as state (Ann Biomed Eng 44:2922), as PredSim evaluates it at every collocation point [PS
// CasadiFunctions/ForceEquilibrium_FtildeState_all_tendon.m @a50fb31; De Groote et al. 2016, tendon
// force as state]. The curves, coefficients and parameters are those of
// laws/muscle_degroote2016.hpp (spec De Groote et al. 2016). From activation a, normalised tendon
// force fT, its rate dfT/dt [1/s], the muscle-tendon length l_MT [m] and lengthening velocity v_MT
// [m/s]:
//   1. lT~ = ln(5 (fT + 0.25 - sT)) / kT + 0.995,  l_T = l_ts lT~                          [m]
//   2. l_M = sqrt((l_opt sin a0)^2 + (l_MT - l_T)^2), lM~ = l_M / l_opt,
//      cos alpha = (l_MT - l_T) / l_M                                                     [m, 1]
//   3. v_T = l_ts dfT/dt / (0.2 kT exp(kT (lT~ - 0.995)))  (inverse slope of the tendon curve)
//                                                                                        [m/s]
//   4. v_M = (v_MT - v_T) cos alpha  (exact for constant fibre width h = l_opt sin a0: from
//      l_M^2 = h^2 + (l_MT - l_T)^2), vM~ = v_M / v_max, v_max = max_contraction_velocity
//      [m/s]; positive = lengthening
//   5. FCE~ = s a fL(lM~) fV(vM~) + d vM~ (d = damping, 0.01),  FPE~ = fPE(lM~; sP, sk)
//   6. Hill residual  (FCE~ + FPE~) cos alpha - fT = 0  (normalised by Fmax)
// Outputs for the force balance and metabolics (De Groote et al. 2016, tendon force as state): F_T
// = fT Fmax, F_ce = Fmax FCE~ (incl. the damping term), F_pass = Fmax FPE~, F_iso = fL(lM~) [N, N,
// N, 1].
// At v_MT = 0 and dfT/dt = 0 the residual is hill::static_equilibrium_residual.
// Needs fT > sT - 0.25 (the logarithm's domain) and max_contraction_velocity > 0.
#pragma once

#include <cmath>

#include "laws/muscle_degroote2016.hpp"

namespace footbench::hill {

// Everything one evaluation of the contraction dynamics gives (SI; "norm" = normalised).
template <typename T>
struct ContractionState {
  T residual;               // (FCE~ + FPE~) cos alpha - fT  [1]
  T tendon_length;          // l_T [m]
  T tendon_velocity;        // v_T [m/s], + lengthening
  T fiber_length;           // l_M [m]
  T fiber_length_norm;      // lM~ = l_M / l_opt [1]
  T fiber_velocity;         // v_M [m/s], + lengthening
  T fiber_velocity_norm;    // vM~ = v_M / v_max [1]
  T cos_pennation;          // cos alpha [1]
  T tendon_force;           // F_T = fT Fmax [N]
  T active_fiber_force;     // F_ce = Fmax (s a fL fV + d vM~) [N] (incl. the damping term)
  T passive_fiber_force;    // F_pass = Fmax fPE [N]
  T isometric_force_norm;   // F_iso = fL(lM~) [1]
};

// Steps 1-6 above for one muscle. a [1], fT [1], dfT_dt [1/s], l_mt [m], v_mt [m/s].
template <typename T>
ContractionState<T> contraction_dynamics(const HillParameters& p, const T& a, const T& fT,
                                         const T& dfT_dt, const T& l_mt, const T& v_mt) {
  using std::exp;
  using std::sqrt;
  const double kT = p.tendon_stiffness;
  const double sT = tendon_shift(kT);
  ContractionState<T> s;
  // 1. Tendon length from its force.
  const T lT_norm = tendon_length_norm(fT, kT, sT);
  s.tendon_length = lT_norm * T(p.tendon_slack_length);
  // 2. Fibre length and pennation at constant width.
  const double h = p.optimal_fiber_length * std::sin(p.pennation_at_optimal);
  const T along = l_mt - s.tendon_length;
  s.fiber_length = sqrt(T(h * h) + along * along);
  s.fiber_length_norm = s.fiber_length / T(p.optimal_fiber_length);
  s.cos_pennation = along / s.fiber_length;
  // 3. Tendon velocity from the force rate (inverse slope of the tendon curve).
  s.tendon_velocity = T(p.tendon_slack_length) * dfT_dt /
                      (T(0.2 * kT) * exp(T(kT) * (lT_norm - T(0.995))));
  // 4. Fibre velocity.
  s.fiber_velocity = (v_mt - s.tendon_velocity) * s.cos_pennation;
  s.fiber_velocity_norm = s.fiber_velocity / T(p.max_contraction_velocity);
  // 5. Contractile (with damping) and passive fibre forces, normalised.
  s.isometric_force_norm = active_force_length(s.fiber_length_norm);
  const T fce = T(p.strength) * a * s.isometric_force_norm * force_velocity(s.fiber_velocity_norm) +
                T(p.damping) * s.fiber_velocity_norm;
  const T fpe = passive_force_length(s.fiber_length_norm, p.passive_shift, p.passive_scale);
  // 6. Hill residual and forces in N.
  s.residual = (fce + fpe) * s.cos_pennation - fT;
  s.tendon_force = fT * T(p.max_isometric_force);
  s.active_fiber_force = fce * T(p.max_isometric_force);
  s.passive_fiber_force = fpe * T(p.max_isometric_force);
  return s;
}

}  // namespace footbench::hill
