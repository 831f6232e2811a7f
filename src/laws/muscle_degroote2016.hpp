// Hill-type muscle-tendon unit of De Groote et al. (2016), Ann Biomed Eng 44:2922, as implemented
// in PredSim CasadiFunctions/ForceEquilibrium_FtildeState_all_tendon.m (De Groote et al. 2016).
// State: normalised tendon force fT (tendon force F_T = fT * Fmax).
//   tendon     lT~ = ln(5 (fT + 0.25 - sT)) / kT + 0.995,  lT = lT~ * l_ts            [m]
//   fibre      lM = sqrt((l_opt sin a0)^2 + (lMT - lT)^2), lM~ = lM / l_opt, cos a = (lMT - lT)/lM
//   active     fL(l) = sum_i b1i exp(-1/2 (l - b2i)^2 / (b3i + b4i l)^2)
//   velocity   fV(v) = e1 ln((e2 v + e3) + sqrt((e2 v + e3)^2 + 1)) + e4,  fV(0) = 1.00211922
//   passive    fPE(l) = [(exp(kPE (l - sP) / (e0 / sk)) - 1) - p1] / p2
//   balance    (s a fL(lM~) fV(v~) + d v~ + fPE(lM~)) cos a - fT = 0
// Tendon shift sT = [exp(35*0.005)/5 - 0.25] - [exp(kT*0.005)/5 - 0.25] (PredSim getShift.m).
// Coefficients: PredSim Faparam.mat, Fvparam.mat, Fpparam.mat (decoded in De Groote et al. 2016).
// Units: lengths m, forces N, velocities m/s, angles rad; normalised quantities are 1.
#pragma once

#include <cmath>
#include <optional>
#include <string>

#include "laws/law_common.hpp"

namespace footbench {

struct HillParameters {
  double max_isometric_force = 0;      // N
  double optimal_fiber_length = 0;     // m
  double tendon_slack_length = 0;      // m
  double pennation_at_optimal = 0;     // rad
  double max_contraction_velocity = 0; // m/s (10 l_opt/s, OpenSim default)
  double tendon_stiffness = 35;        // kT, normalised (17.5 for soleus and gastrocnemii)
  double passive_shift = 0.9;          // sP: passive curve starts at lM~ = sP (D'Hondt et al. 2024 model)
  double passive_scale = 1.0;          // sk
  double strength = 1.0;               // s
  double damping = 0.01;               // d (zero effect in statics)
};

namespace hill {

inline constexpr double kB[3][4] = {
    {0.8144834783430084, 1.0550334289705745, 0.16238457359957373, 0.06330344846546464},
    {0.43300498439264734, 0.7167754133977603, -0.029947116970695593, 0.20035684729618783},
    {0.1, 1.0, 0.35355339059327379, 0.0},
};
inline constexpr double kE1 = -0.31832343689912745, kE2 = -8.14915604347525,
                        kE3 = -0.3741215086478631, kE4 = 0.8856440599150038;
inline constexpr double kPE = 4.0, kE0 = 0.6, kP1 = -0.9951720500061686, kP2 = 53.598150033144236;

// Tendon force shift for stiffness kT (0 for kT = 35).
inline double tendon_shift(double kT) {
  return (std::exp(35.0 * 0.005) / 5.0 - 0.25) - (std::exp(kT * 0.005) / 5.0 - 0.25);
}

template <typename T>
T active_force_length(const T& l) {
  using std::exp;
  T f = T(0.0);
  for (const auto& b : kB) {
    const T w = T(b[2]) + T(b[3]) * l;
    const T d = l - T(b[1]);
    f += T(b[0]) * exp(T(-0.5) * d * d / (w * w));
  }
  return f;
}

template <typename T>
T force_velocity(const T& v) {
  using std::log;
  using std::sqrt;
  const T x = T(kE2) * v + T(kE3);
  return T(kE1) * log(x + sqrt(x * x + T(1.0))) + T(kE4);
}

template <typename T>
T passive_force_length(const T& l, double shift, double scale) {
  using std::exp;
  return ((exp(T(kPE) * (l - T(shift)) / T(kE0 / scale)) - T(1.0)) - T(kP1)) / T(kP2);
}

// Normalised tendon length from normalised tendon force (needs fT > sT - 0.25).
template <typename T>
T tendon_length_norm(const T& fT, double kT, double sT) {
  using std::log;
  return log(T(5.0) * (fT + T(0.25 - sT))) / T(kT) + T(0.995);
}

// Normalised tendon force from normalised tendon length (the inverse form).
template <typename T>
T tendon_force_norm(const T& lT_norm, double kT, double sT) {
  using std::exp;
  return exp(T(kT) * (lT_norm - T(0.995))) / T(5.0) - T(0.25 - sT);
}

// Smallest admissible normalised tendon force (the logarithm's domain).
inline double min_tendon_force_norm(double sT) { return sT - 0.25; }

template <typename T>
struct FiberState {
  T length_norm;    // lM~
  T cos_pennation;  // cos a
};

template <typename T>
FiberState<T> fiber_state(const HillParameters& p, const T& l_mt, const T& fT) {
  using std::sqrt;
  const double sT = tendon_shift(p.tendon_stiffness);
  const T l_t = tendon_length_norm(fT, p.tendon_stiffness, sT) * T(p.tendon_slack_length);
  const double h = p.optimal_fiber_length * std::sin(p.pennation_at_optimal);
  const T along = l_mt - l_t;
  const T l_m = sqrt(T(h * h) + along * along);
  return {l_m / T(p.optimal_fiber_length), along / l_m};
}

// Static (v_M = 0, dfT/dt = 0) fibre-tendon equilibrium residual, normalised by Fmax.
template <typename T>
T static_equilibrium_residual(const HillParameters& p, const T& l_mt, const T& fT,
                              double activation) {
  const FiberState<T> f = fiber_state(p, l_mt, fT);
  const T active = T(p.strength * activation) * active_force_length(f.length_norm) *
                   force_velocity(T(0.0));
  const T passive = passive_force_length(f.length_norm, p.passive_shift, p.passive_scale);
  return (active + passive) * f.cos_pennation - fT;
}

// Solve the static equilibrium for fT in (sT - 0.25, upper] by bracketing + bisection/secant
// (double only; used for initial guesses, tables and tests). Returns nullopt if no root lies in
// the bracket.
std::optional<double> solve_static_equilibrium(const HillParameters& p, double l_mt,
                                               double activation, double upper = 5.0);

}  // namespace hill
}  // namespace footbench
