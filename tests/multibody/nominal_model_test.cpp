// Kinematics and path geometry of the nominal model (models/dhondt2024_4seg.toml) against reference
// tables computed independently from the published model (D'Hondt et al. 2024, models/opensim/) by
// plain geometry, outside footbench: body positions, plantar fascia, muscle paths (l_MT, moment
// arms) and midtarsal ligaments. Every table test prints its largest difference ("REF-DIFF ...")
// so the agreement can be reported.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "multibody/kinematics.hpp"
#include "multibody/paths.hpp"
#include "../force_elements.hpp"
#include "laws/registry.hpp"
#include "model/load_model.hpp"
#include "test_models.hpp"

namespace footbench {
namespace {

using testing::fd_moment_arms;
using testing::jet_length_and_moment_arms;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr int kJetSize = 11;  // number of coordinates of the nominal model

const Model& nominal() {
  static const Model m = load_model(default_model_path());
  return m;
}

// Reference pose of the tables: tibia vertical, its origin at (0, 0, 0), all angles 0; the knee at
// the static-test angle (-pi/2, D'Hondt et al. 2024 static tests), which only moves the femur
// frame.
std::vector<double> reference_q(const Model& m) {
  std::vector<double> q(m.coordinates.size(), 0.0);
  q[m.require_coordinate("knee_angle_r")] = m.static_test.knee_angle;
  return q;
}

Kinematics<double> kinematics_at(const Model& m, const std::vector<double>& q) {
  Kinematics<double> kin;
  calc_kinematics<double>(m, q, kin);
  return kin;
}

const PathForceElement& ligament(const Model& m, const std::string& name) {
  for (const auto& l : m.ligaments)
    if (l.name == name) return l;
  throw std::out_of_range("no ligament " + name);
}

const Muscle& muscle(const Model& m, const std::string& name) {
  const int i = m.muscle_index(name);
  if (i < 0) throw std::out_of_range("no muscle " + name);
  return m.muscles[i];
}

// Largest |difference| over a table, with where it occurred.
struct MaxDiff {
  double value = 0;
  std::string where;
  void add(double d, const std::string& at) {
    if (std::abs(d) > std::abs(value)) {
      value = d;
      where = at;
    }
  }
  void print(const char* table) const {
    std::printf("REF-DIFF %s: max |ours - table| = %.3g at %s\n", table, std::abs(value),
                where.c_str());
  }
};

// --- reference pose -----------------------------------------------------------------------

// The table is printed to 1e-6 m.
TEST(NominalReferencePose, BodyOriginsStationsAndCoMMatchSpec21) {
  const Model& m = nominal();
  const auto kin = kinematics_at(m, reference_q(m));
  struct Row {
    const char* name;
    Vec3 p;
  };
  const Row origins[] = {
      {"tibia_r", {0, 0, 0}},
      {"talus_r", {0, -0.403630, 0}},
      {"calcn_r", {-0.043951, -0.463593, 0.007903}},
      {"midfoot_r", {0.033280, -0.434403, 0.000468}},
      {"forefoot_r", {0.056286, -0.449987, 0.005713}},
      {"toes_r", {0.118228, -0.466630, 0.009003}},
  };
  MaxDiff md;
  for (const Row& r : origins) {
    const Vec3 p = kin.X_W[m.require_body(r.name)].p_W_B;
    EXPECT_LT((p - r.p).cwiseAbs().maxCoeff(), 1e-6) << r.name << " at " << p.transpose();
    md.add((p - r.p).cwiseAbs().maxCoeff(), r.name);
  }
  const Station& nav = m.stations[m.require_station("navicular_r")];
  const Vec3 p_nav = point_in_ground(kin, nav.body, nav.location_B);
  EXPECT_LT((p_nav - Vec3(0.039738, -0.426956, -0.047503)).cwiseAbs().maxCoeff(), 1e-6);
  md.add((p_nav - Vec3(0.039738, -0.426956, -0.047503)).cwiseAbs().maxCoeff(), "navicular_r");
  // CoM of the tibia + foot chain (the femur is a massless frame).
  Vec3 com = Vec3::Zero();
  double mass = 0;
  for (std::size_t b = 1; b < m.bodies.size(); ++b) {
    if (m.bodies[b].is_frame) continue;
    com += m.bodies[b].mass * point_in_ground(kin, static_cast<int>(b), m.bodies[b].com_B);
    mass += m.bodies[b].mass;
  }
  com /= mass;
  EXPECT_LT((com - Vec3(0.019711, -0.278495, 0.000225)).cwiseAbs().maxCoeff(), 1e-6);
  md.add((com - Vec3(0.019711, -0.278495, 0.000225)).cwiseAbs().maxCoeff(), "chain CoM");
  // 4.801138563 kg in the six bodies (the published model's masses).
  EXPECT_NEAR(mass, 4.801138563, 1e-9);
  md.print("positions [m]");
}

// Q_ty of gravity = sum of m g_y = -(total mass) 9.80665 (virtual work of a vertical translation);
// the horizontal translations get nothing.
TEST(NominalReferencePose, GravityOnTibiaTyIsMinusTotalWeight) {
  const Model& m = nominal();
  for (double tilt : {0.0, -0.2}) {
    std::vector<double> q = reference_q(m);
    q[m.require_coordinate("tibia_tilt")] = tilt;
    q[m.require_coordinate("ankle_angle_r")] = 0.3;
    const auto kin = kinematics_at(m, q);
    std::vector<double> Q(m.coordinates.size(), 0.0);
    add_gravity(m, kin, std::span<double>(Q));
    double mass = 0;
    for (const Body& b : m.bodies)
      if (!b.is_frame) mass += b.mass;
    EXPECT_NEAR(Q[m.require_coordinate("tibia_ty")], m.gravity.y() * mass, 1e-12);
    EXPECT_NEAR(Q[m.require_coordinate("tibia_ty")], -9.80665 * 4.801138563, 1e-8);
    EXPECT_NEAR(Q[m.require_coordinate("tibia_tx")], 0.0, 1e-12);
    EXPECT_NEAR(Q[m.require_coordinate("tibia_tz")], 0.0, 1e-12);
  }
}

// --- plantar fascia -----------------------------------------------------------------------

TEST(NominalPlantarFascia, LengthTableMatchesSpec51) {
  const Model& m = nominal();
  ASSERT_TRUE((m.plantar_fascia() != nullptr));
  const double mtp_deg[] = {-30, -15, 0, 15, 30, 45};
  const double mtj_deg[] = {-10, 0, 10};
  const double spec[3][6] = {
      {0.13494, 0.13674, 0.13849, 0.14024, 0.14202, 0.14388},
      {0.14260, 0.14438, 0.14612, 0.14787, 0.14966, 0.15153},
      {0.14941, 0.15118, 0.15293, 0.15468, 0.15647, 0.15834},
  };
  const bool spec_wrapped[3][6] = {{false, true, true, true, true, true},
                                   {false, true, true, true, true, true},
                                   {true, true, true, true, true, true}};
  MaxDiff md;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 6; ++j) {
      std::vector<double> q = reference_q(m);
      q[m.require_coordinate("mtj_angle_r")] = mtj_deg[i] * kDeg;
      q[m.require_coordinate("mtp_angle_r")] = mtp_deg[j] * kDeg;
      const auto kin = kinematics_at(m, q);
      PathGeometry<double> g;
      const double l = calc_path(m, kin, m.plantar_fascia()->path, g);
      const std::string at = "q_mtj " + std::to_string(int(mtj_deg[i])) + " deg, q_mtp " +
                             std::to_string(int(mtp_deg[j])) + " deg";
      // Printed to 1e-5 m (rounding 5e-6); the table's wrap is the same geodesic, and its "-y side
      // only" rule agrees with OpenSim's in every cell (same wrapped/unwrapped pattern).
      EXPECT_NEAR(l, spec[i][j], 6e-6) << at;
      EXPECT_EQ(g.wrapped[0], spec_wrapped[i][j]) << at;
      md.add(l - spec[i][j], at);
    }
  }
  md.print("PF length [m]");
}

