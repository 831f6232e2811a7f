#include "predict/symmetry.hpp"

#include <cmath>
#include <stdexcept>

#include "multibody/kinematics.hpp"

namespace footbench {

const char* to_string(Symmetry s) {
  switch (s) {
    case Symmetry::kSwap: return "swap";
    case Symmetry::kSame: return "same";
    case Symmetry::kOpposite: return "opposite";
    case Symmetry::kForward: return "forward";
  }
  return "?";
}

std::string mirror_name(const std::string& name) {
  if (name.size() < 2) return "";
  const std::string end = name.substr(name.size() - 2);
  if (end == "_r") return name.substr(0, name.size() - 2) + "_l";
  if (end == "_l") return name.substr(0, name.size() - 2) + "_r";
  return "";
}

GaitSymmetry classify_symmetry(const Model& m, const std::string& forward) {
  const std::size_t n = m.coordinates.size();
  GaitSymmetry s;
  s.kind.assign(n, Symmetry::kSame);
  s.partner.resize(n);
  // Mirror body of each body.
  std::vector<int> mirror_body(m.bodies.size());
  for (std::size_t b = 0; b < m.bodies.size(); ++b) {
    const int p = m.body_index(mirror_name(m.bodies[b].name));
    mirror_body[b] = p >= 0 ? p : static_cast<int>(b);
  }
  // Body origins in ground with one coordinate set to v (all others 0).
  auto origins = [&](std::size_t c, double v) {
    std::vector<double> q(n, 0.0);
    q[c] = v;
    Kinematics<double> kin;
    calc_kinematics(m, std::span<const double>(q), kin);
    std::vector<Vec3> p;
    for (const BodyPose<double>& X : kin.X_W) p.push_back(X.p_W_B);
    return p;
  };
  // Largest distance between the mirror image of pose a and pose b.
  auto mirror_gap = [&](const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    double gap = 0;
    for (std::size_t k = 0; k < a.size(); ++k) {
      const Vec3& pm = a[mirror_body[k]];
      gap = std::max(gap, (Vec3(pm.x(), pm.y(), -pm.z()) - b[k]).norm());
    }
    return gap;
  };
  const std::vector<Vec3> zero = origins(0, 0.0);
  const double asym0 = mirror_gap(zero, zero);  // the model's own asymmetry at the zero pose
  for (std::size_t c = 0; c < n; ++c) {
    s.partner[c] = static_cast<int>(c);
    const int p = m.coordinate_index(mirror_name(m.coordinates[c].name));
    if (p >= 0) {
      s.kind[c] = Symmetry::kSwap;
      s.partner[c] = p;
      continue;
    }
    if (m.coordinates[c].name == forward) {
      s.kind[c] = Symmetry::kForward;
      continue;
    }
    const std::vector<Vec3> plus = origins(c, 0.3), minus = origins(c, -0.3);
    const double tol = 1e-9 + 10 * asym0;
    if (mirror_gap(plus, plus) <= tol)
      s.kind[c] = Symmetry::kSame;
    else if (mirror_gap(plus, minus) <= tol)
      s.kind[c] = Symmetry::kOpposite;
    else
      throw std::invalid_argument(m.file + ": coordinate " + m.coordinates[c].name +
                                  " moves the body neither symmetrically nor as a mirror image "
                                  "(no half-cycle symmetry rule applies)");
  }
  for (const Muscle& mu : m.muscles) {
    const int p = m.muscle_index(mirror_name(mu.name));
    s.muscle_partner.push_back(p >= 0 ? p : static_cast<int>(s.muscle_partner.size()));
  }
  for (const CoordinateActuator& a : m.actuators) {
    const int pc = s.partner[a.coordinate];
    int pa = static_cast<int>(s.actuator_partner.size());
    for (std::size_t k = 0; k < m.actuators.size(); ++k)
      if (m.actuators[k].coordinate == pc) pa = static_cast<int>(k);
    s.actuator_partner.push_back(pa);
  }
  return s;
}

}  // namespace footbench
