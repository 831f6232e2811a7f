#include "model/law_defaults.hpp"

#include <span>

#include "io/input_error.hpp"
#include "laws/registry.hpp"

namespace footbench {

std::vector<std::pair<std::string, double>> default_law_parameters(const std::string& section,
                                                                   const std::string& law) {
  std::span<const ParamSpec> specs;
  try {
    if (section == "plantar_fascia" || section == "ligaments") specs = path_force_law_parameters(law);
    else if (section == "contact_spheres") specs = contact_law_parameters(law);
    else if (section == "coordinate_moments") specs = coordinate_moment_law_parameters(law);
  } catch (const InputError&) {
    return {};  // an unknown law: the validator names it, with the known ones
  }
  std::vector<std::pair<std::string, double>> out;
  for (const ParamSpec& s : specs) out.emplace_back(s.name, s.default_value);
  return out;
}

}  // namespace footbench