// "the PF moment arm is about -41.4 mm about mtj (because dl/dq_mtj ~ 0.0414 m/rad) and about
// -6.7 mm about mtp (with wrap)", read off the table: secants over q_mtj = +-10 deg and
// q_mtp = +-15 deg (both wrapped), printed to 0.1 mm. The tangent moment arms at q = 0 equal the
// The muscle table's FDB row (same path).
TEST(NominalPlantarFascia, MomentArmsAtReferencePoseMatchSpec51) {
  const Model& m = nominal();
  const int mtj = m.require_coordinate("mtj_angle_r"), mtp = m.require_coordinate("mtp_angle_r");
  auto pf_length = [&](double q_mtj, double q_mtp) {
    std::vector<double> q = reference_q(m);
    q[mtj] = q_mtj;
    q[mtp] = q_mtp;
    return testing::path_length(m, m.plantar_fascia()->path, q);
  };
  const double l0 = pf_length(0, 0);
  EXPECT_NEAR(l0, 0.14612, 5e-6);
  EXPECT_NEAR(l0 / m.plantar_fascia()->slack_length - 1, 0.0008, 5e-5);  // "strain = +0.08 %"
  const double secant_mtj = -(pf_length(10 * kDeg, 0) - pf_length(-10 * kDeg, 0)) / (20 * kDeg);
  const double secant_mtp = -(pf_length(0, 15 * kDeg) - pf_length(0, -15 * kDeg)) / (30 * kDeg);
  EXPECT_NEAR(secant_mtj, -0.0414, 5e-5);
  EXPECT_NEAR(secant_mtp, -0.0067, 5e-5);
  const auto r = testing::path_moment_arms(m, m.plantar_fascia()->path, reference_q(m));
  EXPECT_NEAR(r[mtj], -0.04146, 1e-5);  // muscle table, FDB row
  EXPECT_NEAR(r[mtp], -0.00666, 1e-5);
  std::printf("REF-DIFF PF moment arms: secants r_mtj = %.6f (table -0.0414), r_mtp = %.6f "
              "(table -0.0067); tangents at q = 0: %.6f, %.6f\n",
              secant_mtj, secant_mtp, r[mtj], r[mtp]);
}

