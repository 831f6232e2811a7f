#include "equilibrium/static_problem.hpp"

#include <stdexcept>

namespace footbench {

const char* to_string(ToeHold h) {
  return h == ToeHold::kCoupled ? "coupled" : "fixed_orientation";
}
const char* to_string(HorizontalCondition h) {
  switch (h) {
    case HorizontalCondition::kPaper: return "paper";
    case HorizontalCondition::kAnkleBelowKnee: return "ankle_below_knee";
    case HorizontalCondition::kMidtarsalBelowKnee: return "midtarsal_below_knee";
    case HorizontalCondition::kTibiaVertical: return "tibia_vertical";
  }
  return "?";
}
const char* to_string(TendonForceBound b) {
  return b == TendonForceBound::kHillDomain ? "hill_domain" : "zero";
}

StaticCoordinates find_static_coordinates(const Model& m) {
  StaticCoordinates c{};
  // The rig is the joint of type rig6; its child is the tibia.
  int rig = -1;
  for (std::size_t j = 0; j < m.joints.size(); ++j)
    if (m.joints[j].type == JointType::kRig6) rig = static_cast<int>(j);
  if (rig < 0) throw std::invalid_argument(m.file + ": the static tests need a rig6 joint (ground-tibia rig)");
  const auto& k = m.joints[rig].coordinates;
  c.tilt = k[0], c.list = k[1], c.rotation = k[2], c.tx = k[3], c.ty = k[4], c.tz = k[5];
  c.knee = m.require_coordinate("knee_angle_r");
  c.ankle = m.require_coordinate("ankle_angle_r");
  c.subtalar = m.require_coordinate("subtalar_angle_r");
  c.midtarsal = m.coordinate_index("mtj_angle_r");
  c.mtp = m.require_coordinate("mtp_angle_r");
  c.talus = m.require_body("talus_r");
  c.calcn = m.require_body("calcn_r");
  c.midfoot = m.require_body("midfoot_r");
  c.toes = m.require_body("toes_r");
  return c;
}

ForceChoice static_force_choice(const StaticCase& c, const MonotoneCubicTable* ligament_table) {
  ForceChoice choice;
  choice.setting = ForceSetting::kStaticTest;
  choice.ligaments_present = c.ligament_present;
  choice.muscles_present = c.muscle_present;
  choice.fascia_present = c.fascia_present;
  choice.ligament_table = ligament_table;
  return choice;
}

ForceSelection static_force_selection(const Model& m, const StaticCase& c,
                                      const MonotoneCubicTable* ligament_table) {
  return select_forces(m, static_force_choice(c, ligament_table));
}

StaticLayout make_static_layout(const Model& m, const StaticCase& c,
                                const MonotoneCubicTable* ligament_table) {
  StaticLayout L;
  L.c = find_static_coordinates(m);
  if (c.muscle_present.size() != m.muscles.size() || c.ligament_present.size() != m.ligaments.size())
    throw std::invalid_argument("static case: structure masks do not match the model");
  L.solve_mtp = c.toe_hold == ToeHold::kFixedOrientation;
  // Coordinate unknowns: ty, tilt, list, then the free foot coordinates.
  L.free_coordinates = {L.c.ty, L.c.tilt, L.c.list, L.c.ankle, L.c.subtalar};
  const bool mtj_free = L.c.midtarsal >= 0 && !m.coordinates[L.c.midtarsal].locked;
  if (mtj_free) L.free_coordinates.push_back(L.c.midtarsal);
  if (L.solve_mtp) L.free_coordinates.push_back(L.c.mtp);
  L.first_muscle = static_cast<int>(L.free_coordinates.size());
  for (std::size_t i = 0; i < m.muscles.size(); ++i)
    if (c.muscle_present[i]) L.muscles.push_back(static_cast<int>(i));
  L.toe_torque = L.first_muscle + static_cast<int>(L.muscles.size());
  L.size = L.toe_torque + 1;
  // Residual rows: balances of ty, ankle, subtalar, (mtj), mtp; Hill; 2 horizontal; (toe).
  L.balance_coordinates = {L.c.ty, L.c.ankle, L.c.subtalar};
  if (mtj_free) L.balance_coordinates.push_back(L.c.midtarsal);
  L.balance_coordinates.push_back(L.c.mtp);
  L.first_hill_row = static_cast<int>(L.balance_coordinates.size());
  L.horizontal_row = L.first_hill_row + static_cast<int>(L.muscles.size());
  L.toe_row = L.solve_mtp ? L.horizontal_row + 2 : -1;
  const int rows = L.horizontal_row + 2 + (L.solve_mtp ? 1 : 0);
  if (rows != L.size)
    throw std::logic_error("static layout: " + std::to_string(rows) + " residuals for " +
                           std::to_string(L.size) + " unknowns");
  L.ligament_table = ligament_table;
  L.forces = static_force_selection(m, c, ligament_table);
  return L;
}

// flatten: GCC otherwise leaves each Jet<8> operation an out-of-line Eigen call; inlining the
// whole evaluation makes the Jacobian ~5x faster (bench: 0.17 -> 0.03 ms). Not under the
// sanitizers: instrumenting the flattened function takes GCC 12 over 15 minutes.
#if defined(__SANITIZE_ADDRESS__)
#define FOOTBENCH_FLATTEN
#else
#define FOOTBENCH_FLATTEN [[gnu::flatten]]
#endif
FOOTBENCH_FLATTEN void static_residuals_and_jacobian(const Model& m, const StaticCase& c,
                                                    const StaticLayout& L, double load,
                                                    const double* x, double* r, double* J,
                                                    StaticWorkspace<PoseJet>& ws) {
  const int n = L.size;
  const int nm = static_cast<int>(L.muscles.size());
  if (n - nm > kPoseJetSize)
    throw std::invalid_argument("static problem: " + std::to_string(n - nm) +
                                " pose unknowns; the structured Jacobian handles at most " +
                                std::to_string(kPoseJetSize));
  // Pose unknowns get Jet slots in x order; tendon forces are constants here.
  std::vector<int>& slot = ws.slot;
  std::vector<PoseJet>& xj = ws.x_scratch;
  std::vector<PoseJet>& rj = ws.r_scratch;
  slot.assign(n, -1);
  xj.resize(n);
  rj.resize(n);
  int next = 0;
  for (int i = 0; i < n; ++i) {
    const bool tendon = i >= L.first_muscle && i < L.first_muscle + nm;
    if (tendon) {
      xj[i] = PoseJet(x[i]);
    } else {
      slot[i] = next;
      xj[i] = PoseJet(x[i], next++);
    }
  }
  ws.forces.keep_muscle_moment_arms = true;
  static_residuals(m, c, L, load, xj.data(), rj.data(), ws);
  std::fill(J, J + static_cast<std::size_t>(n) * n, 0.0);
  for (int i = 0; i < n; ++i) {
    r[i] = rj[i].a;
    for (int k = 0; k < n; ++k)
      if (slot[k] >= 0) J[i * n + k] = rj[i].v[slot[k]];
  }
  // Tendon-force columns.
  using J1 = ceres::Jet<double, 1>;
  for (int k = 0; k < nm; ++k) {
    const Muscle& mu = m.muscles[L.muscles[k]];
    const double fmax = mu.hill.max_isometric_force;
    const int col = L.first_muscle + k;
    const std::vector<PoseJet>& Qk = ws.forces.muscle_moment_arms[L.muscles[k]];
    for (std::size_t row = 0; row < L.balance_coordinates.size(); ++row)
      J[row * n + col] = fmax * Qk[L.balance_coordinates[row]].a;
    const J1 h = hill::static_equilibrium_residual(mu.hill, J1(ws.lmt[k].a), J1(x[col], 0), c.activation);
    J[(L.first_hill_row + k) * n + col] = h.v[0] * fmax;
  }
}

}  // namespace footbench
