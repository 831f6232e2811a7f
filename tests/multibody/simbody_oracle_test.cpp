// The body-tree dynamics against an independent oracle: Simbody 3.7 (Debian libsimbody-dev, used
// only here), building the same tree with one MobilizedBody::FunctionBased per custom joint (the
// mobilizer OpenSim uses for a CustomJoint: rotations as a body-fixed sequence about the given
// axes, then translations along the inboard frame's axes, qdot = u) and Weld for welds. Compared at
// random states: mass matrix, bias forces C(q, qdot) qdot, inverse dynamics with gravity, body
// velocities, and (Falisse et al. 2019, inverse dynamics) inverse dynamics with Simbody's own
// SmoothSphereHalfSpaceForce contact against the assembly's contact (forces/applied_forces.hpp).
// Tolerance 1e-9 relative to the largest entry: both sides are exact to rounding.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "forces/applied_forces.hpp"
#include "model/load_model.hpp"
#include "multibody/dynamics.hpp"
#include "simbody_oracle.hpp"
#include "tree_models.hpp"

namespace footbench {
namespace {

constexpr double kRelTol = 1e-9;

oracle::V3 v3(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
oracle::M3 m3(const Mat3& m) {
  return {m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2)};
}

// Unit vectors completing `used` (0..3 given unit axes) to an independent set of three.
std::vector<Vec3> complete_axes(std::vector<Vec3> used) {
  for (int axis = 0; axis < 3; ++axis) {
    const Vec3 e = Vec3::Unit(axis);
    if (used.size() >= 3) break;
    Mat3 A = Mat3::Zero();
    for (std::size_t k = 0; k < used.size(); ++k) A.col(static_cast<int>(k)) = used[k];
    A.col(static_cast<int>(used.size())) = e;
    if (Eigen::FullPivLU<Mat3>(A).rank() == static_cast<int>(used.size()) + 1) used.push_back(e);
  }
  return used;
}

// The model's tree in the oracle's plain form (bodies in the model's topological order).
oracle::OracleTree oracle_tree(const Model& m) {
  oracle::OracleTree t;
  t.coordinates = static_cast<int>(m.coordinates.size());
  t.gravity = v3(m.gravity);
  t.floor_height = m.floor.height;
  for (std::size_t b = 1; b < m.bodies.size(); ++b) {
    const Body& body = m.bodies[b];
    const Joint& j = m.joints[body.parent_joint];
    oracle::OracleBody o;
    o.parent = j.parent;
    o.mass = body.mass;
    o.com = v3(body.com_B);
    o.inertia_com = m3(body.inertia_com);
    o.R_PF = m3(j.R_parent_F);
    o.p_PF = v3(j.location_in_parent);
    o.R_BM = m3(j.R_child_B);
    o.p_BM = v3(j.location_in_child);
    o.weld = j.transform.empty();
    std::vector<const TransformAxis*> groups[2];  // rotations, translations
    for (const TransformAxis& a : j.transform) groups[a.is_rotation ? 0 : 1].push_back(&a);
    // Mobilities in the order of the functions that use them (rotations, then translations):
    // Simbody 3.7's FunctionBased mobilizer gets the velocity-dependent (bias) forces wrong when
    // a function's input is not its own position in that order (found here: a free body whose
    // rotations read q3..q5 gave biases unlike MobilizedBody::Bushing's; in order they agree).
    for (int g = 0; g < 2; ++g)
      for (const TransformAxis* a : groups[g])
        if (a->coordinate >= 0 &&
            std::find(o.coordinates.begin(), o.coordinates.end(), a->coordinate) == o.coordinates.end())
          o.coordinates.push_back(a->coordinate);
    for (int g = 0; g < 2; ++g) {
      std::vector<Vec3> given;
      for (const TransformAxis* a : groups[g]) given.push_back(a->axis);
      const std::vector<Vec3> axes = complete_axes(given);
      for (std::size_t k = 0; k < 3; ++k) {
        oracle::OracleAxis& out = (g == 0 ? o.rotations : o.translations)[k];
        out.axis = v3(axes[k]);
        if (k >= groups[g].size()) continue;
        const TransformAxis& a = *groups[g][k];
        if (a.coordinate < 0) {
          out.intercept = a.function(0.0);
          continue;
        }
        for (std::size_t c = 0; c < o.coordinates.size(); ++c)
          if (o.coordinates[c] == a.coordinate) out.coordinate = static_cast<int>(c);
        out.slope = a.function.scale * a.function.slope;
        out.intercept = a.function.scale * a.function.intercept;
      }
    }
    t.bodies.push_back(o);
  }
  for (const ContactSphere& s : m.contact_spheres) {
    const auto& law = std::get<SmoothHuntCrossleyContact>(s.law);
    t.spheres.push_back({s.body, v3(s.center_B), s.radius, law.stiffness, law.dissipation,
                         law.static_friction, law.dynamic_friction, law.viscous_friction,
                         law.transition_velocity, law.cf, law.bd, law.bv});
  }
  return t;
}

struct RandomState {
  std::vector<double> q, qdot, qddot;
};
RandomState random_state(const Model& m, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RandomState s;
  for (const Coordinate& c : m.coordinates) {
    const double mid = 0.5 * (c.range_min + c.range_max), half = 0.5 * (c.range_max - c.range_min);
    s.q.push_back(mid + 0.8 * half * u(rng));
    s.qdot.push_back(2.0 * u(rng));
    s.qddot.push_back(10.0 * u(rng));
  }
  return s;
}

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

// Our inertial forces minus gravity (and contact with `contact`) = tau_ID.
std::vector<double> our_inverse_dynamics(const Model& m, const RandomState& s, bool gravity,
                                         bool contact) {
  ForceChoice choice;
  choice.kinds = ForceKindSet::only({ForceKind::kGravity, ForceKind::kContact});
  if (!gravity) choice.kinds = choice.kinds.without({ForceKind::kGravity});
  if (!contact) choice.kinds = choice.kinds.without({ForceKind::kContact});
  const ForceSelection sel = select_forces(m, choice);
  ForceWorkspace<double> ws;
  calc_applied_forces(m, sel, std::span<const double>(s.q), std::span<const double>(s.qdot), {}, {}, ws);
  BodyMotion<double> motion;
  calc_body_motion(m, ws.kin, std::span<const double>(s.qdot), std::span<const double>(s.qddot), motion);
  std::vector<double> tau(m.coordinates.size(), 0.0);
  add_inertial_forces(m, ws.kin, motion, std::span<double>(tau));
  for (std::size_t j = 0; j < tau.size(); ++j) tau[j] -= ws.Q[j];
  return tau;
}

void expect_vectors_near(const std::vector<double>& ours, const std::vector<double>& oracle,
                         const std::string& what, const Model& m) {
  const double scale = std::max(1.0, max_abs(oracle));
  for (std::size_t j = 0; j < ours.size(); ++j)
    EXPECT_NEAR(ours[j], oracle[j], kRelTol * scale) << what << " at " << m.coordinates[j].name;
}

void check_against_simbody(const Model& m, unsigned seed, int states) {
  oracle::SimbodyOracle sim(oracle_tree(m), /*with_contact=*/false);
  std::mt19937 rng(seed);
  const std::size_t n = m.coordinates.size();
  for (int k = 0; k < states; ++k) {
    const RandomState s = random_state(m, rng);
    const oracle::OracleResult o = sim.evaluate(s.q, s.qdot, s.qddot);
    // Mass matrix.
    Kinematics<double> kin;
    calc_kinematics(m, std::span<const double>(s.q), kin);
    const Eigen::MatrixXd M = mass_matrix(m, kin);
    const double scale = max_abs(o.mass_matrix);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        EXPECT_NEAR(M(i, j), o.mass_matrix[i * n + j], kRelTol * scale)
            << "M(" << m.coordinates[i].name << ", " << m.coordinates[j].name << ") state " << k;
    // Bias forces and inverse dynamics with gravity.
    RandomState no_acc = s;
    std::fill(no_acc.qddot.begin(), no_acc.qddot.end(), 0.0);
    expect_vectors_near(our_inverse_dynamics(m, no_acc, false, false), o.bias, "bias", m);
    expect_vectors_near(our_inverse_dynamics(m, s, true, false), o.inverse_dynamics,
                        "inverse dynamics", m);
    // Body velocities (angular, and the body origin's linear velocity).
    BodyMotion<double> motion;
    calc_body_motion(m, kin, std::span<const double>(s.qdot), {}, motion);
    for (std::size_t b = 1; b < m.bodies.size(); ++b) {
      const Vec3 v_origin = point_velocity(motion, static_cast<int>(b), kin.X_W[b].p_W_B);
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(motion.V[b].w[i], o.angular_velocity[b - 1][i], 1e-12 * 100) << m.bodies[b].name;
        EXPECT_NEAR(v_origin[i], o.origin_velocity[b - 1][i], 1e-12 * 100) << m.bodies[b].name;
      }
    }
  }
}

TEST(SimbodyOracle, RandomTreesAgreeInMassMatrixBiasAndInverseDynamics) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const Model m = testing::random_body_tree(seed);
    SCOPED_TRACE("tree seed " + std::to_string(seed));
    check_against_simbody(m, 100 + seed, 5);
  }
}

