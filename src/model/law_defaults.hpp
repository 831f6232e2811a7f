// The published parameters of a law, for an element whose law is chosen without them: a law
// switched by `--set KEY.law=NAME` (model/toml_overrides.hpp), a law the importer chooses by name
// (io/osim_import.hpp), a gait study's insole. A model file lists every numeric parameter of each
// law (validate_model refuses a missing one), so these are written out, never filled in silently.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace footbench {

// Every numeric parameter of law `law` of the model section `section` ("plantar_fascia",
// "ligaments", "contact_spheres", "coordinate_moments") with its default, in the law's order.
// Empty for a law without parameters, an unknown law (validation then names it) or a section
// without laws.
std::vector<std::pair<std::string, double>> default_law_parameters(const std::string& section,
                                                                   const std::string& law);

}  // namespace footbench
