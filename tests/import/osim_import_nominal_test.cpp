// The nominal model: re-import the published D'Hondt et al. (2024) 4-segment .osim with the
// committed paper settings, require the committed models/dhondt2024_4seg.toml to be exactly that
// output, and spot-check imported numbers against reference tables of the published model
// (D'Hondt et al. 2024: bodies, joints, contact spheres, plantar fascia, midtarsal ligaments,
// muscles). Values the tables print with full precision (16-17 significant digits) are copies of
// the .osim and must match exactly; values they print rounded must match to half a unit of the
// last printed digit.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include <toml++/toml.h>

#include "import_test_util.hpp"
#include "io/osim_import.hpp"

namespace footbench {
namespace {

namespace fs = std::filesystem;

const std::string kOsim4 = std::string(FOOTBENCH_SOURCE_DIR) + "/models/opensim/DHondt_et_al_2024_4seg.osim";
const std::string kSettings = std::string(FOOTBENCH_SOURCE_DIR) + "/models/dhondt2024_paper_settings.toml";
const std::string kNominal = std::string(FOOTBENCH_SOURCE_DIR) + "/models/dhondt2024_4seg.toml";

// Compare with a number as printed in the reference table: exact when printed with >= 16
// significant digits (a copy), else within half a unit of the last printed decimal. `scale`
// converts the
// table's unit to the model's (mm^2 -> m^2: 1e-6).
void expect_printed(double actual, const std::string& printed, double scale = 1.0) {
  const double value = std::strtod(printed.c_str(), nullptr);
  std::string digits;
  for (char c : printed.substr(0, printed.find_first_of("eE")))
    if (std::isdigit(static_cast<unsigned char>(c))) digits += c;
  const auto first = digits.find_first_not_of('0');
  const std::size_t significant = first == std::string::npos ? 0 : digits.size() - first;
  const auto dot = printed.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(printed.size() - dot - 1);
  if (significant >= 16 && scale == 1.0) {
    EXPECT_EQ(actual, value) << "the table prints " << printed;
  } else {
    const double tol = 0.5 * std::pow(10.0, -decimals) * scale * (1 + 1e-9) + 1e-15 * std::abs(value * scale);
    EXPECT_NEAR(actual, value * scale, tol) << "the table prints " << printed;
  }
}

void expect_vec(const toml::node_view<const toml::node>& v, const std::vector<std::string>& printed,
                double scale = 1.0) {
  const toml::array* a = v.as_array();
  ASSERT_NE(a, nullptr);
  ASSERT_EQ(a->size(), printed.size());
  for (std::size_t i = 0; i < printed.size(); ++i)
    expect_printed(a->get(i)->value<double>().value(), printed[i], scale);
}

using test::entry;

class NominalImport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    OsimImportOptions opt;
    opt.settings_path = kSettings;
    opt.out_path = kNominal;
    result_ = new ImportResult(import_osim(kOsim4, opt));
  }
  static void TearDownTestSuite() {
    delete result_;
    result_ = nullptr;
  }
  void SetUp() override {
    ASSERT_NE(result_, nullptr) << "import of " << kOsim4 << " failed";
  }
  const toml::table& doc() const { return result_->document; }
  static ImportResult* result_;
};
ImportResult* NominalImport::result_ = nullptr;

TEST(NominalModelFile, IsExactlyTheImporterOutput) {
  test::expect_file_is_importer_output(kOsim4, kSettings, kNominal);
}

TEST_F(NominalImport, ChecksOfTheSubsystemPass) {
  EXPECT_FALSE(result_->report.has_mismatch());
  EXPECT_TRUE(result_->report.unsupported.empty());
  ASSERT_EQ(result_->report.checks.size(), 3u);
  for (const std::string& c : result_->report.checks) EXPECT_EQ(c.rfind("ok: ", 0), 0u) << c;
}

