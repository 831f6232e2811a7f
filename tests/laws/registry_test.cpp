// Law registry (laws/registry.hpp): names, errors with exact messages, overrides, docs coverage.
#include "laws/registry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace footbench {
namespace {

template <typename F>
void expect_input_error(const F& f, const std::string& message) {
  try {
    f();
    ADD_FAILURE() << "no InputError, expected: " << message;
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), message);
  }
}

TEST(LawRegistry, EveryLawIsRegisteredByName) {
  EXPECT_EQ(path_force_law_names(),
            (std::vector<std::string>{
                "PlantarFasciaNatali2010", "PlantarFasciaGefen2002", "PlantarFasciaSong2011",
                "PlantarFasciaLinear", "PlantarFasciaTanh", "PlantarFasciaCheng2008",
                "PlantarFasciaKer1987", "LigamentGefen2002Exponential",
                "LigamentGefen2002ExponentialLinear", "LigamentGefen2002Polynomial",
                "LigamentGefen2002ExponentialSmooth", "TabulatedStressStrain", "TabulatedForceStrain", "PathForceNone", "LigamentQuadratic"}));
  EXPECT_EQ(contact_law_names(), (std::vector<std::string>{"SmoothHuntCrossleyContact"}));
  EXPECT_EQ(coordinate_moment_law_names(),
            (std::vector<std::string>{"CoordinateLimitTorque", "LinearRotationalSpring",
                                      "LinearRotationalDamper", "TabulatedCoordinateMoment", "MidtarsalInsoleStep", "MidtarsalInsoleSpring"}));
  for (const std::string& n : path_force_law_names()) {
    if (n.rfind("Tabulated", 0) == 0) continue;  // needs a table
    EXPECT_STREQ(law_name(make_path_force_law(n, {}, "t", "k")), n.c_str());
  }
}

TEST(LawRegistry, UnknownLawNameIsAnInputError) {
  expect_input_error(
      [] { make_path_force_law("PlantarFasciaNatali2011", {}, "models/m.toml", "plantar_fascia"); },
      "models/m.toml: plantar_fascia = \"PlantarFasciaNatali2011\": unknown path-force law (known: "
      "PlantarFasciaNatali2010, PlantarFasciaGefen2002, PlantarFasciaSong2011, PlantarFasciaLinear, "
      "PlantarFasciaTanh, PlantarFasciaCheng2008, PlantarFasciaKer1987, LigamentGefen2002Exponential, "
      "LigamentGefen2002ExponentialLinear, LigamentGefen2002Polynomial, "
      "LigamentGefen2002ExponentialSmooth, TabulatedStressStrain, "
      "TabulatedForceStrain, PathForceNone, LigamentQuadratic)");
  expect_input_error([] { make_contact_law("Hertz", {}, "m.toml", "contact_spheres[heel_r]"); },
                     "m.toml: contact_spheres[heel_r] = \"Hertz\": unknown contact law (known: "
                     "SmoothHuntCrossleyContact)");
  expect_input_error([] { coordinate_moment_law_parameters("Spring", "m.toml", "coordinate_moments[x]"); },
                     "m.toml: coordinate_moments[x] = \"Spring\": unknown coordinate-moment law (known: "
                     "CoordinateLimitTorque, LinearRotationalSpring, LinearRotationalDamper, "
                     "TabulatedCoordinateMoment, MidtarsalInsoleStep, MidtarsalInsoleSpring)");
}

TEST(LawRegistry, UnknownParameterIsAnInputError) {
  expect_input_error(
      [] { make_path_force_law("LigamentGefen2002Exponential", {{"c4", 1.0}}, "m.toml", "ligaments[LP1]"); },
      "m.toml: ligaments[LP1].parameters.c4 = 1: law LigamentGefen2002Exponential has no parameter "
      "'c4' (it has: c1, c2, c3)");
  expect_input_error([] { make_path_force_law("PathForceNone", {{"k", 1.0}}, "m.toml", "plantar_fascia"); },
                     "m.toml: plantar_fascia.parameters.k = 1: law PathForceNone has no parameter 'k' "
                     "(it has: none)");
}

TEST(LawRegistry, OutOfRangeParametersAreInputErrors) {
  expect_input_error(
      [] { make_contact_law("SmoothHuntCrossleyContact", {{"dissipation", 0.0}}, "m.toml", "contact_spheres[heel_r]"); },
      "m.toml: contact_spheres[heel_r].parameters.dissipation = 0: must be > 0");
  expect_input_error(
      [] { make_path_force_law("PlantarFasciaGefen2002", {{"poisson_ratio", 0.6}}, "m.toml", "plantar_fascia"); },
      "m.toml: plantar_fascia.parameters.poisson_ratio = 0.59999999999999998: must be <= 0.5");
  expect_input_error(
      [] { make_path_force_law("LigamentGefen2002ExponentialLinear", {{"lambda_lin", 1.0}}, "m.toml", "l"); },
      "m.toml: l.parameters.lambda_lin = 1: must be > 1");
  expect_input_error([] { make_path_force_law("PlantarFasciaLinear", {{"youngs_modulus", NAN}}, "m.toml", "pf"); },
                     "m.toml: pf.parameters.youngs_modulus = nan: must be a finite number");
  expect_input_error([] { make_path_force_law("PlantarFasciaSong2011", {{"step_gain", 0.0}}, "m.toml", "pf"); },
                     "m.toml: pf.parameters.step_gain = 0: must be > 0");
}

