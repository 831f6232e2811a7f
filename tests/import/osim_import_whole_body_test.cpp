// The whole-body import ([import] subsystem = "whole_body") on a small inline OpenSim model:
// what each OpenSim element becomes (CustomJoint with its full SpatialTransform, PinJoint,
// PlanarJoint, WeldJoint with a rotated offset frame, Coordinates with OpenSim defaults,
// MovingPathPoint, DeGrooteFregly2016Muscle, ActivationCoordinateActuator, contact), the
// elements refused by name (a SimmSpline in a joint, a BallJoint), the settings' [import] table
// and muscle rules, and the command's refusals: an --out that is an input, and a model the
// model reader would refuse (nothing is written).
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <toml++/toml.h>

#include "io/input_error.hpp"
#include "import_test_util.hpp"
#include "io/osim_import.hpp"
#include "model/load_model.hpp"
#include "../temp_path.hpp"

namespace footbench {
namespace {

namespace fs = std::filesystem;

const char* kWholeBody = "[import]\nsubsystem = \"whole_body\"\n";

std::string fn_linear(const char* coefficients = "1 0") {
  return std::string("<LinearFunction name=\"function\"><coefficients>") + coefficients +
         "</coefficients></LinearFunction>";
}
std::string fn_zero() { return R"(<Constant name="function"><value>0</value></Constant>)"; }
std::string fn_scaled_zero() {
  return R"(<MultiplierFunction name="function"><function><Constant><value>0</value></Constant></function><scale>0.97</scale></MultiplierFunction>)";
}
std::string axis(const char* name, const std::string& coords, const char* dir, const std::string& fn) {
  return std::string("<TransformAxis name=\"") + name + "\"><coordinates>" + coords +
         "</coordinates><axis>" + dir + "</axis>" + fn + "</TransformAxis>";
}
std::string frame(const std::string& name, const std::string& body, const char* t, const char* o = "0 0 0") {
  return "<PhysicalOffsetFrame name=\"" + name + "\"><socket_parent>" + body +
         "</socket_parent><translation>" + t + "</translation><orientation>" + o +
         "</orientation></PhysicalOffsetFrame>";
}
std::string coordinate(const std::string& name, bool full = true) {
  if (!full) return "<Coordinate name=\"" + name + "\"><range>-1 1</range></Coordinate>";
  return "<Coordinate name=\"" + name +
         "\"><default_value>0.1</default_value><range>-1 1</range><clamped>true</clamped>"
         "<locked>false</locked></Coordinate>";
}
std::string body(const std::string& name, const char* mass = "2") {
  return "<Body name=\"" + name + "\"><mass>" + mass +
         "</mass><mass_center>0 -0.1 0</mass_center><inertia>0.01 0.01 0.01 0 0 0</inertia></Body>";
}

struct Tiny {
  std::string pelvis_rotation3 = axis("rotation3", "pelvis_rotation", "0 1 0", fn_linear());
  std::string hip_type = "CustomJoint";
  std::string moving_z_coordinate = "/jointset/knee/knee_angle";
  std::string shank_mass = "2";
  std::string text() const {
    const std::string custom_floating =
        "<CustomJoint name=\"ground_pelvis\"><socket_parent_frame>ground_offset</socket_parent_frame>"
        "<socket_child_frame>pelvis_offset</socket_child_frame><coordinates>" +
        coordinate("pelvis_tilt") + coordinate("pelvis_list") + coordinate("pelvis_rotation") +
        coordinate("pelvis_tx") + coordinate("pelvis_ty") + coordinate("pelvis_tz") +
        "</coordinates><frames>" + frame("ground_offset", "/ground", "0 0 0") +
        frame("pelvis_offset", "/bodyset/pelvis", "0 0 0") + "</frames><SpatialTransform>" +
        axis("rotation1", "pelvis_tilt", "0 0 1", fn_linear()) +
        axis("rotation2", "pelvis_list", "1 0 0", fn_linear()) + pelvis_rotation3 +
        axis("translation1", "pelvis_tx", "1 0 0", fn_linear()) +
        axis("translation2", "pelvis_ty", "0 1 0", fn_linear()) +
        axis("translation3", "pelvis_tz", "0 0 1", fn_linear()) + "</SpatialTransform></CustomJoint>";
    // The hip: a CustomJoint with a scaled rotation, a constant translation and constant-0 axes.
    const std::string hip =
        "<" + hip_type + " name=\"hip\"><socket_parent_frame>pelvis_offset</socket_parent_frame>"
        "<socket_child_frame>thigh_offset</socket_child_frame><coordinates>" +
        coordinate("hip_flexion") + "</coordinates><frames>" +
        frame("pelvis_offset", "/bodyset/pelvis", "-0.07 -0.06 0.08") +
        frame("thigh_offset", "/bodyset/thigh", "0 0 0") + "</frames><SpatialTransform>" +
        axis("rotation1", "hip_flexion", "0 0 1",
             R"(<MultiplierFunction name="function"><function>)" + fn_linear("1 0") +
                 "</function><scale>0.5</scale></MultiplierFunction>") +
        axis("rotation2", "", "1 0 0", fn_zero()) + axis("rotation3", "", "0 1 0", fn_zero()) +
        axis("translation1", "", "1 0 0", fn_scaled_zero()) +
        axis("translation2", "", "0 1 0", R"(<Constant name="function"><value>0.02</value></Constant>)") +
        axis("translation3", "", "0 0 1", fn_zero()) + "</SpatialTransform></" + hip_type + ">";
    const std::string knee =
        "<PinJoint name=\"knee\"><socket_parent_frame>thigh_offset</socket_parent_frame>"
        "<socket_child_frame>shank_offset</socket_child_frame><coordinates>" +
        coordinate("knee_angle", false) + "</coordinates><frames>" +
        frame("thigh_offset", "/bodyset/thigh", "0 -0.4 0") +
        frame("shank_offset", "/bodyset/shank", "0 0 0") + "</frames></PinJoint>";
    const std::string ankle =
        "<WeldJoint name=\"ankle\"><socket_parent_frame>shank_offset</socket_parent_frame>"
        "<socket_child_frame>foot_offset</socket_child_frame><frames>" +
        frame("shank_offset", "/bodyset/shank", "0 -0.4 0", "0 1.5707963267948966 -0") +
        frame("foot_offset", "/bodyset/foot", "0 0 0") + "</frames></WeldJoint>";
    const std::string arm =
        "<PlanarJoint name=\"arm\"><socket_parent_frame>pelvis_offset</socket_parent_frame>"
        "<socket_child_frame>arm_offset</socket_child_frame><coordinates>" +
        coordinate("arm_rz") + coordinate("arm_tx") + coordinate("arm_ty") + "</coordinates><frames>" +
        frame("pelvis_offset", "/bodyset/pelvis", "0 0.3 0") + frame("arm_offset", "/bodyset/arm", "0 0 0") +
        "</frames></PlanarJoint>";
    const std::string spline =
        R"(<MultiplierFunction><function><SimmSpline><x> -2 0 1</x><y> 0.01 0.02 0.03</y></SimmSpline></function><scale>0.9</scale></MultiplierFunction>)";
    const std::string muscle =
        R"(<DeGrooteFregly2016Muscle name="quad"><min_control>0.01</min_control><GeometryPath><PathPointSet><objects>
           <PathPoint name="p1"><location>0.03 -0.2 0.03</location><socket_parent_frame>/bodyset/thigh</socket_parent_frame></PathPoint>
           <MovingPathPoint name="p2"><location>9 9 9</location><socket_parent_frame>/bodyset/shank</socket_parent_frame>
             <x_location>)" + spline + R"(</x_location><socket_x_coordinate>/jointset/knee/knee_angle</socket_x_coordinate>
             <y_location><Constant><value>0.025</value></Constant></y_location><socket_y_coordinate>/jointset/knee/knee_angle</socket_y_coordinate>
             <socket_z_coordinate>)" + moving_z_coordinate + R"(</socket_z_coordinate>
           </MovingPathPoint></objects></PathPointSet></GeometryPath>
           <max_isometric_force>1169</max_isometric_force><optimal_fiber_length>0.11</optimal_fiber_length>
           <tendon_slack_length>0.31</tendon_slack_length><pennation_angle_at_optimal>0.087</pennation_angle_at_optimal>
           <max_contraction_velocity>10</max_contraction_velocity><fiber_damping>0.01</fiber_damping>
         </DeGrooteFregly2016Muscle>)";
    const std::string actuator =
        R"(<ActivationCoordinateActuator name="hip_act"><min_control>-1</min_control><max_control>1</max_control>
           <coordinate>hip_flexion</coordinate><optimal_force>300</optimal_force>
           <activation_time_constant>0.035</activation_time_constant></ActivationCoordinateActuator>)";
    const std::string contact =
        R"(<SmoothSphereHalfSpaceForce name="contact_heel"><socket_sphere>/contactgeometryset/heel</socket_sphere>
           <socket_half_space>/contactgeometryset/floor</socket_half_space><stiffness>3067776</stiffness>
           <dissipation>2</dissipation><static_friction>0.8</static_friction><dynamic_friction>0.8</dynamic_friction>
           <viscous_friction>0.5</viscous_friction><transition_velocity>0.2</transition_velocity>
           <derivative_smoothing>1e-5</derivative_smoothing></SmoothSphereHalfSpaceForce>)";
    return std::string(R"(<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000"><Model name="tiny_whole"><BodySet name="bodyset"><objects>)") +
           body("pelvis", "10") + body("thigh") + body("shank", shank_mass.c_str()) + body("foot", "1") +
           body("arm", "1") + "</objects></BodySet><JointSet name=\"jointset\"><objects>" +
           custom_floating + hip + knee + ankle + arm + "</objects></JointSet><ForceSet><objects>" +
           muscle + actuator + contact +
           R"(<CoordinateLimitForce name="limit"><coordinate>knee_angle</coordinate></CoordinateLimitForce>)"
           "</objects></ForceSet><ContactGeometrySet><objects>"
           R"(<ContactSphere name="heel"><socket_frame>/bodyset/foot</socket_frame><radius>0.035</radius><location>0.03 0.01 0</location></ContactSphere>)"
           R"(<ContactHalfSpace name="floor"><socket_frame>/ground</socket_frame><orientation>0 0 -1.5707963267948966</orientation></ContactHalfSpace>)"
           "</objects></ContactGeometrySet></Model></OpenSimDocument>\n";
  }
};