// Where the fascia's wrap changes from OpenSim's "mandatory" to its "wrapped" branch (q_mtj = 25
// deg,
// q_mtp ~ 23 deg) the sense and the length stay the same: no jump larger than the moment arm times
// the step on a 0.01 deg grid.
TEST(NominalPlantarFascia, NoJumpWhereTheQuadrantBranchSwitches) {
  const Model& m = nominal();
  const int mtj = m.require_coordinate("mtj_angle_r"), mtp = m.require_coordinate("mtp_angle_r");
  const WrapCylinder& cyl = m.cylinders.at(m.plantar_fascia()->path.wraps[0].cylinder);
  std::vector<double> q = reference_q(m);
  q[mtj] = 25 * kDeg;
  const double step = 0.01 * kDeg;
  double prev = 0;
  bool saw_mandatory = false, saw_wrapped = false;
  for (double a = 15 * kDeg; a <= 35 * kDeg; a += step) {
    q[mtp] = a;
    const auto kin = kinematics_at(m, q);
    PathGeometry<double> g;
    const double l = calc_path(m, kin, m.plantar_fascia()->path, g);
    ASSERT_TRUE(g.wrapped[0]);
    // Status of the wrap, recomputed in the cylinder frame.
    const path_detail::CylinderPose<double> pose = path_detail::cylinder_pose(kin, cyl);
    const Vec3 p1 = pose.R_W_C.transpose() * (g.points.front().p_W - pose.o_W);
    const Vec3 p2 = pose.R_W_C.transpose() * (g.points.back().p_W - pose.o_W);
    const WrapStatus st = wrap_cylinder<double>(p1, p2, cyl.radius, cyl.length, cyl.quadrant).status;
    (st == WrapStatus::kMandatory ? saw_mandatory : saw_wrapped) = true;
    const double r = std::abs(moment_arms(m, kin, g)[mtp]);
    if (a > 15 * kDeg) {
      EXPECT_LT(std::abs(l - prev), 1.5 * r * step + 1e-12) << "q_mtp " << a / kDeg;
    }
    prev = l;
  }
  EXPECT_TRUE(saw_mandatory);
  EXPECT_TRUE(saw_wrapped);
}

// --- muscles ------------------------------------------------------------------------------

