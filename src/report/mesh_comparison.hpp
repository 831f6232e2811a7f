// How much a gait prediction depends on its mesh: the quantities of one case's solution at the
// study's mesh beside the same case solved at another mesh (e.g. nominal_4seg at 50 and at 100
// intervals, the paper's size), read from the two solutions' report.json. A quantity missing from
// either report is left out of the table, not shown as zero.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace footbench {

struct MeshDifference {
  std::string key;       // the report.json key, with its unit, e.g. "stride_time_s"
  std::string label;     // what a reader sees, e.g. "stride time (s)"
  double study = 0;      // at the study's mesh
  double other = 0;      // at the other mesh
  double difference = 0; // study - other, in the quantity's unit
  double relative = 0;   // difference / |other| (0 if other is 0)
};

struct MeshComparison {
  std::string case_name;
  int study_mesh = 0, other_mesh = 0;
  std::string other_source;     // where the other solution's report was read
  std::string other_revision;   // its git revision, as recorded
  std::vector<MeshDifference> rows;
};

// Throws InputError naming `other_source` when the other report is of another case, of the same
// mesh, or not converged, and naming "the study's <case>" when the study's report is not converged.
MeshComparison compare_meshes(const nlohmann::json& study_report, const nlohmann::json& other_report,
                              const std::string& other_source);

// A solution's report.json: `path` is the solution's folder or its report.json. Throws InputError
// naming the file for a missing or unreadable file, or one that is not a JSON object.
nlohmann::json read_solution_report(const std::filesystem::path& path);

nlohmann::json mesh_comparison_json(const MeshComparison& c);
// A markdown section (heading, one sentence, the table).
std::string mesh_comparison_markdown(const nlohmann::json& c);

}  // namespace footbench
