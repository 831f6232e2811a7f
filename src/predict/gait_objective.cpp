#include "predict/gait_objective.hpp"

#include <stdexcept>

#include "predict/gait_problem.hpp"

namespace footbench {

double ObjectiveTerms::total() const {
  double sum = 0;
  for (const Term& t : terms) sum += t.value;
  return sum;
}

double ObjectiveTerms::at(std::string_view name) const {
  for (const Term& t : terms)
    if (t.name == name) return t.value;
  throw std::out_of_range("objective terms: no term named \"" + std::string(name) + "\"");
}

namespace {

double scale(const ObjectiveLayout& l, int v) { return l.scale[static_cast<std::size_t>(v)]; }

// The muscles' metabolic rates [W] per kg of body mass, squared (Bhargava et al. 2004 as PredSim
// smooths it; the point evaluation's values and Jacobian rows).
class MetabolicRate final : public ObjectiveTerm {
 public:
  MetabolicRate(double weight, const ObjectiveLayout&) : ObjectiveTerm("metabolic", weight) {}

  double value(const ObjectivePoint& p) const override {
    const ObjectiveLayout& l = p.layout;
    if (l.muscles == 0) return 0;
    double e2 = 0;
    for (int i = 0; i < l.muscles; ++i) e2 += p.values.metabolic[i] * p.values.metabolic[i];
    return p.f * weight_ / l.muscles * e2 / l.body_mass;
  }

  void add_gradient(const ObjectivePoint& p, std::span<double> g) const override {
    const ObjectiveLayout& l = p.layout;
    const GaitOcp& o = *l.ocp;
    const int k = p.k, j = p.j;
    for (int i = 0; i < l.muscles; ++i) {
      // d/dvar of E^2 = 2 E dE/dvar.
      const double ce = p.f * weight_ / l.muscles * 2 * p.values.metabolic[i] / l.body_mass;
      const GaitPointJacobian::MuscleRow& r = p.jacobian->metabolic[i];
      g[o.i_ac(i, k, j)] += ce * r.d_a;
      g[o.i_fc(i, k, j)] += ce * r.d_fT * scale(l, o.i_fc(i, k, j));
      g[o.i_df(i, k, j)] += ce * r.d_dfT * scale(l, o.i_df(i, k, j));
      const std::vector<int>& span = l.point_model->muscle_span[i];
      for (std::size_t s = 0; s < span.size(); ++s) {
        const int c = l.free_slot[span[s]];
        if (c < 0) continue;
        g[o.i_qc(c, k, j)] += ce * r.d_q[s] * scale(l, o.i_qc(c, k, j));
        g[o.i_qdc(c, k, j)] += ce * r.d_qdot[s] * scale(l, o.i_qdc(c, k, j));
      }
    }
  }

  // A muscle's rate depends on its a, fT, dfT and the q, qdot of its span: every pair of those.
  void hessian_pairs(const ObjectiveLayout& l, int k, int j, const PairSink& pair) const override {
    const GaitOcp& o = *l.ocp;
    std::vector<int> v;
    for (int i = 0; i < l.muscles; ++i) {
      v = {o.i_ac(i, k, j), o.i_fc(i, k, j), o.i_df(i, k, j)};
      for (int c : l.point_model->muscle_span[i])
        if (l.free_slot[c] >= 0) {
          v.push_back(o.i_qc(l.free_slot[c], k, j));
          v.push_back(o.i_qdc(l.free_slot[c], k, j));
        }
      for (std::size_t a = 0; a < v.size(); ++a)
        for (std::size_t b = a; b < v.size(); ++b) pair(v[a], v[b]);
    }
  }
};

// The coordinate limit torques [N m] (Falisse et al. 2019, coordinate limit torques), squared.
class LimitTorques final : public ObjectiveTerm {
 public:
  LimitTorques(double weight, const ObjectiveLayout&) : ObjectiveTerm("limit_torque", weight) {}

  double value(const ObjectivePoint& p) const override {
    if (p.limit_torque.empty()) return 0;
    double l2 = 0;
    for (double v : p.limit_torque) l2 += v * v;
    return p.f * weight_ / static_cast<double>(p.limit_torque.size()) * l2;
  }

  void add_gradient(const ObjectivePoint& p, std::span<double> g) const override {
    const ObjectiveLayout& l = p.layout;
    for (std::size_t t = 0; t < l.limit_torques.size(); ++t) {
      const int iq = l.ocp->i_qc(coordinate(l, t), p.k, p.j);
      g[iq] += p.f * weight_ / static_cast<double>(l.limit_torques.size()) * 2 * p.limit_torque[t] *
               p.limit_torque_dq[t] * scale(l, iq);
    }
  }

  void hessian_pairs(const ObjectiveLayout& l, int k, int j, const PairSink& pair) const override {
    for (std::size_t t = 0; t < l.limit_torques.size(); ++t) {
      const int iq = l.ocp->i_qc(coordinate(l, t), k, j);
      pair(iq, iq);
    }
  }

