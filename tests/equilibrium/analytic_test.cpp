// Equilibria with answers known independently of the solver: tiny models written as TOML, solved
// with Ceres from the same building blocks as the static problem (the applied-force assembly,
// forces/applied_forces.hpp, and the path geometry), and compared with the laws written out by
// hand here and solved by bisection.
//   (a) a ball on a vertical slider pressed into the floor: f_contact(d) = W + m g, so the
//       penetration is the inverse of the smooth Hertz law (Hunt & Crossley 1975; Serrancolí et al.
//       2019);
//   (b) a lever on a hinge held by one linear ligament under a known moment: F(l(q)) r(q) = M.
#include <gtest/gtest.h>

#include <ceres/ceres.h>

#include <cmath>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "equilibrium/static_problem.hpp"
#include "multibody/kinematics.hpp"
#include "multibody/paths.hpp"
#include "laws/registry.hpp"
#include "model/load_model.hpp"
#include "../force_elements.hpp"

namespace footbench {
namespace {

constexpr double kG = 9.80665;  // m/s^2, the model's gravity

// Root of a monotone function on [lo, hi] by bisection (independent of Ceres), to ~1e-16 relative.
double bisect(const std::function<double(double)>& f, double lo, double hi) {
  double flo = f(lo);
  EXPECT_LT(flo * f(hi), 0.0) << "bisection bracket does not contain a root";
  for (int i = 0; i < 200 && hi - lo > 1e-17; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double fm = f(mid);
    if ((fm < 0) == (flo < 0)) lo = mid, flo = fm;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}

// Ceres on one unknown with one residual, tolerances tight enough that the residual is at
// rounding level (function_tolerance 1e-20 stops only on a stalled step).
template <typename Functor>
double solve_scalar(Functor* f, double x0, double lo, double hi) {
  double x = x0;
  ceres::Problem problem;
  problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Functor, 1, 1>(f), nullptr, &x);
  problem.SetParameterLowerBound(&x, 0, lo);
  problem.SetParameterUpperBound(&x, 0, hi);
  ceres::Solver::Options o;
  o.linear_solver_type = ceres::DENSE_QR;
  o.function_tolerance = 1e-20;
  o.gradient_tolerance = 1e-30;
  o.parameter_tolerance = 1e-16;
  o.max_num_iterations = 100;
  o.logging_type = ceres::SILENT;
  ceres::Solver::Summary s;
  ceres::Solve(o, &problem, &s);
  EXPECT_TRUE(s.IsSolutionUsable()) << s.BriefReport();
  return x;
}

const char* const kRigCoordinates = R"(
[[coordinates]]
name = "tilt"
default = 0
range = [-1, 1]
clamped = false
locked = false

[[coordinates]]
name = "list"
default = 0
range = [-1, 1]
clamped = false
locked = false

[[coordinates]]
name = "rotation"
default = 0
range = [-1, 1]
clamped = false
locked = false

[[coordinates]]
name = "tx"
default = 0
range = [-1, 1]
clamped = false
locked = false

[[coordinates]]
name = "ty"
default = 0.05
range = [0, 0.2]
clamped = false
locked = false

[[coordinates]]
name = "tz"
default = 0
range = [-1, 1]
clamped = false
locked = false
)";

const char* const kStaticTest = R"(
[static_test]
knee_angle = 0
mtp_coupling = 0
body_mass = 62.0
body_weight_gravity = 9.81
midtarsal_ligaments = "individual"
bounds = {}
)";

// (a) A 2 kg ball (sphere radius 32 mm, the heel sphere's radius; E = 1e7 N/m^2 as in the
// paper's model) on a vertical slider (rig6 with only ty moved) above the floor y = 0.
std::string ball_model() {
  return std::string(R"(format = "footbench-model-1"
name = "ball_on_slider"
gravity = [0, -9.80665, 0]

[[bodies]]
name = "ball"
mass = 2.0
com = [0.0, 0.0, 0.0]
inertia = [0.001, 0.001, 0.001, 0, 0, 0]

[[joints]]
name = "slider"
type = "rig6"
parent = "ground"
child = "ball"
location_in_parent = [0, 0, 0]
location_in_child = [0, 0, 0]
coordinates = ["tilt", "list", "rotation", "tx", "ty", "tz"]
)") + kRigCoordinates +
         R"(
[floor]
height = 0.0

[[contact_spheres]]
name = "ball_sphere"
body = "ball"
center = [0.004, 0.0, -0.003]
radius = 0.032
in_static_tests = true
law = "SmoothHuntCrossleyContact"
parameters = {stiffness = 1.0e7, dissipation = 2.0, static_friction = 0.8, dynamic_friction = 0.8, viscous_friction = 0.5, transition_velocity = 0.2, constant_contact_force = 1.0e-5, hertz_smoothing = 300.0, hunt_crossley_smoothing = 50.0}
)" + kStaticTest;
}

