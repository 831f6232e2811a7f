// A small valid model in the footbench-model-1 format, written by hand for the model tests:
// a tibia on a rig6 joint, a foot on a pin (ankle), a massless femur frame on an inverted pin
// (knee), a ligament with a wrap, a plantar fascia, a muscle with a conditional point, a contact
// sphere and a coordinate moment. The foot is listed before the tibia so that the loader must
// reorder the bodies (topological order). Every line that a test edits is unique in the text.
#pragma once

#include <gtest/gtest.h>

#include <string>

namespace footbench::test {

inline const char* const kTestModelFile = "test.toml";

inline const std::string kTestModel = R"(format = "footbench-model-1"
name = "two_segment_test"
source = "written by hand for tests/model"
gravity = [0, -9.80665, 0]

[[bodies]]
name = "foot"
mass = 1.0
com = [0.05, -0.02, 0]
inertia = [0.0008, 0, 0.0008, 0, 0, 0]
source = "Iyy = 0 like calcn_r in the published model"

[[bodies]]
name = "tibia"
mass = 3
com = [0, -0.2, 0]
inertia = [0.0008, 0.0002, 0.0008, 0.0001, 0, 0]

[[frames]]
name = "femur"

[[joints]]
name = "ground_tibia"
type = "rig6"
parent = "ground"
child = "tibia"
location_in_parent = [0, 0, 0]
location_in_child = [0, 0, 0]
coordinates = ["tilt", "list", "rotation", "tx", "ty", "tz"]

[[joints]]
name = "knee"
type = "pin"
parent = "tibia"
child = "femur"
location_in_parent = [0, 0, 0]
location_in_child = [-0.005, -0.4, 0]
axis = [0, 0, -2]
coordinates = ["knee_angle"]

[[joints]]
name = "ankle"
type = "pin"
parent = "tibia"
child = "foot"
location_in_parent = [0, -0.4, 0]
location_in_child = [0, 0, 0]
axis = [0, 3, 4]
coordinates = ["ankle_angle"]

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
default = 0.49
range = [0, 1]
clamped = false
locked = false

[[coordinates]]
name = "tz"
default = 0
range = [-1, 1]
clamped = false
locked = false

[[coordinates]]
name = "knee_angle"
default = -1.5707963267948966
range = [-2.0943951, 0.17453293]
clamped = true
locked = true

[[coordinates]]
name = "ankle_angle"
default = 0
range = [-0.5236, 0.5236]
clamped = true
locked = false

[[stations]]
name = "navicular"
body = "foot"
location = [0.04, 0.01, -0.05]
description = "navicular tuberosity"

[[wrap_cylinders]]
name = "MetatarsalHead"
body = "foot"
translation = [0.065, -0.015, -0.02]
rotation = [0.3, 0.2, 0.1]
radius = 0.0095
length = 0.05
quadrant = "-y"

[floor]
height = -0.488

[[contact_spheres]]
name = "heel"
body = "foot"
center = [0.01, -0.02, 0]
radius = 0.035
in_static_tests = true
law = "SmoothHuntCrossleyContact"
parameters = {dissipation = 1.5, stiffness = 1.0e7, static_friction = 0.8, dynamic_friction = 0.8, viscous_friction = 0.5, transition_velocity = 0.2, constant_contact_force = 1.0e-5, hertz_smoothing = 300.0, hunt_crossley_smoothing = 50.0}

[plantar_fascia]
name = "PlantarFascia"
group = "plantar_fascia"
slack_length = 0.146
area = 7.0e-5
law = "PlantarFasciaNatali2010"
parameters = {mu = 14.449e6, k = 254.02e6, alpha = 10.397, poisson_ratio = 0.4, step_gain = 4000.0, step_offset = 1.1}
path = [
  {body = "foot", location = [0.0, -0.03, 0.0]},
  {body = "foot", location = [0.12, -0.03, 0.0]},
]

[[ligaments]]
name = "LP1"
group = "long_plantar"
slack_length = 0.05
area = 2.0e-5
law = "PlantarFasciaNatali2010"
parameters = {mu = 1.0e6, k = 254.02e6, alpha = 10.397, poisson_ratio = 0.4, step_gain = 4000.0, step_offset = 1.1}
path = [
  {body = "tibia", location = [0.0, -0.42, 0.0]},
  {body = "foot", location = [0.08, -0.02, 0.0]},
]
wraps = [{cylinder = "MetatarsalHead", range = [0, 1]}]

[[muscles]]
name = "gastroc"
max_isometric_force = 1558.0
optimal_fiber_length = 0.06
tendon_slack_length = 0.39
pennation_at_optimal = 0.3
max_contraction_velocity = 0.6
tendon_stiffness = 17.5
passive_shift = 0.9
passive_scale = 1.0
strength = 1.0
path = [
  {body = "femur", location = [-0.02, 0.0, 0.0], condition = {coordinate = "knee_angle", range = [-2.0, -0.8]}},
  {body = "femur", location = [-0.01, 0.01, 0.0]},
  {body = "foot", location = [0.0, 0.03, 0.0]},
]

[[coordinate_moments]]
name = "ankle_limit"
coordinate = "ankle_angle"
law = "CoordinateLimitTorque"
parameters = {K1 = -2.03, K2 = 38.11, K3 = 0.18, K4 = -12.12, theta1 = -0.74, theta2 = 0.52}
in_static_tests = true
in_gait = true

[static_test]
knee_angle = -1.5707963267948966
mtp_coupling = 0.4751
body_mass = 62.0
body_weight_gravity = 9.81
midtarsal_ligaments = "individual"
bounds = {ankle_angle = [-0.8, 0.8]}
)";

// `text` with `from` (which must occur exactly once) replaced by `to`.
inline std::string edited(const std::string& text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "test edit not found: " << from;
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << "test edit not unique: " << from;
  if (at == std::string::npos) return text;
  std::string out = text;
  out.replace(at, from.size(), to);
  return out;
}

inline std::string edited_model(const std::string& from, const std::string& to) {
  return edited(kTestModel, from, to);
}

}  // namespace footbench::test
