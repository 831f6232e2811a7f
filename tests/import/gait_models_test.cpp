// The three whole-body models (models/dhondt2024_4seg_gait.toml, dhondt2024_3seg_gait.toml,
// gait1018.toml): each committed file is exactly the importer output of its .osim and settings,
// and the loaded models match the .osim facts of D'Hondt et al. 2024 model; D'Hondt et al. 2024 contact spheres; Falisse et al. 2019, arm actuators; models/opensim/README.md, gait1018 and the
// tables of reference_data/gait/predsim (muscles_*.csv: tendon stiffness, passive shift, specific tension,
// slow-twitch ratio, F_max, l_opt, mass; ocp_coordinates_*.csv: coordinate order, damping,
// stiffness, limit torques, actuators; coordinate_limit_torque_coefficients.csv). The CSVs keep
// the source's digits: numbers copied from a source must match exactly, the computed masses
// (printed with 6 decimals) to half a unit of the last digit.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "import_test_util.hpp"
#include "io/osim_import.hpp"
#include "../predsim_csv.hpp"
#include "model/load_model.hpp"

namespace footbench {
namespace {

namespace fs = std::filesystem;

const std::string kSource = FOOTBENCH_SOURCE_DIR;

struct GaitModel {
  const char* osim;      // in models/opensim
  const char* settings;  // in models/
  const char* model;     // in models/
  const char* muscles_csv;
  const char* coordinates_csv;
};

const GaitModel k4seg{"DHondt_et_al_2024_4seg.osim", "dhondt2024_4seg_gait_settings.toml",
                      "dhondt2024_4seg_gait.toml", "muscles_DHondt2024.csv",
                      "ocp_coordinates_DHondt2024_4seg.csv"};
const GaitModel k3seg{"DHondt_et_al_2024_3seg.osim", "dhondt2024_3seg_gait_settings.toml",
                      "dhondt2024_3seg_gait.toml", "muscles_DHondt2024.csv",
                      "ocp_coordinates_DHondt2024_3seg.csv"};
const GaitModel kGait1018{"gait1018.osim", "gait1018_settings.toml", "gait1018.toml",
                          "muscles_gait1018.csv", "ocp_coordinates_gait1018.csv"};

std::string osim_path(const GaitModel& g) { return kSource + "/models/opensim/" + g.osim; }
std::string model_path(const GaitModel& g) { return kSource + "/models/" + g.model; }

using test::read_text;

std::vector<std::map<std::string, std::string>> read_csv(const std::string& name) {
  return test::read_predsim_csv(name);
}

double number(const std::string& text) { return std::stod(text); }

void expect_importer_output(const GaitModel& g) {
  test::expect_file_is_importer_output(osim_path(g), kSource + "/models/" + g.settings,
                                       model_path(g));
}

TEST(GaitModelFiles, FourSegmentIsExactlyTheImporterOutput) { expect_importer_output(k4seg); }
TEST(GaitModelFiles, ThreeSegmentIsExactlyTheImporterOutput) { expect_importer_output(k3seg); }
TEST(GaitModelFiles, Gait1018IsExactlyTheImporterOutput) { expect_importer_output(kGait1018); }

TEST(GaitModelFiles, HeadersSayGeneratedAndGiveTheCommand) {
  for (const GaitModel* g : {&k4seg, &k3seg, &kGait1018}) {
    const std::string text = read_text(model_path(*g));
    EXPECT_EQ(text.rfind("# GENERATED FILE - do not edit by hand.", 0), 0u) << g->model;
    const std::string command = std::string("footbench import-osim models/opensim/") + g->osim;
    EXPECT_NE(text.find(command), std::string::npos) << g->model;
    EXPECT_NE(text.find(std::string("models/") + g->settings), std::string::npos) << g->model;
    EXPECT_NE(text.find("unsupported elements: none"), std::string::npos) << g->model;
  }
}

// ---- the loaded models ------------------------------------------------------------------------

class GaitModels : public ::testing::Test {
 protected:
  static const Model& get(const GaitModel& g) {
    static std::map<std::string, Model> cache;
    auto it = cache.find(g.model);
    if (it == cache.end()) it = cache.emplace(g.model, load_model(model_path(g))).first;
    return it->second;
  }
};

int count_joints(const Model& m, JointType t) {
  int n = 0;
  for (const Joint& j : m.joints) n += j.type == t;
  return n;
}

double total_mass(const Model& m) {
  double s = 0;
  for (const Body& b : m.bodies) s += b.mass;
  return s;
}

struct PathCounts {
  int points = 0, conditional = 0, moving = 0, wraps = 0;
};
PathCounts path_counts(const Model& m) {
  PathCounts c;
  auto add = [&](const Path& p) {
    for (const PathPoint& q : p.points) {
      ++c.points;
      c.conditional += q.condition_coordinate >= 0;
      c.moving += q.is_moving();
    }
    c.wraps += static_cast<int>(p.wraps.size());
  };
  for (const Muscle& mu : m.muscles) add(mu.path);
  for (const PathForceElement& e : m.ligaments) add(e.path);
  for (const PathForceElement& e : m.plantar_fasciae) add(e.path);
  return c;
}

// D'Hondt et al. 2024 model (the element table) and Falisse et al. 2019, arm actuators.
TEST_F(GaitModels, FourSegmentCountsAreThoseOfSpecSection11) {
  const Model& m = get(k4seg);
  EXPECT_EQ(m.bodies.size(), 25u);  // 24 and ground
  EXPECT_NEAR(total_mass(m), 62.0, 1e-12);
  EXPECT_EQ(count_joints(m, JointType::kCustom), 18);
  EXPECT_EQ(count_joints(m, JointType::kWeld), 6);
  EXPECT_EQ(m.coordinates.size(), 33u);
  for (const Coordinate& c : m.coordinates) EXPECT_FALSE(c.locked) << c.name;
  EXPECT_EQ(m.muscles.size(), 94u);
  EXPECT_EQ(m.plantar_fasciae.size(), 2u);
  EXPECT_EQ(m.plantar_fasciae[0].name, "PlantarFascia_r");
  EXPECT_EQ(m.plantar_fasciae[1].name, "PlantarFascia_l");
  EXPECT_EQ(m.ligaments.size(), 24u);
  EXPECT_EQ(m.contact_spheres.size(), 10u);
  EXPECT_EQ(m.actuators.size(), 8u);
  EXPECT_EQ(m.cylinders.size(), 2u);
  const PathCounts p = path_counts(m);
  EXPECT_EQ(p.points, 352 + 26 + 8);  // spec: 352 path points, 26 conditional, 8 moving
  EXPECT_EQ(p.conditional, 26);
  EXPECT_EQ(p.moving, 8);
  EXPECT_EQ(p.wraps, 6);  // PF, FDB, flex_hal per side
  EXPECT_EQ(m.gravity, Vec3(0, -9.80665, 0));
  EXPECT_FALSE(m.has_static_test);
  EXPECT_TRUE(m.gait.no_muscle_moment_coordinates.empty());
  EXPECT_EQ(m.gait.midtarsal_ligaments, "individual");
  EXPECT_EQ(m.gait.conditional_point_blend_width, 0.01);
  // The pelvis floats: ground_pelvis a custom joint of 3 rotations and 3 translations.
  const Joint& floating = m.joints[0];
  EXPECT_EQ(floating.name, "ground_pelvis");
  EXPECT_EQ(floating.transform.size(), 6u);
  for (const char* t : {"pelvis_tx", "pelvis_ty", "pelvis_tz"})
    EXPECT_TRUE(m.coordinates[m.coordinate_index(t)].is_translation) << t;
}

TEST_F(GaitModels, ThreeSegmentIsTheFourSegmentWithTheMidtarsalWelded) {
  const Model& m = get(k3seg);
  EXPECT_EQ(m.bodies.size(), 25u);
  EXPECT_NEAR(total_mass(m), 62.0, 1e-12);
  EXPECT_EQ(count_joints(m, JointType::kCustom), 16);
  EXPECT_EQ(count_joints(m, JointType::kWeld), 8);
  for (const char* body : {"midfoot_r", "midfoot_l"}) {
    const Joint& midtarsal = m.joints[m.bodies[m.body_index(body)].parent_joint];
    EXPECT_EQ(midtarsal.name.substr(0, 9), "midtarsal") << body;
    EXPECT_EQ(midtarsal.type, JointType::kWeld) << body;
  }
  EXPECT_EQ(m.coordinates.size(), 31u);
  EXPECT_EQ(m.coordinate_index("mtj_angle_r"), -1);
  EXPECT_EQ(m.muscles.size(), 92u);
  EXPECT_EQ(m.muscle_index("FDB_r"), -1);
  EXPECT_TRUE(m.plantar_fasciae.empty());
  EXPECT_TRUE(m.ligaments.empty());
  EXPECT_EQ(m.contact_spheres.size(), 10u);
  EXPECT_EQ(m.actuators.size(), 8u);
  const PathCounts p = path_counts(m);
  EXPECT_EQ(p.points, 288 + 26 + 8);
  EXPECT_EQ(p.conditional, 26);
  EXPECT_EQ(p.moving, 8);
  EXPECT_EQ(p.wraps, 2);  // flex_hal per side
  // No muscle moments on the MTPs (De Groote et al. 2016; docs/gait.md; D'Hondt et al. 2024, 3-segment model).
  EXPECT_EQ(m.gait.no_muscle_moment_coordinates,
            (std::vector<int>{m.coordinate_index("mtp_angle_r"), m.coordinate_index("mtp_angle_l")}));
}

// models/opensim/README.md, gait1018.
TEST_F(GaitModels, Gait1018IsThePlanarModelOfSpecSection62) {
  const Model& m = get(kGait1018);
  EXPECT_EQ(m.bodies.size(), 13u);
  EXPECT_NEAR(total_mass(m), 62.0, 1e-12);
  EXPECT_EQ(count_joints(m, JointType::kPlanar), 1);
  EXPECT_EQ(count_joints(m, JointType::kPin), 7);
  EXPECT_EQ(count_joints(m, JointType::kWeld), 4);
  EXPECT_EQ(m.coordinates.size(), 10u);
  const Joint& pelvis = m.joints[0];
  EXPECT_EQ(pelvis.type, JointType::kPlanar);
  std::vector<std::string> q;
  for (int c : pelvis.coordinates) q.push_back(m.coordinates[c].name);
  EXPECT_EQ(q, (std::vector<std::string>{"pelvis_tilt", "pelvis_tx", "pelvis_ty"}));
  for (const Joint& j : m.joints)
    if (j.type == JointType::kPin) {
      EXPECT_EQ(j.axis, Vec3(0, 0, 1)) << j.name;
    }
  EXPECT_EQ(m.muscles.size(), 18u);
  EXPECT_EQ(m.contact_spheres.size(), 4u);
  ASSERT_EQ(m.actuators.size(), 1u);
  EXPECT_EQ(m.coordinates[m.actuators[0].coordinate].name, "lumbar_extension");
  EXPECT_EQ(m.actuators[0].optimal_force, 300.0);
  EXPECT_EQ(m.actuators[0].activation_time, 0.035);
  EXPECT_EQ(m.gravity, Vec3(0, -9.80665, 0));  // the OpenSim default: the file has none
  // Spheres: heel r = 0.035 at (0.031308, 0.010436, 0), front r = 0.015 at
  // (0.177409, -0.015654, +-0.005218), + right, - left (printed to 6 decimals).
  for (const char* side : {"r", "l"}) {
    const double sign = side[0] == 'r' ? 1.0 : -1.0;
    for (const ContactSphere& s : m.contact_spheres) {
      if (s.name == std::string("heel_") + side) {
        EXPECT_EQ(s.radius, 0.035);
        EXPECT_NEAR((s.center_B - Vec3(0.031308, 0.010436, 0)).cwiseAbs().maxCoeff(), 0, 5e-7);
      } else if (s.name == std::string("front_") + side) {
        EXPECT_EQ(s.radius, 0.015);
        EXPECT_NEAR((s.center_B - Vec3(0.177409, -0.015654, sign * 0.005218)).cwiseAbs().maxCoeff(), 0, 5e-7);
      }
    }
  }
  for (const ContactSphere& s : m.contact_spheres)
    EXPECT_EQ(s.law_spec.parameters.at("stiffness"), 3067776.0) << s.name;
}

// D'Hondt et al. 2024 contact spheres: every force E = 1e7 N/m^2, c = 2 s/m, mu_s = mu_d = 0.8, mu_v = 0.5 s/m,
// v_t = 0.2 m/s (the .osim), cf = 1e-5, bd = 300, bv = 50 (OpenSim defaults); gait1018 E as models/opensim/README.md, gait1018.
TEST_F(GaitModels, ContactParametersOfSpecSection141) {
  for (const GaitModel* g : {&k4seg, &k3seg, &kGait1018}) {
    const Model& m = get(*g);
    EXPECT_EQ(m.floor.height, 0.0);
    for (const ContactSphere& s : m.contact_spheres) {
      const auto& p = s.law_spec.parameters;
      EXPECT_EQ(s.law_spec.name, "SmoothHuntCrossleyContact");
      EXPECT_EQ(p.at("stiffness"), g == &kGait1018 ? 3067776.0 : 1.0e7) << s.name;
      EXPECT_EQ(p.at("dissipation"), 2.0);
      EXPECT_EQ(p.at("static_friction"), 0.8);
      EXPECT_EQ(p.at("dynamic_friction"), 0.8);
      EXPECT_EQ(p.at("viscous_friction"), 0.5);
      EXPECT_EQ(p.at("transition_velocity"), 0.2);
      EXPECT_EQ(p.at("constant_contact_force"), 1e-5);
      EXPECT_EQ(p.at("hertz_smoothing"), 300.0);
      EXPECT_EQ(p.at("hunt_crossley_smoothing"), 50.0);
    }
  }
  // The left spheres of the D'Hondt models mirror the right ones (z -> -z).
  const Model& m = get(k4seg);
  for (const ContactSphere& s : m.contact_spheres) {
    if (s.name.size() < 2 || s.name.substr(s.name.size() - 2) != "_r") continue;
    const std::string left = s.name.substr(0, s.name.size() - 2) + "_l";
    bool found = false;
    for (const ContactSphere& l : m.contact_spheres)
      if (l.name == left) {
        found = true;
        EXPECT_EQ(l.center_B, Vec3(s.center_B.x(), s.center_B.y(), -s.center_B.z())) << left;
        EXPECT_EQ(l.radius, s.radius);
      }
    EXPECT_TRUE(found) << left;
  }
}

// The muscles against reference_data/gait/predsim/muscles_*.csv, row by row in .osim ForceSet order.
void expect_muscles_match_csv(const Model& m, const GaitModel& g, double expected_total_kg,
                              double total_tolerance_kg) {
  const auto rows = read_csv(g.muscles_csv);
  std::vector<std::map<std::string, std::string>> used;
  for (const auto& r : rows)
    if (std::string(g.model) != k3seg.model || r.at("in_3seg_model") == "yes")
      used.push_back(r);
  ASSERT_EQ(used.size(), m.muscles.size());
  double total = 0;
  for (std::size_t i = 0; i < used.size(); ++i) {
    const auto& r = used[i];
    const Muscle& mu = m.muscles[i];
    ASSERT_EQ(mu.name, r.at("muscle")) << "muscle order differs from the .osim ForceSet order";
    EXPECT_EQ(mu.hill.tendon_stiffness, number(r.at("tendon_stiffness_kT"))) << mu.name;
    EXPECT_EQ(mu.hill.passive_shift, number(r.at("passive_curve_shift"))) << mu.name;
    EXPECT_EQ(mu.hill.passive_scale, number(r.at("passive_curve_scale"))) << mu.name;
    EXPECT_EQ(mu.hill.strength, number(r.at("strength"))) << mu.name;
    // MPa -> Pa: the settings write the decimal digits times 1e6 exactly.
    EXPECT_NEAR(mu.metabolics.specific_tension, number(r.at("specific_tension_MPa")) * 1e6,
                1e-9 * mu.metabolics.specific_tension)
        << mu.name;
    EXPECT_EQ(mu.metabolics.slow_twitch_ratio, number(r.at("slow_twitch_ratio"))) << mu.name;
    EXPECT_EQ(mu.hill.max_isometric_force, number(r.at("max_isometric_force_N"))) << mu.name;
    EXPECT_EQ(mu.hill.optimal_fiber_length, number(r.at("optimal_fiber_length_m"))) << mu.name;
    EXPECT_EQ(mu.hill.max_contraction_velocity, 10.0 * mu.hill.optimal_fiber_length) << mu.name;
    EXPECT_NEAR(mu.mass(), number(r.at("muscle_mass_kg")), 5e-7 * (1 + 1e-9)) << mu.name;
    EXPECT_EQ(mu.activation.activation, 0.015) << mu.name;
    EXPECT_EQ(mu.activation.deactivation, 0.060) << mu.name;
    total += mu.mass();
  }
  EXPECT_NEAR(total, expected_total_kg, total_tolerance_kg);
}

// Falisse et al. 2019, muscle mass: the 94 masses sum to 12.73 kg (printed to 2 decimals).
TEST_F(GaitModels, FourSegmentMusclesMatchTheSharedTable) {
  expect_muscles_match_csv(get(k4seg), k4seg, 12.73, 0.005);
}
TEST_F(GaitModels, ThreeSegmentMusclesMatchTheSharedTable) {
  // The 92 muscles without FDB: 12.730814 - 2 * 0.058503 kg (muscles_DHondt2024.csv FDB rows).
  double fdb = 0;
  for (const auto& r : read_csv(k3seg.muscles_csv))
    if (r.at("in_3seg_model") == "no") fdb += number(r.at("muscle_mass_kg"));
  expect_muscles_match_csv(get(k3seg), k3seg, 12.730814 - fdb, 94 * 5e-7);
}
TEST_F(GaitModels, Gait1018MusclesMatchTheSharedTable) {
  double sum = 0;
  for (const auto& r : read_csv(kGait1018.muscles_csv)) sum += number(r.at("muscle_mass_kg"));
  expect_muscles_match_csv(get(kGait1018), kGait1018, sum, 18 * 5e-7);
}

// Passive moments and actuators against ocp_coordinates_*.csv (coordinate order = .osim JointSet
// order, damping, linear stiffness, limit torque yes/no, actuator optimal force) and the limit
// torque coefficients against coordinate_limit_torque_coefficients.csv.
void expect_coordinates_match_csv(const Model& m, const GaitModel& g) {
  const auto rows = read_csv(g.coordinates_csv);
  ASSERT_EQ(rows.size(), m.coordinates.size());
  std::map<std::string, std::map<std::string, std::string>> limits;
  for (const auto& r : read_csv("coordinate_limit_torque_coefficients.csv")) limits[r.at("coordinate")] = r;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    const std::string name = r.at("coordinate");
    ASSERT_EQ(m.coordinates[i].name, name) << "coordinate order differs from the .osim JointSet";
    EXPECT_EQ(m.coordinates[i].is_translation, r.at("q_unit") == "m") << name;
    const int c = static_cast<int>(i);
    double damping = 0, stiffness = 0;
    int n_limit = 0, n_damper = 0, n_spring = 0;
    for (const CoordinateMoment& cm : m.coordinate_moments) {
      if (cm.coordinate != c) continue;
      EXPECT_FALSE(cm.in_static_tests) << cm.name;
      EXPECT_TRUE(cm.in_gait) << cm.name;
      const auto& p = cm.law_spec.parameters;
      if (cm.law_spec.name == "LinearRotationalDamper") {
        ++n_damper;
        damping += p.at("damping");
      } else if (cm.law_spec.name == "LinearRotationalSpring") {
        ++n_spring;
        stiffness += p.at("stiffness");
        EXPECT_EQ(p.at("rest_angle"), 0.0);
      } else if (cm.law_spec.name == "CoordinateLimitTorque") {
        ++n_limit;
        ASSERT_TRUE(limits.count(name)) << name;
        const auto& l = limits.at(name);
        EXPECT_EQ(p.at("K1"), number(l.at("K1_Nm"))) << name;
        EXPECT_EQ(p.at("K2"), number(l.at("K2_per_rad"))) << name;
        EXPECT_EQ(p.at("K3"), number(l.at("K3_Nm"))) << name;
        EXPECT_EQ(p.at("K4"), number(l.at("K4_per_rad"))) << name;
        EXPECT_EQ(p.at("theta1"), number(l.at("theta1_rad"))) << name;
        EXPECT_EQ(p.at("theta2"), number(l.at("theta2_rad"))) << name;
      } else {
        ADD_FAILURE() << "unexpected law " << cm.law_spec.name << " on " << name;
      }
    }
    EXPECT_EQ(damping, number(r.at("damping_Nm_s_per_rad"))) << name;
    EXPECT_EQ(n_damper, r.at("floating_base") == "yes" ? 0 : 1) << name;
    EXPECT_EQ(stiffness, number(r.at("linear_stiffness_Nm_per_rad"))) << name;
    EXPECT_EQ(n_spring, stiffness > 0 ? 1 : 0) << name;
    EXPECT_EQ(n_limit, r.at("limit_torque") == "yes" ? 1 : 0) << name;
    double actuator = 0;
    for (const CoordinateActuator& a : m.actuators)
      if (a.coordinate == c) actuator += a.optimal_force;
    EXPECT_EQ(actuator, number(r.at("torque_actuator_max_Nm"))) << name;
  }
}

TEST_F(GaitModels, FourSegmentPassiveMomentsMatchTheSharedTable) {
  const Model& m = get(k4seg);
  expect_coordinates_match_csv(m, k4seg);
  EXPECT_EQ(m.coordinate_moments.size(), 17u + 2u + 27u);  // limit torques, MTP springs, dampers
}
TEST_F(GaitModels, ThreeSegmentPassiveMomentsMatchTheSharedTable) {
  const Model& m = get(k3seg);
  expect_coordinates_match_csv(m, k3seg);
  EXPECT_EQ(m.coordinate_moments.size(), 17u + 2u + 25u);
}
TEST_F(GaitModels, Gait1018PassiveMomentsMatchTheSharedTable) {
  const Model& m = get(kGait1018);
  expect_coordinates_match_csv(m, kGait1018);
  EXPECT_EQ(m.coordinate_moments.size(), 7u + 7u);
}

// The gait models' ten contact spheres round the friction saturation's corner
// (friction_saturation = "smooth", from their settings; docs/gait.md "Models"); the rest of the
// contact law is the .osim's with OpenSim's defaults.
TEST_F(GaitModels, ContactFrictionIsTheSmoothSaturation) {
  for (const GaitModel* g : {&k4seg, &k3seg}) {
    const Model& m = get(*g);
    ASSERT_EQ(m.contact_spheres.size(), 10u) << g->osim;
    for (const ContactSphere& c : m.contact_spheres) {
      EXPECT_EQ(c.law_spec.name, "SmoothHuntCrossleyContact") << c.name;
      EXPECT_EQ(c.law_spec.text_parameters.at("friction_saturation"), "smooth") << g->osim << " " << c.name;
      EXPECT_EQ(c.law_spec.parameters.at("transition_velocity"), 0.2) << c.name;
    }
  }
}

// The midtarsal ligaments and the plantar fasciae (D'Hondt et al. 2024, plantar fascia and midtarsal ligaments; D'Hondt et al. 2024 plantar fascia; D'Hondt et al. 2024 midtarsal ligaments,
// models/opensim/README.md, gait1018).
TEST_F(GaitModels, FourSegmentFootPassiveElements) {
  const Model& m = get(k4seg);
  for (const PathForceElement& f : m.plantar_fasciae) {
    EXPECT_EQ(f.law_spec.name, "PlantarFasciaNatali2010");
    EXPECT_EQ(f.slack_length, 0.146);
    EXPECT_EQ(f.area, 70e-6);
    EXPECT_EQ(f.path.wraps.size(), 1u);
  }
  std::map<std::string, int> groups;
  for (const PathForceElement& l : m.ligaments) {
    // PredSim's smooth form of the Gefen law (the static model keeps the clamp; docs/gait.md).
    EXPECT_EQ(l.law_spec.name, "LigamentGefen2002ExponentialSmooth") << l.name;
    groups[l.group]++;
  }
  // Per side: 4 long plantar, 2 short plantar, 3 spring, 3 other (dorsal and bifurcate).
  EXPECT_EQ(groups, (std::map<std::string, int>{
                        {"long_plantar", 8}, {"short_plantar", 4}, {"spring", 6}, {"other", 6}}));
}

}  // namespace
}  // namespace footbench
