#include "report/report.hpp"
#include "util/git_revision.hpp"
#include "util/number_text.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <sstream>

#include "io/input_error.hpp"
#include "io/output_dir.hpp"
#include "io/sha256.hpp"
#include "io/toml_reader.hpp"
#include "report/compare.hpp"

namespace footbench {
namespace {

using nlohmann::json;

std::string fmt(double v, int digits = 3) { return fixed_text(v, digits); }

const char* measure_column(Measure m) {
  switch (m) {
    case Measure::kElongation: return "elongation_mm";
    case Measure::kDisplacement: return "displacement_mm";
    case Measure::kCompression: return "compression_norm_1";
  }
  return "";
}

json agreement_json(const LoadingBranchAgreement& a) {
  return {{"overlap_points", a.overlap_points}, {"rms", a.rms}, {"max_abs", a.max_abs},
          {"force_at_max_abs", a.force_at_max_abs}, {"mean", a.mean}, {"force_min", a.force_min},
          {"force_max", a.force_max}, {"force_unit", a.force_unit},
          {"deformation_unit", a.deformation_unit}};
}

json shift_json(const CurveShift& s) {
  return {{"first", s.first}, {"second", s.second}, {"points", s.points},
          {"mean_shift", s.mean_shift}, {"rms_about_mean", s.rms_about_mean},
          {"min_shift", s.min_shift}, {"max_shift", s.max_shift}, {"paper_offset", s.paper_offset},
          {"paper_rmse", s.paper_rmse}, {"force_min", s.force_min}, {"force_max", s.force_max},
          {"force_unit", s.force_unit}, {"deformation_unit", s.deformation_unit}};
}

json ratio_json(const StiffnessRatio& r) {
  return {{"first", r.first}, {"second", r.second}, {"points", r.points},
          {"slope_ratio", r.slope_ratio}, {"secant_ratio", r.secant_ratio},
          {"secant_force", r.secant_force}, {"stiffness_first", r.stiffness_first},
          {"stiffness_second", r.stiffness_second}, {"force_min", r.force_min},
          {"force_max", r.force_max}, {"force_unit", r.force_unit}};
}

// Experimental loading branch of a case in the force unit of the simulated curve.
ForceDeformationCurve experimental_curve(const std::filesystem::path& dir, const std::string& id) {
  return find_loading_reference(dir, id).loading_branch();
}

}  // namespace

ForceDeformationCurve simulated_curve(const ExperimentResult& er, const CaseResult& cr,
                                      const std::string& deformation_column) {
  ForceDeformationCurve c;
  c.name = er.experiment.name + "/" + cr.experiment_case->name;
  const std::string col =
      deformation_column.empty() ? measure_column(er.experiment.measure) : deformation_column;
  const double bw = cr.model->static_test.body_weight();
  for (std::size_t i = 0; i < cr.points.size(); ++i) {
    if (!cr.points[i].converged) continue;
    const OutputRow& r = cr.rows[i];
    double f = 0;
    switch (er.experiment.measure) {
      case Measure::kElongation: f = r.get("force_kN"), c.force_unit = "kN", c.deformation_unit = "mm"; break;
      case Measure::kDisplacement: f = r.get("force_rel_bw"), c.force_unit = "bw", c.deformation_unit = "mm"; break;
      case Measure::kCompression:
        if (cr.points[i].load > er.experiment.compression_max_load_bw * bw) continue;
        f = r.get("force_bw"), c.force_unit = "bw", c.deformation_unit = "1";
        break;
    }
    const double d = r.get(col);
    if (!std::isfinite(d)) continue;
    c.force.push_back(f);
    c.deformation.push_back(d);
  }
  return c;
}

json compare_experiment(const ExperimentResult& er, const std::filesystem::path& reference_dir) {
  json ex = {{"name", er.experiment.name}, {"title", er.experiment.title},
             {"measure", measure_column(er.experiment.measure)}, {"cases", json::array()},
             {"shifts", json::array()}, {"stiffness_ratios", json::array()}};
  for (const CaseResult& cr : er.cases) {
    const ExperimentCase& c = *cr.experiment_case;
    json jc = {{"name", c.name}, {"label", c.label}, {"reference", c.reference},
               {"points", cr.points.size()}, {"converged", cr.converged_count()},
               {"failed", static_cast<int>(cr.points.size()) - cr.converged_count()},
               {"wall_time_ms", cr.wall_time_ms}};
    json failures = json::array();
    for (const PointResult& p : cr.points)
      if (!p.converged) failures.push_back({{"load_N", p.load}, {"status", p.status}});
    jc["failures"] = failures;
    if (c.reference != "none") {
      try {
        const LoadingBranchAgreement a =
            compare_loading_branch(simulated_curve(er, cr), experimental_curve(reference_dir, c.reference));
        jc["agreement"] = agreement_json(a);
      } catch (const std::exception& e) {
        jc["agreement_error"] = e.what();
      }
    }
    ex["cases"].push_back(jc);
  }
  // Yawar: shift of every case relative to its displacement reference case (sim and experiment).
  if (er.experiment.measure == Measure::kDisplacement) {
    for (const CaseResult& cr : er.cases) {
      const ExperimentCase& c = *cr.experiment_case;
      if (c.displacement_reference_case == c.name) continue;
      const CaseResult* ref = er.find_case(c.displacement_reference_case);
      json js = {{"first", ref->experiment_case->name}, {"second", c.name}};
      try {
        MatchedForceOptions o;
        o.sampling = ForceSampling::kFirstCurvePoints;
        js["simulated"] = shift_json(calc_curve_shift(simulated_curve(er, *ref), simulated_curve(er, cr), o));
      } catch (const std::exception& e) {
        js["simulated_error"] = e.what();
      }
      if (c.reference != "none" && ref->experiment_case->reference != "none") {
        try {
          js["experimental"] = shift_json(calc_curve_shift(
              experimental_curve(reference_dir, ref->experiment_case->reference),
              experimental_curve(reference_dir, c.reference)));
        } catch (const std::exception& e) {
          js["experimental_error"] = e.what();
        }
      }
      ex["shifts"].push_back(js);
    }
  }
  // Welte: stiffness ratio of the lowest vs the highest toe angle in each normalisation group.
  if (er.experiment.measure == Measure::kCompression) {
    std::map<std::string, std::vector<const CaseResult*>> groups;
    for (const CaseResult& cr : er.cases) groups[cr.experiment_case->normalisation_group].push_back(&cr);
    for (auto& [g, cases] : groups) {
      if (cases.size() < 2) continue;
      std::sort(cases.begin(), cases.end(), [](const CaseResult* a, const CaseResult* b) {
        return a->experiment_case->toe_angle < b->experiment_case->toe_angle;
      });
      const CaseResult* lo = cases.front();
      const CaseResult* hi = cases.back();
      json jr = {{"group", g}, {"first", lo->experiment_case->name}, {"second", hi->experiment_case->name}};
      try {
        jr["simulated"] = ratio_json(calc_stiffness_ratio(simulated_curve(er, *lo), simulated_curve(er, *hi)));
      } catch (const std::exception& e) {
        jr["simulated_error"] = e.what();
      }
      try {
        jr["experimental"] = ratio_json(
            calc_stiffness_ratio(experimental_curve(reference_dir, lo->experiment_case->reference),
                                 experimental_curve(reference_dir, hi->experiment_case->reference)));
      } catch (const std::exception& e) {
        jr["experimental_error"] = e.what();
      }
      ex["stiffness_ratios"].push_back(jr);
    }
  }
  return ex;
}

Shortfalls experiment_shortfalls(const json& ex, const std::string& run) {
  const std::string prefix = (run.empty() ? "" : run + " ") + ex["name"].get<std::string>() + "/";
  Shortfalls s;
  for (const json& c : ex["cases"]) {
    const std::string item = prefix + c["name"].get<std::string>();
    for (const json& f : c["failures"])
      s.push_back({item + " at " + number_text(f["load_N"].get<double>()) + " N", f["status"]});
    if (c.contains("agreement_error"))
      s.push_back({item + " vs " + c["reference"].get<std::string>(), c["agreement_error"]});
  }
  for (const char* kind : {"shifts", "stiffness_ratios"}) {
    const std::string what = std::string(kind) == "shifts" ? "shift" : "stiffness ratio";
    for (const json& j : ex[kind])
      for (const char* side : {"simulated", "experimental"}) {
        const std::string key = std::string(side) + "_error";
        if (j.contains(key))
          s.push_back({prefix + j["second"].get<std::string>() + " vs " + j["first"].get<std::string>() +
                           ", " + side + " " + what,
                       j[key]});
      }
  }
  return s;
}

std::string json_file_text(const json& j) {
  return j.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

json shortfalls_json(const Shortfalls& s) {
  json a = json::array();
  for (const Shortfall& f : s) a.push_back({{"item", f.item}, {"reason", f.reason}});
  return a;
}

std::string report_markdown(const json& report) {
  std::ostringstream md;
  md << "# footbench comparison report\n\n"
     << "Model: `" << report.value("model", "") << "`, git " << report.value("git_revision", "")
     << ". Agreement with the experimental loading branch at matched force "
        "(simulation − experiment; positive: the model deforms more).\n\n";
  for (const json& ex : report["experiments"]) {
    md << "## " << ex["title"].get<std::string>() << "\n\n"
       << "| case | points | failed | reference | overlap | RMS | max |diff| | mean | unit |\n"
       << "|---|---|---|---|---|---|---|---|---|\n";
    for (const json& c : ex["cases"]) {
      md << "| " << c["name"].get<std::string>() << " | " << c["points"] << " | " << c["failed"]
         << " | " << c["reference"].get<std::string>() << " | ";
      if (c.contains("agreement")) {
        const json& a = c["agreement"];
        md << a["overlap_points"] << " | " << fmt(a["rms"]) << " | " << fmt(a["max_abs"]) << " | "
           << fmt(a["mean"]) << " | " << a["deformation_unit"].get<std::string>() << " |\n";
      } else if (c.contains("agreement_error")) {
        md << "error: " << c["agreement_error"].get<std::string>() << " | | | | |\n";
      } else {
        md << "– | | | | |\n";
      }
    }
    for (const json& s : ex["shifts"]) {
      md << "\nShift " << s["second"].get<std::string>() << " vs " << s["first"].get<std::string>()
         << " (mm, at matched force):";
      for (const char* side : {"simulated", "experimental"}) {
        if (s.contains(side))
          md << " " << side << " mean " << fmt(s[side]["mean_shift"]) << ", rms about mean "
             << fmt(s[side]["rms_about_mean"]) << " (paper offset " << fmt(s[side]["paper_offset"])
             << ", rmse " << fmt(s[side]["paper_rmse"]) << ");";
        else if (s.contains(std::string(side) + "_error"))
          md << " " << side << ": " << s[std::string(side) + "_error"].get<std::string>() << ";";
      }
      md << "\n";
    }
    for (const json& r : ex["stiffness_ratios"]) {
      md << "\nStiffness ratio " << r["first"].get<std::string>() << " / "
         << r["second"].get<std::string>() << " (group " << r["group"].get<std::string>() << "):";
      for (const char* side : {"simulated", "experimental"}) {
        if (r.contains(side))
          md << " " << side << " slope ratio " << fmt(r[side]["slope_ratio"]) << ", secant ratio "
             << fmt(r[side]["secant_ratio"]) << ";";
        else if (r.contains(std::string(side) + "_error"))
          md << " " << side << ": " << r[std::string(side) + "_error"].get<std::string>() << ";";
      }
      md << "\n";
    }
    md << "\n";
  }
  return md.str();
}

std::string shortfalls_markdown(const Shortfalls& s) {
  if (s.empty()) return "";
  std::string md = "## Incomplete\n\n";
  for (const Shortfall& f : s) md += "- " + f.item + ": " + f.reason + "\n";
  return md + "\n";
}

RunOutcome run_and_report(const RunRequest& req) {
  const auto t0 = std::chrono::steady_clock::now();
  RunOutcome out;
  const std::filesystem::path ref_dir =
      req.reference_dir.empty() ? default_reference_data_dir() : req.reference_dir;
  std::vector<std::filesystem::path> inputs = {req.settings.model_file, ref_dir};
  inputs.insert(inputs.end(), req.experiment_files.begin(), req.experiment_files.end());
  OutputDir staged(req.out_dir, inputs);  // refuses a bad --out before any work
  const std::filesystem::path& dir = staged.path();
  json manifest = {{"footbench_version", "0.1.0"}, {"git_revision", git_revision()},
                   {"model_file", req.settings.model_file.string()},
                   {"model_sha256", sha256_file(req.settings.model_file)},
                   {"model_overrides", req.settings.model_overrides},
                   {"experiment_overrides", req.experiment_overrides},
                   {"solver",
                    {{"method", "Ceres Levenberg-Marquardt, dense QR, autodiff"},
                     {"max_iterations", req.settings.solve.max_iterations},
                     {"force_tolerance_N", req.settings.solve.force_tolerance},
                     {"moment_tolerance_Nm", req.settings.solve.moment_tolerance},
                     {"offset_tolerance_m", req.settings.solve.offset_tolerance},
                     {"max_substep_depth", req.settings.solve.max_substep_depth}}},
                   {"experiments", json::array()}, {"reference_data", json::array()}};
  json report = {{"model", req.settings.model_file.string()}, {"git_revision", git_revision()},
                 {"experiments", json::array()}};
  for (const auto& file : req.experiment_files) {
    Experiment e = load_experiment(file, req.experiment_overrides);
    if (req.edit_experiment) e = req.edit_experiment(std::move(e));
    ExperimentResult r = run_experiment(e, req.settings);
    write_case_csvs(r, dir);
    json cases = json::array();
    for (const ExperimentCase& c : e.cases) {
      cases.push_back({{"name", c.name}, {"label", c.label}, {"reference", c.reference},
                       {"toe_angle_deg", c.toe_angle * 180.0 / 3.14159265358979323846},
                       {"activation", c.activation}, {"plantar_fascia_law", c.plantar_fascia_law},
                       {"removed_muscles", c.removed_muscles},
                       {"removed_ligament_groups", c.removed_ligament_groups},
                       {"loads_N", c.loads}, {"model_overrides", c.model_overrides},
                       {"toe_hold", to_string(c.toe_hold)}, {"horizontal", to_string(c.horizontal)},
                       {"tendon_bound", to_string(c.tendon_bound)}});
      if (c.reference != "none") {
        // A curve that cannot be read is a comparison not made (compare_experiment says why).
        try {
          const ReferenceCurve rc = find_loading_reference(ref_dir, c.reference);
          manifest["reference_data"].push_back({{"id", rc.id}, {"sha256", sha256_file(rc.file)}});
        } catch (const InputError& err) {
          manifest["reference_data"].push_back({{"id", c.reference}, {"error", err.what()}});
        }
      }
    }
    manifest["experiments"].push_back({{"name", e.name}, {"file", file.string()},
                                       {"sha256", sha256_file(file)}, {"cases", cases}});
    for (const CaseResult& cr : r.cases) {
      out.points += static_cast<int>(cr.points.size());
      out.failed += static_cast<int>(cr.points.size()) - cr.converged_count();
    }
    json ex = compare_experiment(r, ref_dir);
    for (const json& c : ex["cases"]) out.comparison_errors += c.contains("agreement_error");
    append(out.shortfalls, experiment_shortfalls(ex));
    report["experiments"].push_back(ex);
    out.results.push_back(std::move(r));
  }
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  report["points"] = out.points;
  report["failed"] = out.failed;
  report["comparison_errors"] = out.comparison_errors;
  report["complete"] = out.shortfalls.empty();
  report["shortfalls"] = shortfalls_json(out.shortfalls);
  report["wall_time_s"] = out.wall_time_s;
  manifest["wall_time_s"] = out.wall_time_s;
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  manifest["finished_utc"] = stamp;
  out.summary_text = report_markdown(report);
  write_output_file(dir / "report.json", json_file_text(report));
  write_output_file(dir / "report.md", out.summary_text + shortfalls_markdown(out.shortfalls));
  write_output_file(dir / "manifest.json", json_file_text(manifest));
  staged.commit();
  out.report = std::move(report);
  return out;
}

}  // namespace footbench
