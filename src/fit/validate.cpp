#include "fit/validate.hpp"
#include "util/git_revision.hpp"
#include "util/number_text.hpp"

#include <chrono>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "io/input_error.hpp"
#include "io/output_dir.hpp"
#include "io/sha256.hpp"
#include "model/load_model.hpp"
#include "plot/fig2.hpp"
#include "report/report.hpp"

namespace footbench::fit {
namespace {

using nlohmann::json;

std::string fixed(const json& v, int digits = 3) {
  return v.is_number() ? fixed_text(v.get<double>(), digits) : "–";
}

// "rms / max" of one case's agreement, or why there is none.
std::string agreement_cell(const json& c) {
  if (c.contains("agreement"))
    return fixed(c["agreement"]["rms"]) + " / " + fixed(c["agreement"]["max_abs"]);
  if (c.contains("agreement_error")) return "not compared";
  return "–";
}

std::string delta_cell(const json& a, const json& b, const char* what) {
  if (!a.contains("agreement") || !b.contains("agreement")) return "–";
  const double d = b["agreement"][what].get<double>() - a["agreement"][what].get<double>();
  return (d > 0 ? "+" : "") + fixed(d);
}

std::string side_value(const json& j, const char* side, const char* key) {
  if (j.contains(side)) return fixed(j[side][key]);
  if (j.contains(std::string(side) + "_error")) return "error";
  return "–";
}

void write_run(const std::filesystem::path& dir, const std::vector<json>& experiments,
               const std::string& model) {
  json report = {{"model", model}, {"git_revision", git_revision()},
                 {"experiments", experiments}};
  write_output_file(dir / "report.json", json_file_text(report));
  write_output_file(dir / "report.md", report_markdown(report));
}

}  // namespace

std::string validate_markdown(const json& report) {
  std::ostringstream md;
  md << "# footbench validate\n\n"
     << "Candidate `" << report["candidate"]["name"].get<std::string>() << "` against the nominal model `"
     << report["model"].get<std::string>() << "` (git " << report["git_revision"].get<std::string>()
     << "). Agreement with the experimental loading branch at matched force, as in `footbench run`: "
        "RMS / largest |simulation − experiment|; Δ = candidate − nominal (negative: closer to the "
        "experiment). Cases marked `unchanged` do not use any candidate law (they remove the "
        "structure or name another fascia law on purpose).\n\n";
  for (const json& ex : report["experiments"]) {
    md << "## " << ex["title"].get<std::string>() << "\n\n"
       << "| case | reference | unit | nominal RMS / max | candidate RMS / max | Δ RMS | Δ max | "
          "failed (nom / cand) | candidate |\n"
       << "|---|---|---|---|---|---|---|---|---|\n";
    for (const json& c : ex["cases"]) {
      const json& n = c["nominal"];
      const json& k = c["candidate"];
      std::string unit = "–";
      if (n.contains("agreement")) unit = n["agreement"]["deformation_unit"].get<std::string>();
      md << "| " << c["name"].get<std::string>() << " | " << c["reference"].get<std::string>()
         << " | " << unit << " | " << agreement_cell(n) << " | " << agreement_cell(k) << " | "
         << delta_cell(n, k, "rms") << " | " << delta_cell(n, k, "max_abs") << " | "
         << n["failed"] << " / " << k["failed"] << " | "
         << (c["changed"].get<bool>() ? "changed" : "unchanged") << " |\n";
    }
    for (const json& s : ex["shifts"]) {
      md << "\nShift " << s["second"].get<std::string>() << " vs " << s["first"].get<std::string>()
         << " (mm, at matched force), mean shift / rms about mean: experiment "
         << side_value(s, "experimental", "mean_shift") << " / "
         << side_value(s, "experimental", "rms_about_mean") << "; nominal "
         << side_value(s, "nominal", "mean_shift") << " / " << side_value(s, "nominal", "rms_about_mean")
         << "; candidate " << side_value(s, "candidate", "mean_shift") << " / "
         << side_value(s, "candidate", "rms_about_mean") << ".\n";
    }
    for (const json& r : ex["stiffness_ratios"]) {
      md << "\nStiffness ratio " << r["first"].get<std::string>() << " / "
         << r["second"].get<std::string>() << " (group " << r["group"].get<std::string>()
         << "), slope ratio / secant ratio: experiment " << side_value(r, "experimental", "slope_ratio")
         << " / " << side_value(r, "experimental", "secant_ratio") << "; nominal "
         << side_value(r, "nominal", "slope_ratio") << " / " << side_value(r, "nominal", "secant_ratio")
         << "; candidate " << side_value(r, "candidate", "slope_ratio") << " / "
         << side_value(r, "candidate", "secant_ratio") << ".\n";
    }
    md << "\n";
  }
  md << "Load points per run: " << report["points"] << "; failed: nominal " << report["failed_nominal"]
     << ", candidate " << report["failed_candidate"] << ".\n";
  return md.str();
}

namespace {

// The candidate laws as given and as read.
json laws_json(const std::vector<LawChoice>& choices) {
  json laws = json::array();
  for (const LawChoice& c : choices) {
    json p = json::object(), t = json::object();
    for (const auto& [k, v] : c.parameters) p[k] = v;
    for (const auto& [k, v] : c.text_parameters) t[k] = v;
    laws.push_back({{"given", c.text}, {"part", to_string(c.part)}, {"law", c.law},
                    {"parameters", p}, {"text_parameters", t}});
  }
  return laws;
}

// One experiment side by side: its cases, shifts and stiffness ratios from the comparisons of the
// nominal (jn) and candidate (jc) runs; the load points and failures counted into `out`.
json side_by_side(const Experiment& e, const std::filesystem::path& file, const json& jn, const json& jc,
                  const std::vector<bool>& changed, ValidateOutcome& out) {
  json ex = {{"name", e.name}, {"title", e.title}, {"file", file.string()},
             {"sha256", sha256_file(file)}, {"measure", jn["measure"]}, {"cases", json::array()},
             {"shifts", json::array()}, {"stiffness_ratios", json::array()}};
  for (std::size_t i = 0; i < e.cases.size(); ++i) {
    const json& n = jn["cases"][i];
    const json& k = jc["cases"][i];
    ex["cases"].push_back({{"name", n["name"]}, {"label", n["label"]}, {"reference", n["reference"]},
                           {"changed", static_cast<bool>(changed[i])}, {"nominal", n}, {"candidate", k}});
    out.points += n["points"].get<int>();
    out.failed_nominal += n["failed"].get<int>();
    out.failed_candidate += k["failed"].get<int>();
  }
  for (std::size_t i = 0; i < jn["shifts"].size(); ++i) {
    const json& n = jn["shifts"][i];
    const json& k = jc["shifts"][i];
    json s = {{"first", n["first"]}, {"second", n["second"]}};
    if (n.contains("experimental")) s["experimental"] = n["experimental"];
    if (n.contains("experimental_error")) s["experimental_error"] = n["experimental_error"];
    if (n.contains("simulated")) s["nominal"] = n["simulated"];
    if (n.contains("simulated_error")) s["nominal_error"] = n["simulated_error"];
    if (k.contains("simulated")) s["candidate"] = k["simulated"];
    if (k.contains("simulated_error")) s["candidate_error"] = k["simulated_error"];
    ex["shifts"].push_back(s);
  }
  for (std::size_t i = 0; i < jn["stiffness_ratios"].size(); ++i) {
    const json& n = jn["stiffness_ratios"][i];
    const json& k = jc["stiffness_ratios"][i];
    json r = {{"group", n["group"]}, {"first", n["first"]}, {"second", n["second"]}};
    if (n.contains("experimental")) r["experimental"] = n["experimental"];
    if (n.contains("experimental_error")) r["experimental_error"] = n["experimental_error"];
    if (n.contains("simulated")) r["nominal"] = n["simulated"];
    if (n.contains("simulated_error")) r["nominal_error"] = n["simulated_error"];
    if (k.contains("simulated")) r["candidate"] = k["simulated"];
    if (k.contains("simulated_error")) r["candidate_error"] = k["simulated_error"];
    ex["stiffness_ratios"].push_back(r);
  }
  return ex;
}

// Fig 2 with the candidate over the nominal: whole when all three experiments ran, else a panel
// per experiment; the files' final paths (under req.out_dir) into out.figures.
void draw_validate_figures(const ValidateRequest& req, const std::filesystem::path& dir, const std::set<std::string>& names,
                           const std::string& legend_name, const std::string& laws_text, ValidateOutcome& out) {
  const std::filesystem::path nominal_dir = dir / "nominal";
  const std::filesystem::path candidate_dir = dir / "candidate";
  const plot::ReferenceLookup refs = plot::project_reference_lookup();
  if (names == std::set<std::string>{"ker1987", "yawar2021", "welte2018"}) {
    plot::Fig2Data nd = plot::load_fig2_data(nominal_dir, refs);
    plot::Fig2Data cd = plot::load_fig2_data(candidate_dir, refs);
    nd.name = "nominal";
    cd.name = legend_name;
    cd.description = laws_text;
    const plot::OutputPaths paths{dir / "fig2_validate"};
    plot::draw_fig2(nd, &cd, paths);
    const plot::OutputPaths final_paths{req.out_dir / "fig2_validate"};
    out.figures = {final_paths.png().string(), final_paths.svg().string(), final_paths.pdf().string()};
  } else {
    for (const std::string& en : names) {
      if (en != "ker1987" && en != "yawar2021" && en != "welte2018") continue;
      const plot::Panel np = plot::load_panel(nominal_dir, en, refs);
      const plot::Panel cp = plot::load_panel(candidate_dir, en, refs);
      const std::string stem = "fig2" + np.letter + "_validate";
      plot::draw_panel(np, &cp, "nominal", legend_name, plot::OutputPaths{dir / stem}, laws_text);
      out.figures.push_back(plot::OutputPaths{req.out_dir / stem}.png().string());
    }
  }
}

}  // namespace

ValidateOutcome run_validate(const ValidateRequest& req) {
  const auto t0 = std::chrono::steady_clock::now();
  if (req.laws.empty()) throw InputError("command line", "--law", "", "at least one --law is needed");
  const std::filesystem::path model_file = req.settings.model_path();
  const CandidateLaws candidate_laws = check_candidate_laws(req.settings, req.laws);
  const ModelEdits& edits = candidate_laws.edits;
  const std::string& nominal_law = candidate_laws.nominal_fascia_law;
  const std::filesystem::path ref_dir = req.settings.reference_path();
  const RunSettings rs = req.settings.run_settings();
  std::vector<std::filesystem::path> files = req.experiment_files;
  if (files.empty()) files = experiment_files({});

  std::string name = req.candidate_name;
  std::string laws_text;
  for (const LawChoice& c : req.laws) laws_text += (laws_text.empty() ? "" : " + ") + c.text;
  if (name.empty()) name = laws_text;
  // Figure legends: the --name, else "candidate" (the law texts are too long for a key; the
  // caption says them).
  const std::string legend_name = req.candidate_name.empty() ? "candidate" : req.candidate_name;

  std::vector<std::filesystem::path> inputs = {model_file, ref_dir};
  inputs.insert(inputs.end(), files.begin(), files.end());
  for (const LawChoice& c : req.laws)
    for (const auto& [k, v] : c.text_parameters) inputs.push_back(v);  // table files (and texts)
  OutputDir staged(req.out_dir, inputs);
  const std::filesystem::path& dir = staged.path();
  const std::filesystem::path nominal_dir = dir / "nominal";
  const std::filesystem::path candidate_dir = dir / "candidate";
  std::filesystem::create_directories(nominal_dir);
  std::filesystem::create_directories(candidate_dir);

  ValidateOutcome out;
  json report = {{"format", "footbench-validate-1"},
                 {"model", model_file.string()},
                 {"model_sha256", sha256_file(model_file)},
                 {"model_overrides", req.settings.model_overrides},
                 {"git_revision", git_revision()},
                 {"reference_dir", ref_dir.string()},
                 {"nominal_fascia_law", nominal_law},
                 {"candidate",
                  {{"name", name}, {"laws", laws_json(req.laws)},
                   {"model_overrides_every_case", edits.every_case},
                   {"model_overrides_nominal_fascia_cases", edits.nominal_fascia_cases}}},
                 {"experiments", json::array()}};
  std::vector<json> nominal_reports, candidate_reports;
  std::set<std::string> names;
  for (const auto& file : files) {
    const Experiment e = load_experiment(file);
    names.insert(e.name);
    std::vector<bool> changed;
    const Experiment ce = candidate_laws.apply(e, &changed);
    const ExperimentResult nominal = run_experiment(e, rs);
    const ExperimentResult candidate = run_experiment(ce, rs);
    write_case_csvs(nominal, nominal_dir);
    write_case_csvs(candidate, candidate_dir);
    const json jn = compare_experiment(nominal, ref_dir);
    const json jc = compare_experiment(candidate, ref_dir);
    nominal_reports.push_back(jn);
    candidate_reports.push_back(jc);
    append(out.shortfalls, experiment_shortfalls(jn, "nominal"));
    append(out.shortfalls, experiment_shortfalls(jc, "candidate"));
    report["experiments"].push_back(side_by_side(e, file, jn, jc, changed, out));
  }
  report["points"] = out.points;
  report["failed_nominal"] = out.failed_nominal;
  report["failed_candidate"] = out.failed_candidate;
  report["complete"] = out.shortfalls.empty();
  report["shortfalls"] = shortfalls_json(out.shortfalls);
  write_run(nominal_dir, nominal_reports, model_file.string());
  write_run(candidate_dir, candidate_reports, model_file.string());

  // Tables first: a figure that cannot be drawn must not cost them.
  out.table = validate_markdown(report);
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  report["wall_time_s"] = out.wall_time_s;
  write_output_file(dir / "validate.json", json_file_text(report));
  write_output_file(dir / "validate.md", out.table + shortfalls_markdown(out.shortfalls));

  if (req.figure) draw_validate_figures(req, dir, names, legend_name, laws_text, out);
  staged.commit();
  out.report = std::move(report);
  return out;
}

}  // namespace footbench::fit
