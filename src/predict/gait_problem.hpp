// The predictive gait simulation as an NLP (Falisse et al. 2019; D'Hondt et al. 2024, PredSim's
// formulation): half a gait cycle with left-right symmetry, free final time, imposed average speed,
// Radau IIA direct collocation (kCollocationDegree points per interval) of activation, contraction and skeletal dynamics with their
// slack controls,
// arm actuators, anti-collision distances, and the objective of D'Hondt et al. 2024, objective
// (metabolic rate, activations, joint accelerations, limit torques, arm excitations and slack
// terms, per metre walked; one type per term, predict/gait_objective.hpp).
//
// Variables (scaled: value / scale), in PredSim's order of blocks (Falisse et al. 2019): t_f; a and
// fT at the mesh and collocation points; q and qdot of the free (unlocked) coordinates at mesh and
// collocation points; actuator activations a_act likewise; per interval the activation rates v_A
// and the actuator excitations e_act; per collocation point the tendon force rates dfT and the
// accelerations qddot. Constraints per collocation point: the five collocations, the
// generalized-force balance of every free coordinate, the Hill residual of every muscle, the two
// activation-rate inequalities, the distances; per interval the continuity of a, fT, q, qdot, a_act
// (scaled); once the symmetry (scaled) and the average speed. Every collocation-point block is
// evaluated by the gait point (dynamics/gait_point.hpp) with its exact Jacobian, the points on
// several threads; the constraint Jacobian is assembled into a triplet pattern computed once from
// the structure (which coordinates share a kinematic chain, which coordinates each path spans).
#pragma once

#include <array>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "dynamics/gait_point.hpp"
#include "gait/trajectory.hpp"
#include "model/model.hpp"
#include "ocp/differenced_hessian.hpp"
#include "ocp/nlp.hpp"
#include "ocp/radau.hpp"
#include "predict/gait_bounds.hpp"
#include "predict/gait_objective.hpp"
#include "predict/symmetry.hpp"

namespace footbench {

// The collocation of the gait problem: Radau IIA (ocp/radau.hpp) and its degree, the collocation
// points per interval. Every per-point layout, loop and index of predict/ takes these two.
inline constexpr int kCollocationDegree = ocp::kRadau3Degree;
inline const ocp::CollocationScheme& gait_collocation() { return ocp::radau3(); }

struct DistanceConstraint {
  std::string body1, body2;  // body origins, distance in the ground x-z plane
  double lower = 0, upper = 2;  // m (the constraint is on the squares)
};

struct GaitOcpSettings {
  int mesh_intervals = 50;
  double speed = 1.33;  // m/s, average forward speed
  double final_time_lower = 0.1, final_time_upper = 2.0;  // s; the half cycle's upper bound is half
  double activation_lower = 0.05, activation_upper = 1.0;
  double tendon_force_upper = 25;  // Falisse et al. 2019, bounds and scaling; docs/gait.md; docs/decisions.md (PredSim as run)
  double tendon_force_scale = 5, activation_rate_scale = 100, tendon_rate_scale = 100,
         tendon_rate_bound = 100;
  GaitWeights weights;
  double metabolic_smoothing = 100;  // tanh_b (100 D'Hondt, 10 gait1018)
  CoordinateBoundRules bounds;
  std::vector<DistanceConstraint> distances;
  std::vector<std::string> fixed_activation_muscles;  // nerve block: a = activation_lower, v_A = 0
  bool guess_velocity_quirk = true;  // Falisse et al. 2019, quasi-random guess; docs/decisions.md
  int threads = 0;                   // collocation points in parallel; 0: every core
  // The Hessian of the Lagrangian by differences of the exact gradient and Jacobian along the
  // problem's structure (ocp/differenced_hessian.hpp; hessian_recovery() below); false: none
  // (the solver uses L-BFGS).
  bool differenced_hessian = false;
  std::string label = "gait study";  // names the settings' source in messages (study/case)
};

// The unscaled trajectories of a solution (half cycle).
struct GaitTrajectories {
  double final_time = 0;  // t_f [s] of the half cycle
  int N = 0;
  // Per mesh point k = 0..N (rows), model-sized columns: q, qdot (locked at their defaults).
  Eigen::MatrixXd q_mesh, qdot_mesh;
  Eigen::MatrixXd a_mesh, fT_mesh, a_act_mesh;  // (N+1) x muscles / actuators
  // Per interval k = 0..N-1: v_A, e_act; per collocation point (kCollocationDegree N rows, row
  // kCollocationDegree k + j - 1 for point j of interval k): qddot (model-sized), dfT.
  Eigen::MatrixXd vA, e_act, qddot_col, dfT_col;
  // Collocation-point values (kCollocationDegree N rows): q, qdot (model-sized), a, fT, a_act.
  Eigen::MatrixXd q_col, qdot_col, a_col, fT_col, a_act_col;
};

class GaitOcp : public ocp::Nlp {
 public:
  GaitOcp(const Model& model, GaitOcpSettings settings);
  ~GaitOcp() override;

