// The Simbody side of the oracle (C++17: see simbody_oracle.hpp).
#include "simbody_oracle.hpp"

#include <Simbody.h>

#include <stdexcept>

namespace footbench::oracle {
namespace {

SimTK::Vec3 sv(const V3& v) { return SimTK::Vec3(v[0], v[1], v[2]); }
SimTK::Mat33 sm(const M3& m) {
  return SimTK::Mat33(m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8]);
}
V3 av(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }

}  // namespace

struct SimbodyOracle::Impl {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  std::vector<SimTK::MobilizedBody> mobod;  // per body, 0 = ground
  std::vector<int> q_index;                 // Simbody q index of each caller coordinate
  std::vector<double> mass;
  std::vector<V3> com;
  V3 gravity{};
  bool with_contact = false;
  SimTK::State state;
};

SimbodyOracle::SimbodyOracle(const OracleTree& tree, bool with_contact) : impl_(new Impl) {
  Impl& s = *impl_;
  s.with_contact = with_contact;
  s.gravity = tree.gravity;
  s.mobod.push_back(s.matter.Ground());
  s.mass.push_back(0);
  s.com.push_back({0, 0, 0});
  std::vector<std::pair<int, int>> mobility(tree.coordinates, {-1, -1});  // (body, local)
  for (std::size_t b = 0; b < tree.bodies.size(); ++b) {
    const OracleBody& body = tree.bodies[b];
    const SimTK::Transform X_PF(SimTK::Rotation(sm(body.R_PF), true), sv(body.p_PF));
    const SimTK::Transform X_BM(SimTK::Rotation(sm(body.R_BM), true), sv(body.p_BM));
    const SimTK::Inertia I_com(sm(body.inertia_com));
    const SimTK::Body::Rigid info(SimTK::MassProperties(
        body.mass, sv(body.com), I_com.shiftFromMassCenter(sv(body.com), body.mass)));
    SimTK::MobilizedBody& parent = s.mobod.at(body.parent);
    if (body.weld) {
      s.mobod.push_back(SimTK::MobilizedBody::Weld(parent, X_PF, info, X_BM));
    } else {
      std::vector<const SimTK::Function*> functions;
      std::vector<std::vector<int>> inputs;
      std::vector<SimTK::Vec3> axes;
      for (const auto* group : {&body.rotations, &body.translations})
        for (const OracleAxis& a : *group) {
          axes.push_back(sv(a.axis));
          if (a.coordinate >= 0) {
            SimTK::Vector coef(2);
            coef[0] = a.slope;
            coef[1] = a.intercept;
            functions.push_back(new SimTK::Function::Linear(coef));
            inputs.push_back({a.coordinate});
          } else {
            functions.push_back(new SimTK::Function::Constant(a.intercept, 0));
            inputs.push_back({});
          }
        }
      s.mobod.push_back(SimTK::MobilizedBody::FunctionBased(
          parent, X_PF, info, X_BM, static_cast<int>(body.coordinates.size()), functions, inputs, axes));
      for (std::size_t c = 0; c < body.coordinates.size(); ++c)
        mobility.at(body.coordinates[c]) = {static_cast<int>(b) + 1, static_cast<int>(c)};
    }
    s.mass.push_back(body.mass);
    s.com.push_back(body.com);
  }
  if (with_contact)
    for (const OracleSphere& sp : tree.spheres) {
      SimTK::SmoothSphereHalfSpaceForce f(s.forces);
      f.setParameters(sp.stiffness, sp.dissipation, sp.static_friction, sp.dynamic_friction,
                      sp.viscous_friction, sp.transition_velocity, sp.cf, sp.bd, sp.bv);
      f.setContactSphereBody(s.mobod.at(sp.body));
      f.setContactSphereLocationInBody(sv(sp.center));
      f.setContactSphereRadius(sp.radius);
      f.setContactHalfSpaceBody(s.matter.Ground());
      // OpenSim's floor: the half-space x > 0 of a frame turned -pi/2 about z (normal +y).
      f.setContactHalfSpaceFrame(SimTK::Transform(SimTK::Rotation(-SimTK::Pi / 2, SimTK::ZAxis),
                                                  SimTK::Vec3(0, tree.floor_height, 0)));
    }
  s.state = s.system.realizeTopology();
  s.q_index.assign(tree.coordinates, -1);
  for (int c = 0; c < tree.coordinates; ++c) {
    const auto [b, local] = mobility[c];
    if (b < 0) throw std::invalid_argument("oracle: coordinate " + std::to_string(c) + " has no mobility");
    s.q_index[c] = static_cast<int>(s.mobod[b].getFirstQIndex(s.state)) + local;
  }
}

SimbodyOracle::~SimbodyOracle() = default;

OracleResult SimbodyOracle::evaluate(const std::vector<double>& q, const std::vector<double>& qdot,
                                     const std::vector<double>& qddot) {
  Impl& s = *impl_;
  const int n = static_cast<int>(q.size());
  for (int c = 0; c < n; ++c) {
    s.state.updQ()[s.q_index[c]] = q[c];
    s.state.updU()[s.q_index[c]] = qdot[c];
  }
  s.system.realize(s.state, SimTK::Stage::Dynamics);
  OracleResult r;
  SimTK::Matrix M;
  s.matter.calcM(s.state, M);
  r.mass_matrix.resize(static_cast<std::size_t>(n) * n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) r.mass_matrix[i * n + j] = M(s.q_index[i], s.q_index[j]);
  auto model_order = [&](const SimTK::Vector& v) {
    std::vector<double> out(n);
    for (int c = 0; c < n; ++c) out[c] = v[s.q_index[c]];
    return out;
  };
  SimTK::Vector residual;
  s.matter.calcResidualForceIgnoringConstraints(s.state, SimTK::Vector(),
                                                SimTK::Vector_<SimTK::SpatialVec>(), SimTK::Vector(),
                                                residual);
  r.bias = model_order(residual);
  // Gravity as body forces at the body origins (ground frame), plus the contact forces.
  const int nb = s.matter.getNumBodies();
  SimTK::Vector_<SimTK::SpatialVec> applied(nb, SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
  for (std::size_t b = 1; b < s.mobod.size(); ++b) {
    const SimTK::Vec3 weight = sv(s.gravity) * s.mass[b];
    const SimTK::Vec3 r_com = s.mobod[b].getBodyTransform(s.state).R() * sv(s.com[b]);
    applied[s.mobod[b].getMobilizedBodyIndex()] += SimTK::SpatialVec(r_com % weight, weight);
  }
  if (s.with_contact) {
    const SimTK::Vector_<SimTK::SpatialVec>& contact =
        s.system.getRigidBodyForces(s.state, SimTK::Stage::Dynamics);
    for (int b = 0; b < nb; ++b) {
      applied[b] += contact[b];
      // On the feet only: Ground (index 0) carries the reaction, which would cancel the sum.
      if (b > 0) r.contact_vertical_force += contact[b][1][1];
    }
  }
  SimTK::Vector udot(n);
  for (int c = 0; c < n; ++c) udot[s.q_index[c]] = qddot[c];
  s.matter.calcResidualForceIgnoringConstraints(s.state, SimTK::Vector(), applied, udot, residual);
  r.inverse_dynamics = model_order(residual);
  for (std::size_t b = 1; b < s.mobod.size(); ++b) {
    const SimTK::SpatialVec& V = s.mobod[b].getBodyVelocity(s.state);
    r.angular_velocity.push_back(av(V[0]));
    r.origin_velocity.push_back(av(V[1]));
  }
  return r;
}

}  // namespace footbench::oracle