TEST(NominalMuscles, LengthsAndMomentArmsAtReferencePoseMatchSpec74) {
  const Model& m = nominal();
  const auto kin = kinematics_at(m, reference_q(m));
  struct Row {
    const char* name;
    double l, r_ankle, r_subt, r_mtj, r_mtp;
  };
  // per_brev r_mtj is given as "~0": entered as 0 and checked separately below.
  const Row rows[] = {
      {"med_gas_r", 0.40819, -0.04056, 0.00212, 0, 0},
      {"lat_gas_r", 0.40528, -0.04122, 0.00648, 0, 0},
      {"soleus_r", 0.27855, -0.04013, 0.00495, 0, 0},
      {"tib_post_r", 0.33509, -0.01131, 0.01947, -0.00971, 0},
      {"flex_dig_r", 0.41553, -0.01091, 0.02001, -0.01858, -0.01090},
      {"flex_hal_r", 0.40031, -0.01550, 0.01627, -0.01715, -0.00688},
      {"tib_ant_r", 0.29246, +0.04072, 0.01152, +0.02728, 0},
      {"per_brev_r", 0.23122, -0.00614, -0.02993, 0, 0},
      {"per_long_r", 0.39970, -0.00962, -0.02720, -0.00725, 0},
      {"per_tert_r", 0.19833, +0.02900, -0.02438, +0.01991, 0},
      {"ext_dig_r", 0.42141, +0.03534, -0.01146, +0.01573, +0.00697},
      {"ext_hal_r", 0.38877, +0.03695, +0.00638, +0.01153, +0.01425},
      {"FDB_r", 0.14612, 0, 0, -0.04146, -0.00666},
  };
  const int coord[4] = {m.require_coordinate("ankle_angle_r"),
                        m.require_coordinate("subtalar_angle_r"),
                        m.require_coordinate("mtj_angle_r"), m.require_coordinate("mtp_angle_r")};
  const char* coord_name[4] = {"ankle", "subtalar", "mtj", "mtp"};
  MaxDiff md_l, md_r, md_l_wrap, md_r_wrap;
  for (const Row& row : rows) {
    const Muscle& mu = muscle(m, row.name);
    PathGeometry<double> g;
    const double l = calc_path(m, kin, mu.path, g);
    const auto r = moment_arms(m, kin, g);
    const bool wrap_row = !mu.path.wraps.empty();
    // Table printed to 1e-5 m: rounding 5e-6; the table is given to 1e-5.
    EXPECT_NEAR(l, row.l, 1e-5) << row.name;
    (wrap_row ? md_l_wrap : md_l).add(l - row.l, row.name);
    const double spec_r[4] = {row.r_ankle, row.r_subt, row.r_mtj, row.r_mtp};
    for (int k = 0; k < 4; ++k) {
      if (std::string(row.name) == "per_brev_r" && k == 2) {
        // "~0" in the table, whose other entries have 5 decimals: read as |r| < 5e-5 m.
        EXPECT_LT(std::abs(r[coord[k]]), 5e-5) << "per_brev_r r_mtj";
        std::printf("REF-DIFF per_brev_r r_mtj = %.3g m (table \"~0\")\n", r[coord[k]]);
        continue;
      }
      EXPECT_NEAR(r[coord[k]], spec_r[k], 1e-5) << row.name << " r_" << coord_name[k];
      (wrap_row ? md_r_wrap : md_r).add(r[coord[k]] - spec_r[k],
                                        std::string(row.name) + " r_" + coord_name[k]);
    }
    // The gastrocnemius conditional via point is inactive at knee -pi/2: 2 active points.
    if (std::string(row.name).find("_gas_") != std::string::npos) {
      EXPECT_EQ(g.points.size(), 2u) << row.name;
    }
  }
  md_l.print("muscle l_MT, no-wrap rows [m]");
  md_l_wrap.print("muscle l_MT, wrapped rows (flex_hal, FDB) [m]");
  md_r.print("moment arms, no-wrap rows [m]");
  md_r_wrap.print("moment arms, wrapped rows (flex_hal, FDB) [m]");
}

// --- Derivatives on the real model --------------------------------------------------------

