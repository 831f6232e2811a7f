// The plausible magnitude of every value of a model file, declared once per kind of value (the
// law parameters declare theirs in their ParamSpec). The validator (validate_model.cpp) refuses
// a value outside its range with InputError(file, key, value, "outside the plausible range ...").
//
// The ranges describe a human (or any animal up to a horse) in SI units. They are wide on purpose:
// they catch unit slips (millimetres for metres, grams for kilograms, degrees for radians, MPa
// for Pa) and absurd values (1e308), not unusual anatomy. docs/model-format.md lists them.
#pragma once

#include <numbers>

namespace footbench {

struct PlausibleRange {
  const char* quantity;  // "location component", ...
  const char* unit;      // SI
  double min, max;       // inclusive
};

namespace plausible {

// Positions in a body frame or the ground frame: body size (the tallest human is 2.7 m).
inline constexpr PlausibleRange kLocation{"location component", "m", -5.0, 5.0};
// Lengths of elements (slack lengths, fibre lengths, radii, cylinder lengths): 10 µm to 5 m.
inline constexpr PlausibleRange kElementLength{"element length", "m", 1e-5, 5.0};
// Segment masses: 1 mg (a massless-looking frame still has mass) to 500 kg.
inline constexpr PlausibleRange kMass{"body mass", "kg", 1e-6, 500.0};
// Each inertia component, about the centre of mass: a 500 kg segment of 2 m has ~170 kg m^2.
inline constexpr PlausibleRange kInertia{"inertia component", "kg m^2", -500.0, 500.0};
// Each component of gravity (Earth 9.81; Jupiter 24.8).
inline constexpr PlausibleRange kGravity{"gravity component", "m/s^2", -100.0, 100.0};
// Angles: orientations, rotational coordinates and their bounds, function constants (two turns).
inline constexpr PlausibleRange kAngle{"angle", "rad", -4 * std::numbers::pi, 4 * std::numbers::pi};
// Values of a translational coordinate and its bounds (a walk on a 200 m track).
inline constexpr PlausibleRange kTranslation{"translational coordinate value", "m", -100.0, 100.0};
// A coordinate value of either kind, before the joints say which it is (the widest of the two).
inline constexpr PlausibleRange kCoordinateValue{"coordinate value", "rad or m", -100.0, 100.0};
// The ratio of a linear function in a joint or path (m/rad, rad/rad or m/m).
inline constexpr PlausibleRange kFunctionSlope{"function slope", "1 (m/rad, rad/rad or m/m)", -100.0, 100.0};
// The scale factor of a function (OpenSim MultiplierFunction).
inline constexpr PlausibleRange kFunctionScale{"function scale", "1", -100.0, 100.0};
// Cross-sections of ligaments and fascia (the plantar fascia is 24-210 mm^2): up to 100 cm^2.
inline constexpr PlausibleRange kArea{"cross-sectional area", "m^2", 0.0, 1e-2};
// Maximal isometric forces of muscles (the soleus ~5 kN; elephants stay below 100 kN).
inline constexpr PlausibleRange kMuscleForce{"maximal isometric force", "N", 1e-3, 1e5};
// Maximal contraction velocity (~10 optimal fibre lengths per second).
inline constexpr PlausibleRange kContractionVelocity{"maximal contraction velocity", "m/s", 1e-3, 100.0};
// The normalised tendon stiffness kT of De Groote 2016 (35 nominal; 17.5 compliant).
inline constexpr PlausibleRange kTendonStiffness{"normalised tendon stiffness", "1", 1.0, 1000.0};
// The passive fibre-force shift and scale (1 nominal).
inline constexpr PlausibleRange kPassiveFactor{"passive-force factor", "1", 1e-2, 10.0};
// A muscle strength factor (1 nominal; 0 removes the muscle's active force).
inline constexpr PlausibleRange kStrength{"strength factor", "1", 0.0, 100.0};
// Activation and deactivation time constants (15 and 60 ms nominal), actuator time constants.
inline constexpr PlausibleRange kTimeConstant{"time constant", "s", 1e-4, 1.0};
// Specific tension of muscle (0.25-1.5 MPa in the gait models).
inline constexpr PlausibleRange kSpecificTension{"specific tension", "Pa", 1e4, 1e7};
// Optimal force of an ideal coordinate actuator (150-300 N m for the arms).
inline constexpr PlausibleRange kActuatorForce{"actuator optimal force", "N m or N", 1e-3, 1e5};
// Actuator control bounds (±1 nominal).
inline constexpr PlausibleRange kControl{"actuator control bound", "1", -1000.0, 1000.0};
// The floor's height in the ground frame.
inline constexpr PlausibleRange kFloorHeight{"floor height", "m", -10.0, 10.0};
// The smoothing width of conditional path points (0.01 rad nominal).
inline constexpr PlausibleRange kBlendWidth{"conditional point blend width", "rad", 0.0, 1.0};
// The body mass of the static test's subject and the gravity that gives body weight.
inline constexpr PlausibleRange kSubjectMass{"subject body mass", "kg", 1.0, 500.0};
inline constexpr PlausibleRange kGravityMagnitude{"gravity magnitude", "m/s^2", 0.1, 100.0};
// The MTP coupling of the static test (toe angle per tibia angle, 0.4751 nominal).
inline constexpr PlausibleRange kCoupling{"coupling ratio", "1", -10.0, 10.0};

}  // namespace plausible

}  // namespace footbench
