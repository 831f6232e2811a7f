// The paper's per-case quantities (gait/gait_metrics.hpp) of a decoded prediction: its full cycle,
// tendon forces, activations and analysis (footbench gait predict's report.json "gait_quantities").
#pragma once

#include <nlohmann/json.hpp>

#include "predict/gait_prediction.hpp"

namespace footbench {

nlohmann::json gait_prediction_quantities(const GaitPrediction& p);

}  // namespace footbench
