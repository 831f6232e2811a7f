#include "report/gait_analysis_report.hpp"

#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "io/sha256.hpp"
#include "io/storage.hpp"
#include "report/git_revision.hpp"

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

void write_grf(const std::filesystem::path& dir, const GaitAnalysis& a) {
  std::vector<std::string> labels{"time"};
  for (const char* s : kSide) {
    for (const char* c : {"vx", "vy", "vz", "px", "py", "pz"})
      labels.push_back(std::string("ground_force_") + s + "_" + c);
    for (const char* c : {"x", "y", "z"}) labels.push_back(std::string("ground_torque_") + s + "_" + c);
  }
  std::vector<std::vector<double>> rows;
  for (const GaitSample& g : a.samples) {
    std::vector<double> r{g.time};
    for (const FootLoad& f : g.feet) {
      for (int k = 0; k < 3; ++k) r.push_back(f.force[k]);
      for (int k = 0; k < 3; ++k) r.push_back(f.cop[k]);
      for (int k = 0; k < 3; ++k) r.push_back(f.free_torque[k]);
    }
    rows.push_back(r);
  }
  write_storage(dir / "grf.mot", table("grf", labels, rows));
  // OpenSim ExternalLoads applying the two feet's loads to the calcanei, expressed in ground.
  std::ofstream x(dir / "grf_external_loads.xml");
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n"
    << "<OpenSimDocument Version=\"40000\">\n"
    << "\t<ExternalLoads name=\"footbench_grf\">\n\t\t<objects>\n";
  for (const char* s : kSide)
    x << "\t\t\t<ExternalForce name=\"ground_reaction_" << s << "\">\n"
      << "\t\t\t\t<applied_to_body>calcn_" << s << "</applied_to_body>\n"
      << "\t\t\t\t<force_expressed_in_body>ground</force_expressed_in_body>\n"
      << "\t\t\t\t<point_expressed_in_body>ground</point_expressed_in_body>\n"
      << "\t\t\t\t<force_identifier>ground_force_" << s << "_v</force_identifier>\n"
      << "\t\t\t\t<point_identifier>ground_force_" << s << "_p</point_identifier>\n"
      << "\t\t\t\t<torque_identifier>ground_torque_" << s << "_</torque_identifier>\n"
      << "\t\t\t\t<data_source_name>grf.mot</data_source_name>\n"
      << "\t\t\t</ExternalForce>\n";
  x << "\t\t</objects>\n\t\t<datafile>grf.mot</datafile>\n\t</ExternalLoads>\n</OpenSimDocument>\n";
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
            {"peak_plantar_fascia_force_N", a.peak_plantar_fascia_force_N},
            {"periodic", t.periodic},
            {"differentiation", t.method},
            {"filter_cutoff_hz", run.options.filter_cutoff_hz},
            {"unused_columns", t.unused_columns},
            {"coordinates_held_at_default", t.held_at_default},
            {"git_revision", git_revision()}};
  if (t.periodic) j["period_s"] = t.period_s;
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
    << "| peak plantar fascia force | " << fixed(r["peak_plantar_fascia_force_N"].get<double>(), 1)
    << " N |\n\n"
    << "Stance: " << r["stance_threshold_rule"].get<std::string>() << ".\n\n"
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
  return s.str();
}

void write_gait_analysis_tables(const std::filesystem::path& dir, const Model& m,
                                const GaitAnalysis& a) {
  std::filesystem::create_directories(dir);
  write_grf(dir, a);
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
                         {"model_sha256", sha256_file(run.model_file)},
                         {"model_overrides", run.model_overrides},
                         {"trajectory_file", run.trajectory_file.string()},
                         {"trajectory_sha256", sha256_file(run.trajectory_file)},
                         {"filter_cutoff_hz", run.options.filter_cutoff_hz},
                         {"hold_missing_at_default", run.options.hold_missing_at_default},
                         {"periodic", t.periodic},
                         {"finished_utc", stamp}};
  std::ofstream(run.out_dir / "manifest.json") << manifest.dump(2) << "\n";
  return report;
}

}  // namespace footbench
