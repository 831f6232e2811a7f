// A small valid whole-body model in the footbench-model-1 format, written by hand for the tests of
// the whole-body elements: a pelvis on a floating custom joint (3 rotations, 3 translations), a
// thigh on a custom hip (2 rotations, one scaled, and a constant translation), a shank on a
// planar knee joint, a foot welded with a rotated parent frame, a muscle with a moving point
// (spline and linear components), one plantar fascia per foot ([[plantar_fascia]]), a damper, a
// coordinate actuator and [gait]; no [static_test]. Every line a test edits is unique.
#pragma once

#include <string>

namespace footbench::test {

inline const char* const kWholeBodyFile = "whole.toml";

inline const std::string kWholeBodyModel = R"(format = "footbench-model-1"
name = "whole_body_test"
gravity = [0, -9.80665, 0]

[[bodies]]
name = "pelvis"
mass = 10.0
com = [0, 0, 0]
inertia = [0.1, 0.1, 0.1, 0, 0, 0]

[[bodies]]
name = "thigh"
mass = 7.0
com = [0, -0.2, 0]
inertia = [0.1, 0.03, 0.1, 0, 0, 0]

[[bodies]]
name = "shank"
mass = 3.0
com = [0, -0.2, 0]
inertia = [0.04, 0.004, 0.04, 0, 0, 0]

[[bodies]]
name = "foot"
mass = 1.0
com = [0.05, 0, 0]
inertia = [0.001, 0.002, 0.002, 0, 0, 0]

[[joints]]
name = "ground_pelvis"
type = "custom"
parent = "ground"
child = "pelvis"
location_in_parent = [0, 0, 0]
location_in_child = [0, 0, 0]
transform = [
  { type = "rotation", coordinate = "tilt", axis = [0, 0, 1], function = { type = "linear", slope = 1.0, intercept = 0.0 } },
  { type = "rotation", coordinate = "list", axis = [1, 0, 0], function = { type = "linear", slope = 1.0, intercept = 0.0 } },
  { type = "rotation", coordinate = "rotation", axis = [0, 1, 0], function = { type = "linear", slope = 1.0, intercept = 0.0 } },
  { type = "translation", coordinate = "tx", axis = [1, 0, 0], function = { type = "linear", slope = 1.0, intercept = 0.0 } },
  { type = "translation", coordinate = "ty", axis = [0, 1, 0], function = { type = "linear", slope = 1.0, intercept = 0.0 } },
  { type = "translation", coordinate = "tz", axis = [0, 0, 1], function = { type = "linear", slope = 1.0, intercept = 0.0 } },
]

[[joints]]
name = "hip"
type = "custom"
parent = "pelvis"
child = "thigh"
location_in_parent = [-0.07, -0.06, 0.08]
location_in_child = [0, 0, 0]
transform = [
  { type = "rotation", coordinate = "hip_flexion", axis = [0, 0, 2], function = { type = "linear", slope = 1.0, intercept = 0.0 } },
  { type = "rotation", coordinate = "hip_adduction", axis = [1, 0, 0], function = { type = "linear", slope = 0.5, intercept = 0.1, scale = 2.0 } },
  { type = "translation", axis = [0, 1, 0], function = { type = "constant", value = 0.01 } },
]

[[joints]]
name = "knee"
type = "planar"
parent = "thigh"
child = "shank"
location_in_parent = [0, -0.4, 0]
location_in_child = [0, 0, 0]
coordinates = ["knee_angle", "knee_tx", "knee_ty"]

[[joints]]
name = "ankle"
type = "weld"
parent = "shank"
child = "foot"
location_in_parent = [0, -0.4, 0]
orientation_in_parent = [0, 1.5707963267948966, 0]
location_in_child = [0, 0, 0]

[[coordinates]]
name = "tilt"
default = 0
range = [-1.5, 1.5]
clamped = true
locked = false

[[coordinates]]
name = "list"
default = 0
range = [-1.5, 1.5]
clamped = true
locked = false

[[coordinates]]
name = "rotation"
default = 0
range = [-1.5, 1.5]
clamped = true
locked = false

[[coordinates]]
name = "tx"
default = 0
range = [-5, 5]
clamped = true
locked = false

[[coordinates]]
name = "ty"
default = 0.9
range = [-1, 2]
clamped = true
locked = false

[[coordinates]]
name = "tz"
default = 0
range = [-3, 3]
clamped = true
locked = false

[[coordinates]]
name = "hip_flexion"
default = 0
range = [-0.8, 0.8]
clamped = true
locked = false

[[coordinates]]
name = "hip_adduction"
default = 0
range = [-0.5, 0.5]
clamped = true
locked = false

[[coordinates]]
name = "knee_angle"
default = 0
range = [-2.0, 0.17]
clamped = true
locked = false

[[coordinates]]
name = "knee_tx"
default = 0
range = [-0.1, 0.1]
clamped = false
locked = true

[[coordinates]]
name = "knee_ty"
default = 0
range = [-0.1, 0.1]
clamped = false
locked = true

[[contact_spheres]]
name = "heel"
body = "foot"
center = [0.01, -0.02, 0]
radius = 0.035
in_static_tests = true
law = "SmoothHuntCrossleyContact"
parameters = {stiffness = 1.0e7, dissipation = 2.0, static_friction = 0.8, dynamic_friction = 0.8, viscous_friction = 0.5, transition_velocity = 0.2, constant_contact_force = 1.0e-5, hertz_smoothing = 300.0, hunt_crossley_smoothing = 50.0}

[floor]
height = 0.0

[[plantar_fascia]]
name = "PlantarFascia_r"
group = "plantar_fascia"
slack_length = 0.146
area = 7.0e-5
law = "PlantarFasciaNatali2010"
parameters = {mu = 14.449e6, k = 254.02e6, alpha = 10.397, poisson_ratio = 0.4, step_gain = 4000.0, step_offset = 1.1}
path = [
  {body = "foot", location = [0.0, -0.03, 0.0]},
  {body = "foot", location = [0.12, -0.03, 0.0]},
]

[[plantar_fascia]]
name = "PlantarFascia_l"
group = "plantar_fascia"
slack_length = 0.146
area = 7.0e-5
law = "PlantarFasciaNatali2010"
parameters = {mu = 14.449e6, k = 254.02e6, alpha = 10.397, poisson_ratio = 0.4, step_gain = 4000.0, step_offset = 1.1}
path = [
  {body = "foot", location = [0.0, -0.03, 0.01]},
  {body = "foot", location = [0.12, -0.03, 0.01]},
]

[[muscles]]
name = "rect_fem"
max_isometric_force = 1169.0
optimal_fiber_length = 0.114
tendon_slack_length = 0.31
pennation_at_optimal = 0.087
max_contraction_velocity = 1.14
tendon_stiffness = 35.0
passive_shift = 1.0
passive_scale = 1.0
strength = 1.0
activation_time = 0.015
deactivation_time = 0.06
specific_tension = 749360.0
slow_twitch_ratio = 0.3865
path = [
  {body = "pelvis", location = [-0.03, -0.03, 0.09]},
  {body = "shank", moving = {coordinate = "knee_angle", x = {type = "simm_spline", x = [-2.0944, -1.0472, 0.0, 0.174533], y = [0.0155, 0.0366, 0.0618, 0.0733], scale = 0.95}, y = {type = "linear", slope = 0.01, intercept = 0.02}, z = {type = "constant", value = 0.0014}}},
]

[[muscles]]
name = "vasti"
max_isometric_force = 5000.0
optimal_fiber_length = 0.1077
tendon_slack_length = 0.1
pennation_at_optimal = 0.05
max_contraction_velocity = 1.077
tendon_stiffness = 35.0
passive_shift = 1.0
passive_scale = 1.0
strength = 1.0
path = [
  {body = "thigh", location = [0.03, -0.19, 0.03]},
  {body = "shank", location = [0.05, 0.02, 0.0]},
]

[[coordinate_moments]]
name = "knee_damping"
coordinate = "knee_angle"
law = "LinearRotationalDamper"
parameters = {damping = 0.1}
in_static_tests = false
in_gait = true

[[actuators]]
name = "hip_actuator"
coordinate = "hip_flexion"
optimal_force = 150.0
activation_time = 0.035
min_control = -1.0
max_control = 1.0

[gait]
no_muscle_moment_coordinates = ["knee_angle"]
midtarsal_ligaments = "table"
conditional_point_blend_width = 0.02
)";

}  // namespace footbench::test
