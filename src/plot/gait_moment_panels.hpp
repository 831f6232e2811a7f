// Joint moment and power panels for the gait-cycle figures (gait_plot.hpp): per joint, the net
// moment from inverse dynamics (id.sto's <coordinate>_moment) and its power (moment times the
// coordinate's speed, powers.sto's <coordinate>_power_W), both per kg of body mass, right and left
// foot as the figures draw them. A locked coordinate's panels say "held fixed".
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "gait/analysis.hpp"
#include "model/model.hpp"
#include "plot/gait_plot.hpp"

namespace footbench::plot {

// `joints`: coordinate names without the side suffix (e.g. "ankle_angle"); a joint the model lacks
// is left out. `qdot`: rows x model coordinates, the rows of `analysis`; `percent`: those rows in %
// of the cycle. Panels in the order: each joint's moment, then each joint's power.
std::vector<CyclePanel> joint_moment_power_panels(const Model& model, const GaitAnalysis& analysis,
                                                  const Eigen::MatrixXd& qdot, const std::vector<double>& percent,
                                                  const std::vector<std::string>& joints = {"ankle_angle", "mtj_angle",
                                                                                            "mtp_angle"});

}  // namespace footbench::plot
