#include "report/mesh_comparison.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "io/input_error.hpp"
#include "util/number_text.hpp"

namespace footbench {
namespace {

using json = nlohmann::json;

struct Quantity {
  const char* key;
  const char* label;
};

// The scalars of a prediction's report.json that describe the gait (not the solver).
constexpr Quantity kQuantities[] = {
    {"objective", "objective (per metre walked)"},
    {"cost_of_transport_J_per_kg_m", "cost of transport (J/(kg m))"},
    {"stride_time_s", "stride time (s)"},
    {"stride_length_m", "stride length (m)"},
    {"cadence_steps_per_min", "cadence (steps/min)"},
    {"stance_percent_r", "right stance (% of cycle)"},
    {"peak_ankle_dorsiflexion_stance_deg", "peak ankle dorsiflexion in stance (deg)"},
    {"peak_mtp_extension_deg", "peak MTP extension (deg)"},
    {"midtarsal_range_deg", "midtarsal range (deg)"},
    {"peak_ankle_power_W_per_kg", "peak ankle power (W/kg)"},
    {"peak_plantar_fascia_force_N", "peak plantar fascia force (N)"},
    {"mean_vertical_grf_bw", "mean vertical GRF (body weights)"},
};

bool is_converged(const json& r) {
  if (!r.is_object()) return false;
  const auto it = r.find("converged");
  return it != r.end() && it->is_boolean() && it->get<bool>();
}

int mesh_of(const json& r) {
  const auto it = r.find("mesh_intervals");
  return it != r.end() && it->is_number_integer() ? it->get<int>() : 0;
}

std::string text_of(const json& r, const char* key) {
  const auto it = r.find(key);
  return it != r.end() && it->is_string() ? it->get<std::string>() : std::string();
}

}  // namespace

MeshComparison compare_meshes(const json& study_report, const json& other_report, const std::string& other_source) {
  const std::string name = text_of(study_report, "case");
  if (!is_converged(study_report))
    throw InputError("the study's " + (name.empty() ? std::string("case") : name), "converged", "false",
                     "a mesh comparison needs the study's solution converged");
  const std::string other_name = text_of(other_report, "case");
  if (other_name != name)
    throw InputError(other_source, "case", other_name.empty() ? "(none)" : other_name,
                     "must be the study's case " + name);
  if (!is_converged(other_report))
    throw InputError(other_source, "converged", "false", "a mesh comparison needs a converged solution");
  MeshComparison c;
  c.case_name = name;
  c.study_mesh = mesh_of(study_report);
  c.other_mesh = mesh_of(other_report);
  if (c.other_mesh <= 0 || c.other_mesh == c.study_mesh)
    throw InputError(other_source, "mesh_intervals", std::to_string(c.other_mesh),
                     "must be a mesh other than the study's " + std::to_string(c.study_mesh));
  c.other_source = other_source;
  c.other_revision = text_of(other_report, "git_revision");
  for (const Quantity& q : kQuantities) {
    const auto a = study_report.find(q.key), b = other_report.find(q.key);
    if (a == study_report.end() || b == other_report.end() || !a->is_number() || !b->is_number()) continue;
    MeshDifference d;
    d.key = q.key;
    d.label = q.label;
    d.study = a->get<double>();
    d.other = b->get<double>();
    if (!std::isfinite(d.study) || !std::isfinite(d.other)) continue;
    d.difference = d.study - d.other;
    d.relative = d.other != 0 ? d.difference / std::abs(d.other) : 0.0;
    c.rows.push_back(d);
  }
  return c;
}

json read_solution_report(const std::filesystem::path& path) {
  const std::filesystem::path file =
      std::filesystem::is_directory(path) ? path / "report.json" : path;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw InputError(file.string(), "file", file.string(), "must be a solution's report.json (or its folder)");
  std::ifstream in(file);
  if (!in) throw InputError(file.string(), "file", file.string(), "cannot be read");
  json r;
  try {
    r = json::parse(in);
  } catch (const json::exception& e) {
    throw InputError(file.string(), "json", e.what(), "must be a JSON report of footbench gait predict");
  }
  if (!r.is_object()) throw InputError(file.string(), "json", r.type_name(), "must be a JSON object");
  return r;
}

json mesh_comparison_json(const MeshComparison& c) {
  json rows = json::array();
  for (const MeshDifference& d : c.rows)
    rows.push_back({{"quantity", d.key},
                    {"label", d.label},
                    {"study_mesh", d.study},
                    {"other_mesh", d.other},
                    {"difference", d.difference},
                    {"relative", d.relative}});
  return {{"case", c.case_name},       {"study_mesh_intervals", c.study_mesh},
          {"other_mesh_intervals", c.other_mesh}, {"other_source", c.other_source},
          {"other_git_revision", c.other_revision}, {"quantities", rows}};
}

std::string mesh_comparison_markdown(const json& c) {
  std::ostringstream s;
  const int a = c["study_mesh_intervals"].get<int>(), b = c["other_mesh_intervals"].get<int>();
  s << "## Mesh: " << c["case"].get<std::string>() << " at " << a << " and " << b << " intervals\n\n"
    << "The study's solution at " << a << " mesh intervals beside the same case solved at " << b
    << " (" << c["other_source"].get<std::string>();
  if (!c["other_git_revision"].get<std::string>().empty())
    s << ", revision " << c["other_git_revision"].get<std::string>();
  s << "); the difference is " << a << " minus " << b << ".\n\n"
    << "| quantity | " << a << " intervals | " << b << " intervals | difference | relative (%) |\n"
    << "|---|---|---|---|---|\n";
  for (const json& d : c["quantities"])
    s << "| " << d["label"].get<std::string>() << " | " << fixed_text(d["study_mesh"].get<double>(), 3) << " | "
      << fixed_text(d["other_mesh"].get<double>(), 3) << " | " << fixed_text(d["difference"].get<double>(), 3)
      << " | " << fixed_text(100 * d["relative"].get<double>(), 2) << " |\n";
  s << "\n";
  return s.str();
}

}  // namespace footbench
