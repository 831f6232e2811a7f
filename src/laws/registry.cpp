#include "laws/registry.hpp"

namespace footbench {

namespace {
constexpr const char* kPathForce = "path-force";
constexpr const char* kContact = "contact";
constexpr const char* kCoordinateMoment = "coordinate-moment";
}  // namespace

PathForceLaw make_path_force_law(const std::string& name,
                                 const std::map<std::string, double>& overrides,
                                 const std::string& file, const std::string& key) {
  return detail::make_by_name<PathForceLaw>(name, overrides, file, key, kPathForce);
}
PathForceLaw make_path_force_law(const std::string& name,
                                 const std::map<std::string, double>& overrides,
                                 const TextValues& text, const std::string& file,
                                 const std::string& key) {
  return detail::make_by_name<PathForceLaw>(name, overrides, text, file, key, kPathForce);
}
std::vector<std::string> path_force_law_names() { return detail::names<PathForceLaw>(); }
std::vector<LawInfo> path_force_laws() { return detail::infos<PathForceLaw>(); }
std::span<const ParamSpec> path_force_law_parameters(const std::string& name,
                                                     const std::string& file,
                                                     const std::string& key) {
  return detail::params_by_name<PathForceLaw>(name, file, key, kPathForce);
}
std::span<const TextParamSpec> path_force_law_text_parameters(const std::string& name,
                                                              const std::string& file,
                                                              const std::string& key) {
  return detail::info_by_name<PathForceLaw>(name, file, key, kPathForce).text_parameters;
}

ContactLaw make_contact_law(const std::string& name, const std::map<std::string, double>& overrides,
                            const std::string& file, const std::string& key) {
  return detail::make_by_name<ContactLaw>(name, overrides, file, key, kContact);
}
ContactLaw make_contact_law(const std::string& name, const std::map<std::string, double>& overrides,
                            const TextValues& text, const std::string& file,
                            const std::string& key) {
  return detail::make_by_name<ContactLaw>(name, overrides, text, file, key, kContact);
}
std::vector<std::string> contact_law_names() { return detail::names<ContactLaw>(); }
std::vector<LawInfo> contact_laws() { return detail::infos<ContactLaw>(); }
std::span<const ParamSpec> contact_law_parameters(const std::string& name, const std::string& file,
                                                  const std::string& key) {
  return detail::params_by_name<ContactLaw>(name, file, key, kContact);
}
std::span<const TextParamSpec> contact_law_text_parameters(const std::string& name,
                                                           const std::string& file,
                                                           const std::string& key) {
  return detail::info_by_name<ContactLaw>(name, file, key, kContact).text_parameters;
}

CoordinateMomentLaw make_coordinate_moment_law(const std::string& name,
                                               const std::map<std::string, double>& overrides,
                                               const std::string& file, const std::string& key) {
  return detail::make_by_name<CoordinateMomentLaw>(name, overrides, file, key, kCoordinateMoment);
}
CoordinateMomentLaw make_coordinate_moment_law(const std::string& name,
                                               const std::map<std::string, double>& overrides,
                                               const TextValues& text, const std::string& file,
                                               const std::string& key) {
  return detail::make_by_name<CoordinateMomentLaw>(name, overrides, text, file, key,
                                                   kCoordinateMoment);
}
std::vector<std::string> coordinate_moment_law_names() {
  return detail::names<CoordinateMomentLaw>();
}
std::vector<LawInfo> coordinate_moment_laws() { return detail::infos<CoordinateMomentLaw>(); }
std::span<const ParamSpec> coordinate_moment_law_parameters(const std::string& name,
                                                            const std::string& file,
                                                            const std::string& key) {
  return detail::params_by_name<CoordinateMomentLaw>(name, file, key, kCoordinateMoment);
}
std::span<const TextParamSpec> coordinate_moment_law_text_parameters(const std::string& name,
                                                                     const std::string& file,
                                                                     const std::string& key) {
  return detail::info_by_name<CoordinateMomentLaw>(name, file, key, kCoordinateMoment)
      .text_parameters;
}

}  // namespace footbench