 private:
  static int coordinate(const ObjectiveLayout& l, std::size_t t) {  // free coordinate of torque t
    return l.free_slot[l.model->coordinate_moments[l.limit_torques[t]].coordinate];
  }
};

// w / n times the sum of the squares of n of the point's scaled variables, variable(i) for
// i < n (none: 0).
class SquaredVariables : public ObjectiveTerm {
 public:
  SquaredVariables(std::string name, double weight, int count)
      : ObjectiveTerm(std::move(name), weight), count_(count) {}

  double value(const ObjectivePoint& p) const override {
    if (count_ == 0) return 0;
    double s = 0;
    for (int i = 0; i < count_; ++i) {
      const double v = p.x[variable(p.layout, p.k, p.j, i)];
      s += v * v;
    }
    return p.f * weight_ / count_ * s;
  }

  void add_gradient(const ObjectivePoint& p, std::span<double> g) const override {
    for (int i = 0; i < count_; ++i) {
      const int v = variable(p.layout, p.k, p.j, i);
      g[v] += p.f * weight_ / count_ * 2 * p.x[v];
    }
  }

  void hessian_pairs(const ObjectiveLayout& l, int k, int j, const PairSink& pair) const override {
    for (int i = 0; i < count_; ++i) pair(variable(l, k, j, i), variable(l, k, j, i));
  }

 protected:
  virtual int variable(const ObjectiveLayout& l, int k, int j, int i) const = 0;

 private:
  int count_;
};

// The muscles' activations [1].
class Activations final : public SquaredVariables {
 public:
  Activations(double weight, const ObjectiveLayout& l) : SquaredVariables("activation", weight, l.muscles) {}

 protected:
  int variable(const ObjectiveLayout& l, int k, int j, int i) const override { return l.ocp->i_ac(i, k, j); }
};

// The activation rates v_A (scaled; a slack control).
class ActivationRates final : public SquaredVariables {
 public:
  ActivationRates(double weight, const ObjectiveLayout& l)
      : SquaredVariables("activation_rate", weight, l.muscles) {}

 protected:
  int variable(const ObjectiveLayout& l, int k, int, int i) const override { return l.ocp->i_va(i, k); }
};

// The normalised tendon force rates dfT (scaled; a slack control).
class TendonForceRates final : public SquaredVariables {
 public:
  TendonForceRates(double weight, const ObjectiveLayout& l)
      : SquaredVariables("tendon_force_rate", weight, l.muscles) {}

 protected:
  int variable(const ObjectiveLayout& l, int k, int j, int i) const override { return l.ocp->i_df(i, k, j); }
};

// The arm actuators' excitations e_act [1].
class ArmExcitations final : public SquaredVariables {
 public:
  ArmExcitations(double weight, const ObjectiveLayout& l)
      : SquaredVariables("arm_excitation", weight, l.actuators) {}

 protected:
  int variable(const ObjectiveLayout& l, int k, int, int i) const override { return l.ocp->i_ea(i, k); }
};

// The accelerations (scaled) of the free coordinates that are (arm = true) or are not arm
// coordinates.
class CoordinateAccelerations : public SquaredVariables {
 public:
  CoordinateAccelerations(std::string name, double weight, const ObjectiveLayout& l, bool arm)
      : SquaredVariables(std::move(name), weight, static_cast<int>(select(l, arm).size())),
        coordinates_(select(l, arm)) {}

 protected:
  int variable(const ObjectiveLayout& l, int k, int j, int i) const override {
    return l.ocp->i_qdd(coordinates_[static_cast<std::size_t>(i)], k, j);
  }

 private:
  static std::vector<int> select(const ObjectiveLayout& l, bool arm) {
    std::vector<int> c;
    for (int f = 0; f < l.coordinates; ++f)
      if ((l.arm[f] != 0) == arm) c.push_back(f);
    return c;
  }
  std::vector<int> coordinates_;
};

class JointAccelerations final : public CoordinateAccelerations {
 public:
  JointAccelerations(double weight, const ObjectiveLayout& l)
      : CoordinateAccelerations("joint_acceleration", weight, l, false) {}
};

// The arm coordinates' accelerations (a slack term).
class ArmAccelerations final : public CoordinateAccelerations {
 public:
  ArmAccelerations(double weight, const ObjectiveLayout& l)
      : CoordinateAccelerations("arm_acceleration", weight, l, true) {}
};

}  // namespace

// One line per term: its type and the weight it takes. The order is the order of the sums (see
// the header).
ObjectiveTermList make_objective_terms(const GaitWeights& w, const ObjectiveLayout& l) {
  ObjectiveTermList t;
  t.push_back(std::make_unique<MetabolicRate>(w.metabolic, l));
  t.push_back(std::make_unique<Activations>(w.activation, l));
  t.push_back(std::make_unique<JointAccelerations>(w.joint_acceleration, l));
  t.push_back(std::make_unique<LimitTorques>(w.limit_torque, l));
  t.push_back(std::make_unique<ActivationRates>(w.slack, l));
  t.push_back(std::make_unique<TendonForceRates>(w.slack, l));
  t.push_back(std::make_unique<ArmExcitations>(w.arm_excitation, l));
  t.push_back(std::make_unique<ArmAccelerations>(w.slack, l));
  return t;
}

}  // namespace footbench
