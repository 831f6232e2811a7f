#include "predict/gait_quantities.hpp"

#include "gait/gait_metrics.hpp"

namespace footbench {

nlohmann::json gait_prediction_quantities(const GaitPrediction& p) {
  GaitMetricsInput in;
  in.model = p.model.get();
  in.time = &p.cycle.time;
  in.q = &p.cycle.q;
  in.qdot = &p.cycle.qdot;
  in.tendon_force_norm = &p.cycle.fT;
  in.activation = &p.cycle.a;
  in.analysis = &p.analysis;
  in.stride_time_s = p.cycle.stride_time_s;
  in.stride_length_m = p.cycle.stride_length_m;
  in.cost_of_transport_J_per_kg_m = p.cost_of_transport;
  return gait_quantities(in);
}

}  // namespace footbench