// A value the law could evaluate but no foot has: refused with the plausible range.
TEST(LawRegistry, ImplausibleMagnitudesAreInputErrors) {
  expect_input_error(
      [] { make_contact_law("SmoothHuntCrossleyContact", {{"stiffness", 5e10}}, "m.toml", "contact_spheres[heel_r]"); },
      "m.toml: contact_spheres[heel_r].parameters.stiffness = 50000000000: outside the plausible range [-1e+10, 1e+10] "
      "N/m^2 (parameter of law SmoothHuntCrossleyContact; a unit slip?)");
  expect_input_error(
      [] { make_path_force_law("PlantarFasciaNatali2010", {{"alpha", 2e3}}, "m.toml", "pf"); },
      "m.toml: pf.parameters.alpha = 2000: outside the plausible range [-1000, 1000] 1 (parameter of law "
      "PlantarFasciaNatali2010; a unit slip?)");
  // At the magnitude itself the value is accepted.
  EXPECT_NO_THROW(make_path_force_law("PlantarFasciaNatali2010", {{"alpha", 1e3}}, "m.toml", "pf"));
}

// Every parameter of every law declares a finite magnitude that holds its default and does not
// contradict its admissible range.
TEST(LawRegistry, EveryParameterDeclaresAPlausibleMagnitude) {
  std::vector<LawInfo> all = path_force_laws();
  for (const LawInfo& i : contact_laws()) all.push_back(i);
  for (const LawInfo& i : coordinate_moment_laws()) all.push_back(i);
  std::size_t checked = 0;
  for (const LawInfo& i : all)
    for (const ParamSpec& p : i.parameters) {
      ++checked;
      EXPECT_TRUE(std::isfinite(p.magnitude) && p.magnitude > 0) << i.name << "." << p.name;
      EXPECT_LE(std::abs(p.default_value), p.magnitude) << i.name << "." << p.name;
      EXPECT_LT(-p.magnitude, p.max) << i.name << "." << p.name;
      EXPECT_GT(p.magnitude, p.min) << i.name << "." << p.name;
    }
  EXPECT_GE(checked, 60u);
}

// Overrides take effect: doubling E doubles the linear fascia force.
TEST(LawRegistry, ParameterOverridesChangeTheLaw) {
  const PathForceLaw a = make_path_force_law("PlantarFasciaLinear", {}, "t", "pf");
  const PathForceLaw b = make_path_force_law("PlantarFasciaLinear", {{"youngs_modulus", 700e6}}, "t", "pf");
  EXPECT_NEAR(path_force(b, 0.15, 0.146, 70e-6), 2.0 * path_force(a, 0.15, 0.146, 70e-6), 1e-9);
  ASSERT_EQ(path_force_law_text_parameters("TabulatedStressStrain").size(), 3u);
  EXPECT_TRUE(path_force_law_text_parameters("PlantarFasciaNatali2010").empty());
  EXPECT_EQ(path_force_law_parameters("PlantarFasciaTanh").size(), 4u);
}

// docs/laws.md lists every registered law with every parameter name (keeps the table honest).
TEST(LawRegistry, DocsListEveryLawAndParameter) {
  std::ifstream in(std::string(FOOTBENCH_SOURCE_DIR) + "/docs/laws.md");
  ASSERT_TRUE(in) << "docs/laws.md missing";
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str();
  std::vector<LawInfo> all = path_force_laws();
  for (const LawInfo& i : contact_laws()) all.push_back(i);
  for (const LawInfo& i : coordinate_moment_laws()) all.push_back(i);
  for (const LawInfo& i : all) {
    const std::size_t at = doc.find("`" + i.name + "`");
    ASSERT_NE(at, std::string::npos) << i.name << " not in docs/laws.md";
    const std::size_t next = doc.find("\n| `", at + 1);
    const std::string row = doc.substr(at, next == std::string::npos ? std::string::npos : next - at);
    for (const ParamSpec& p : i.parameters)
      EXPECT_NE(row.find(p.name), std::string::npos) << i.name << "." << p.name << " not documented";
    for (const TextParamSpec& p : i.text_parameters)
      EXPECT_NE(row.find(p.name), std::string::npos) << i.name << "." << p.name << " not documented";
  }
}

}  // namespace
}  // namespace footbench