// For every muscle, the fascia and every ligament, at the reference pose and a displaced pose
// (tibia tilted, all foot joints turned, knee at -pi/2 and at 0 where the gastrocnemius via point
// is active): r from add_path_tension (F = 1) = -dl/dq by central differences = the Jet
// derivative, for every coordinate; Jet and double lengths agree.
TEST(NominalPaths, MomentArmsEqualMinusLengthDerivativeForEveryPathAndCoordinate) {
  const Model& m = nominal();
  ASSERT_EQ(static_cast<int>(m.coordinates.size()), kJetSize);
  std::vector<const Path*> paths;
  std::vector<std::string> names;
  for (const Muscle& mu : m.muscles) {
    paths.push_back(&mu.path);
    names.push_back(mu.name);
  }
  for (const PathForceElement& e : m.ligaments) {
    paths.push_back(&e.path);
    names.push_back(e.name);
  }
  paths.push_back(&m.plantar_fascia()->path);
  names.push_back(m.plantar_fascia()->name);

  std::vector<double> displaced = reference_q(m);
  displaced[m.require_coordinate("tibia_tilt")] = -0.1;
  displaced[m.require_coordinate("tibia_list")] = 0.05;
  displaced[m.require_coordinate("tibia_ty")] = 0.45;
  displaced[m.require_coordinate("ankle_angle_r")] = 0.2;
  displaced[m.require_coordinate("subtalar_angle_r")] = -0.1;
  displaced[m.require_coordinate("mtj_angle_r")] = 0.15;
  displaced[m.require_coordinate("mtp_angle_r")] = 0.3;
  std::vector<double> knee_straight = displaced;
  knee_straight[m.require_coordinate("knee_angle_r")] = 0.0;
  // Forefoot dorsiflexed and toes up: the fascia wrap is in OpenSim's "wrapped" branch (both
  // end points above the cylinder's x-z plane).
  std::vector<double> arch_flat = reference_q(m);
  arch_flat[m.require_coordinate("mtj_angle_r")] = 25 * kDeg;
  arch_flat[m.require_coordinate("mtp_angle_r")] = 40 * kDeg;

  double max_fd = 0, max_jet = 0;
  for (const auto& q : {reference_q(m), displaced, knee_straight, arch_flat}) {
    for (std::size_t p = 0; p < paths.size(); ++p) {
      const auto r = testing::path_moment_arms(m, *paths[p], q);
      // Central differences, h = 1e-6: error ~ h^2 l''' + 1e-16 / h ~ 1e-10 m.
      const auto r_fd = fd_moment_arms(m, *paths[p], q, 1e-6);
      const auto [lj, rj] = jet_length_and_moment_arms<kJetSize>(m, *paths[p], q);
      EXPECT_NEAR(lj, testing::path_length(m, *paths[p], q), 1e-15) << names[p];
      for (int j = 0; j < kJetSize; ++j) {
        EXPECT_NEAR(r[j], r_fd[j], 1e-8) << names[p] << " coordinate " << m.coordinates[j].name;
        EXPECT_NEAR(r[j], rj[j], 1e-12) << names[p] << " coordinate " << m.coordinates[j].name;
        max_fd = std::max(max_fd, std::abs(r[j] - r_fd[j]));
        max_jet = std::max(max_jet, std::abs(r[j] - rj[j]));
      }
    }
  }
  std::printf("DERIV moment arms: max |tension - FD| = %.3g, max |tension - Jet| = %.3g\n", max_fd,
              max_jet);
}

// --- midtarsal ligaments --------------------------------------------------------------------

struct LigamentRow {
  const char* name;
  double length0, strain0, lambda_plus30, lambda_minus30;
};
// Length and strain at q = 0, and lambda at +-30 deg.
const LigamentRow kLigaments[] = {
    {"LongPlantar1_r", 0.083083, -0.0099, 1.118, 0.843},
    {"LongPlantar2_r", 0.078754, -0.0091, 1.126, 0.841},
    {"LongPlantar3_r", 0.073023, -0.0120, 1.127, 0.840},
    {"LongPlantar4_r", 0.065459, -0.0129, 1.130, 0.843},
    {"CalcaneoCuboidPlantar1Mus_r", 0.017447, -0.0385, 1.428, 0.488},
    {"CalcaneoCuboidPlantar2Mus_r", 0.021951, -0.0734, 1.245, 0.580},
    {"CalcaneoNavicularPlantar1Mus_r", 0.017145, -0.1576, 1.015, 0.843},
    {"CalcaneoNavicularPlantar2Mus_r", 0.012512, +0.0026, 1.277, 0.987},
    {"CalcaneoNavicularPlantar3Mus_r", 0.010814, -0.0073, 1.133, 1.074},
    {"CalcaneoCuboidDorsalMus_r", 0.026235, -0.0014, 0.883, 1.073},
    {"CalcaneoNavicularBifurcateMus_r", 0.017328, -0.0101, 0.708, 1.359},
    {"CalcaneoCuboidBifurcateMus_r", 0.014958, +0.0015, 0.595, 1.398},
};