fs::path temp_dir() {
  const fs::path dir = test::process_temp_path("footbench_import_whole_body_test");
  fs::create_directories(dir);
  return dir;
}

std::string write_temp(const std::string& name, const std::string& text) {
  const fs::path p = temp_dir() / name;
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

ImportResult import_whole(const std::string& name, const std::string& osim,
                          const std::string& settings = kWholeBody) {
  OsimImportOptions opt;
  opt.law_defaults = default_law_parameters;
  opt.settings_path = write_temp(name + ".settings.toml", settings);
  return import_osim(write_temp(name + ".osim", osim), opt);
}

InputError import_error(const std::string& name, const std::string& osim,
                        const std::string& settings = kWholeBody) {
  try {
    import_whole(name, osim, settings);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for " << name;
  return InputError("", "", "", "");
}

bool contains(const std::vector<std::string>& lines, const std::string& s) {
  for (const std::string& l : lines)
    if (l.find(s) != std::string::npos) return true;
  return false;
}

using test::entry;
using test::read_text;

TEST(OsimWholeBody, JointsBecomeCustomPinPlanarAndWeldWithTheirFrames) {
  const ImportResult r = import_whole("joints", Tiny{}.text());
  const toml::table& d = r.document;
  EXPECT_EQ(d["name"].value<std::string>(), "tiny_whole: whole body");
  const toml::table& floating = entry(d, "joints", "ground_pelvis");
  EXPECT_EQ(floating["type"].value<std::string>(), "custom");
  EXPECT_EQ(floating["transform"].as_array()->size(), 6u);
  EXPECT_EQ(floating["transform"][3]["type"].value<std::string>(), "translation");
  EXPECT_EQ(floating["transform"][3]["coordinate"].value<std::string>(), "pelvis_tx");
  // The hip: the scaled rotation and the constant translation; the constant-0 axes left out.
  const toml::table& hip = entry(d, "joints", "hip");
  const toml::array& axes = *hip["transform"].as_array();
  ASSERT_EQ(axes.size(), 2u);
  const toml::node_view<const toml::node> t[] = {toml::node_view(axes[0]), toml::node_view(axes[1])};
  EXPECT_EQ(t[0]["function"]["type"].value<std::string>(), "linear");
  EXPECT_EQ(t[0]["function"]["scale"].value<double>(), 0.5);
  EXPECT_EQ(t[1]["type"].value<std::string>(), "translation");
  EXPECT_FALSE(axes[1].as_table()->contains("coordinate"));
  EXPECT_EQ(t[1]["function"]["value"].value<double>(), 0.02);
  EXPECT_NE(hip["source"].value<std::string>()->find(
                "constant-0 transform axes left out: rotation2, rotation3, translation1, translation3"),
            std::string::npos);
  const toml::table& knee = entry(d, "joints", "knee");
  EXPECT_EQ(knee["type"].value<std::string>(), "pin");
  EXPECT_EQ(knee["axis"][2].value<double>(), 1.0);
  EXPECT_EQ(entry(d, "joints", "arm")["type"].value<std::string>(), "planar");
  const toml::table& ankle = entry(d, "joints", "ankle");
  EXPECT_EQ(ankle["type"].value<std::string>(), "weld");
  EXPECT_EQ(ankle["orientation_in_parent"][1].value<double>(), 1.5707963267948966);
  EXPECT_EQ(ankle["orientation_in_parent"][2].value<double>(), 0.0);  // "-0" written as 0
  EXPECT_FALSE(ankle.contains("orientation_in_child"));               // zero: left out
  // A Coordinate without default_value, clamped, locked: OpenSim's defaults, said in its source.
  const toml::table& q = entry(d, "coordinates", "knee_angle");
  EXPECT_EQ(q["default"].value<double>(), 0.0);
  EXPECT_EQ(q["clamped"].value<bool>(), false);
  EXPECT_NE(q["source"].value<std::string>()->find(
                "absent in the .osim, OpenSim defaults (Coordinate.cpp): default_value 0, clamped "
                "false, locked false"),
            std::string::npos);
  EXPECT_EQ(entry(d, "coordinates", "hip_flexion")["default"].value<double>(), 0.1);
  // No <gravity>: OpenSim's default, noted.
  EXPECT_EQ(d["gravity"][1].value<double>(), -9.80665);
  EXPECT_TRUE(contains(r.report.notes, "no <gravity>: OpenSim default"));
}

TEST(OsimWholeBody, ForcesMovingPointsActuatorsAndContact) {
  const ImportResult r = import_whole("forces", Tiny{}.text());
  const toml::table& d = r.document;
  const toml::table& m = entry(d, "muscles", "quad");
  EXPECT_EQ(m["max_contraction_velocity"].value<double>(), 10 * 0.11);
  const toml::table& p2 = *m["path"][1].as_table();
  EXPECT_FALSE(p2.contains("location"));  // OpenSim overwrites a moving point's location
  EXPECT_EQ(p2["moving"]["coordinate"].value<std::string>(), "knee_angle");
  EXPECT_EQ(p2["moving"]["x"]["type"].value<std::string>(), "simm_spline");
  EXPECT_EQ(p2["moving"]["x"]["scale"].value<double>(), 0.9);
  EXPECT_EQ(p2["moving"]["x"]["y"].as_array()->size(), 3u);
  EXPECT_EQ(p2["moving"]["y"]["value"].value<double>(), 0.025);
  EXPECT_EQ(p2["moving"]["z"]["value"].value<double>(), 0.0);  // absent: OpenSim's Constant 0
  EXPECT_TRUE(contains(r.report.notes, "1 MovingPathPoint <location> elements ignored"));
  EXPECT_TRUE(contains(r.report.notes, "OpenSim 4 clamps it to the coordinate range first"));
  const toml::table& a = entry(d, "actuators", "hip_act");
  EXPECT_EQ(a["coordinate"].value<std::string>(), "hip_flexion");
  EXPECT_EQ(a["optimal_force"].value<double>(), 300.0);
  EXPECT_EQ(a["activation_time"].value<double>(), 0.035);
  EXPECT_EQ(d["floor"]["height"].value<double>(), 0.0);  // no location: OpenSim's (0, 0, 0)
  const toml::table& s = entry(d, "contact_spheres", "heel");
  EXPECT_EQ(s["parameters"]["constant_contact_force"].value<double>(), 1e-5);
  EXPECT_NE(s["source"].value<std::string>()->find("not OpenSim 4 properties, ignored as OpenSim "
                                                    "ignores them: derivative_smoothing"),
            std::string::npos);
  // A force type the importer does not know is reported by name.
  EXPECT_TRUE(contains(r.report.unsupported, "unsupported OpenSim element <CoordinateLimitForce name=\"limit\">"));
  // The document is a valid model.
  OsimImportOptions opt;
  opt.law_defaults = default_law_parameters;
  opt.settings_path = write_temp("forces_valid.settings.toml", kWholeBody);
  const std::string text = import_osim_to_text(write_temp("forces_valid.osim", Tiny{}.text()), opt);
  const Model model = load_model_from_string(text, "tiny_whole.toml");
  EXPECT_EQ(model.coordinates.size(), 11u);  // 6 pelvis, hip, knee, 3 arm
  EXPECT_EQ(model.actuators.size(), 1u);
  EXPECT_TRUE(model.muscles[0].path.points[1].is_moving());
}

TEST(OsimWholeBody, SplineInAJointAndOtherJointTypesAreRefusedByName) {
  Tiny t;
  t.pelvis_rotation3 = axis("rotation3", "pelvis_rotation", "0 1 0",
                            "<SimmSpline name=\"function\"><x>0 1</x><y>0 1</y></SimmSpline>");
  InputError e = import_error("spline", t.text());
  EXPECT_NE(e.rule().find("unsupported OpenSim element <SimmSpline name=\"function\">"), std::string::npos) << e.what();
  EXPECT_NE(e.rule().find("TransformAxis rotation3 of CustomJoint ground_pelvis: supported functions "
                          "are Constant, LinearFunction and a MultiplierFunction of those"),
            std::string::npos)
      << e.what();
  t = Tiny{};
  t.pelvis_rotation3 = axis("rotation3", "pelvis_rotation", "0 1 0",
                            "<PolynomialFunction name=\"function\"><coefficients>1 0</coefficients></PolynomialFunction>");
  e = import_error("polynomial", t.text());
  EXPECT_NE(e.rule().find("<PolynomialFunction name=\"function\">"), std::string::npos) << e.what();
  t = Tiny{};
  t.hip_type = "BallJoint";
  e = import_error("ball", t.text());
  EXPECT_NE(e.rule().find("unsupported OpenSim element <BallJoint name=\"hip\">"), std::string::npos) << e.what();
  EXPECT_NE(e.rule().find("supported joints: CustomJoint, PinJoint, PlanarJoint, WeldJoint"), std::string::npos);
}

TEST(OsimWholeBody, MovingPointComponentsMustShareOneCoordinate) {
  Tiny t;
  t.moving_z_coordinate = "/jointset/hip/hip_flexion";
  const InputError e = import_error("moving", t.text());
  EXPECT_NE(e.rule().find("x, y and z depend on different coordinates (knee_angle, hip_flexion); "
                          "OpenSim requires one"),
            std::string::npos)
      << e.what();
}

TEST(OsimWholeBody, ImportTableAndMuscleRulesAreStrict) {
  const std::string osim = Tiny{}.text();
  InputError e = import_error("subsystem", osim, "[import]\nsubsystem = \"legs\"\n");
  EXPECT_EQ(e.key(), "import.subsystem");
  EXPECT_NE(e.rule().find("must be \"tibia_foot\" (the default) or \"whole_body\""), std::string::npos);
  e = import_error("import_key", osim, std::string(kWholeBody) + "mode = 1\n");
  EXPECT_EQ(e.key(), "import.mode");
  EXPECT_NE(e.rule().find("unknown key (allowed: subsystem, muscle_rules, source)"), std::string::npos);
  e = import_error("rule_none", osim,
                   std::string(kWholeBody) + "[[import.muscle_rules]]\nname_contains = [\"soleus\"]\ntendon_stiffness = 17.5\n");
  EXPECT_EQ(e.key(), "import.muscle_rules[0]");
  EXPECT_EQ(e.rule(), "matches no imported muscle");
  e = import_error("rule_key", osim,
                   std::string(kWholeBody) + "[[import.muscle_rules]]\nall = true\ncolour = 1\n");
  EXPECT_EQ(e.key(), "import.muscle_rules[0].colour");
  e = import_error("rule_both", osim,
                   std::string(kWholeBody) + "[[import.muscle_rules]]\nall = true\nname_contains = [\"q\"]\nstrength = 1.0\n");
  EXPECT_EQ(e.rule(), "needs exactly one of name_contains and all = true");
  // A rule sets the keys on the muscles it matches and says so in their source and the report.
  const ImportResult r = import_whole(
      "rule_ok", osim,
      std::string(kWholeBody) +
          "[[import.muscle_rules]]\nname_contains = [\"ua\"]\ntendon_stiffness = 17.5\nsource = \"why\"\n");
  const toml::table& m = entry(r.document, "muscles", "quad");
  EXPECT_EQ(m["tendon_stiffness"].value<double>(), 17.5);
  EXPECT_NE(m["source"].value<std::string>()->find("| settings: import.muscle_rules[0]: tendon_stiffness = 17.5"),
            std::string::npos);
  EXPECT_TRUE(contains(r.report.notes, "import.muscle_rules[0] (why): tendon_stiffness = 17.5 on 1 muscles: quad"));
  // --side and --root select a tibia-foot subsystem.
  OsimImportOptions opt;
  opt.settings_path = write_temp("side.settings.toml", kWholeBody);
  opt.side = "l";
  try {
    import_osim(write_temp("side.osim", osim), opt);
    ADD_FAILURE() << "--side accepted with a whole-body import";
  } catch (const InputError& x) {
    EXPECT_EQ(x.key(), "import.subsystem");
  }
}

TEST(OsimWholeBody, PlantarFasciaFormFollowsTheImport) {
  // The tiny model has no fascia: a [[plantar_fascia]] settings entry must then be complete, and a
  // single [plantar_fascia] table given where the import has an array is refused.
  toml::table doc{{"plantar_fascia", toml::array{toml::table{{"name", "PF_r"}, {"group", "plantar_fascia"}}}}};
  try {
    apply_settings(doc, toml::parse("[plantar_fascia]\narea = 1e-5\n"), "s.toml");
    ADD_FAILURE() << "a table accepted for an array";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "plantar_fascia");
    EXPECT_NE(e.rule().find("the import has [[plantar_fascia]] entries"), std::string::npos) << e.what();
  }
  apply_settings(doc, toml::parse("[[plantar_fascia]]\nname = \"PF_r\"\narea = 1e-5\n"), "s.toml");
  EXPECT_EQ(doc["plantar_fascia"][0]["area"].value<double>(), 1e-5);
}

// ---- the command ------------------------------------------------------------------------------

std::pair<int, std::string> run_cli(const std::string& args) {
  const std::string command = std::string(FOOTBENCH_CLI) + " " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return {-1, "popen failed"};
  std::string out;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe)) out += buf.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

