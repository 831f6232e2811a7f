#include "forces/applied_forces.hpp"

namespace footbench {

ForceSelection gait_force_selection(const Model& m) {
  ForceSelection s;
  s.gravity = true;
  s.spheres.assign(m.contact_spheres.size(), 1);
  s.ligaments.assign(m.ligaments.size(), 1);
  s.fasciae.assign(m.plantar_fasciae.size(), 1);
  s.muscles.assign(m.muscles.size(), 1);
  for (const CoordinateMoment& cm : m.coordinate_moments) s.coordinate_moments.push_back(cm.in_gait);
  s.actuators = true;
  s.conditional_point_blend_width = m.gait.conditional_point_blend_width;
  s.no_muscle_moment_coordinates = m.gait.no_muscle_moment_coordinates;
  return s;
}

}  // namespace footbench