  // ocp::Nlp
  int num_variables() const override { return n_vars_; }
  int num_constraints() const override { return n_cons_; }
  void variable_bounds(std::span<double> lower, std::span<double> upper) const override;
  void constraint_bounds(std::span<double> lower, std::span<double> upper) const override;
  void starting_point(std::span<double> x) const override;
  void new_point(std::span<const double> x) override;
  double objective(std::span<const double> x) override;
  void objective_gradient(std::span<const double> x, std::span<double> gradient) override;
  void constraints(std::span<const double> x, std::span<double> g) override;
  ocp::SparsityPattern jacobian_pattern() const override;
  void jacobian_values(std::span<const double> x, std::span<double> values) override;
  bool has_hessian() const override { return hessian_ != nullptr; }
  ocp::SparsityPattern hessian_pattern() const override;
  void hessian_values(std::span<const double> x, double objective_factor,
                      std::span<const double> multipliers, std::span<double> values) override;
  std::vector<ocp::Block> constraint_blocks() const override;
  std::vector<ocp::Block> variable_blocks() const override;
  std::string variable_name(int i) const override;      // "q[ankle_angle_r] at mesh point 12"
  std::string constraint_name(int row) const override;  // "Hill residual[soleus_r] at collocation point 2 of interval 7"

  // Starting points (scaled variables).
  std::vector<double> quasi_random_guess() const;               // Falisse et al. 2019, quasi-random guess
  // The same with the hips in antiphase, +-amplitude [rad] (see the .cpp).
  std::vector<double> antiphase_guess(double amplitude = 0.3) const;
  std::vector<double> guess_from_trajectory(const CoordinateTrajectory& t) const;  // Falisse et al. 2019, data-informed guess
  void set_starting_point(std::vector<double> x);
  // Quasi-random t_f0 for a speed (PredSim's speed table, Falisse et al. 2019, quasi-random guess).
  static double quasi_random_final_time(double speed);

  // Where every second derivative of the Lagrangian is and how it is read: 2 n_q + 8 directions,
  // one more with actuators
  // (see the .cpp). Built whether or not the settings ask for the Hessian (for the tests).
  ocp::HessianRecovery hessian_recovery() const;
  // The mesh whose problem (this model and these settings otherwise) has n variables; -1 if none.
  int mesh_with_variables(int n) const;
  // All but the states at the mesh points (ocp::Nlp; see the .cpp).
  std::optional<std::vector<int>> nonlinear_variables() const override;
  int hessian_directions() const { return hessian_ ? hessian_->num_directions() : 0; }

  // Decoding.
  GaitTrajectories trajectories(std::span<const double> x) const;
  ObjectiveTerms objective_terms(std::span<const double> x);
  // The objective's terms, in its order (predict/gait_objective.hpp).
  const ObjectiveTermList& objective_term_list() const { return terms_; }
  const ObjectiveLayout& objective_layout() const { return objective_layout_; }
  // The gradient of term `term` of the list through the points' variables alone (t_f and the
  // distance walked held: their part is the objective's), for tests of a term's Hessian pairs.
  void term_gradient(std::span<const double> x, int term, std::span<double> gradient);
  std::vector<double> scaled_from(const GaitTrajectories& t) const;  // inverse of trajectories()

  const Model& model() const { return model_; }
  const GaitOcpSettings& settings() const { return settings_; }
  const GaitSymmetry& symmetry() const { return symmetry_; }
  const std::vector<OcpCoordinateBounds>& bounds() const { return bounds_; }
  const GaitPointModel& point_model() const { return point_model_; }
  const std::vector<int>& free_coordinates() const { return free_; }
  const std::vector<int>& actuators() const { return actuators_; }
  int mesh_intervals() const { return N_; }
  // Counts of equalities and inequalities (for the sizes test against docs/gait.md).
  int num_equalities() const;
  int num_inequalities() const;

 private:
  struct PointCache;
  // Construction, in this order.
  void select_coordinates();     // free coordinates, actuators, arm coordinates, limit torques
  void derive_structure();       // shared chains, the muscles' spans, nerve block, distances
  void lay_out_variables();      // offsets and scales
  void lay_out_constraints();    // rows per point and interval, symmetry, speed
  void evaluate_points(std::span<const double> x, bool jacobian);
  GaitPointInput point_input(std::span<const double> x, int k, int j, std::vector<double>& store) const;
  double distance_walked(std::span<const double> x) const;  // d [m], the objective's divisor
  // What the objective's terms see at point (k, j), with h = t_f / N and the distance d.
  ObjectivePoint objective_point(std::span<const double> x, int k, int j, double h, double d,
                                 bool jacobian) const;
  template <typename Emit>
  void walk_jacobian(Emit& emit, std::span<const double> x) const;
  template <typename Emit>
  void walk_collocation_rows(Emit& emit, std::span<const double> x, int k, int j) const;
  template <typename Emit>
  void walk_point_rows(Emit& emit, std::span<const double> x, int k, int j) const;
  template <typename Emit>
  void walk_cycle_rows(Emit& emit, std::span<const double> x) const;
  double scale_of(int var) const { return scale_[static_cast<std::size_t>(var)]; }