TEST_F(NominalImport, BodiesMatchSpecTable1) {
  struct Row {
    const char* name;
    std::string mass;
    std::vector<std::string> com, inertia;
  };
  const Row rows[] = {
      {"tibia_r", "3.0056463803283915", {"0", "-0.17525042630686288", "0"},
       {"0.036002132103816815", "0.0036448720961714449", "0.036002132103816815", "0", "0", "0"}},
      {"talus_r", "0.1146107610586188", {"0", "0", "0"},
       {"0.0015614278004828727", "0.0014539381989265988", "0.0015614278004828727", "0", "0", "0"}},
      {"calcn_r", "0.61234489257640645",
       {"0.035703886635941651", "0.0075116435872500595", "-0.004421386780000011"},
       {"0.0008212948069942533", "0", "0.0008212948069942533", "0", "0", "0"}},
      {"midfoot_r", "0.29545720755743304",
       {"0.013954384832107989", "-0.0063976966242749993", "-0.00260126983"},
       {"0.00044030645909543523", "0", "0.00044030645909543523", "0", "0", "0"}},
      {"forefoot_r", "0.49884953688625716",
       {"0.03109280751133555", "-0.008181545115149999", "-0.00047461483600000001"},
       {"0.0010900119095010158", "0.0010537934033209425", "0.0010537934033209425", "0", "0", "0"}},
      {"toes_r", "0.27422978466560655",
       {"0.035432815357756733", "0.0070879049999999994", "-0.020072500000000004"},
       {"0.0001805888152486832", "0.00024452548712495067", "0.00024452548712495067", "0", "0", "0"}},
  };
  const toml::array& bodies = *doc()["bodies"].as_array();
  ASSERT_EQ(bodies.size(), 6u);  // femur_r is a frame, not a body
  double total = 0;
  for (const Row& r : rows) {
    const toml::table& b = entry(doc(), "bodies", r.name);
    expect_printed(b["mass"].value<double>().value(), r.mass);
    expect_vec(b["com"], r.com);
    expect_vec(b["inertia"], r.inertia);
    total += b["mass"].value<double>().value();
  }
  EXPECT_NEAR(total, 4.801138563, 5e-10);  // D'Hondt et al. 2024 model sum, printed to 9 decimals
  EXPECT_EQ(entry(doc(), "frames", "femur_r")["name"].value<std::string>(), "femur_r");
  expect_vec(doc()["gravity"], {"0", "-9.80665", "0"});
}