TEST(OsimWholeBodyCommand, OutputThatIsAnInputIsRefusedAndTheInputKept) {
  const std::string osim_text = Tiny{}.text();
  const std::string osim = write_temp("cli_in.osim", osim_text);
  const std::string settings = write_temp("cli_in.settings.toml", kWholeBody);
  auto [status, out] = run_cli("import-osim " + osim + " --settings " + settings + " --out " + osim);
  EXPECT_EQ(status, 2) << out;
  EXPECT_NE(out.find("--out: is the input .osim"), std::string::npos) << out;
  EXPECT_EQ(read_text(osim), osim_text);
  std::tie(status, out) = run_cli("import-osim " + osim + " --settings " + settings + " --out " + settings);
  EXPECT_EQ(status, 2) << out;
  EXPECT_NE(out.find("--out: is the settings file"), std::string::npos) << out;
  EXPECT_EQ(read_text(settings), kWholeBody);
  // The same file reached by another path.
  const std::string other = (temp_dir() / "." / "cli_in.osim").string();
  std::tie(status, out) = run_cli("import-osim " + osim + " --settings " + settings + " --out " + other);
  EXPECT_EQ(status, 2) << out;
  EXPECT_EQ(read_text(osim), osim_text);
}

TEST(OsimWholeBodyCommand, AModelTheReaderWouldRefuseIsNotWritten) {
  Tiny t;
  t.shank_mass = "0";  // the model reader requires mass > 0
  const std::string osim = write_temp("cli_invalid.osim", t.text());
  const std::string settings = write_temp("cli_invalid.settings.toml", kWholeBody);
  const fs::path out = temp_dir() / "cli_invalid.toml";
  fs::remove(out);
  auto [status, text] = run_cli("import-osim " + osim + " --settings " + settings + " --out " + out.string());
  EXPECT_EQ(status, 2) << text;
  EXPECT_NE(text.find("the imported model would be refused by the model reader, nothing written: " +
                      out.string() + ": bodies[shank].mass = 0: must be > 0"),
            std::string::npos)
      << text;
  EXPECT_FALSE(fs::exists(out));
  // A valid import is written, and only the target appears (no temporary file is left).
  const std::string good = write_temp("cli_valid.osim", Tiny{}.text());
  const fs::path good_out = temp_dir() / "cli_valid.toml";
  std::tie(status, text) = run_cli("import-osim " + good + " --settings " + settings + " --out " + good_out.string());
  EXPECT_EQ(status, 0) << text;
  EXPECT_TRUE(fs::exists(good_out));
  EXPECT_FALSE(fs::exists(good_out.string() + ".tmp-import"));
  EXPECT_NO_THROW(load_model(good_out));
}

}  // namespace
}  // namespace footbench
