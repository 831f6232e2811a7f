#include "report/gait_analysis_report.hpp"

#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "io/sha256.hpp"
#include "io/storage.hpp"
#include "report/opensim_export.hpp"
#include "util/git_revision.hpp"

namespace footbench {
namespace {

using nlohmann::json;

// A storage table with time and the given columns (rows x columns, time first).
StorageTable table(const std::string& name, const std::vector<std::string>& labels,
                   const std::vector<std::vector<double>>& rows) {
  StorageTable t;
  t.name = name;
  t.in_degrees = false;
  t.columns = labels;
  t.data.resize(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(labels.size()));
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t k = 0; k < labels.size(); ++k)
      t.data(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = rows[i][k];
  return t;
}

const char* kSide[2] = {"r", "l"};

// grf.mot: per foot (force, COP, free torque: OpenSim's usual external-loads columns, for
// plots and for comparison with measured data), then per contact sphere its force and the point
// where footbench applies it (report/opensim_export.hpp), which grf_external_loads.xml applies to
// the sphere's body.
void write_grf(const std::filesystem::path& dir, const Model& m, const GaitAnalysis& a) {
  std::vector<std::string> labels{"time"};
  for (const char* s : kSide) {
    for (const char* c : {"vx", "vy", "vz", "px", "py", "pz"})
      labels.push_back(std::string("ground_force_") + s + "_" + c);
    for (const char* c : {"x", "y", "z"}) labels.push_back(std::string("ground_torque_") + s + "_" + c);
  }
  for (const ContactSphere& s : m.contact_spheres) {
    for (const char* c : {"x", "y", "z"}) labels.push_back(sphere_force_identifier(s) + c);
    for (const char* c : {"x", "y", "z"}) labels.push_back(sphere_point_identifier(s) + c);
  }
  std::vector<std::vector<double>> rows;
  for (const GaitSample& g : a.samples) {
    std::vector<double> r{g.time};
    for (const FootLoad& f : g.feet) {
      for (int k = 0; k < 3; ++k) r.push_back(f.force[k]);
      for (int k = 0; k < 3; ++k) r.push_back(f.cop[k]);
      for (int k = 0; k < 3; ++k) r.push_back(f.free_torque[k]);
    }
    for (std::size_t k = 0; k < m.contact_spheres.size(); ++k) {
      for (int c = 0; c < 3; ++c) r.push_back(g.sphere_force[k][c]);
      for (int c = 0; c < 3; ++c) r.push_back(g.sphere_point[k][c]);
    }
    rows.push_back(r);
  }
  StorageTable t = table("grf", labels, rows);
  t.description.push_back("units: N (force, on the foot), m (points), N m (torque); ground frame; "
                          "<sphere>_force_v* and _p* are what grf_external_loads.xml applies");
  write_storage(dir / "grf.mot", t);
  std::ofstream x(dir / "grf_external_loads.xml");
  x << sphere_external_loads_xml(m, "grf.mot");
  if (!x) throw std::runtime_error("cannot write " + (dir / "grf_external_loads.xml").string());
}

void write_contact(const std::filesystem::path& dir, const Model& m, const GaitAnalysis& a) {
  std::vector<std::string> labels{"time"};
  for (const ContactSphere& s : m.contact_spheres) {
    for (const char* c : {"vx", "vy", "vz"}) labels.push_back(s.name + "_force_" + c + "_N");
    labels.push_back(s.name + "_indentation_m");
  }
  std::vector<std::vector<double>> rows;
  for (const GaitSample& g : a.samples) {
    std::vector<double> r{g.time};
    for (std::size_t k = 0; k < m.contact_spheres.size(); ++k) {
      for (int c = 0; c < 3; ++c) r.push_back(g.sphere_force[k][c]);
      r.push_back(g.sphere_indentation[k]);
    }
    rows.push_back(r);
  }
  write_storage(dir / "contact.sto", table("contact", labels, rows));
}

void write_id(const std::filesystem::path& dir, const Model& m, const GaitAnalysis& a) {
  std::vector<std::string> labels{"time"};
  for (const Coordinate& c : m.coordinates) labels.push_back(c.name + (c.is_translation ? "_force" : "_moment"));
  std::vector<std::vector<double>> rows;
  for (const GaitSample& g : a.samples) {
    std::vector<double> r{g.time};
    r.insert(r.end(), g.tau_id.begin(), g.tau_id.end());
    rows.push_back(r);
  }
  StorageTable t = table("Inverse Dynamics Generalized Forces", labels, rows);
  t.description.push_back("units: N m for rotational coordinates (_moment), N for translations (_force)");
  write_storage(dir / "id.sto", t);
}

void write_passive(const std::filesystem::path& dir, const Model& m, const GaitAnalysis& a) {
  std::vector<std::string> labels{"time"};
  for (const PathForceElement& e : m.plantar_fasciae) {
    labels.push_back(e.name + "_force_N");
    labels.push_back(e.name + "_strain_1");
  }
  for (const PathForceElement& e : m.ligaments) {
    labels.push_back(e.name + "_force_N");
    labels.push_back(e.name + "_strain_1");
  }
  for (const CoordinateMoment& cm : m.coordinate_moments)
    labels.push_back(cm.name + (m.coordinates[cm.coordinate].is_translation ? "_N" : "_Nm"));
  std::vector<std::vector<double>> rows;
  for (const GaitSample& g : a.samples) {
    std::vector<double> r{g.time};
    for (std::size_t k = 0; k < g.fascia_force.size(); ++k) {
      r.push_back(g.fascia_force[k]);
      r.push_back(g.fascia_strain[k]);
    }
    for (std::size_t k = 0; k < g.ligament_force.size(); ++k) {
      r.push_back(g.ligament_force[k]);
      r.push_back(g.ligament_strain[k]);
    }
    r.insert(r.end(), g.coordinate_moment.begin(), g.coordinate_moment.end());
    rows.push_back(r);
  }
  write_storage(dir / "passive.sto", table("passive", labels, rows));
}

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

}  // namespace

json gait_analysis_json(const Model& m, const CoordinateTrajectory& t, const GaitAnalysis& a,
                        const GaitAnalysisRun& run) {
  json j = {{"model", run.model_file.string()},
            {"trajectory", run.trajectory_file.string()},
            {"samples", a.samples.size()},
            {"duration_s", t.time.size() > 1 ? t.time[t.time.size() - 1] - t.time[0] : 0.0},
            {"body_mass_kg", a.body_mass_kg},
            {"body_weight_N", a.body_weight_N},
            {"mean_vertical_grf_N", a.mean_vertical_grf_N},
            {"mean_vertical_grf_bw", a.mean_vertical_grf_N / a.body_weight_N},
            {"stance_threshold_N", a.stance_threshold_N},
            {"stance_threshold_rule",
             "vertical GRF > body mass / 3 (in N, PredSim getStancePhaseSimulation.m), raised by 1 N "
             "while no sample of either foot is below it"},
            {"stance_threshold_capped", a.threshold_capped},
            {"stance_percent_r", a.stance_percent[0]},
            {"stance_percent_l", a.stance_percent[1]},
            {"pelvis_residual_rms_N", a.pelvis_residual_rms_N},
            {"pelvis_residual_moment_rms_Nm", a.pelvis_residual_moment_rms_Nm},
            {"peak_plantar_fascia_force_N", m.plantar_fasciae.empty() ? json(nullptr)
                                                                        : json(a.peak_plantar_fascia_force_N)},
            {"periodic", t.periodic},
            {"differentiation", t.method},
            {"filter", run.filter_setting},
            {"sample_rate_hz", t.sample_rate_hz},
            {"unused_columns", t.unused_columns},
            {"coordinates_held_at_default", t.held_at_default},
            {"git_revision", git_revision()}};
  if (t.periodic) j["period_s"] = t.period_s;
  json cutoffs = json::object();
  for (std::size_t c = 0; c < t.filter_cutoff_hz.size() && c < m.coordinates.size(); ++c)
    cutoffs[m.coordinates[c].name] = t.filter_cutoff_hz[c];
  j["filter_cutoff_hz"] = cutoffs;  // per coordinate, 0: not filtered
  j["ground_offset_m"] = run.ground_offset_m ? json(*run.ground_offset_m) : json(nullptr);
  j["ground_offset_fitted"] = run.ground_offset_fitted;
  json checks = json::array();
  for (const LoadCheck& c : run.load_checks)
    checks.push_back({{"name", c.name}, {"value", c.value}, {"limit", c.limit}, {"unit", c.unit},
                      {"rule", c.rule}, {"applies", c.applies}, {"passed", c.passed}});
  j["load_checks"] = checks;
  j["complete"] = run.shortfalls.empty();
  json shortfalls = json::array();
  for (const Shortfall& s : run.shortfalls) shortfalls.push_back({{"item", s.item}, {"reason", s.reason}});
  j["shortfalls"] = shortfalls;
  json fasciae = json::array();
  for (std::size_t k = 0; k < m.plantar_fasciae.size(); ++k) {
    double peak = 0, peak_strain = -HUGE_VAL;
    for (const GaitSample& g : a.samples) {
      peak = std::max(peak, g.fascia_force[k]);
      peak_strain = std::max(peak_strain, g.fascia_strain[k]);
    }
    fasciae.push_back({{"name", m.plantar_fasciae[k].name}, {"peak_force_N", peak},
                       {"peak_strain_1", peak_strain}});
  }
  j["plantar_fasciae"] = fasciae;
  return j;
}

std::string gait_analysis_markdown(const json& r) {
  std::ostringstream s;
  s << "# footbench gait analyze\n\n"
    << "Trajectory `" << r["trajectory"].get<std::string>() << "` (" << r["samples"].get<int>()
    << " samples, " << fixed(r["duration_s"].get<double>(), 3) << " s), model `"
    << r["model"].get<std::string>() << "`.\n\n"
    << "| quantity | value |\n|---|---|\n"
    << "| body weight | " << fixed(r["body_weight_N"].get<double>(), 1) << " N |\n"
    << "| mean vertical GRF (both feet) | " << fixed(r["mean_vertical_grf_N"].get<double>(), 1)
    << " N (" << fixed(r["mean_vertical_grf_bw"].get<double>(), 3) << " BW) |\n"
    << "| stance, right / left | " << fixed(r["stance_percent_r"].get<double>(), 1) << " % / "
    << fixed(r["stance_percent_l"].get<double>(), 1) << " % |\n"
    << "| stance threshold | " << fixed(r["stance_threshold_N"].get<double>(), 2) << " N |\n"
    << "| pelvis residual force, RMS | " << fixed(r["pelvis_residual_rms_N"].get<double>(), 1) << " N |\n"
    << "| pelvis residual moment, RMS | "
    << fixed(r["pelvis_residual_moment_rms_Nm"].get<double>(), 1) << " N m |\n"
    << "| peak plantar fascia force | "
    << (r["peak_plantar_fascia_force_N"].is_null() ? std::string("(no plantar fascia)")
                                                     : fixed(r["peak_plantar_fascia_force_N"].get<double>(), 1) + " N")
    << " |\n";
  if (!r["ground_offset_m"].is_null())
    s << "| pelvis height offset" << (r["ground_offset_fitted"].get<bool>() ? " (fitted: mean vertical GRF = BW)" : "")
      << " | " << fixed(1000 * r["ground_offset_m"].get<double>(), 1) << " mm |\n";
  s << "\n";
  if (r.contains("load_checks") && !r["load_checks"].empty()) {
    s << "Load checks (gait/load_checks.hpp: a failed check means the loads cannot be trusted):\n\n"
      << "| check | value | limit | result |\n|---|---|---|---|\n";
    for (const auto& c : r["load_checks"])
      s << "| " << c["rule"].get<std::string>() << " | " << fixed(c["value"].get<double>(), 3) << " "
        << c["unit"].get<std::string>() << " | " << fixed(c["limit"].get<double>(), 3) << " "
        << c["unit"].get<std::string>() << " | "
        << (!c["applies"].get<bool>() ? "not applicable" : c["passed"].get<bool>() ? "pass" : "**FAIL**") << " |\n";
    s << "\n";
  }
  s << "Stance: " << r["stance_threshold_rule"].get<std::string>() << ".\n\n"
    << "Differentiation: " << r["differentiation"].get<std::string>() << ".\n\n"
    << "The six pelvis rows of `id.sto` are the residuals of the trajectory: a measured trajectory "
       "is not dynamically consistent with the model, so they need not vanish.\n";
  if (!r["unused_columns"].empty()) {
    s << "\nColumns not used (no such coordinate):";
    for (const auto& c : r["unused_columns"]) s << " `" << c.get<std::string>() << "`";
    s << ".\n";
  }
  if (!r["coordinates_held_at_default"].empty()) {
    s << "\nCoordinates not in the file, held at their defaults:";
    for (const auto& c : r["coordinates_held_at_default"]) s << " `" << c.get<std::string>() << "`";
    s << ".\n";
  }
  if (r.contains("shortfalls") && !r["shortfalls"].empty()) {
    s << "\n**Incomplete** (exit status 3): the loads of this trajectory cannot be trusted.\n\n";
    for (const auto& f : r["shortfalls"])
      s << "- " << f["item"].get<std::string>() << ": " << f["reason"].get<std::string>() << "\n";
  }
  return s.str();
}

void write_gait_analysis_tables(const std::filesystem::path& dir, const Model& m,
                                const GaitAnalysis& a) {
  std::filesystem::create_directories(dir);
  write_grf(dir, m, a);
  write_contact(dir, m, a);
  write_id(dir, m, a);
  write_passive(dir, m, a);
}

json write_gait_analysis(const Model& m, const CoordinateTrajectory& t, const GaitAnalysis& a,
                         const GaitAnalysisRun& run) {
  write_gait_analysis_tables(run.out_dir, m, a);
  const json report = gait_analysis_json(m, t, a, run);
  std::ofstream(run.out_dir / "report.json") << report.dump(2) << "\n";
  std::ofstream(run.out_dir / "report.md") << gait_analysis_markdown(report);
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  const json manifest = {{"footbench_version", "0.1.0"},
                         {"git_revision", git_revision()},
                         {"command", run.command_line},
                         {"model_file", run.model_file.string()},
                         {"model_sha256", m.file_sha256},  // of the bytes the model was loaded from
                         {"model_overrides", run.model_overrides},
                         {"trajectory_file", run.trajectory_file.string()},
                         {"trajectory_sha256", sha256_file(run.trajectory_file)},
                         {"filter", run.filter_setting},
                         {"ground_offset_m", run.ground_offset_m ? json(*run.ground_offset_m) : json(nullptr)},
                         {"hold_missing_at_default", run.options.hold_missing_at_default},
                         {"periodic", t.periodic},
                         {"finished_utc", stamp}};
  std::ofstream(run.out_dir / "manifest.json") << manifest.dump(2) << "\n";
  return report;
}

}  // namespace footbench
