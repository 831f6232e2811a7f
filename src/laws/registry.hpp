// Registry of the force laws, by name. A new law is one header (a struct with kName, kSummary,
// kParams, a constructor from ParamValues and a templated evaluation) plus one line: its type
// added to the variant below (docs/laws.md has a worked example). Evaluation goes through
// std::visit, so every law serves double, ceres::Jet and any other scalar.
// Table-based laws (Tabulated*) also declare kTextParams (the table file, extrapolation rules)
// and are built by the overloads that take TextValues; they can also be built directly from
// vectors and assigned to the variant. The contact law declares one enumerated text parameter
// (friction_saturation) the same way.
#pragma once

#include <map>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "laws/law_common.hpp"
#include "laws/registry_detail.hpp"
// Contact.
#include "laws/contact_smooth_hunt_crossley.hpp"
// Coordinate moments.
#include "laws/coordinate_limit_torque.hpp"
#include "laws/linear_rotational_damper.hpp"
#include "laws/midtarsal_insole.hpp"
#include "laws/tabulated_coordinate_moment.hpp"
// Path forces: plantar fascia.
#include "laws/plantar_fascia_cheng2008.hpp"
#include "laws/plantar_fascia_gefen2002.hpp"
#include "laws/plantar_fascia_ker1987.hpp"
#include "laws/plantar_fascia_linear.hpp"
#include "laws/plantar_fascia_natali2010.hpp"
#include "laws/plantar_fascia_song2011.hpp"
#include "laws/plantar_fascia_tanh.hpp"
// Path forces: ligaments, tables, none.
#include "laws/ligament_gefen2002_exponential.hpp"
#include "laws/ligament_gefen2002_exponential_linear.hpp"
#include "laws/ligament_gefen2002_exponential_smooth.hpp"
#include "laws/ligament_gefen2002_polynomial.hpp"
#include "laws/ligament_quadratic.hpp"
#include "laws/path_force_none.hpp"
#include "laws/tabulated_force_strain.hpp"
#include "laws/tabulated_stress_strain.hpp"