// Vertical balance of the ball: Q_ty(gravity + contact) - load = 0 (the static problem's ty row).
struct BallResidual {
  const Model* m;
  int ty;
  double load;
  template <typename T>
  bool operator()(const T* y, T* r) const {
    std::vector<T> q(m->coordinates.size(), T(0.0));
    q[ty] = y[0];
    // Gravity and contact only, at rest.
    ForceChoice choice;
    choice.kinds = ForceKindSet::only({ForceKind::kGravity, ForceKind::kContact});
    const ForceSelection sel = select_forces(*m, choice);
    ForceWorkspace<T> ws;
    calc_applied_forces(*m, sel, std::span<const T>(q), {}, {}, {}, ws);
    r[0] = ws.Q[ty] - T(load);
    return true;
  }
};

// The smooth Hertz force of Hunt & Crossley 1975; Serrancolí et al. 2019 written out by hand
// (Simbody SmoothSphereHalfSpaceForceImpl with OpenSim's defaults cf = 1e-5, bd = 300, bv = 50), at
// zero velocity: f = 4/3 k sqrt(R k) (d^2 + cf)^(3/4) (1 + tanh(bd d))/2 * (1 + tanh(bv 2/(3
// c)))/2.
double hertz_by_hand(double d, double R, double E = 1e7, double c = 2.0) {
  const double k = 0.5 * std::cbrt(E * E);
  const double cf = 1e-5, bd = 300.0, bv = 50.0;
  return 4.0 / 3.0 * k * std::sqrt(R * k) * std::pow(d * d + cf, 0.75) * 0.5 *
         (1.0 + std::tanh(bd * d)) * 0.5 * (1.0 + std::tanh(bv * 2.0 / (3.0 * c)));
}

TEST(BallOnVerticalSlider, PenetrationIsTheInverseOfTheHertzLaw) {
  const Model m = load_model_from_string(ball_model(), "ball.toml");
  const int ty = m.require_coordinate("ty");
  const double R = 0.032, weight = 2.0 * kG;
  for (double load : {0.0, 50.0, 500.0, 3000.0}) {
    const double ty_solved = solve_scalar(new BallResidual{&m, ty, load}, 0.05, 0.0, 0.2);
    const double d_solved = R - ty_solved;
    // Independent: f_H(d) = load + m g by bisection on d in [-10 mm, 30 mm].
    const double d_exact =
        bisect([&](double d) { return hertz_by_hand(d, R) - (load + weight); }, -0.01, 0.03);
    // 1e-9 m: the bisection is exact to rounding and the contact stiffness (> 1e4 N/m here) turns
    // Ceres' rounding-level residual (< 1e-9 N) into < 1e-13 m.
    EXPECT_NEAR(d_solved, d_exact, 1e-9) << "load " << load << " N";
    // The library's law agrees with the hand-written one (not just the inverse).
    EXPECT_NEAR(contact_normal_force(m.contact_spheres[0].law, d_exact, 0.0, R), load + weight,
                1e-9 * (load + weight));
    // Sanity of the magnitudes: the smoothed law already pushes at d = 0 (cf = 1e-5 m^2 gives
    // f(0) = 4/3 k sqrt(R k) cf^(3/4) / 2 = 75 N here), so a load + weight below f(0) is carried
    // at a negative indentation (sphere above the floor) and a larger one at a positive one;
    // millimetres in both cases.
    EXPECT_EQ(d_exact > 0.0, load + weight > hertz_by_hand(0.0, R)) << "load " << load << " N";
    EXPECT_LT(std::abs(d_exact), 0.03);
  }
}

// The offset sphere centre changes nothing for a pure translation (the application point of a
// force on a translation coordinate does not matter, D'Hondt et al. 2024 static tests).
TEST(BallOnVerticalSlider, SphereOffsetDoesNotChangeTheBalance) {
  const Model m = load_model_from_string(ball_model(), "ball.toml");
  const Model centred = load_model_from_string(ball_model(), "ball.toml",
                                               {"contact_spheres[ball_sphere].center=[0.0, 0.0, 0.0]"});
  const int ty = m.require_coordinate("ty");
  const double a = solve_scalar(new BallResidual{&m, ty, 700.0}, 0.05, 0.0, 0.2);
  const double b = solve_scalar(new BallResidual{&centred, ty, 700.0}, 0.05, 0.0, 0.2);
  EXPECT_NEAR(a, b, 1e-12);
}

