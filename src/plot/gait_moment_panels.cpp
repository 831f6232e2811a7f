#include "plot/gait_moment_panels.hpp"

namespace footbench::plot {

std::vector<CyclePanel> joint_moment_power_panels(const Model& m, const GaitAnalysis& a, const Eigen::MatrixXd& qdot,
                                                  const std::vector<double>& percent,
                                                  const std::vector<std::string>& joints) {
  std::vector<CyclePanel> moments, powers;
  const double mass = a.body_mass_kg > 0 ? a.body_mass_kg : 1.0;
  const char* side_name[2] = {"right", "left"};
  for (const std::string& joint : joints) {
    CyclePanel mp{joint + " moment", "moment (N m/kg)", {}}, pp{joint + " power", "power (W/kg)", {}};
    bool any = false, all_locked = true;
    for (int f = 0; f < 2; ++f) {
      const int c = m.coordinate_index(joint + (f == 0 ? "_r" : "_l"));
      if (c < 0) continue;
      any = true;
      all_locked = all_locked && m.coordinates[static_cast<std::size_t>(c)].locked;
      CycleCurve cm{side_name[f], percent, {}, f, f == 0 ? 1 : 2}, cp = cm;
      for (std::size_t i = 0; i < a.samples.size() && i < percent.size(); ++i) {
        const double tau = a.samples[i].tau_id[static_cast<std::size_t>(c)];
        cm.y.push_back(tau / mass);
        cp.y.push_back(tau * qdot(static_cast<Eigen::Index>(i), c) / mass);
      }
      cm.percent.resize(cm.y.size());
      cp.percent.resize(cp.y.size());
      mp.curves.push_back(cm);
      pp.curves.push_back(cp);
    }
    if (!any) continue;
    mp.held_fixed = pp.held_fixed = all_locked;
    moments.push_back(mp);
    powers.push_back(pp);
  }
  moments.insert(moments.end(), powers.begin(), powers.end());
  return moments;
}

}  // namespace footbench::plot
