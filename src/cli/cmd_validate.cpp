// footbench validate --law PART=LAW[:NAME=VALUE,...] [--law ...] [--experiments ker1987,...]
//                    [--out DIR] [--model FILE] [--set KEY=VALUE ...] [--name TEXT]
//                    [--reference-dir DIR] [--threads N] [--no-figure]
//                    [--gait STUDY/CASE [--gait-mesh N] [--gait-tol X] [--gait-nominal DIR]]
// Runs every experiment with the nominal model and with the candidate laws and prints the
// side-by-side comparison with the experiments (docs/validate-and-fit.md). With --gait, also a
// gait prediction with the candidate laws, warm-started from the nominal solution (the case's
// folder from `gait predict`, --gait-nominal, or solved first), and the foot's gait figures side
// by side with the nominal ones (DIR/gait_comparison.md, .json; DIR/gait_candidate/gait.png with
// the nominal gait overlaid).
#include <filesystem>
#include <fstream>
#include <optional>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "cli/cmd_gait_predict.hpp"
#include "cli/commands.hpp"
#include "cli/option_checks.hpp"
#include "cli/study_options.hpp"
#include "fit/validate.hpp"
#include "io/output_dir.hpp"

namespace footbench::cli {
namespace {

struct GaitValidateOptions {
  std::string gait_case, nominal_dir;
  std::optional<int> mesh;
  std::optional<double> tolerance;
};

// The figures compared side by side (report.json keys of gait predict).
const char* const kGaitFigures[] = {
    "converged", "iterations", "objective", "stride_time_s", "stride_length_m", "speed_m_per_s",
    "stance_percent_r", "cost_of_transport_J_per_kg_m", "peak_ankle_dorsiflexion_stance_deg",
    "peak_mtp_extension_deg", "midtarsal_range_deg", "peak_plantar_fascia_force_N",
    "peak_ankle_power_W_per_kg"};

std::string cell(const nlohmann::json& v) {
  std::ostringstream s;
  if (v.is_number_float()) s << std::setprecision(5) << v.get<double>();
  else s << v.dump();
  return s.str();
}

void run_gait_validation(const GaitValidateOptions& g, const std::vector<std::string>& laws,
                         const std::vector<std::string>& overrides, int threads,
                         const std::filesystem::path& out, VerbOutcome& outcome) {
  namespace fs = std::filesystem;
  GaitPredictRequest base;
  base.case_path = g.gait_case;
  base.overrides = overrides;
  base.mesh = g.mesh;
  base.tolerance = g.tolerance;
  base.threads = threads;
  base.progress = &std::cout;
  // The nominal solution: given, or the case's own folder from `gait predict`, else solved here.
  const GaitCase c = find_gait_case(g.gait_case);
  fs::path nominal = g.nominal_dir;
  if (nominal.empty()) {
    const fs::path own = gait_case_dir(c, GaitRun{});
    if (fs::exists(own / "solution.iterate") && !g.mesh) nominal = own;
  }
  nlohmann::json nominal_report;
  if (nominal.empty()) {
    GaitPredictRequest r = base;
    r.out_dir = out / "gait_nominal";
    r.command_line = "footbench validate --gait " + g.gait_case + " (nominal)";
    const GaitPredictCommandResult res = run_gait_predict(r);
    nominal = res.out_dir;
    nominal_report = res.report;
    if (!res.prediction.converged())
      outcome.add(g.gait_case + " (nominal)", "IPOPT did not converge: " + res.prediction.solve.status);
  } else {
    std::ifstream in(nominal / "report.json");
    if (!in) throw InputError("command line", "--gait-nominal", nominal.string(), "has no report.json of gait predict");
    nominal_report = nlohmann::json::parse(in);
  }
  GaitPredictRequest r = base;
  r.laws = laws;
  r.guess = (nominal / "solution.iterate").string();
  // Started near the nominal optimum (predict::warm_start_ipopt_options): with IPOPT's defaults the
  // bound pushes and mu = 0.1 move it far (docs/gait.md "Resuming": sagittal_4seg with the Gefen
  // 2002 fascia).
  r.warm_start = true;
  r.out_dir = out / "gait_candidate";
  r.command_line = "footbench validate --gait " + g.gait_case + " (candidate)";
  r.compare_gaits.push_back(read_compared_gait(nominal / "gait.mot",
                                               std::make_shared<const Model>(load_case_model(c, overrides)),
                                               "nominal"));
  const GaitPredictCommandResult cand = run_gait_predict(r);
  if (!cand.prediction.converged())
    outcome.add(g.gait_case + " (candidate)", "IPOPT did not converge: " + cand.prediction.solve.status);
  nlohmann::json cmp = nlohmann::json::object();
  std::ostringstream md;
  md << "# Gait with the candidate laws: " << g.gait_case << "\n\nCandidate: ";
  for (const std::string& l : laws) md << "`" << l << "` ";
  md << "(warm-started from the nominal solution in " << nominal.string() << ")\n\n"
     << "| figure | nominal | candidate |\n|---|---|---|\n";
  for (const char* k : kGaitFigures) {
    const nlohmann::json a = nominal_report.value(k, nlohmann::json()), b = cand.report.value(k, nlohmann::json());
    cmp[k] = {{"nominal", a}, {"candidate", b}};
    md << "| `" << k << "` | " << cell(a) << " | " << cell(b) << " |\n";
  }
  md << "\nFigure: " << (out / "gait_candidate" / "gait.png").string() << " (nominal dashed).\n";
  write_output_file(out / "gait_comparison.md", md.str());
  write_output_file(out / "gait_comparison.json", cmp.dump(2) + "\n");
  std::cout << "\n" << md.str();
}

}  // namespace

void add_validate_command(CLI::App& app, VerbOutcome& outcome) {
  struct Options {
    StudyOptions study;
    std::vector<std::string> laws, experiments;
    std::string out = "results/validate", name;
    bool no_figure = false;
    GaitValidateOptions gait;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "validate", "compare candidate ligament, fascia or contact laws with the nominal model on every experiment");
  cmd->add_option("--law", opt->laws,
                  "PART=LAW[:NAME=VALUE,...], PART = plantar_fascia, long_plantar, short_plantar, "
                  "spring, other, ligaments or contact (repeatable)")
      ->required();
  cmd->add_option("--experiments", opt->experiments,
                  "comma-separated experiments (ker1987, yawar2021, welte2018 or .toml files; default all)")
      ->delimiter(',');
  cmd->add_option("--out", opt->out, "output folder (default results/validate)");
  cmd->add_option("--name", opt->name, "legend name of the candidate (default: the --law texts)");
  add_study_options(cmd, opt->study, "model override KEY=VALUE for both runs (repeatable)");
  cmd->add_flag("--no-figure", opt->no_figure, "skip Fig 2");
  cmd->add_option("--gait", opt->gait.gait_case,
                  "also predict gait with the candidate laws, STUDY/CASE (e.g. gait2024/sagittal_4seg), "
                  "warm-started from the nominal solution");
  // The ranges of gait predict's --mesh and --tol (the study keys mesh_intervals and tolerance).
  cmd->add_option("--gait-mesh", opt->gait.mesh, "mesh intervals of the gait predictions")->check(integer_in(2, 1000));
  cmd->add_option("--gait-tol", opt->gait.tolerance, "IPOPT tolerance of the gait predictions")
      ->check(number_in(1e-10, 1, ""));
  cmd->add_option("--gait-nominal", opt->gait.nominal_dir,
                  "folder of the nominal gait predict solution (default: the case's own results folder)");
  cmd->callback([opt, &outcome] {
    check_out_folder(opt->out);
    fit::ValidateRequest req;
    apply_study_options(opt->study, req.settings);
    req.experiment_files = fit::experiment_files(opt->experiments);
    for (const std::string& l : opt->laws)
      req.laws.push_back(parse_law_choice(l, std::filesystem::current_path()));
    req.candidate_name = opt->name;
    req.out_dir = opt->out;
    req.figure = !opt->no_figure;
    const fit::ValidateOutcome out = fit::run_validate(req);
    std::cout << out.table;
    std::cout << "wrote " << opt->out << "/validate.md, validate.json, nominal/, candidate/";
    for (const std::string& f : out.figures) std::cout << ", " << std::filesystem::path(f).filename().string();
    std::cout << " (" << 2 * out.points << " load points, failed: nominal " << out.failed_nominal
              << ", candidate " << out.failed_candidate << ") in " << out.wall_time_s << " s\n";
    outcome.add(out.shortfalls);
    if (!opt->gait.gait_case.empty())
      run_gait_validation(opt->gait, opt->laws, {}, opt->study.threads, opt->out, outcome);
  });
}

}  // namespace footbench::cli
