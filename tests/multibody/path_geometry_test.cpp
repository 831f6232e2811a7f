// Path geometry on small hand-built models with closed-form answers: straight ligaments across a
// hinge, conditional via points, a string over a circle, the helical (geodesic) wrap, pulleys,
// OpenSim's quadrant / activation rule, and derivative consistency (Jets, finite differences,
// add_path_tension).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "multibody/paths.hpp"
#include "../force_elements.hpp"
#include "multibody/wrap_cylinder.hpp"
#include "laws/registry.hpp"
#include "test_models.hpp"

namespace footbench {
namespace {

using testing::fd_moment_arms;
using testing::jet_length_and_moment_arms;
using testing::kAll;
using testing::kMinusY;
using testing::ModelBuilder;
using testing::path_length;
using testing::path_moment_arms;
using testing::point;
constexpr double kPi = std::numbers::pi;

// Geometry is evaluated in double: closed forms agree to rounding (1e-12 m on 0.1 m lengths).
constexpr double kExact = 1e-12;
// Central differences with h = 1e-6: truncation ~ h^2 l''' ~ 1e-13, rounding ~ 1e-16 / h = 1e-10.
constexpr double kFd = 1e-8;

// --- Straight paths --------------------------------------------------------------------------

// A ligament from ground point (-a, c, e) to body point (b, 0, e) across a z hinge at the origin:
//   l^2 = (b cos q + a)^2 + (b sin q - c)^2,  r = -dl/dq = b (a sin q + c cos q) / l.
TEST(StraightLigamentAcrossHinge, LengthAndMomentArmMatchClosedForm) {
  ModelBuilder mb;
  const int body = mb.add_pin_body("link", kGround, Vec3::Zero(), Vec3::UnitZ(), "q");
  const Model m = mb.finish();
  const double a = 0.05, b = 0.08, c = 0.02, e = 0.01;
  Path path;
  path.points = {point(kGround, {-a, c, e}), point(body, {b, 0, e})};
  for (double q : {-1.0, -0.3, 0.0, 0.4, 1.2}) {
    const double l = std::hypot(b * std::cos(q) + a, b * std::sin(q) - c);
    const double r = b * (a * std::sin(q) + c * std::cos(q)) / l;
    EXPECT_NEAR(path_length(m, path, {q}), l, kExact) << "q = " << q;
    EXPECT_NEAR(path_moment_arms(m, path, {q})[0], r, kExact) << "q = " << q;
    const auto [lj, rj] = jet_length_and_moment_arms<1>(m, path, {q});
    EXPECT_NEAR(lj, l, kExact);
    EXPECT_NEAR(rj[0], r, kExact);
  }
}

// Two points on one body: constant length, zero moment arm, and the soft norm keeps a
// zero-length path finite under Jets (no sqrt(0)).
TEST(StraightLigamentAcrossHinge, PointsOnOneBodyHaveNoMomentArm) {
  ModelBuilder mb;
  const int body = mb.add_pin_body("link", kGround, Vec3::Zero(), Vec3::UnitZ(), "q");
  const Model m = mb.finish();
  Path path;
  path.points = {point(body, {0.01, 0.02, 0}), point(body, {0.01, 0.02, 0})};
  const auto [l, r] = jet_length_and_moment_arms<1>(m, path, {0.7});
  EXPECT_NEAR(l, 0.0, 1e-11);
  EXPECT_TRUE(std::isfinite(r[0]));
  EXPECT_EQ(r[0], 0.0);
}

// OpenSim ConditionalPathPoint: the via point counts only while q lies in [min, max] (inclusive).
TEST(ConditionalViaPoint, ActiveOnlyInsideItsRange) {
  ModelBuilder mb;
  const int body = mb.add_pin_body("link", kGround, Vec3::Zero(), Vec3::UnitZ(), "q");
  const Model m = mb.finish();
  const Vec3 p1(-0.1, 0, 0), via(0, 0.03, 0), p2_B(0.1, 0, 0);
  Path path;
  PathPoint v = point(kGround, via);
  v.condition_coordinate = 0;
  v.condition_min = -0.5;
  v.condition_max = 0.25;
  path.points = {point(kGround, p1), v, point(body, p2_B)};
  auto p2 = [&](double q) { return Vec3(0.1 * std::cos(q), 0.1 * std::sin(q), 0); };
  for (double q : {-0.5, 0.0, 0.25}) {
    EXPECT_NEAR(path_length(m, path, {q}), (via - p1).norm() + (p2(q) - via).norm(), kExact)
        << "active at q = " << q;
  }
  for (double q : {-0.6, 0.2500001, 1.0}) {
    EXPECT_NEAR(path_length(m, path, {q}), (p2(q) - p1).norm(), kExact) << "inactive at q = " << q;
  }
  // Derivatives follow the active branch.
  const auto r = path_moment_arms(m, path, {0.1});
  EXPECT_NEAR(r[0], fd_moment_arms(m, path, {0.1})[0], kFd);
}

// --- Wraps in the plane of the circle ---------------------------------------------------------

// A string from (-x0, h) to (x0, h) round the -y side of a circle of radius R at the origin.
// By symmetry the arc is centred on -y; tangency at T2 = R (sin(th/2), -cos(th/2)) requires
// P2 . T2/R = R, i.e. rho sin(th/2 - gamma) = R with gamma = atan2(h, x0), so
//   theta = 2 (gamma + asin(R / rho)),  l = 2 sqrt(rho^2 - R^2) + R theta.
double symmetric_string_length(double x0, double h, double R) {
  const double rho = std::hypot(x0, h);
  const double theta = 2 * (std::atan2(h, x0) + std::asin(R / rho));
  return 2 * std::sqrt(rho * rho - R * R) + R * theta;
}

Path ground_path(const Vec3& p1, const Vec3& p2, int cylinder) {
  Path path;
  path.points = {point(kGround, p1), point(kGround, p2)};
  path.wraps = {PathWrap{cylinder, 0, 1}};
  return path;
}

TEST(StringOverCircle, SymmetricWrapMatchesClosedForm) {
  ModelBuilder mb;
  mb.add_pin_body("unused", kGround, Vec3::Zero(), Vec3::UnitZ(), "q");
  const double R = 0.01;
  const int cyl = mb.add_cylinder(kGround, Vec3::Zero(), Mat3::Identity(), R, 0.05, kMinusY);
  const Model m = mb.finish();
  const double x0 = 0.06;
  // h > 0: both ends on the inactive (+y) side; OpenSim still wraps round -y (pulley-like).
  // -R < h < 0: the straight line crosses the circle (mandatory wrap).
  for (double h : {0.03, 0.005, 0.0, -0.004, -0.0095}) {
    const Path path = ground_path({-x0, h, 0}, {x0, h, 0}, cyl);
    Kinematics<double> kin;
    calc_kinematics<double>(m, std::vector<double>{0.0}, kin);
    PathGeometry<double> g;
    const double l = calc_path(m, kin, path, g);
    EXPECT_NEAR(l, symmetric_string_length(x0, h, R), kExact) << "h = " << h;
    ASSERT_TRUE(g.wrapped[0]);
    ASSERT_EQ(g.points.size(), 4u);
    // Tangent points: on the circle, on the -y side, and the straight pieces are tangent.
    for (int i : {1, 2}) {
      const Vec3& t = g.points[i].p_W;
      EXPECT_NEAR(std::hypot(t.x(), t.y()), R, kExact);
      EXPECT_LT(t.y(), 0.0);
      const Vec3& p = g.points[i == 1 ? 0 : 3].p_W;
      EXPECT_NEAR((p - t).dot(t), 0.0, kExact);
    }
    EXPECT_TRUE(g.points[1].arc_to_next);
    EXPECT_EQ(g.points[1].body, kGround);
  }
  // h = -R - 1 mm: the line passes below the circle: straight.
  const Path below = ground_path({-x0, -R - 0.001, 0}, {x0, -R - 0.001, 0}, cyl);
  EXPECT_NEAR(path_length(m, below, {0.0}), 2 * x0, kExact);
}

// The length is continuous (and C1) where a crossing line becomes tangent: approach from both
// sides of h = -R.
TEST(StringOverCircle, TangencySwitchIsContinuous) {
  ModelBuilder mb;
  mb.add_pin_body("unused", kGround, Vec3::Zero(), Vec3::UnitZ(), "q");
  const double R = 0.01, x0 = 0.06;
  const int cyl = mb.add_cylinder(kGround, Vec3::Zero(), Mat3::Identity(), R, 0.05, kMinusY);
  const Model m = mb.finish();
  for (double dh : {1e-7, 1e-9}) {
    const double above = path_length(m, ground_path({-x0, -R + dh, 0}, {x0, -R + dh, 0}, cyl), {0});
    const double below = path_length(m, ground_path({-x0, -R - dh, 0}, {x0, -R - dh, 0}, cyl), {0});
    // The wrapped excess over the chord shrinks like dh^1.5: far below dh itself.
    EXPECT_GE(above, 2 * x0 - 1e-15);
    EXPECT_NEAR(above, 2 * x0, dh) << "dh = " << dh;
    EXPECT_NEAR(below, 2 * x0, 1e-15);
  }
}

// --- Helical wrap ------------------------------------------------------------------------------

// With axial offsets the wrap is the unrolled straight line: l^2 = s^2 + dz^2, where s is the
// length of the same wrap projected on the plane normal to the axis. The tangent points minimise
// the length: moving either along the axis or round the cylinder makes the path longer.
TEST(HelicalWrap, IsTheUnrolledStraightLineAndMinimal) {
  const double R = 0.0095, L = 0.2;
  const Eigen::Vector3d p1(-0.12, -0.012, -0.02), p2(0.011, -0.004, 0.035);
  const auto w = wrap_cylinder<double>(p1, p2, R, L, kMinusY);
  ASSERT_EQ(w.status, WrapStatus::kMandatory);
  const auto w2d = wrap_cylinder<double>(Vec3(p1.x(), p1.y(), 0), Vec3(p2.x(), p2.y(), 0), R, L,
                                         kMinusY);
  const double s = w2d.length(), dz = p2.z() - p1.z();
  EXPECT_NEAR(w.length(), std::hypot(s, dz), kExact);
  EXPECT_NEAR(w.theta, w2d.theta, kExact);  // the projection is the planar wrap
  // Pieces proportional to their projections (one slope dz/s along the whole path).
  EXPECT_NEAR((w.t1_C - p1).norm(), w.straight1, kExact);
  EXPECT_NEAR((p2 - w.t2_C).norm(), w.straight2, kExact);
  EXPECT_NEAR((w.t1_C.z() - p1.z()) / w2d.straight1, dz / s, kExact);
  EXPECT_NEAR((w.t2_C.z() - w.t1_C.z()) / (R * w.theta), dz / s, kExact);

  // Length of P1 -> T1' -> helix -> T2' -> P2 through perturbed tangent points.
  auto length_through = [&](double ang1, double z1, double ang2, double z2) {
    const Vec3 t1(R * std::cos(ang1), R * std::sin(ang1), z1);
    const Vec3 t2(R * std::cos(ang2), R * std::sin(ang2), z2);
    const double th = w.sense * (ang2 - ang1);
    return (t1 - p1).norm() + std::hypot(R * th, z2 - z1) + (p2 - t2).norm();
  };
  const double a1 = std::atan2(w.t1_C.y(), w.t1_C.x());
  double a2 = std::atan2(w.t2_C.y(), w.t2_C.x());
  if (w.sense * (a2 - a1) < 0) a2 += w.sense * 2 * kPi;
  const double l0 = length_through(a1, w.t1_C.z(), a2, w.t2_C.z());
  EXPECT_NEAR(l0, w.length(), kExact);
  for (double d : {-1e-3, 1e-3}) {
    EXPECT_GT(length_through(a1, w.t1_C.z() + d, a2, w.t2_C.z()), l0);
    EXPECT_GT(length_through(a1, w.t1_C.z(), a2, w.t2_C.z() + d), l0);
    EXPECT_GT(length_through(a1 + d, w.t1_C.z(), a2, w.t2_C.z()), l0);
    EXPECT_GT(length_through(a1, w.t1_C.z(), a2 + d, w.t2_C.z()), l0);
  }
}

// --- OpenSim activation rule ------------------------------------------------------------------

TEST(QuadrantRule, LineBelowCylinderOnActiveSideDoesNotWrap) {
  const auto w = wrap_cylinder<double>(Vec3(-0.1, -0.02, 0), Vec3(0.1, -0.015, 0), 0.01, 0.05,
                                       kMinusY);
  EXPECT_EQ(w.status, WrapStatus::kNoWrap);
}

// P1 on the active side, P2 on the other, the straight line passing above the cylinder: OpenSim
// pulls the path round the -y side ("wrapped", not mandatory).
TEST(QuadrantRule, LineOnForbiddenSideIsPulledRoundActiveSide) {
  const double R = 1.0;
  const Vec3 p1(-5, -0.2, 0), p2(5, 3, 0);
  const auto w = wrap_cylinder<double>(p1, p2, R, 10.0, kMinusY);
  EXPECT_EQ(w.status, WrapStatus::kWrapped);
  EXPECT_EQ(w.sense, +1);
  EXPECT_LT(w.t1_C.y(), 0.0);
  EXPECT_LT(w.t2_C.y(), 0.0);
  EXPECT_GT(w.length(), (p2 - p1).norm());
  // Tangency at both points.
  EXPECT_NEAR((p1 - w.t1_C).dot(w.t1_C), 0.0, 1e-12);
  EXPECT_NEAR((p2 - w.t2_C).dot(w.t2_C), 0.0, 1e-12);
  // The same segment with an unrestricted cylinder misses it.
  EXPECT_EQ(wrap_cylinder<double>(p1, p2, R, 10.0, kAll).status, WrapStatus::kNoWrap);
}

// Both ends on the active side; the infinite line passes within R of the axis on the +y side, but
// its closest approach lies outside the segment (t < 0): neither "crosses" nor "opposite sides".
TEST(QuadrantRule, BothEndsActiveClosestApproachOutsideSegmentDoesNotWrap) {
  const auto w = wrap_cylinder<double>(Vec3(0.02, -0.001, 0), Vec3(0.1, -0.05, 0), 0.01, 1.0,
                                       kMinusY);
  EXPECT_EQ(w.status, WrapStatus::kNoWrap);
}

// The +x quadrant wraps on the +x side.
TEST(QuadrantRule, PlusXWrapsOnPlusXSide) {
  const auto w = wrap_cylinder<double>(Vec3(0.005, -0.1, 0), Vec3(0.005, 0.1, 0), 0.01, 0.05,
                                       WrapQuadrant{0, +1});
  ASSERT_EQ(w.status, WrapStatus::kMandatory);
  EXPECT_GT(w.t1_C.x(), 0.0);
  EXPECT_GT(w.t2_C.x(), 0.0);
  EXPECT_NEAR(w.length(), symmetric_string_length(0.1, -0.005, 0.01), kExact);
}

TEST(UnrestrictedCylinder, WrapsOnlyWhenCrossedAndTakesTheShortSide) {
  const double R = 0.01;
  const auto w = wrap_cylinder<double>(Vec3(-0.1, 0.004, 0), Vec3(0.1, 0.004, 0), R, 0.05, kAll);
  ASSERT_EQ(w.status, WrapStatus::kMandatory);
  EXPECT_GT(w.t1_C.y(), 0.0);  // over the top: the shorter way
  EXPECT_NEAR(w.length(), symmetric_string_length(0.1, -0.004, R), kExact);
  EXPECT_EQ(wrap_cylinder<double>(Vec3(-0.1, 0.011, 0), Vec3(0.1, 0.011, 0), R, 0.05, kAll).status,
            WrapStatus::kNoWrap);
  // Closest approach outside the segment (both points on one side of the cylinder): no wrap.
  EXPECT_EQ(wrap_cylinder<double>(Vec3(0.02, 0.001, 0), Vec3(0.1, 0.001, 0), R, 0.05, kAll).status,
            WrapStatus::kNoWrap);
}

TEST(CylinderLimits, EndPointInsideRadiusDoesNotWrap) {
  const auto w = wrap_cylinder<double>(Vec3(-0.1, -0.005, 0), Vec3(0.005, 0.002, 0.3), 0.01, 0.05,
                                       kMinusY);
  EXPECT_EQ(w.status, WrapStatus::kInside);
  EXPECT_FALSE(w.wrapped());
}

// Finite length L: a path crossing the axis line beyond both ends of the cylinder stays straight;
// the same path with one tangent point on the cylinder wraps.
TEST(CylinderLimits, PathBeyondTheCylinderEndsDoesNotWrap) {
  const double R = 0.01, L = 0.05;
  const auto beyond =
      wrap_cylinder<double>(Vec3(-0.1, -0.005, 0.04), Vec3(0.1, -0.005, 0.04), R, L, kMinusY);
  EXPECT_EQ(beyond.status, WrapStatus::kNoWrap);
  const auto one_end =
      wrap_cylinder<double>(Vec3(-0.1, -0.005, -0.02), Vec3(0.1, -0.005, 0.04), R, L, kMinusY);
  EXPECT_TRUE(one_end.wrapped());
}

// --- Moment arms ------------------------------------------------------------------------------

// A string over a pulley centred on the hinge axis: while wrapped, turning the end point about the
// axis only changes the arc, so dl/dq = R exactly (r = -R). Same with the pulley fixed to ground
// or to the rotating link (then the link receives the tension at its tangent point).
TEST(Pulley, MomentArmEqualsRadius) {
  const double R = 0.02;
  for (bool on_link : {false, true}) {
    ModelBuilder mb;
    const int link = mb.add_pin_body("link", kGround, Vec3::Zero(), Vec3::UnitZ(), "q");
    const int cyl = mb.add_cylinder(on_link ? link : kGround, Vec3::Zero(), Mat3::Identity(), R,
                                    0.1, kMinusY);
    const Model m = mb.finish();
    Path path;
    path.points = {point(kGround, {-0.1, 0.05, 0.0}), point(link, {0.1, 0.05, 0.0})};
    path.wraps = {PathWrap{cyl, 0, 1}};
    for (double q : {-0.3, 0.0, 0.3}) {
      EXPECT_NEAR(path_moment_arms(m, path, {q})[0], -R, 1e-12) << "q = " << q;
      EXPECT_NEAR(jet_length_and_moment_arms<1>(m, path, {q}).second[0], -R, 1e-12);
      EXPECT_NEAR(fd_moment_arms(m, path, {q})[0], -R, kFd);
    }
  }
}

// A tension F on a ligament from the Natali law: Q = r F, and F = law(l).
TEST(PathForceElement, TensionFromLawAndGeneralizedForce) {
  ModelBuilder mb;
  const int body = mb.add_pin_body("link", kGround, Vec3::Zero(), Vec3::UnitZ(), "q");
  const Model m = mb.finish();
  PathForceElement e{.name = "lig",
                     .group = "other",
                     .path = {},
                     .slack_length = 0.1,
                     .area = 70e-6,
                     .law_spec = {"PlantarFasciaNatali2010", {}},
                     .law = make_path_force_law("PlantarFasciaNatali2010", {}, "<test>", "law")};
  e.path.points = {point(kGround, {-0.05, 0.02, 0}), point(body, {0.056, 0.0, 0})};
  const std::vector<double> q{0.3};
  Kinematics<double> kin;
  calc_kinematics<double>(m, q, kin);
  PathGeometry<double> g;
  std::vector<double> Q(1, 0.0);
  const double F = add_path_force_element(m, kin, e, std::span<double>(Q), g);
  EXPECT_NEAR(F, path_force(e.law, g.length, 0.1, 70e-6), 1e-12 * F);
  EXPECT_GT(F, 100.0);  // the pose is chosen stretched (l = 1.036 l_s)
  EXPECT_NEAR(Q[0], F * path_moment_arms(m, e.path, q)[0], 1e-12 * F);
}

// A chain ground -> A -> B -> C with tilted axes; the cylinder (rotated, offset) rides on B, the
// path runs A -> B (via point) -> C over the cylinder. At poses with and without the wrap: the
// Jet derivative, the central difference and add_path_tension (F = 1) agree, and Jet and double
// lengths are equal.
TEST(ChainWithCylinder, MomentArmsAgreeThreeWays) {
  ModelBuilder mb;
  const int A = mb.add_pin_body("A", kGround, Vec3(0, 0, 0), Vec3(0.1, 0.2, 1.0), "qa");
  const int B = mb.add_pin_body("B", A, Vec3(0.1, -0.02, 0.01), Vec3(0.3, -0.1, 0.9), "qb");
  const int C = mb.add_pin_body("C", B, Vec3(0.06, -0.01, 0.0), Vec3(-0.28, 0.04, 0.96), "qc");
  const Eigen::Matrix3d R_B_C =
      (Eigen::AngleAxisd(0.1, Vec3::UnitX()) * Eigen::AngleAxisd(-0.05, Vec3::UnitY()))
          .toRotationMatrix();
  const int cyl = mb.add_cylinder(B, Vec3(0.062, -0.012, 0.0), R_B_C, 0.0095, 0.05, kMinusY);
  const Model m = mb.finish();
  Path path;
  path.points = {point(A, {0.02, -0.03, 0.005}), point(B, {0.0, -0.02, 0.004}),
                 point(C, {0.015, -0.003, 0.003})};
  path.wraps = {PathWrap{cyl, 1, 2}};
  int n_wrapped = 0, n_straight = 0;
  for (const std::vector<double>& q :
       {std::vector<double>{0, 0, 0}, {0.2, -0.1, 0.5}, {-0.3, 0.2, -0.6}, {0.1, 0.3, 0.9}, {0, 0, -1.5},
        {0.2, 0.1, -2.0}}) {
    Kinematics<double> kin;
    calc_kinematics<double>(m, q, kin);
    PathGeometry<double> g;
    const double l = calc_path(m, kin, path, g);
    (g.wrapped[0] ? n_wrapped : n_straight)++;
    const auto r = moment_arms(m, kin, g);
    const auto r_fd = fd_moment_arms(m, path, q);
    const auto [lj, rj] = jet_length_and_moment_arms<3>(m, path, q);
    EXPECT_NEAR(lj, l, 1e-15);
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(r[j], r_fd[j], kFd) << "coordinate " << j << ", wrapped " << g.wrapped[0];
      EXPECT_NEAR(r[j], rj[j], 1e-13) << "coordinate " << j;
    }
  }
  EXPECT_GT(n_wrapped, 0);
  EXPECT_GT(n_straight, 0);
}

}  // namespace
}  // namespace footbench
