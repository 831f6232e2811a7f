// The importer on small inline OpenSim models: what it imports, what it reports by name, and the
// InputError (file, element path, value, rule) for malformed input; the settings merge rule.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <toml++/toml.h>

#include "io/input_error.hpp"
#include "io/osim_import.hpp"
#include "../temp_path.hpp"

namespace footbench {
namespace {

namespace fs = std::filesystem;

const char* kZero = R"(<Constant name="function"><value>0</value></Constant>)";

std::string axis(const char* name, const std::string& coords, const char* dir, const std::string& fn) {
  return std::string("<TransformAxis name=\"") + name + "\"><coordinates>" + coords +
         "</coordinates><axis>" + dir + "</axis>" + fn + "</TransformAxis>";
}

// A pin-form CustomJoint parent -> child with the parent offset at `t_parent`.
std::string pin_joint(const std::string& name, const std::string& parent, const std::string& child,
                      const std::string& t_parent, const std::string& coord,
                      const std::string& parent_orientation = "0 0 0",
                      const std::string& rot2 = kZero) {
  const std::string multiplier_zero =
      std::string(R"(<MultiplierFunction name="function"><function>)") + kZero +
      "</function><scale>1.1</scale></MultiplierFunction>";
  return "<CustomJoint name=\"" + name + "\"><socket_parent_frame>" + parent +
         "_offset</socket_parent_frame><socket_child_frame>" + child +
         "_offset</socket_child_frame><coordinates><Coordinate name=\"" + coord +
         "\"><default_value>0</default_value><range>-1 1</range><clamped>true</clamped>"
         "<locked>false</locked></Coordinate></coordinates><frames>"
         "<PhysicalOffsetFrame name=\"" + parent + "_offset\"><socket_parent>/bodyset/" + parent +
         "</socket_parent><translation>" + t_parent + "</translation><orientation>" +
         parent_orientation + "</orientation></PhysicalOffsetFrame>"
         "<PhysicalOffsetFrame name=\"" + child + "_offset\"><socket_parent>/bodyset/" + child +
         "</socket_parent><translation>0 0 0</translation><orientation>0 0 0</orientation>"
         "</PhysicalOffsetFrame></frames><SpatialTransform>" +
         axis("rotation1", coord, "0 0 1", R"(<LinearFunction name="function"><coefficients> 1 0</coefficients></LinearFunction>)") +
         axis("rotation2", "", "0 1 0", rot2) + axis("rotation3", "", "1 0 0", kZero) +
         axis("translation1", "", "1 0 0", multiplier_zero) + axis("translation2", "", "0 1 0", kZero) +
         axis("translation3", "", "0 0 1", kZero) + "</SpatialTransform></CustomJoint>";
}

std::string body(const std::string& name, const std::string& mass, const std::string& wraps = "",
                 const std::string& inertia = "0.01 0.01 0.01 0 0 0") {
  return "<Body name=\"" + name + "\"><WrapObjectSet name=\"wrapobjectset\"><objects>" + wraps +
         "</objects></WrapObjectSet><mass>" + mass + "</mass><mass_center>0 0 0</mass_center><inertia>" +
         inertia + "</inertia></Body>";
}

struct Tiny {
  std::string talus_mass = "0.11";
  std::string talus_inertia = "0.01 0.01 0.01 0 0 0";
  std::string talus_wraps;
  std::string ankle_orientation = "0 0 0";
  std::string ankle_rot2 = kZero;
  std::string ankle_override;  // replaces the ankle joint XML
  std::string forces;
  std::string extra_joints;
  std::string text() const {
    return std::string(R"(<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000"><Model name="tiny"><gravity>0 -9.80665 0</gravity>
<BodySet name="bodyset"><objects>)") +
           body("pelvis", "10") + body("femur_r", "9") + body("tibia_r", "3") +
           body("talus_r", talus_mass, talus_wraps, talus_inertia) +
           "</objects></BodySet><JointSet name=\"jointset\"><objects>" +
           pin_joint("knee_r", "femur_r", "tibia_r", "-0.005 -0.4 0", "knee_angle_r") +
           (ankle_override.empty()
                ? pin_joint("ankle_r", "tibia_r", "talus_r", "0 -0.4 0", "ankle_angle_r",
                            ankle_orientation, ankle_rot2)
                : ankle_override) +
           extra_joints + "</objects></JointSet><ForceSet name=\"forceset\"><objects>" + forces +
           "</objects></ForceSet></Model></OpenSimDocument>\n";
  }
};

std::string write_temp(const std::string& name, const std::string& text) {
  const fs::path dir = test::process_temp_path("footbench_import_test");
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

ImportResult import_text(const std::string& name, const std::string& text) {
  return import_osim(write_temp(name, text), OsimImportOptions{});
}

// The InputError of importing `text`.
InputError import_error(const std::string& name, const std::string& text) {
  try {
    import_text(name, text);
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

const std::string kTalusXpath =
    "/OpenSimDocument/Model[@name='tiny']/BodySet[@name='bodyset']/objects/Body[@name='talus_r']";

TEST(OsimImportTinyModel, PinJointsRigAndInvertedKnee) {
  const ImportResult r = import_text("tiny.osim", Tiny{}.text());
  const toml::table& d = r.document;
  ASSERT_EQ(d["bodies"].as_array()->size(), 2u);  // tibia, talus; pelvis ignored, femur a frame
  EXPECT_EQ(d["bodies"][1]["mass"].value<double>(), 0.11);
  EXPECT_EQ(d["frames"][0]["name"].value<std::string>(), "femur_r");
  ASSERT_EQ(d["joints"].as_array()->size(), 3u);
  EXPECT_EQ(d["joints"][0]["type"].value<std::string>(), "rig6");
  EXPECT_EQ(d["joints"][1]["name"].value<std::string>(), "knee_r");
  EXPECT_EQ(d["joints"][1]["axis"][2].value<double>(), -1.0);
  EXPECT_EQ(d["joints"][1]["location_in_child"][1].value<double>(), -0.4);
  EXPECT_EQ(d["joints"][2]["axis"][2].value<double>(), 1.0);
  EXPECT_EQ(d["coordinates"].as_array()->size(), 8u);  // 6 rig + knee + ankle
  EXPECT_TRUE(r.report.unsupported.empty());
  EXPECT_EQ(r.report.ignored.at("Body"), 1);  // pelvis
}

TEST(OsimImportTinyModel, ElementsOutsideTheSubsystemAreIgnoredEvenIfUnsupported) {
  Tiny t;
  // A rotated joint frame and a non-pin CustomJoint outside the subsystem (pelvis -> femur).
  t.extra_joints = pin_joint("hip_r", "pelvis", "femur_r", "0 -0.1 0.08", "hip_flexion_r",
                             "0 1.5707963267948966 0",
                             R"(<LinearFunction name="function"><coefficients> 2 0</coefficients></LinearFunction>)");
  const ImportResult r = import_text("outside.osim", t.text());
  EXPECT_TRUE(r.report.unsupported.empty());
  EXPECT_EQ(r.report.ignored.at("CustomJoint"), 1);
  EXPECT_EQ(r.document["joints"].as_array()->size(), 3u);
}

TEST(OsimImportTinyModel, UnsupportedElementsOnTheSubsystemAreReportedByName) {
  Tiny t;
  t.talus_wraps = R"(<WrapEllipsoid name="talus_ellipsoid"><dimensions>0.1 0.1 0.1</dimensions></WrapEllipsoid>)";
  t.forces =
      // A force type the importer does not know, acting on a subsystem coordinate.
      R"(<CoordinateLimitForce name="ankle_limit"><coordinate>ankle_angle_r</coordinate></CoordinateLimitForce>)"
      // A muscle with a MovingPathPoint on its (selected) path.
      R"(<Thelen2003Muscle name="mover_r"><GeometryPath name="geometrypath"><PathPointSet><objects>
           <PathPoint name="p1"><socket_parent_frame>/bodyset/tibia_r</socket_parent_frame><location>0 -0.1 0</location></PathPoint>
           <MovingPathPoint name="p2"><socket_parent_frame>/bodyset/talus_r</socket_parent_frame></MovingPathPoint>
         </objects></PathPointSet></GeometryPath><max_isometric_force>100</max_isometric_force>
         <optimal_fiber_length>0.1</optimal_fiber_length><tendon_slack_length>0.2</tendon_slack_length>
         <pennation_angle_at_optimal>0</pennation_angle_at_optimal></Thelen2003Muscle>)"
      // Outside the subsystem: counted, not reported.
      R"(<PointActuator name="push"><body>pelvis</body></PointActuator>)";
  const ImportResult r = import_text("unsupported.osim", t.text());
  EXPECT_TRUE(contains(r.report.unsupported,
                       "unsupported OpenSim element <WrapEllipsoid name=\"talus_ellipsoid\"> at " +
                           kTalusXpath + "/WrapObjectSet[@name='wrapobjectset']/objects/"
                                         "WrapEllipsoid[@name='talus_ellipsoid']"));
  EXPECT_TRUE(contains(r.report.unsupported,
                       "unsupported OpenSim element <CoordinateLimitForce name=\"ankle_limit\"> at "
                       "/OpenSimDocument/Model[@name='tiny']/ForceSet[@name='forceset']/objects/"
                       "CoordinateLimitForce[@name='ankle_limit']"));
  EXPECT_TRUE(contains(r.report.unsupported,
                       "unsupported OpenSim element <MovingPathPoint name=\"p2\"> at"));
  EXPECT_TRUE(contains(r.report.unsupported, "on the path of <Thelen2003Muscle name=\"mover_r\">"));
  EXPECT_EQ(r.report.unsupported.size(), 3u);
  EXPECT_FALSE(r.document["muscles"]);  // the muscle with the moving point is not imported
  EXPECT_EQ(r.report.ignored.at("PointActuator"), 1);
  // The same lines are in the output file's header.
  EXPECT_TRUE(contains(r.header, "unsupported OpenSim element <WrapEllipsoid name=\"talus_ellipsoid\">"));
  EXPECT_TRUE(contains(r.header, "unsupported OpenSim element <CoordinateLimitForce name=\"ankle_limit\">"));
  // And on stderr of the command.
  const std::string osim = write_temp("unsupported_cli.osim", t.text());
  const std::string out = write_temp("unsupported_cli.toml", "");
  const std::string err = write_temp("unsupported_cli.err", "");
  const std::string cmd = std::string(FOOTBENCH_CLI) + " import-osim " + osim + " --out " + out + " 2> " + err;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream in(err);
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_NE(s.str().find("unsupported OpenSim element <WrapEllipsoid name=\"talus_ellipsoid\">"),
            std::string::npos) << s.str();
  EXPECT_NE(s.str().find("check MISMATCH: 0 muscles"), std::string::npos) << s.str();
}

TEST(OsimImportMalformed, MissingElementNamesFileAndElementPath) {
  Tiny t;
  t.talus_mass = "";
  std::string text = t.text();
  text.replace(text.find("<mass></mass>"), 13, "");
  const InputError e = import_error("missing_mass.osim", text);
  EXPECT_NE(e.file().find("missing_mass.osim"), std::string::npos);
  EXPECT_EQ(e.key(), kTalusXpath + "/mass");
  EXPECT_EQ(e.rule(), "missing element");
}

TEST(OsimImportMalformed, BadNumberNamesElementPathAndValue) {
  Tiny t;
  t.talus_mass = "heavy";
  const InputError e = import_error("bad_mass.osim", t.text());
  EXPECT_NE(e.file().find("bad_mass.osim"), std::string::npos);
  EXPECT_EQ(e.key(), kTalusXpath + "/mass");
  EXPECT_EQ(e.value(), "\"heavy\"");
  EXPECT_EQ(e.rule(), "not a finite number");
  EXPECT_NE(std::string(e.what()).find("bad_mass.osim: " + kTalusXpath + "/mass = \"heavy\""),
            std::string::npos) << e.what();
}

TEST(OsimImportMalformed, WrongCountOfNumbers) {
  Tiny t;
  t.talus_inertia = "0.01 0.01 0.01 0 0";
  const InputError e = import_error("short_inertia.osim", t.text());
  EXPECT_EQ(e.key(), kTalusXpath + "/inertia");
  EXPECT_EQ(e.value(), "\"0.01 0.01 0.01 0 0\"");
  EXPECT_EQ(e.rule(), "expected 6 numbers");
}

TEST(OsimImportMalformed, RotatedJointFrameIsAnErrorNamingTheFrame) {
  Tiny t;
  t.ankle_orientation = "0 0.1 0";
  const InputError e = import_error("rotated.osim", t.text());
  EXPECT_NE(e.key().find("CustomJoint[@name='ankle_r']/frames/PhysicalOffsetFrame[@name='tibia_r_offset']/orientation"),
            std::string::npos) << e.what();
  EXPECT_EQ(e.value(), "\"0 0.1 0\"");
  EXPECT_NE(e.rule().find("tibia_r_offset"), std::string::npos) << e.rule();
}

TEST(OsimImportMalformed, NonPinTransformAxisIsAnErrorNamingJointAndAxis) {
  Tiny t;
  t.ankle_rot2 = R"(<LinearFunction name="function"><coefficients> 1 0</coefficients></LinearFunction>)";
  const InputError e = import_error("not_a_pin.osim", t.text());
  EXPECT_NE(e.key().find("CustomJoint[@name='ankle_r']/SpatialTransform/TransformAxis[@name='rotation2']"),
            std::string::npos) << e.what();
  EXPECT_NE(e.rule().find("TransformAxis rotation2 in CustomJoint ankle_r"), std::string::npos) << e.rule();
}

TEST(OsimImportMalformed, OtherJointTypeInTheSubsystemIsReportedByName) {
  Tiny t;
  t.ankle_override = R"(<PinJoint name="ankle_r"><socket_parent_frame>/bodyset/tibia_r</socket_parent_frame><socket_child_frame>/bodyset/talus_r</socket_child_frame></PinJoint>)";
  const InputError e = import_error("pinjoint.osim", t.text());
  EXPECT_NE(std::string(e.what()).find("unsupported OpenSim element <PinJoint name=\"ankle_r\">"),
            std::string::npos) << e.what();
}

TEST(OsimImportMalformed, BrokenXmlAndMissingFile) {
  const InputError e = import_error("broken.osim", "<OpenSimDocument Version=\"40000\"><Model>");
  EXPECT_NE(e.rule().find("XML parse error"), std::string::npos) << e.what();
  try {
    import_osim("/nonexistent/model.osim", OsimImportOptions{});
    ADD_FAILURE() << "no error";
  } catch (const InputError& x) {
    EXPECT_EQ(x.file(), "/nonexistent/model.osim");
    EXPECT_NE(x.rule().find("cannot read file"), std::string::npos);
  }
}

// --- Settings overlay --------------------------------------------------------------------------

toml::table tiny_document() { return import_text("tiny_settings.osim", Tiny{}.text()).document; }

InputError settings_error(const std::string& settings) {
  toml::table d = tiny_document();
  try {
    apply_settings(d, toml::parse(settings), "s.toml");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for settings:\n" << settings;
  return InputError("", "", "", "");
}

TEST(OsimImportSettings, MatchingEntryIsOverriddenAndSourcesAreKept) {
  toml::table d = tiny_document();
  apply_settings(d, toml::parse(R"(
[[coordinates]]
name = "ankle_angle_r"
locked = true
source = "because"
[[stations]]
name = "ankle_centre_r"
body = "talus_r"
location = [0.0, 0.0, 0.0]
description = "talus origin"
[static_test]
knee_angle = -1.5707963267948966
mtp_coupling = 0.4751
body_mass = 62.0
body_weight_gravity = 9.81
midtarsal_ligaments = "individual"
[static_test.bounds]
ankle_angle_r = [-0.5, 0.5]
)"),
                 "s.toml");
  const toml::table& c = *d["coordinates"][7].as_table();
  EXPECT_EQ(c["name"].value<std::string>(), "ankle_angle_r");
  EXPECT_TRUE(c["locked"].value<bool>().value());
  EXPECT_EQ(c["range"][1].value<double>(), 1.0);  // untouched key kept
  EXPECT_NE(c["source"].value<std::string>()->find("Coordinate ankle_angle_r of ankle_r | settings: because"),
            std::string::npos);
  EXPECT_EQ(d["stations"].as_array()->size(), 1u);  // complete new entry appended
  EXPECT_EQ(d["static_test"]["bounds"]["ankle_angle_r"][0].value<double>(), -0.5);
}

TEST(OsimImportSettings, UnknownKeyIsAnError) {
  const InputError e = settings_error("[[coordinates]]\nname = \"ankle_angle_r\"\ncolour = \"red\"\n");
  EXPECT_EQ(e.file(), "s.toml");
  EXPECT_EQ(e.key(), "coordinates[ankle_angle_r].colour");
  EXPECT_NE(e.rule().find("unknown key (allowed: name, default"), std::string::npos) << e.rule();
}

TEST(OsimImportSettings, MisspelledNameIsAnErrorNotANewEntry) {
  const InputError e = settings_error("[[coordinates]]\nname = \"ankle_angel_r\"\nlocked = true\n");
  EXPECT_EQ(e.key(), "coordinates[ankle_angel_r]");
  EXPECT_NE(e.rule().find("matches no coordinates entry"), std::string::npos) << e.rule();
  EXPECT_NE(e.rule().find("missing: default, range, clamped"), std::string::npos) << e.rule();
}

TEST(OsimImportSettings, BoundOfAnUnknownCoordinateIsAnError) {
  const InputError e = settings_error("[static_test.bounds]\nmtj_angle_r = [-0.5, 0.5]\n");
  EXPECT_EQ(e.key(), "static_test.bounds.mtj_angle_r");
  EXPECT_NE(e.rule().find("no coordinate of that name"), std::string::npos) << e.rule();
}

TEST(OsimImportSettings, UnknownSectionIsAnError) {
  const InputError e = settings_error("[[tendons]]\nname = \"x\"\n");
  EXPECT_EQ(e.key(), "tendons");
  EXPECT_NE(e.rule().find("unknown key"), std::string::npos);
}

}  // namespace
}  // namespace footbench