double ligament_length(const Model& m, const PathForceElement& e, double q_mtj) {
  std::vector<double> q = reference_q(m);
  q[m.require_coordinate("mtj_angle_r")] = q_mtj;
  return testing::path_length(m, e.path, q);
}

TEST(NominalLigaments, LengthsAndStrainsAtZeroMatchSpec61) {
  const Model& m = nominal();
  ASSERT_EQ(m.ligaments.size(), 12u);
  MaxDiff md_l, md_s;
  for (const LigamentRow& row : kLigaments) {
    const PathForceElement& e = ligament(m, row.name);
    const double l = ligament_length(m, e, 0.0);
    const double strain = l / e.slack_length - 1;
    EXPECT_NEAR(l, row.length0, 1e-6) << row.name;  // printed to 1e-6 m
    // Printed to 0.01 % but not consistently rounded: LongPlantar1's own length column gives
    // -0.9958 %, printed -0.99 %. Tolerance one printed unit, 1e-4.
    EXPECT_NEAR(strain, row.strain0, 1e-4) << row.name;
    md_l.add(l - row.length0, row.name);
    md_s.add(strain - row.strain0, row.name);
  }
  md_l.print("ligament length at q = 0 [m]");
  md_s.print("ligament strain at q = 0 [-]");
}

TEST(NominalLigaments, StretchAtPlusMinus30DegMatchesSpec63) {
  const Model& m = nominal();
  MaxDiff md;
  for (const LigamentRow& row : kLigaments) {
    const PathForceElement& e = ligament(m, row.name);
    const double lp = ligament_length(m, e, 30 * kDeg) / e.slack_length;
    const double lm = ligament_length(m, e, -30 * kDeg) / e.slack_length;
    // Printed to 1e-3: rounding 5e-4, met by 23 of the 24 entries. CalcaneoCuboidPlantar1 at +30
    // deg is 1.42747 here, 1.428 in the table (5.3e-4), although M_lig at +30 deg, which that
    // bundle dominates, agrees to 5e-4 N m: allowed one printed unit (1e-3) for that entry only.
    const bool ccp1 = std::string(row.name) == "CalcaneoCuboidPlantar1Mus_r";
    EXPECT_NEAR(lp, row.lambda_plus30, ccp1 ? 1e-3 : 5e-4 + 1e-12) << row.name;
    EXPECT_NEAR(lm, row.lambda_minus30, 5e-4 + 1e-12) << row.name;
    md.add(lp - row.lambda_plus30, std::string(row.name) + " +30");
    md.add(lm - row.lambda_minus30, std::string(row.name) + " -30");
  }
  md.print("ligament lambda at +-30 deg [-]");
}