TEST_F(NominalImport, JointsAndCoordinatesMatchSpecTable2) {
  struct Row {
    const char* joint;
    const char* parent;
    const char* child;
    std::vector<std::string> location, axis;
    const char* coordinate;
    std::string lo, hi;
    bool clamped;
  };
  const Row rows[] = {
      {"ankle_r", "tibia_r", "talus_r", {"0", "-0.40362979813578487", "0"},
       {"-0.10501355", "-0.17402245", "0.97912632"}, "ankle_angle_r", "-0.5236", "0.5236", true},
      {"subtalar_r", "talus_r", "calcn_r",
       {"-0.043950618393007533", "-0.059963085641249997", "0.0079032887999999999"},
       {"0.78717961", "0.60474746", "-0.12094949"}, "subtalar_angle_r", "-0.5236", "0.5236", true},
      {"midtarsal_r", "calcn_r", "midfoot_r",
       {"0.077230736607309336", "0.029190024656100086", "-0.0074348929980000032"},
       {"-0.2258", "-0.4041", "0.8864"}, "mtj_angle_r", "-1.5707963", "1.5707963", false},
      {"mtp_r", "forefoot_r", "toes_r",
       {"0.061942091222322117", "-0.016642164676499996", "0.0032899056899999999"},
       {"-0.282997", "0.0424223", "0.958182"}, "mtp_angle_r", "-0.3491", "0.8727", false},
  };
  for (const Row& r : rows) {
    const toml::table& j = entry(doc(), "joints", r.joint);
    EXPECT_EQ(j["type"].value<std::string>(), "pin");
    EXPECT_EQ(j["parent"].value<std::string>(), r.parent);
    EXPECT_EQ(j["child"].value<std::string>(), r.child);
    expect_vec(j["location_in_parent"], r.location);
    expect_vec(j["location_in_child"], {"0", "0", "0"});  // child frames at the body origins
    expect_vec(j["axis"], r.axis);
    const toml::table& c = entry(doc(), "coordinates", r.coordinate);
    expect_vec(c["range"], {r.lo, r.hi});
    EXPECT_EQ(c["clamped"].value<bool>(), r.clamped) << r.coordinate;
    EXPECT_EQ(c["default"].value<double>(), 0.0);
  }
  const toml::table& weld = entry(doc(), "joints", "tarsometatarsal_r");
  EXPECT_EQ(weld["type"].value<std::string>(), "weld");
  expect_vec(weld["location_in_parent"],
             {"0.023005830644321993", "-0.015584531118749998", "0.0052443478100000001"});
  // Knee: inverted (tibia parent, axis (0, 0, -1), the femur offset as location_in_child).
  const toml::table& knee = entry(doc(), "joints", "knee_r");
  EXPECT_EQ(knee["parent"].value<std::string>(), "tibia_r");
  EXPECT_EQ(knee["child"].value<std::string>(), "femur_r");
  expect_vec(knee["axis"], {"0", "0", "-1"});
  expect_vec(knee["location_in_child"], {"-0.0050137252286382005", "-0.39658566558528169", "0"});
  expect_vec(knee["location_in_parent"], {"0", "0", "0"});
  const toml::table& kc = entry(doc(), "coordinates", "knee_angle_r");
  expect_vec(kc["range"], {"-2.0943951", "0.17453293"});
  EXPECT_TRUE(kc["clamped"].value<bool>().value());
  // Settings: static-test knee angle, locked (D'Hondt et al. 2024 static tests).
  EXPECT_EQ(kc["default"].value<double>(), -std::numbers::pi / 2);
  EXPECT_TRUE(kc["locked"].value<bool>().value());
  // The rig (D'Hondt et al. 2024 model; D'Hondt et al. 2024 static tests).
  const toml::table& rig = entry(doc(), "joints", "ground_tibia");
  EXPECT_EQ(rig["type"].value<std::string>(), "rig6");
  EXPECT_EQ(rig["parent"].value<std::string>(), "ground");
  EXPECT_EQ(rig["child"].value<std::string>(), "tibia_r");
  const toml::array& rc = *rig["coordinates"].as_array();
  const char* names[] = {"tibia_tilt", "tibia_list", "tibia_rotation", "tibia_tx", "tibia_ty", "tibia_tz"};
  ASSERT_EQ(rc.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(rc.get(i)->value<std::string>(), names[i]);
  EXPECT_EQ(entry(doc(), "coordinates", "tibia_ty")["default"].value<double>(), 0.49);
}

// The inverted knee puts the femur points where D'Hondt et al. 2024 model computes them: p_tib =
// Rz(q)^T (p_femur - t_knee) at q = -pi/2 (printed to 6 decimals).
TEST_F(NominalImport, InvertedKneeGivesTheSpecGastrocnemiusOriginsInTheTibia) {
  const toml::table& knee = entry(doc(), "joints", "knee_r");
  auto v3 = [](const toml::node_view<const toml::node>& n) {
    const toml::array& a = *n.as_array();
    return Eigen::Vector3d(a[0].value<double>().value(), a[1].value<double>().value(),
                           a[2].value<double>().value());
  };
  const Eigen::Vector3d axis = v3(knee["axis"]).normalized();
  const Eigen::Vector3d loc_p = v3(knee["location_in_parent"]), loc_c = v3(knee["location_in_child"]);
  const double q = -std::numbers::pi / 2;
  // docs/model-format.md: R_P_C = Rot(axis, q), p_P_C = location_in_parent - R_P_C location_in_child.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(q, axis).toRotationMatrix();
  auto in_tibia = [&](const Eigen::Vector3d& p_femur) { return Eigen::Vector3d(loc_p - R * loc_c + R * p_femur); };
  auto first_point = [&](const char* muscle) {
    return v3(entry(doc(), "muscles", muscle)["path"][0]["location"]);
  };
  const Eigen::Vector3d med = in_tibia(first_point("med_gas_r"));
  const Eigen::Vector3d lat = in_tibia(first_point("lat_gas_r"));
  const double tol = 5e-7;  // half a unit of the 6th decimal
  EXPECT_NEAR(med.x(), -0.002607, tol);
  EXPECT_NEAR(med.y(), -0.014038, tol);
  EXPECT_NEAR(med.z(), -0.023565, tol);
  EXPECT_NEAR(lat.x(), -0.000902, tol);
  EXPECT_NEAR(lat.y(), -0.017047, tol);
  EXPECT_NEAR(lat.z(), 0.027275, tol);
}

TEST_F(NominalImport, ContactMatchesSpecSection4) {
  struct Row {
    const char* name;
    const char* body;
    std::vector<std::string> center;
    std::string radius;
    bool in_static;
  };
  const Row rows[] = {
      {"heel_r", "calcn_r", {"0.01", "0.0069229175108780888", "-0.0049972000000000003"}, "0.032", true},
      {"hindfoot_lat_r", "calcn_r", {"0.059999999999999998", "0.01192291751087809", "0.020001000000000001"}, "0.032", true},
      {"forefoot_lat_r", "forefoot_r", {"0.063970169355678008", "-0.011406010125810932", "0.022748652190000006"}, "0.023", true},
      {"forefoot_med_r", "forefoot_r", {"0.063970169355678008", "-0.011406010125810932", "-0.0084340478099999942"}, "0.021", true},
      {"hallux_r", "toes_r", {"0.053154", "-0.0015385412445609557", "-0.0034172999999999999"}, "0.016", false},
  };
  ASSERT_EQ(doc()["contact_spheres"].as_array()->size(), 5u);
  for (const Row& r : rows) {
    const toml::table& s = entry(doc(), "contact_spheres", r.name);
    EXPECT_EQ(s["body"].value<std::string>(), r.body);
    expect_vec(s["center"], r.center);
    expect_printed(s["radius"].value<double>().value(), r.radius);
    EXPECT_EQ(s["in_static_tests"].value<bool>(), r.in_static) << r.name;
    EXPECT_EQ(s["law"].value<std::string>(), "SmoothHuntCrossleyContact");
    const toml::table& p = *s["parameters"].as_table();
    EXPECT_EQ(p["stiffness"].value<double>(), 1.0e7);
    EXPECT_EQ(p["dissipation"].value<double>(), 2.0);
    EXPECT_EQ(p["static_friction"].value<double>(), 0.8);
    EXPECT_EQ(p["dynamic_friction"].value<double>(), 0.8);
    EXPECT_EQ(p["viscous_friction"].value<double>(), 0.5);
    EXPECT_EQ(p["transition_velocity"].value<double>(), 0.2);
    // Absent in the file: OpenSim defaults (SmoothSphereHalfSpaceForce).
    EXPECT_EQ(p["constant_contact_force"].value<double>(), 1e-5);
    EXPECT_EQ(p["hertz_smoothing"].value<double>(), 300.0);
    EXPECT_EQ(p["hunt_crossley_smoothing"].value<double>(), 50.0);
  }
  EXPECT_EQ(doc()["floor"]["height"].value<double>(), 0.0);
}

TEST_F(NominalImport, PlantarFasciaMatchesSpecSection5) {
  const toml::table& pf = *doc()["plantar_fascia"].as_table();
  EXPECT_EQ(pf["name"].value<std::string>(), "PlantarFascia_r");
  EXPECT_EQ(pf["group"].value<std::string>(), "plantar_fascia");
  EXPECT_EQ(pf["law"].value<std::string>(), "PlantarFasciaNatali2010");
  EXPECT_EQ(pf["slack_length"].value<double>(), 0.146);
  EXPECT_EQ(pf["area"].value<double>(), 70.0 / 1e6);  // 70 mm^2
  const auto path = pf["path"];
  ASSERT_EQ(path.as_array()->size(), 2u);
  EXPECT_EQ(path[0]["body"].value<std::string>(), "calcn_r");
  expect_vec(path[0]["location"], {"0.032360605933673785", "-0.016", "-0.015208299999999999"});
  EXPECT_EQ(path[1]["body"].value<std::string>(), "toes_r");
  expect_vec(path[1]["location"], {"0.014999999999999999", "-0.0027273077122499994", "-0.014256576749999998"});
  // OpenSim range 1 2 (1-based) -> [0, 1].
  const auto wraps = pf["wraps"];
  ASSERT_EQ(wraps.as_array()->size(), 1u);
  EXPECT_EQ(wraps[0]["cylinder"].value<std::string>(), "MetatarsalHead_r");
  EXPECT_EQ(wraps[0]["range"][0].value<int64_t>(), 0);
  EXPECT_EQ(wraps[0]["range"][1].value<int64_t>(), 1);
  // The cylinder (D'Hondt et al. 2024 model).
  const toml::table& cyl = entry(doc(), "wrap_cylinders", "MetatarsalHead_r");
  EXPECT_EQ(cyl["body"].value<std::string>(), "forefoot_r");
  expect_vec(cyl["translation"], {"0.065", "-0.015", "-0.02"});
  expect_vec(cyl["rotation"], {"0", "0", "0"});
  expect_printed(cyl["radius"].value<double>().value(), "0.0095");
  expect_printed(cyl["length"].value<double>().value(), "0.05");
  EXPECT_EQ(cyl["quadrant"].value<std::string>(), "-y");
}

TEST_F(NominalImport, LigamentsMatchSpecTable61) {
  struct Row {
    const char* name;
    const char* group;
    std::string slack, area_mm2;
  };
  const Row rows[] = {
      {"LongPlantar1_r", "long_plantar", "0.083918704604", "55.256486374"},
      {"LongPlantar2_r", "long_plantar", "0.079477084606", "41.442364780"},
      {"LongPlantar3_r", "long_plantar", "0.073910217669", "27.628243187"},
      {"LongPlantar4_r", "long_plantar", "0.066313944472", "13.814121593"},
      {"CalcaneoCuboidPlantar1Mus_r", "short_plantar", "0.018145049512", "15.397139348"},
      {"CalcaneoCuboidPlantar2Mus_r", "short_plantar", "0.023689987752", "15.397139348"},
      {"CalcaneoNavicularPlantar1Mus_r", "spring", "0.020351839139", "10.601915858"},
      {"CalcaneoNavicularPlantar2Mus_r", "spring", "0.012479820504", "12.317711478"},
      {"CalcaneoNavicularPlantar3Mus_r", "spring", "0.010893416120", "12.317711478"},
      {"CalcaneoCuboidDorsalMus_r", "other", "0.026271926560", "10.601915858"},
      {"CalcaneoNavicularBifurcateMus_r", "other", "0.017505231878", "10.601915858"},
      {"CalcaneoCuboidBifurcateMus_r", "other", "0.014934488329", "10.601915858"},
  };
  ASSERT_EQ(doc()["ligaments"].as_array()->size(), 12u);
  for (const Row& r : rows) {
    const toml::table& l = entry(doc(), "ligaments", r.name);
    EXPECT_EQ(l["group"].value<std::string>(), r.group) << r.name;
    expect_printed(l["slack_length"].value<double>().value(), r.slack);
    expect_printed(l["area"].value<double>().value(), r.area_mm2, 1e-6);
    EXPECT_EQ(l["law"].value<std::string>(), "LigamentGefen2002ExponentialLinear");  // docs/decisions.md
    EXPECT_FALSE(l["wraps"]);
  }
  // Paths: LongPlantar1 calcn -> midfoot -> forefoot, CCP1 calcn -> midfoot (D'Hondt et al. 2024
  // midtarsal ligaments).
  const auto lp1 = entry(doc(), "ligaments", "LongPlantar1_r")["path"];
  ASSERT_EQ(lp1.as_array()->size(), 3u);
  expect_vec(lp1[0]["location"], {"0.03589548253", "-0.01009525184", "0.00200752147"});
  expect_vec(lp1[1]["location"], {"0.01075294759", "-0.0274630136", "0.00832902079"});
  expect_vec(lp1[2]["location"], {"0.01167924604", "0.003254473232", "-0.00573815425"});
  EXPECT_EQ(lp1[2]["body"].value<std::string>(), "forefoot_r");
  const auto ccp1 = entry(doc(), "ligaments", "CalcaneoCuboidPlantar1Mus_r")["path"];
  ASSERT_EQ(ccp1.as_array()->size(), 2u);
  expect_vec(ccp1[0]["location"], {"0.058805767", "0.00313970608", "0.00429530473"});
  expect_vec(ccp1[1]["location"], {"-0.001177796928", "-0.02483122768", "0.0140603848"});
}

TEST_F(NominalImport, MusclesMatchSpecTable71) {
  struct Row {
    const char* name;
    std::string fmax, lopt, lts, alpha, vmax;
    double kT;
  };
  const Row rows[] = {
      {"med_gas_r", "1870", "0.057094579516889093", "0.37111476685977907", "0.29670597", "0.570946", 17.5},
      {"lat_gas_r", "820", "0.060872633872223796", "0.36143126361632877", "0.13962634", "0.608726", 17.5},
      {"soleus_r", "4259", "0.047795690079289015", "0.23897845039644508", "0.43633231", "0.477957", 17.5},
      {"tib_post_r", "1588", "0.03007614982125675", "0.30076149821256748", "0.20943951", "0.300761", 35},
      {"flex_dig_r", "310", "0.032528894336432572", "0.3826928745462656", "0.12217305", "0.325289", 35},
      {"flex_hal_r", "322", "0.040939342380689712", "0.36178953731772306", "0.17453293", "0.409393", 35},
      {"tib_ant_r", "905", "0.094345736880558417", "0.21468468698331153", "0.08726646", "0.943457", 35},
      {"per_brev_r", "435", "0.054843010022573954", "0.17659449227268811", "0.08726646", "0.548430", 35},
      {"per_long_r", "943", "0.049481366757543062", "0.3483892149255583", "0.17453293", "0.494814", 35},
      {"per_tert_r", "180", "0.087921771231252943", "0.11129338130538348", "0.2268928", "0.879218", 35},
      {"ext_dig_r", "512", "0.097084679876892038", "0.32837465252478187", "0.13962634", "0.970847", 35},
      {"ext_hal_r", "162", "0.10509291329032745", "0.2887688157977466", "0.10471976", "1.050929", 35},
      {"FDB_r", "600", "0.023", "0.123", "0.3491", "0.23", 35},
  };
  ASSERT_EQ(doc()["muscles"].as_array()->size(), 13u);
  for (const Row& r : rows) {
    const toml::table& m = entry(doc(), "muscles", r.name);
    expect_printed(m["max_isometric_force"].value<double>().value(), r.fmax);
    expect_printed(m["optimal_fiber_length"].value<double>().value(), r.lopt);
    expect_printed(m["tendon_slack_length"].value<double>().value(), r.lts);
    expect_printed(m["pennation_at_optimal"].value<double>().value(), r.alpha);
    expect_printed(m["max_contraction_velocity"].value<double>().value(), r.vmax);
    EXPECT_EQ(m["tendon_stiffness"].value<double>(), r.kT) << r.name;
    EXPECT_EQ(m["passive_shift"].value<double>(), 0.9) << r.name;
    EXPECT_EQ(m["passive_scale"].value<double>(), 1.0) << r.name;
    EXPECT_EQ(m["strength"].value<double>(), 1.0) << r.name;
  }
}

TEST_F(NominalImport, MusclePathsMatchSpecSection73) {
  // med_gas_r: femur, femur (conditional on the knee), calcn.
  const auto mg = entry(doc(), "muscles", "med_gas_r")["path"];
  ASSERT_EQ(mg.as_array()->size(), 3u);
  EXPECT_EQ(mg[0]["body"].value<std::string>(), "femur_r");
  expect_vec(mg[0]["location"], {"-0.019052155868825162", "-0.39397852846638981", "-0.023564508574599543"});
  expect_vec(mg[1]["location"], {"-0.030082351371829203", "-0.40330405739165687", "-0.025870822179773115"});
  EXPECT_EQ(mg[1]["condition"]["coordinate"].value<std::string>(), "knee_angle_r");
  expect_vec(mg[1]["condition"]["range"], {"-0.78539816", "0.17453293"});
  EXPECT_FALSE(mg[0]["condition"]);
  EXPECT_EQ(mg[2]["body"].value<std::string>(), "calcn_r");
  expect_vec(mg[2]["location"], {"0", "0.044311219424999999", "-0.0052888169999999995"});
  // tib_ant_r: tibia, tibia, midfoot.
  const auto ta = entry(doc(), "muscles", "tib_ant_r")["path"];
  ASSERT_EQ(ta.as_array()->size(), 3u);
  expect_vec(ta[0]["location"], {"0.016806633414526262", "-0.15244064934244528", "0.010797557780282236"});
  expect_vec(ta[2]["location"], {"0.044973761139999999", "0.009615513279999998", "-0.02084099"});
  EXPECT_EQ(ta[2]["body"].value<std::string>(), "midfoot_r");
  // flex_hal_r: 7 points, wrap between points 5 and 6 (1-based) -> [4, 5].
  const toml::table& fh = entry(doc(), "muscles", "flex_hal_r");
  ASSERT_EQ(fh["path"].as_array()->size(), 7u);
  expect_vec(fh["path"][4]["location"], {"0.055307347750072573", "-0.023", "-0.027"});
  EXPECT_EQ(fh["wraps"][0]["cylinder"].value<std::string>(), "MetatarsalHead_r");
  EXPECT_EQ(fh["wraps"][0]["range"][0].value<int64_t>(), 4);
  EXPECT_EQ(fh["wraps"][0]["range"][1].value<int64_t>(), 5);
  // FDB_r: the PF path, wrap over points 1 and 2 -> [0, 1].
  const toml::table& fdb = entry(doc(), "muscles", "FDB_r");
  ASSERT_EQ(fdb["path"].as_array()->size(), 2u);
  expect_vec(fdb["path"][0]["location"], {"0.032360605933673785", "-0.016", "-0.015208299999999999"});
  expect_vec(fdb["path"][1]["location"], {"0.014999999999999999", "-0.0027273077122499994", "-0.014256576749999998"});
  EXPECT_EQ(fdb["wraps"][0]["range"][1].value<int64_t>(), 1);
  // ext_hal_r: 7 points ending on the toes.
  const auto eh = entry(doc(), "muscles", "ext_hal_r")["path"];
  ASSERT_EQ(eh.as_array()->size(), 7u);
  expect_vec(eh[6]["location"], {"0.050736514568921962", "0.0048599401949999989", "-0.022560753999999999"});
  EXPECT_EQ(eh[6]["body"].value<std::string>(), "toes_r");
}

TEST_F(NominalImport, PaperSettingsAreApplied) {
  const toml::table& st = *doc()["static_test"].as_table();
  EXPECT_EQ(st["mtp_coupling"].value<double>(), 0.4751);
  EXPECT_EQ(st["body_mass"].value<double>(), 62.0);
  EXPECT_EQ(st["body_weight_gravity"].value<double>(), 9.81);
  EXPECT_EQ(st["knee_angle"].value<double>(), -std::numbers::pi / 2);
  EXPECT_EQ(st["midtarsal_ligaments"].value<std::string>(), "individual");
  const double deg = std::numbers::pi / 180;
  expect_vec(st["bounds"]["tibia_list"], {"-0.08726646259971647", "0.08726646259971647"});
  EXPECT_NEAR(st["bounds"]["tibia_tilt"][0].value<double>().value(), -20 * deg, 1e-16);
  EXPECT_NEAR(st["bounds"]["ankle_angle_r"][1].value<double>().value(), 50 * deg, 1e-16);
  EXPECT_NEAR(st["bounds"]["mtj_angle_r"][0].value<double>().value(), -30 * deg, 1e-16);
  const toml::table& mtj = entry(doc(), "coordinate_moments", "mtj_limit_torque_r");
  EXPECT_EQ(mtj["law"].value<std::string>(), "CoordinateLimitTorque");
  EXPECT_TRUE(mtj["in_static_tests"].value<bool>().value());
  const toml::table& mtp = entry(doc(), "coordinate_moments", "mtp_limit_torque_r");
  EXPECT_FALSE(mtp["in_static_tests"].value<bool>().value());
  EXPECT_TRUE(mtp["in_gait"].value<bool>().value());
  EXPECT_EQ(entry(doc(), "coordinate_moments", "mtp_spring_r")["law"].value<std::string>(),
            "LinearRotationalSpring");
  const toml::table& nav = entry(doc(), "stations", "navicular_r");
  EXPECT_EQ(nav["body"].value<std::string>(), "midfoot_r");
  expect_vec(nav["location"], {"0.00645768", "0.00744676", "-0.0479717"});
  // Provenance of both kinds is kept: the .osim note and the settings note.
  const std::string src = entry(doc(), "muscles", "soleus_r")["source"].value<std::string>().value();
  EXPECT_NE(src.find("Thelen2003Muscle soleus_r"), std::string::npos) << src;
  EXPECT_NE(src.find("| settings: "), std::string::npos) << src;
}

}  // namespace
}  // namespace footbench