  const Model& model_;
  GaitOcpSettings settings_;
  int N_ = 0;
  std::vector<int> free_, actuators_;  // model coordinate / actuator indices that are variables
  std::vector<int> free_slot_;         // per model coordinate: index in free_ or -1
  std::vector<char> arm_;              // per free coordinate: an arm coordinate (slack q̈ term)
  std::vector<int> limit_torques_;     // coordinate-moment indices of the limit torques (free)
  std::vector<std::vector<int>> related_;  // per free coordinate: free coordinates sharing a chain
  std::vector<std::vector<int>> dyn_muscles_;  // per free coordinate: muscles with a moment on it
  std::vector<std::vector<int>> muscle_free_span_;  // per muscle: free-coordinate indices
  std::vector<int> fixed_activation_;  // per muscle: 1 if nerve-blocked
  std::vector<std::pair<int, int>> distance_bodies_;
  std::vector<std::vector<int>> distance_coords_;  // free coordinate indices moving either body
  GaitSymmetry symmetry_;
  std::vector<OcpCoordinateBounds> bounds_;
  GaitPointModel point_model_;
  const ocp::CollocationScheme& radau_;
  double body_mass_ = 0;
  // Layout.
  int n_vars_ = 0, n_cons_ = 0;
  int nm_ = 0, nq_ = 0, na_ = 0, nd_ = 0;
  int off_a_ = 0, off_ac_ = 0, off_f_ = 0, off_fc_ = 0, off_q_ = 0, off_qc_ = 0, off_qd_ = 0,
      off_qdc_ = 0, off_aa_ = 0, off_aac_ = 0, off_va_ = 0, off_ea_ = 0, off_df_ = 0, off_qdd_ = 0;
  int rows_per_point_ = 0, rows_per_interval_ = 0, off_sym_ = 0, row_speed_ = 0;
  struct VariableBlock {
    int GaitOcp::*offset;
    int per_mesh_point, per_interval;
  };
  std::array<VariableBlock, 14> variable_layout() const;  // (see the .cpp)
  std::vector<double> scale_;
  std::vector<double> x0_;
  // Evaluation cache.
  std::unique_ptr<PointCache> cache_;
  std::vector<double> x_cached_;
  bool values_ok_ = false, jacobian_ok_ = false;
  std::unique_ptr<ocp::DifferencedHessian> hessian_;  // if settings_.differenced_hessian
  ObjectiveLayout objective_layout_;  // refers to the members above
  ObjectiveTermList terms_;

 public:
  // Collocation point j of interval k in the points' order (0 .. kCollocationDegree N - 1).
  static int point(int k, int j) { return kCollocationDegree * k + j - 1; }
  // Variable indices (scaled vector). k: mesh 0..N / interval 0..N-1; j: collocation point
  // 1..kCollocationDegree.
  int i_tf() const { return 0; }
  int i_a(int m, int k) const { return off_a_ + k * nm_ + m; }
  int i_ac(int m, int k, int j) const { return off_ac_ + point(k, j) * nm_ + m; }
  int i_f(int m, int k) const { return off_f_ + k * nm_ + m; }
  int i_fc(int m, int k, int j) const { return off_fc_ + point(k, j) * nm_ + m; }
  int i_q(int c, int k) const { return off_q_ + k * nq_ + c; }
  int i_qc(int c, int k, int j) const { return off_qc_ + point(k, j) * nq_ + c; }
  int i_qd(int c, int k) const { return off_qd_ + k * nq_ + c; }
  int i_qdc(int c, int k, int j) const { return off_qdc_ + point(k, j) * nq_ + c; }
  int i_aa(int i, int k) const { return off_aa_ + k * na_ + i; }
  int i_aac(int i, int k, int j) const { return off_aac_ + point(k, j) * na_ + i; }
  int i_va(int m, int k) const { return off_va_ + k * nm_ + m; }
  int i_ea(int i, int k) const { return off_ea_ + k * na_ + i; }
  int i_df(int m, int k, int j) const { return off_df_ + point(k, j) * nm_ + m; }
  int i_qdd(int c, int k, int j) const { return off_qdd_ + point(k, j) * nq_ + c; }
  // The value at collocation index i = 0..kCollocationDegree of interval k (i = 0: the mesh point).
  int i_a_at(int m, int k, int i) const { return i == 0 ? i_a(m, k) : i_ac(m, k, i); }
  int i_f_at(int m, int k, int i) const { return i == 0 ? i_f(m, k) : i_fc(m, k, i); }
  int i_q_at(int c, int k, int i) const { return i == 0 ? i_q(c, k) : i_qc(c, k, i); }
  int i_qd_at(int c, int k, int i) const { return i == 0 ? i_qd(c, k) : i_qdc(c, k, i); }
  int i_aa_at(int a, int k, int i) const { return i == 0 ? i_aa(a, k) : i_aac(a, k, i); }
};

}  // namespace footbench
