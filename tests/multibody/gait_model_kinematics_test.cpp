// Kinematics of the whole-body models (OpenSim's CustomJoint, Seth et al. 2018 tests (1) and (2)),
// through calc_kinematics on the committed model files:
//  (1) at q = 0 the right-foot body origins relative to the tibia origin are those of spec
//      D'Hondt et al. 2024 model (printed to 6 decimals: tolerance half a unit, 5e-7 m) after
//      composing the whole chain from ground (the pelvis, hip and knee at 0 leave the tibia
//      upright);
//  (2) mirror: with the left leg and arm coordinates equal to the right ones and pelvis list,
//      rotation, tz, lumbar bending and rotation at 0, each left body origin is the right one with
//      z -> -z (the .osim writes mirrored numbers: agreement to round-off, 1e-12 m);
//  and the two import modes agree: the right foot's muscle, plantar fascia and ligament paths
//  have the lengths of the static nominal model (models/dhondt2024_4seg.toml: the tibia-foot
//  subsystem with the inverted knee) at the same knee and foot angles, to round-off.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "model/load_model.hpp"
#include "multibody/kinematics.hpp"
#include "multibody/paths.hpp"

namespace footbench {
namespace {

const std::string kModels = std::string(FOOTBENCH_SOURCE_DIR) + "/models/";

Vec3 origin(const Model& m, const Kinematics<double>& ws, const std::string& body) {
  const int b = m.body_index(body);
  EXPECT_GE(b, 0) << body;
  return b < 0 ? Vec3::Zero() : ws.X_W[b].p_W_B;
}

// D'Hondt et al. 2024 model (tibia origin at 0, tibia vertical, all foot angles 0).
struct Printed {
  const char* body;
  Vec3 position;
};
const Printed kSpec21[] = {
    {"talus_r", {0, -0.403630, 0}},
    {"calcn_r", {-0.043951, -0.463593, 0.007903}},
    {"midfoot_r", {0.033280, -0.434403, 0.000468}},
    {"forefoot_r", {0.056286, -0.449987, 0.005713}},
    {"toes_r", {0.118228, -0.466630, 0.009003}},
};

void expect_reference_pose(const std::string& file) {
  const Model m = load_model(kModels + file);
  const std::vector<double> q(m.coordinates.size(), 0.0);
  Kinematics<double> ws;
  calc_kinematics<double>(m, q, ws);
  const int tibia = m.body_index("tibia_r");
  ASSERT_GE(tibia, 0);
  EXPECT_LT((ws.X_W[tibia].R_W_B - Mat3::Identity()).norm(), 1e-15) << "the tibia is upright";
  const Vec3 p_tibia = ws.X_W[tibia].p_W_B;
  for (const Printed& p : kSpec21) {
    const Vec3 relative = origin(m, ws, p.body) - p_tibia;
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(relative[k], p.position[k], 5e-7 * (1 + 1e-9)) << file << " " << p.body << "[" << k << "]";
  }
}

TEST(GaitModelKinematics, FourSegmentRightFootAtTheReferencePoseIsSpecTable21) {
  expect_reference_pose("dhondt2024_4seg_gait.toml");
}
TEST(GaitModelKinematics, ThreeSegmentRightFootAtTheReferencePoseIsSpecTable21) {
  // The midtarsal is welded at its anatomical position: the same origins.
  expect_reference_pose("dhondt2024_3seg_gait.toml");
}

// A random pose with left = right and the out-of-plane pelvis and lumbar coordinates at 0.
std::vector<double> mirrored_pose(const Model& m, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> q(m.coordinates.size(), 0.0);
  for (std::size_t c = 0; c < q.size(); ++c) {
    const Coordinate& k = m.coordinates[c];
    q[c] = k.range_min + (k.range_max - k.range_min) * u(rng);
  }
  for (const char* zero : {"pelvis_list", "pelvis_rotation", "pelvis_tz", "lumbar_bending", "lumbar_rotation"})
    if (const int c = m.coordinate_index(zero); c >= 0) q[c] = 0.0;
  for (std::size_t c = 0; c < q.size(); ++c) {
    const std::string& name = m.coordinates[c].name;
    if (name.size() > 2 && name.substr(name.size() - 2) == "_l") {
      const int right = m.coordinate_index(name.substr(0, name.size() - 2) + "_r");
      EXPECT_GE(right, 0) << name;
      if (right >= 0) q[c] = q[right];
    }
  }
  return q;
}

void expect_mirror(const std::string& file) {
  const Model m = load_model(kModels + file);
  std::mt19937 rng(20240612);
  int pairs = 0;
  for (int trial = 0; trial < 5; ++trial) {
    const std::vector<double> q = mirrored_pose(m, rng);
    Kinematics<double> ws;
    calc_kinematics<double>(m, q, ws);
    pairs = 0;
    for (std::size_t b = 1; b < m.bodies.size(); ++b) {
      const std::string& name = m.bodies[b].name;
      if (name.size() < 3 || name.substr(name.size() - 2) != "_r") continue;
      const std::string left = name.substr(0, name.size() - 2) + "_l";
      const Vec3 r = ws.X_W[b].p_W_B;
      const Vec3 l = origin(m, ws, left);
      EXPECT_LT((l - Vec3(r.x(), r.y(), -r.z())).norm(), 1e-12) << file << " " << left << " trial " << trial;
      ++pairs;
    }
  }
  EXPECT_GE(pairs, 5) << "too few left/right body pairs in " << file;
}

TEST(GaitModelKinematics, FourSegmentLeftIsTheMirrorOfRight) { expect_mirror("dhondt2024_4seg_gait.toml"); }
TEST(GaitModelKinematics, ThreeSegmentLeftIsTheMirrorOfRight) { expect_mirror("dhondt2024_3seg_gait.toml"); }
TEST(GaitModelKinematics, Gait1018LeftIsTheMirrorOfRight) { expect_mirror("gait1018.toml"); }

// Lengths are invariant to the rigid motion of the whole chain, so the whole-body model at pelvis
// and hip 0 and the static model with its rig at 0 must give the same path lengths for the same
// knee, ankle, subtalar, mtj and mtp angles. Differences come only from the order of the
// floating-point operations (1e-12 m).
TEST(GaitModelKinematics, FootPathsHaveTheLengthsOfTheStaticModel) {
  const Model whole = load_model(kModels + "dhondt2024_4seg_gait.toml");
  const Model foot = load_model(kModels + "dhondt2024_4seg.toml");
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int compared = 0;
  for (int trial = 0; trial < 6; ++trial) {
    const double angles[] = {-1.0 + 0.9 * u(rng), 0.4 * u(rng), 0.4 * u(rng), 0.3 * u(rng), 0.5 * u(rng)};
    const char* names[] = {"knee_angle_r", "ankle_angle_r", "subtalar_angle_r", "mtj_angle_r", "mtp_angle_r"};
    std::vector<double> qw(whole.coordinates.size(), 0.0), qf(foot.coordinates.size(), 0.0);
    for (int k = 0; k < 5; ++k) {
      qw[whole.require_coordinate(names[k])] = angles[k];
      qf[foot.require_coordinate(names[k])] = angles[k];
    }
    Kinematics<double> kw, kf;
    calc_kinematics<double>(whole, qw, kw);
    calc_kinematics<double>(foot, qf, kf);
    auto expect_same = [&](const std::string& name, const Path& pf, const Path& pw) {
      PathGeometry<double> gf, gw;
      const double lf = calc_path(foot, kf, pf, gf), lw = calc_path(whole, kw, pw, gw);
      EXPECT_NEAR(lw, lf, 1e-12) << name << " trial " << trial;
      ++compared;
    };
    for (const Muscle& m : foot.muscles) {
      const int i = whole.muscle_index(m.name);
      ASSERT_GE(i, 0) << m.name;
      expect_same(m.name, m.path, whole.muscles[i].path);
    }
    for (const PathForceElement& l : foot.ligaments)
      for (const PathForceElement& w : whole.ligaments)
        if (w.name == l.name) expect_same(l.name, l.path, w.path);
    expect_same("PlantarFascia_r", foot.plantar_fascia()->path, whole.plantar_fascia()->path);
  }
  EXPECT_EQ(compared, 6 * (13 + 12 + 1));
}

}  // namespace
}  // namespace footbench