// The whole-body gait models (when generated): every joint as the importer wrote it.
std::filesystem::path gait_model(const char* name) {
  return std::filesystem::path(FOOTBENCH_SOURCE_DIR) / "models" / name;
}

TEST(SimbodyOracle, GaitModelsAgreeInMassMatrixBiasAndInverseDynamics) {
  int checked = 0;
  for (const char* name : {"dhondt2024_4seg_gait.toml", "dhondt2024_3seg_gait.toml", "gait1018.toml"}) {
    if (!std::filesystem::exists(gait_model(name))) continue;
    const Model m = load_model(gait_model(name));
    SCOPED_TRACE(name);
    check_against_simbody(m, 7, 5);
    ++checked;
  }
  if (checked == 0) GTEST_SKIP() << "no gait model in models/ yet";
}

// Inverse dynamics with the ten contact spheres: ours (forces/applied_forces.hpp contact) against
// Simbody's SmoothSphereHalfSpaceForce, at states with the feet in the floor and moving. Simbody
// saturates friction with min(v_rel, 1); the gait model rounds that corner ("smooth"), so the
// comparison sets its spheres back to "simbody_source" (the law the oracle implements).
TEST(SimbodyOracle, InverseDynamicsWithContactAgrees) {
  const std::filesystem::path file = gait_model("dhondt2024_4seg_gait.toml");
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "no 4-segment gait model yet";
  std::vector<std::string> source_friction;
  for (const ContactSphere& c : load_model(file).contact_spheres)
    source_friction.push_back("contact_spheres[" + c.name + "].parameters.friction_saturation=simbody_source");
  const Model m = load_model(file, source_friction);
  for (const ContactSphere& c : m.contact_spheres)
    ASSERT_EQ(c.law_spec.text_parameters.at("friction_saturation"), "simbody_source") << c.name;
  oracle::SimbodyOracle sim(oracle_tree(m), /*with_contact=*/true);
  std::mt19937 rng(11);
  const int ty = m.require_coordinate("pelvis_ty");
  int in_contact_states = 0;
  for (int k = 0; k < 8; ++k) {
    RandomState s = random_state(m, rng);
    for (std::size_t c = 0; c < s.q.size(); ++c) {  // a near-upright pose, feet near the floor
      s.q[c] *= 0.3;
      s.qdot[c] *= 0.5;
    }
    s.q[ty] = 0.88 + 0.04 * k / 7.0;
    const oracle::OracleResult o = sim.evaluate(s.q, s.qdot, s.qddot);
    if (o.contact_vertical_force > 100) ++in_contact_states;
    expect_vectors_near(our_inverse_dynamics(m, s, true, true), o.inverse_dynamics,
                        "inverse dynamics with contact, state " + std::to_string(k), m);
  }
  EXPECT_GE(in_contact_states, 4) << "too few states with the feet loaded";
}

}  // namespace
}  // namespace footbench
