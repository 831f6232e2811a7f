// The files of `footbench gait predict` (predict/gait_prediction.hpp), in DIR:
//   gait.mot           the full cycle from right initial contact at every mesh point and at the
//                      two Radau collocation points inside each interval (3 rows per interval;
//                      the third point is the next mesh point): time, every coordinate
//                      (inDegrees=yes: rotations in degrees, translations in m), then
//                      <muscle>/activation (so that OpenSim's GUI colours the muscles);
//   opensim_id_setup.xml  OpenSim's InverseDynamicsTool setup for gait.mot and
//                      grf_external_loads.xml with the .osim the model was imported from
//                      (report/opensim_export.hpp; docs/opensim-export.md);
//   grf.mot, grf_external_loads.xml, contact.sto, id.sto, passive.sto   as gait analyze
//                      (report/gait_analysis_report.hpp);
//   activations.sto    <muscle>/activation, <muscle>/excitation [1], <actuator>/activation [1];
//   tendon_forces.sto  <muscle>/tendon_force_norm [1], <muscle>/tendon_force_N;
//   metabolics.sto     <muscle>/metabolic_rate_W, total_metabolic_rate_W (with basal 1.2 W/kg);
//   powers.sto         <coordinate>_moment [N m] (or _force [N]) and <coordinate>_power_W;
//   solution.iterate   the solution's NLP variables (a warm start: --guess DIR);
//   report.json, report.md, manifest.json.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "predict/gait_prediction.hpp"

namespace footbench {

// The cycle at every collocation point (gait.mot's rows): times, q (SI) and muscle activations,
// from the half cycle's mesh and collocation values, mirrored into the second half and started
// where `cycle` starts (GaitCycle::shifted_by). Row 3 i is the cycle's row i.
struct CollocationCycle {
  Eigen::VectorXd time;
  Eigen::MatrixXd q, a;
};
CollocationCycle collocation_cycle(const GaitOcp& ocp, const GaitTrajectories& half, const GaitCycle& cycle);

// report.json's content (docs/gait.md; the keys listed in docs/gait-predict.md).
// The case as run is p.gait_case (its command-line edits and --law texts included); `run` gives
// the command line, the threads and a coarser stage that started the solve.
nlohmann::json gait_prediction_json(const GaitPrediction& p, const GaitRun& run);
std::string gait_prediction_markdown(const nlohmann::json& report);

// Writes every file above into `dir` (which must exist); returns report.json's content.
nlohmann::json write_gait_prediction(const std::filesystem::path& dir, const GaitPrediction& p,
                                     const GaitRun& run);

}  // namespace footbench
