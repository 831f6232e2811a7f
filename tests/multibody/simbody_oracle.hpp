// Simbody (Debian libsimbody-dev 3.7) as an independent oracle of the body-tree dynamics, behind a
// plain interface: Simbody's headers do not compile as C++20 (ambiguous reversed operator== in
// simmath/internal/ContactGeometry.h), so simbody_oracle.cpp is the one C++17 translation unit
// that includes them, and this header uses only the standard library.
//
// The tree is given body by body in topological order: mass properties, the parent, the inboard
// and outboard frames (X_PF in the parent, X_BM in the body) and the joint as OpenSim's
// CustomJoint (built as MobilizedBody::FunctionBased: three rotations as a body-fixed sequence
// about the given axes, then three translations along F's axes, each a linear function
// slope * q + intercept of one of the joint's coordinates or a constant; qdot = u), or a weld.
#pragma once

#include <array>
#include <memory>
#include <vector>

namespace footbench::oracle {

using V3 = std::array<double, 3>;
using M3 = std::array<double, 9>;  // row-major

struct OracleAxis {
  V3 axis{0, 0, 1};        // unit
  int coordinate = -1;     // local index into the joint's coordinates, -1: constant
  double slope = 0, intercept = 0;  // value = slope q + intercept, or intercept when constant
};

struct OracleBody {
  int parent = 0;  // 0 = ground; bodies are numbered from 1 in the order given
  double mass = 0;
  V3 com{0, 0, 0};
  M3 inertia_com{};  // about the CoM, body frame
  M3 R_PF{1, 0, 0, 0, 1, 0, 0, 0, 1};
  V3 p_PF{0, 0, 0};
  M3 R_BM{1, 0, 0, 0, 1, 0, 0, 0, 1};
  V3 p_BM{0, 0, 0};
  bool weld = false;
  std::array<OracleAxis, 3> rotations;     // in sequence; independent axes
  std::array<OracleAxis, 3> translations;  // independent axes
  std::vector<int> coordinates;            // global coordinate index of each local mobility
};

struct OracleSphere {
  int body = 0;
  V3 center{0, 0, 0};
  double radius = 0;
  double stiffness = 0, dissipation = 0, static_friction = 0, dynamic_friction = 0,
         viscous_friction = 0, transition_velocity = 0, cf = 0, bd = 0, bv = 0;
};

struct OracleTree {
  std::vector<OracleBody> bodies;
  std::vector<OracleSphere> spheres;  // against the floor y < floor_height (normal +y)
  double floor_height = 0;
  V3 gravity{0, -9.80665, 0};
  int coordinates = 0;
};

// Results at one state, in the caller's coordinate order.
struct OracleResult {
  std::vector<double> mass_matrix;          // n x n, row-major
  std::vector<double> bias;                 // C(q, qdot) qdot: residual at qddot = 0, no forces
  std::vector<double> inverse_dynamics;     // M qddot + C - Q_gravity (- Q_contact with contact)
  std::vector<V3> angular_velocity;         // per body (1..), ground frame
  std::vector<V3> origin_velocity;          // per body, velocity of its origin, ground frame
  double contact_vertical_force = 0;        // sum of the spheres' vertical forces on the bodies [N]
};

class SimbodyOracle {
 public:
  SimbodyOracle(const OracleTree& tree, bool with_contact);
  ~SimbodyOracle();
  SimbodyOracle(const SimbodyOracle&) = delete;
  SimbodyOracle& operator=(const SimbodyOracle&) = delete;
  OracleResult evaluate(const std::vector<double>& q, const std::vector<double>& qdot,
                        const std::vector<double>& qddot);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace footbench::oracle