// (b) A lever on a z hinge at the origin, held by one ligament from the ground point A = (0, a, 0)
// to the lever point B = (b, 0, 0): l(q)^2 = a^2 + b^2 - 2 a b sin q, moment arm
// r(q) = -dl/dq = a b cos q / l. Linear ligament law (PlantarFasciaLinear, docs/laws.md):
// F = E A0 / l_s (l - l_s) (tanh(g (l - l_s) - o) + 1)/2. Gravity along the hinge axis does no
// work on it, so the only other generalized force is the applied moment M (negative: it lengthens
// the ligament) and equilibrium is F(l(q)) r(q) + M = 0.
constexpr double kA = 0.10, kB = 0.05, kSlack = 0.11, kArea = 1.0e-5;
constexpr double kE = 350.0e6, kGain = 5000.0, kOffset = 1.2;

std::string lever_model() {
  return std::string(R"(format = "footbench-model-1"
name = "lever_with_ligament"
gravity = [0, 0, -9.80665]

[[bodies]]
name = "lever"
mass = 0.5
com = [0.03, 0.0, 0.0]
inertia = [0.001, 0.001, 0.001, 0, 0, 0]

[[joints]]
name = "hinge"
type = "pin"
parent = "ground"
child = "lever"
location_in_parent = [0, 0, 0]
location_in_child = [0, 0, 0]
axis = [0, 0, 1]
coordinates = ["q"]

[[coordinates]]
name = "q"
default = 0
range = [-1.5, 1.5]
clamped = false
locked = false

[floor]
height = -1.0

[[ligaments]]
name = "lig"
group = "other"
slack_length = 0.11
area = 1.0e-5
law = "PlantarFasciaLinear"
parameters = {youngs_modulus = 350.0e6, step_gain = 5000.0, step_offset = 1.2}
path = [
  {body = "ground", location = [0.0, 0.10, 0.0]},
  {body = "lever", location = [0.05, 0.0, 0.0]},
]
)") + kStaticTest;
}

struct LeverResidual {
  const Model* m;
  double applied_moment;
  template <typename T>
  bool operator()(const T* x, T* r) const {
    std::vector<T> q = {x[0]};
    Kinematics<T> kin;
    calc_kinematics(*m, std::span<const T>(q), kin);
    std::vector<T> Q(1, T(0.0));
    add_gravity(*m, kin, std::span<T>(Q));
    PathGeometry<T> g;
    add_path_force_element(*m, kin, m->ligaments[0], std::span<T>(Q), g);
    r[0] = Q[0] + T(applied_moment);
    return true;
  }
};

double lever_length(double q) { return std::sqrt(kA * kA + kB * kB - 2 * kA * kB * std::sin(q)); }
double lever_arm(double q) { return kA * kB * std::cos(q) / lever_length(q); }
double ligament_by_hand(double l) {
  const double dl = l - kSlack;
  return kE * kArea / kSlack * dl * 0.5 * (std::tanh(kGain * dl - kOffset) + 1.0);
}

TEST(LeverHeldByOneLigament, TensionTimesMomentArmEqualsTheAppliedMoment) {
  const Model m = load_model_from_string(lever_model(), "lever.toml");
  for (double M : {0.5, 2.0, 10.0}) {
    const double q = solve_scalar(new LeverResidual{&m, -M}, 0.0, -1.5, 1.5);
    // Independent 1-D root of F(l(q)) r(q) = M.
    const double q_exact =
        bisect([&](double t) { return ligament_by_hand(lever_length(t)) * lever_arm(t) - M; }, -1.2, 0.3);
    // Moment stiffness here is > 0.1 N m/rad, rounding-level residuals (< 1e-12 N m): 1e-10 rad.
    EXPECT_NEAR(q, q_exact, 1e-10) << "M = " << M << " N m";
    // Tension from the model's law and moment arm from the tension mapping at the solved angle.
    Kinematics<double> kin;
    const std::vector<double> qs = {q};
    calc_kinematics(m, std::span<const double>(qs), kin);
    PathGeometry<double> g;
    const double l = calc_path(m, kin, m.ligaments[0].path, g);
    const double F = path_force(m.ligaments[0].law, l, kSlack, kArea);
    const double r = moment_arms(m, kin, g)[0];
    EXPECT_NEAR(l, lever_length(q), 1e-12);
    EXPECT_NEAR(r, lever_arm(q), 1e-12);
    EXPECT_NEAR(F * r, M, 1e-9 * M);
    // The ligament is already taut at q = 0 (l(0) = 0.1118 m > l_s): a moment below the one it
    // holds there (about 2.5 N m) lets the lever turn to shorten it (q > 0), a larger one
    // lengthens it (q < 0).
    const double M0 = ligament_by_hand(lever_length(0.0)) * lever_arm(0.0);
    EXPECT_EQ(q < 0.0, M > M0) << "M = " << M << " N m, moment held at q = 0: " << M0 << " N m";
  }
}

}  // namespace
}  // namespace footbench
