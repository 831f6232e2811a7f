// Implicit activation dynamics of De Groote et al. (2016), Ann Biomed Eng 44:2922, as PredSim
// poses it [PS OCP/OCP_formulation.m, OCP/getBounds.m @a50fb31; De Groote et al. 2016, activation
// dynamics]. The activation rate v_A = da/dt [1/s] is the control; the excitation is not a
// variable. Two linear inequalities at every collocation point keep v_A between the rate at zero
// excitation, -a/tau_deact, and the rate at full excitation, (1 - a)/tau_act:
//   deactivation bound   v_A + a / tau_deact >= 0
//   activation bound     v_A + a / tau_act   <= 1 / tau_act
// and the box bounds v_A in [-1/tau_deact, 1/tau_act] = [-16.667, 66.667] 1/s (the inequalities
// at a = 1 and a = 0). Defaults tau_act = 0.015 s, tau_deact = 0.060 s [PS
// PreProcessing/read_and_scale_MTparameters.m].
//
// Excitation for output [PS PostProcessing/computeExcitationRaasch.m], from Raasch's model
//   da/dt = (e - a) (c1 e + c2),  c1 = 1/tau_act - 1/tau_deact,  c2 = 1/tau_deact  [1/s]:
//   v_A <= 0:  e = tau_deact v_A + a                                (PS's linear branch)
//   v_A >  0:  e = [c1 a - c2 + sqrt((c2 + c1 a)^2 + 4 c1 v_A)] / (2 c1)
//              (the root of c1 e^2 + (c2 - c1 a) e - (c2 a + v_A) = 0 with e >= a).
// The branches meet at v_A = 0 (e = a) with slopes tau_deact and 1/(c2 + c1 a): the excitation
// is continuous, its derivative in v_A is not (unless a = 0). For v_A < 0 the linear branch is
// not the inverse of Raasch's equation (docs/decisions.md: PS's formula, kept). With
// tau_act = tau_deact (c1 = 0) the model is linear and e = a + tau v_A on both sides.
#pragma once

#include <cmath>

#include "laws/law_common.hpp"

namespace footbench {

// Every function takes the two time constants tau_act, tau_deact [s] (the model keeps them per
// muscle, model.hpp ActivationTimes).
inline constexpr double kActivationTime = 0.015;    // tau_act [s]
inline constexpr double kDeactivationTime = 0.060;  // tau_deact [s]

namespace activation {

// v_A + a / tau_deact [1/s]: must be >= 0 (activation falls no faster than at zero excitation).
template <typename T>
T deactivation_constraint(double tau_deact, const T& v_a, const T& a) {
  return v_a + a / T(tau_deact);
}

// v_A + a / tau_act [1/s]: must be <= 1 / tau_act (rises no faster than at full excitation).
template <typename T>
T activation_constraint(double tau_act, const T& v_a, const T& a) {
  return v_a + a / T(tau_act);
}

// The upper bound of activation_constraint, 1 / tau_act [1/s].
inline double activation_constraint_bound(double tau_act) { return 1.0 / tau_act; }

// Box bounds of the control v_A [1/s]: [-1/tau_deact, 1/tau_act].
inline double min_activation_rate(double tau_deact) { return -1.0 / tau_deact; }
inline double max_activation_rate(double tau_act) { return 1.0 / tau_act; }

// Raasch's da/dt = (e - a)(c1 e + c2) [1/s] for excitation e and activation a.
template <typename T>
T raasch_activation_rate(double tau_act, double tau_deact, const T& e, const T& a) {
  const double c1 = 1.0 / tau_act - 1.0 / tau_deact, c2 = 1.0 / tau_deact;
  return (e - a) * (T(c1) * e + T(c2));
}

// The excitation PS reports for activation a and rate v_A (see the header comment).
template <typename T>
T raasch_excitation(double tau_act, double tau_deact, const T& v_a, const T& a) {
  using std::sqrt;
  const double c1 = 1.0 / tau_act - 1.0 / tau_deact, c2 = 1.0 / tau_deact;
  if (c1 == 0.0) return a + T(tau_deact) * v_a;
  // Branch on the scalar part: a Jet differentiates as the active branch.
  if (!(ad::value(v_a) > 0.0)) return T(tau_deact) * v_a + a;
  const T b = T(c2) + T(c1) * a;
  return (T(c1) * a - T(c2) + sqrt(b * b + T(4.0 * c1) * v_a)) / T(2.0 * c1);
}

}  // namespace activation
}  // namespace footbench