namespace footbench {

// Laws that give a tension from a path length (ligaments, plantar fascia):
//   template <class T> T force(const T& length, double slack_length, double area) const;
using PathForceLaw =
    std::variant<PlantarFasciaNatali2010, PlantarFasciaGefen2002, PlantarFasciaSong2011,
                 PlantarFasciaLinear, PlantarFasciaTanh, PlantarFasciaCheng2008,
                 PlantarFasciaKer1987, LigamentGefen2002Exponential,
                 LigamentGefen2002ExponentialLinear, LigamentGefen2002Polynomial,
                 LigamentGefen2002ExponentialSmooth,
                 TabulatedStressStrain, TabulatedForceStrain, PathForceNone, LigamentQuadratic>;

// Sphere-plane contact laws:
//   template <class T> T normal_force(const T& indentation, const T& v_n, double radius) const;
//   template <class T> T friction_force(const T& normal_force, const T& v_t_squared) const;
// Text parameters here are enumerated flags (friction_saturation), not tables.
using ContactLaw = std::variant<SmoothHuntCrossleyContact>;

// Moments on one coordinate: template <class T> T moment(const T& q) const, or, for a law that
// depends on the coordinate's speed (a damper), moment(q, qdot).
using CoordinateMomentLaw =
    std::variant<CoordinateLimitTorque, LinearRotationalSpring, LinearRotationalDamper,
                 TabulatedCoordinateMoment, MidtarsalInsoleStep, MidtarsalInsoleSpring>;

// A law chosen by name with every parameter value resolved (defaults filled in); kept next to
// the constructed law in the model so that results and manifests can say what was used.
struct LawSpec {
  std::string name;
  std::map<std::string, double> parameters;
  std::map<std::string, std::string> text_parameters = {};  // table laws: table file, extrapolation
};

// Errors: an unknown name is "FILE: KEY = \"NAME\": unknown path-force law (known: ...)";
// parameter errors name KEY.parameters.NAME (see law_common.hpp, resolve_parameters).
PathForceLaw make_path_force_law(const std::string& name,
                                 const std::map<std::string, double>& overrides,
                                 const std::string& file, const std::string& key);
PathForceLaw make_path_force_law(const std::string& name,
                                 const std::map<std::string, double>& overrides,
                                 const TextValues& text, const std::string& file,
                                 const std::string& key);
std::vector<std::string> path_force_law_names();
std::vector<LawInfo> path_force_laws();
// Parameter declarations of a registered law; throws InputError for an unknown name.
std::span<const ParamSpec> path_force_law_parameters(const std::string& name,
                                                     const std::string& file = "",
                                                     const std::string& key = "law");
std::span<const TextParamSpec> path_force_law_text_parameters(const std::string& name,
                                                              const std::string& file = "",
                                                              const std::string& key = "law");

ContactLaw make_contact_law(const std::string& name, const std::map<std::string, double>& overrides,
                            const std::string& file, const std::string& key);
// With text parameters (SmoothHuntCrossleyContact: friction_saturation).
ContactLaw make_contact_law(const std::string& name, const std::map<std::string, double>& overrides,
                            const TextValues& text, const std::string& file,
                            const std::string& key);
std::vector<std::string> contact_law_names();
std::vector<LawInfo> contact_laws();
std::span<const ParamSpec> contact_law_parameters(const std::string& name,
                                                  const std::string& file = "",
                                                  const std::string& key = "law");
std::span<const TextParamSpec> contact_law_text_parameters(const std::string& name,
                                                           const std::string& file = "",
                                                           const std::string& key = "law");

CoordinateMomentLaw make_coordinate_moment_law(const std::string& name,
                                               const std::map<std::string, double>& overrides,
                                               const std::string& file, const std::string& key);
CoordinateMomentLaw make_coordinate_moment_law(const std::string& name,
                                               const std::map<std::string, double>& overrides,
                                               const TextValues& text, const std::string& file,
                                               const std::string& key);
std::vector<std::string> coordinate_moment_law_names();
std::vector<LawInfo> coordinate_moment_laws();
std::span<const ParamSpec> coordinate_moment_law_parameters(const std::string& name,
                                                            const std::string& file = "",
                                                            const std::string& key = "law");
std::span<const TextParamSpec> coordinate_moment_law_text_parameters(const std::string& name,
                                                                     const std::string& file = "",
                                                                     const std::string& key = "law");

template <typename T>
T contact_normal_force(const ContactLaw& law, const T& indentation, const T& v_n, double radius) {
  return std::visit([&](const auto& f) { return f.normal_force(indentation, v_n, radius); }, law);
}

template <typename T>
T contact_friction_force(const ContactLaw& law, const T& normal_force, const T& v_t_squared) {
  return std::visit([&](const auto& f) { return f.friction_force(normal_force, v_t_squared); }, law);
}

template <typename T>
T contact_slip_speed(const ContactLaw& law, const T& v_t_squared) {
  return std::visit([&](const auto& f) { return f.slip_speed(v_t_squared); }, law);
}

// The moment [N m or N] at coordinate value q and speed qdot (statics: qdot = 0).
template <typename T>
T coordinate_moment(const CoordinateMomentLaw& law, const T& q, const T& qdot) {
  return std::visit(
      [&](const auto& f) {
        if constexpr (requires { f.moment(q, qdot); })
          return T(f.moment(q, qdot));
        else
          return T(f.moment(q));
      },
      law);
}
template <typename T>
T coordinate_moment(const CoordinateMomentLaw& law, const T& q) {
  return coordinate_moment(law, q, T(0.0));
}

template <typename T>
T path_force(const PathForceLaw& law, const T& length, double slack_length, double area) {
  return std::visit([&](const auto& f) { return f.force(length, slack_length, area); }, law);
}

// The registered name of a constructed law.
inline const char* law_name(const PathForceLaw& law) {
  return std::visit([](const auto& f) { return std::decay_t<decltype(f)>::kName; }, law);
}
inline const char* law_name(const ContactLaw& law) {
  return std::visit([](const auto& f) { return std::decay_t<decltype(f)>::kName; }, law);
}
inline const char* law_name(const CoordinateMomentLaw& law) {
  return std::visit([](const auto& f) { return std::decay_t<decltype(f)>::kName; }, law);
}

}  // namespace footbench