// M_lig(q_mtj) = sum_j r_j F_j (r_j = -dl_j/dq_mtj) over the 12 bundles, for the PredSim law
// (LigamentGefen2002Exponential) and the 3D table law (LigamentGefen2002ExponentialLinear), with
// the PredSim group columns. Also: add_path_force_element gives the same Q_mtj.
TEST(NominalLigaments, LumpedMidtarsalMomentMatchesSpec63) {
  const Model& m = nominal();
  struct Row {
    double q_deg, predsim, long_plantar, short_plantar, spring, other, table3d;
  };
  const Row rows[] = {
      {-30, 40.620, 0, 0, 0.305, 40.315, 22.396},
      {-25, 24.369, 0, 0, 0.137, 24.232, 17.741},
      {-20, 14.039, 0, 0, 0.046, 13.993, 12.750},
      {-15, 7.607, 0, 0, 0.005, 7.602, 7.600},
      {-10, 3.679, 0, 0, 0, 3.679, 3.679},
      {-5, 1.307, 0, 0, 0, 1.307, 1.307},
      {0, -0.003, 0, 0, -0.003, 0, -0.005},
      {2.5, -0.153, -0.081, -0.007, -0.064, 0, -0.099},
      {5, -3.416, -2.434, -0.826, -0.157, 0, -3.416},
      {7.5, -7.423, -5.030, -2.092, -0.301, 0, -7.423},
      {10, -12.395, -7.774, -4.114, -0.506, 0, -12.395},
      {12.5, -18.227, -10.658, -6.781, -0.789, 0, -18.227},
      {15, -25.129, -13.670, -10.288, -1.171, 0, -25.127},
      {17.5, -33.366, -16.800, -14.887, -1.680, 0, -32.739},
      {20, -43.282, -20.030, -20.899, -2.353, 0, -40.659},
      {25, -69.996, -26.720, -38.885, -4.390, 0, -57.555},
      {30, -110.338, -33.563, -68.851, -7.925, 0, -74.973},
  };
  const PathForceLaw predsim = make_path_force_law("LigamentGefen2002Exponential", {}, "<test>", "law");
  const PathForceLaw table3d =
      make_path_force_law("LigamentGefen2002ExponentialLinear", {}, "<test>", "law");
  const int mtj = m.require_coordinate("mtj_angle_r");
  MaxDiff md_ps, md_3d, md_groups;
  for (const Row& row : rows) {
    std::vector<double> q = reference_q(m);
    q[mtj] = row.q_deg * kDeg;
    const auto kin = kinematics_at(m, q);
    double M_ps = 0, M_3d = 0, group[4] = {0, 0, 0, 0};
    std::vector<double> Q(m.coordinates.size(), 0.0);
    for (const PathForceElement& e : m.ligaments) {
      PathGeometry<double> g;
      const double l = calc_path(m, kin, e.path, g);
      const double r = moment_arms(m, kin, g)[mtj];
      const double f_ps = path_force(predsim, l, e.slack_length, e.area);
      M_ps += r * f_ps;
      M_3d += r * path_force(table3d, l, e.slack_length, e.area);
      const int gi = e.group == "long_plantar" ? 0 : e.group == "short_plantar" ? 1
                     : e.group == "spring"     ? 2 : 3;
      group[gi] += r * f_ps;
      add_path_force_element(m, kin, e, std::span<double>(Q), g);
    }
    const std::string at = "q_mtj " + std::to_string(row.q_deg) + " deg";
    // Printed to 1e-3 N m (rounding 5e-4); the table's author took r from central differences of
    // unknown step: allowed one printed unit, 1e-3 N m.
    EXPECT_NEAR(M_ps, row.predsim, 1e-3) << at;
    EXPECT_NEAR(M_3d, row.table3d, 1e-3) << at;
    const double spec_groups[4] = {row.long_plantar, row.short_plantar, row.spring, row.other};
    for (int k = 0; k < 4; ++k) {
      EXPECT_NEAR(group[k], spec_groups[k], 1e-3) << at << " group " << k;
      md_groups.add(group[k] - spec_groups[k], at + " group " + std::to_string(k));
    }
    md_ps.add(M_ps - row.predsim, at);
    md_3d.add(M_3d - row.table3d, at);
    // The model's own law (the file's choice) through add_path_force_element.
    const double M_model = Q[mtj];
    const bool model_is_3d = m.ligaments.front().law_spec.name == "LigamentGefen2002ExponentialLinear";
    EXPECT_NEAR(M_model, model_is_3d ? M_3d : M_ps, 1e-9 * (1 + std::abs(M_model))) << at;
    // The ligaments cross only the midtarsal joint: the other generalized forces cancel (to
    // rounding, ~1e-16 of F ~ 1e3 N times lever arms ~ 0.5 m).
    for (int j = 0; j < static_cast<int>(Q.size()); ++j) {
      if (j == mtj) continue;
      EXPECT_NEAR(Q[j], 0.0, 1e-9) << m.coordinates[j].name;
    }
  }
  md_ps.print("M_lig PredSim law [N m]");
  md_3d.print("M_lig 3D table law [N m]");
  md_groups.print("M_lig group columns (PredSim law) [N m]");
}

}  // namespace
}  // namespace footbench
