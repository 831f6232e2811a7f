// The objective of the gait problem (predict/gait_problem.hpp; D'Hondt et al. 2024, objective;
// Falisse et al. 2019): per metre walked, a weighted sum of terms integrated over the half cycle
// by the Radau quadrature,
//   J = sum_terms sum_k sum_j f_kj w_t / n_t L_t(k, j),   f_kj = h B_j / d,
// with h = t_f / N, B_j the quadrature weight of collocation point j (ocp/radau.hpp), d the
// distance walked (the forward coordinate from mesh point 0 to N), w_t the term's weight from the
// study (experiments/gait2024.toml `weights`), n_t the number of items it averages (muscles,
// coordinates, actuators) and L_t a sum of squares at collocation point j of interval k.
//
// Each term is one type (an ObjectiveTerm) giving together, at one collocation point:
//   * value: f w / n L;
//   * add_gradient: its derivatives through the point's variables, added to the gradient (the
//     dependence through t_f and d, J / t_f and -J / d, is the objective's own: GaitOcp);
//   * hessian_pairs: the pairs of variables whose second derivative it can make non-zero (the
//     sparsity it contributes to the Hessian of the Lagrangian; t_f and d pair with every variable
//     and are the objective's). GaitOcp::hessian_recovery() adds them to the differenced
//     Hessian's structure, each read in the direction of its column (today every pair is already
//     in the constraints' structure, so the pattern is unchanged); tests/predict/
//     gait_problem_test.cpp checks each term's pairs against finite differences of its gradient.
//     The limited-memory mode needs nothing of a term.
//
// Adding a term: one new type below (deriving from ObjectiveTerm, defined in gait_objective.cpp)
// and one line in make_objective_terms(), with the weight it takes from GaitWeights (a new weight:
// also a GaitWeights member and its key in the study parser, predict/gait_study.cpp). The list's
// order is the order of the sums: the objective adds the terms' values, and each gradient entry
// the terms' derivatives, in it; reordering it changes the last bits of the iterates.
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dynamics/gait_point.hpp"
#include "model/model.hpp"

namespace footbench {

class GaitOcp;

struct GaitWeights {
  double metabolic = 500, activation = 2000, joint_acceleration = 50000, limit_torque = 1000,
         slack = 0.001, arm_excitation = 1e6;  // D'Hondt et al. 2024, objective, PS getDefaultSettings.m
};

// The value of each objective term (already divided by the distance), in the objective's order,
// and their sum.
struct ObjectiveTerms {
  struct Term {
    std::string name;  // report.json objective_terms key
    double value = 0;
  };
  std::vector<Term> terms;
  double total() const;  // summed in the list's order
  // The value of the named term; std::out_of_range for a name that is not a term.
  double at(std::string_view name) const;
};

// What the terms see of the problem (GaitOcp builds it once; it refers to GaitOcp's members).
struct ObjectiveLayout {
  const GaitOcp* ocp = nullptr;  // the variable indices (i_ac, i_qdd, ...)
  const Model* model = nullptr;
  const GaitPointModel* point_model = nullptr;  // the muscles' spans
  std::span<const double> scale;      // per variable: value = scaled value * scale
  std::span<const int> free_slot;     // per model coordinate: index among the free ones, or -1
  std::span<const char> arm;          // per free coordinate: 1 for an arm coordinate
  std::span<const int> limit_torques;  // coordinate-moment indices of the limit torques
  double body_mass = 0;                // kg
  int muscles = 0, coordinates = 0, actuators = 0;  // free coordinates, actuators of free ones
};

// What a term sees at collocation point j = 1..degree of interval k.
struct ObjectivePoint {
  const ObjectiveLayout& layout;
  std::span<const double> x;  // scaled variables
  int k = 0, j = 0;
  double f = 0;  // h B_j / d
  const GaitPointValues& values;
  const GaitPointJacobian* jacobian = nullptr;  // for add_gradient only
  std::span<const double> limit_torque, limit_torque_dq;  // per limit torque [N m], d/dq [N m/rad]
};

class ObjectiveTerm {
 public:
  using PairSink = std::function<void(int u, int v)>;

  ObjectiveTerm(std::string name, double weight) : name_(std::move(name)), weight_(weight) {}
  virtual ~ObjectiveTerm() = default;
  const std::string& name() const { return name_; }
  double weight() const { return weight_; }

  virtual double value(const ObjectivePoint& p) const = 0;
  virtual void add_gradient(const ObjectivePoint& p, std::span<double> gradient) const = 0;
  // Every pair (u, v) of variables of point (k, j) that the term couples (u == v for a square).
  virtual void hessian_pairs(const ObjectiveLayout& layout, int k, int j, const PairSink& pair) const = 0;

 protected:
  std::string name_;
  double weight_;
};

using ObjectiveTermList = std::vector<std::unique_ptr<const ObjectiveTerm>>;

// The terms of D'Hondt et al. 2024, objective, in the objective's order.
ObjectiveTermList make_objective_terms(const GaitWeights& weights, const ObjectiveLayout& layout);

}  // namespace footbench
