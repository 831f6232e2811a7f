#include "forces/applied_forces.hpp"

#include <stdexcept>
#include <string>

namespace footbench {
namespace {

void check_mask(const Model& m, const std::vector<bool>& mask, std::size_t elements, const char* what) {
  if (!mask.empty() && mask.size() != elements)
    throw std::invalid_argument(m.file + ": a force selection's " + what + " mask has " +
                                std::to_string(mask.size()) + " entries for " +
                                std::to_string(elements) + " elements");
}
char present(const std::vector<bool>& mask, std::size_t i) { return mask.empty() || mask[i] ? 1 : 0; }

}  // namespace

ForceSelection select_forces(const Model& m, const ForceChoice& choice) {
  check_mask(m, choice.ligaments_present, m.ligaments.size(), "ligament");
  check_mask(m, choice.muscles_present, m.muscles.size(), "muscle");
  const bool gait = choice.setting == ForceSetting::kGait;
  const ForceKindSet& k = choice.kinds;
  ForceSelection s;
  s.gravity = k.has(ForceKind::kGravity);
  for (const ContactSphere& sp : m.contact_spheres)
    s.spheres.push_back(k.has(ForceKind::kContact) && (gait || sp.in_static_tests));
  const bool lumped = choice.ligament_table != nullptr;
  for (std::size_t i = 0; i < m.ligaments.size(); ++i)
    s.ligaments.push_back(k.has(ForceKind::kLigament) && !lumped && present(choice.ligaments_present, i));
  if (k.has(ForceKind::kLigament) && lumped)
    s.lumped_ligament_moments.push_back({m.require_coordinate("mtj_angle_r"), choice.ligament_table});
  s.fasciae.assign(m.plantar_fasciae.size(), k.has(ForceKind::kPlantarFascia) && choice.fascia_present);
  for (std::size_t i = 0; i < m.muscles.size(); ++i)
    s.muscles.push_back(k.has(ForceKind::kMuscle) && present(choice.muscles_present, i));
  for (const CoordinateMoment& cm : m.coordinate_moments)
    s.coordinate_moments.push_back(k.has(ForceKind::kCoordinateMoment) &&
                                   (gait ? cm.in_gait : cm.in_static_tests));
  s.actuators = gait && k.has(ForceKind::kActuator);
  if (gait) {
    s.conditional_point_blend_width = m.gait.conditional_point_blend_width;
    s.no_muscle_moment_coordinates = m.gait.no_muscle_moment_coordinates;
  }
  s.measure_inactive_paths = choice.measure_inactive_paths;
  return s;
}

ForceSelection gait_force_selection(const Model& m) { return select_forces(m); }

}  // namespace footbench
