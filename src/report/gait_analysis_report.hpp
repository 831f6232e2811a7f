// The files of `footbench gait analyze` (gait/analysis.hpp), in DIR:
//   grf.mot       per foot: force, centre of pressure, free torque, in OpenSim's external-loads
//                 layout and column names (ground_force_r_vx ... ground_torque_l_z), then per
//                 contact sphere its force and point (<sphere>_force_vx ... _force_pz), plus
//                 grf_external_loads.xml applying each sphere's force to the sphere's body
//                 (report/opensim_export.hpp, docs/opensim-export.md);
//   contact.sto   every sphere's force on the foot (N) and indentation (m);
//   id.sto        the net generalized force per coordinate, named as OpenSim's inverse dynamics
//                 names them (<coordinate>_moment [N m], <coordinate>_force [N]);
//   passive.sto   plantar fascia and ligament forces [N] and strains [1], coordinate moments
//                 (limit torques, springs, dampers) [N m];
//   report.md, report.json   the summary (body weight, mean vertical GRF, stance per foot with
//                 the threshold used, pelvis residuals, peak fascia force, how the trajectory was
//                 filtered and differentiated, the ground offset applied), the load checks
//                 (gait/load_checks.hpp) and "complete" / "shortfalls" as every verb's report;
//   manifest.json provenance (model and trajectory hashes, settings, git revision).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gait/analysis.hpp"
#include "gait/load_checks.hpp"
#include "gait/trajectory.hpp"

namespace footbench {

struct GaitAnalysisRun {
  std::filesystem::path model_file, trajectory_file, out_dir;
  std::vector<std::string> model_overrides;
  TrajectoryOptions options;
  std::string command_line;
  std::string filter_setting;               // the --filter given: "auto", "none" or a cutoff in Hz
  std::optional<double> ground_offset_m;    // added to the pelvis height (--ground-offset)
  bool ground_offset_fitted = false;        // by --ground-offset auto
  std::vector<LoadCheck> load_checks;       // gait/load_checks.hpp
  Shortfalls shortfalls;                    // the failed checks (report.json "shortfalls")
};

// The summary as JSON (report.json).
nlohmann::json gait_analysis_json(const Model& model, const CoordinateTrajectory& trajectory,
                                  const GaitAnalysis& analysis, const GaitAnalysisRun& run);
// report.md text.
std::string gait_analysis_markdown(const nlohmann::json& report);

// The tables alone (grf.mot, grf_external_loads.xml, contact.sto, id.sto, passive.sto), into
// `dir` (gait predict writes them for its predicted cycle).
void write_gait_analysis_tables(const std::filesystem::path& dir, const Model& model,
                                const GaitAnalysis& analysis);

// Writes every file above into run.out_dir (created if needed); returns report.json's content.
nlohmann::json write_gait_analysis(const Model& model, const CoordinateTrajectory& trajectory,
                                   const GaitAnalysis& analysis, const GaitAnalysisRun& run);

}  // namespace footbench
