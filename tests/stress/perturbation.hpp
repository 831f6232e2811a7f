// Physical parameters of a model perturbed at random (fixed seeds), as `--set` overrides: every
// body mass, the fascia's and every ligament's slack length, cross-section and law parameters,
// every muscle's strength, fibre and tendon lengths and tendon stiffness, every static contact
// sphere's radius, stiffness and dissipation, and every coordinate moment's parameters, each
// multiplied by its own factor drawn uniformly from [1 - fraction, 1 + fraction]; a tendon slack
// length by [1 - tendon_fraction, 1 + tendon_fraction] (it fixes the fibre length at rest: 30 % of
// the Achilles' 0.37 m is two optimal fibre lengths, a muscle beyond the tendon-force bound of
// 5 Fmax, with no equilibrium). For the stress tier (stress_test.cpp).
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "io/toml_reader.hpp"
#include "model/model.hpp"

namespace footbench::test {

inline std::vector<std::string> perturbed_overrides(const Model& m, std::uint32_t seed, double fraction,
                                                    double tendon_fraction) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<std::string> out;
  auto set = [&](const std::string& key, double nominal) {
    out.push_back(key + "=" + number_text(nominal * (1 + fraction * unit(rng))));
  };
  auto set_tendon = [&](const std::string& key, double nominal) {
    out.push_back(key + "=" + number_text(nominal * (1 + tendon_fraction * unit(rng))));
  };
  // A stretch is perturbed as its strain lambda - 1: lambda_lin, and the Gefen laws' c3 (the
  // stretch at which the exponential's stress is zero; +-30 % of c3 itself would move the slack
  // point by 30 % strain and open a jump of ~10 c1 at lambda = 1).
  auto set_law_parameter = [&](const std::string& key, const std::string& name, double nominal) {
    if (name.starts_with("lambda") || name == "c3")
      out.push_back(key + "=" + number_text(1 + (nominal - 1) * (1 + fraction * unit(rng))));
    else
      set(key, nominal);
  };
  for (const Body& b : m.bodies)
    if (!b.is_frame && b.mass > 0) set("bodies[" + b.name + "].mass", b.mass);
  auto element = [&](const std::string& key, const PathForceElement& e) {
    set(key + ".slack_length", e.slack_length);
    set(key + ".area", e.area);
  };
  if (const PathForceElement* pf = m.plantar_fascia()) element("plantar_fascia", *pf);
  for (const PathForceElement& l : m.ligaments) {
    const std::string key = "ligaments[" + l.name + "]";
    element(key, l);
    for (const auto& [name, v] : l.law_spec.parameters) set_law_parameter(key + ".parameters." + name, name, v);
  }
  for (const Muscle& mu : m.muscles) {
    const std::string key = "muscles[" + mu.name + "]";
    set(key + ".max_isometric_force", mu.hill.max_isometric_force);
    set(key + ".optimal_fiber_length", mu.hill.optimal_fiber_length);
    set_tendon(key + ".tendon_slack_length", mu.hill.tendon_slack_length);
    set(key + ".tendon_stiffness", mu.hill.tendon_stiffness);
  }
  for (const ContactSphere& s : m.contact_spheres) {
    if (!s.in_static_tests) continue;
    const std::string key = "contact_spheres[" + s.name + "]";
    set(key + ".radius", s.radius);
    set(key + ".parameters.stiffness", s.law_spec.parameters.at("stiffness"));
    set(key + ".parameters.dissipation", s.law_spec.parameters.at("dissipation"));
  }
  for (const CoordinateMoment& c : m.coordinate_moments) {
    if (!c.in_static_tests) continue;
    for (const auto& [name, v] : c.law_spec.parameters)
      set_law_parameter("coordinate_moments[" + c.name + "].parameters." + name, name, v);
  }
  return out;
}

}  // namespace footbench::test
