// footbench fit --param PART.NAME=START:LO:HI [--param ...] --target CASE_OR_CURVE[,...]
//               [--law PART=LAW[:NAME=VALUE,...]] [--algorithm bobyqa|sbplx|neldermead|cobyla|
//               crs2|isres|direct|esch] [--max-evals N] [--seed N] [--out DIR] [--model FILE]
//               [--set KEY=VALUE ...] [--reference-dir DIR] [--threads N] [--no-analysis]
// Calibrates law parameters with NLopt against the targets' curves (docs/validate-and-fit.md).
#include <filesystem>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/study_options.hpp"
#include "fit/fit.hpp"
#include "io/output_dir.hpp"

namespace footbench::cli {

void add_fit_command(CLI::App& app, VerbOutcome& outcome) {
  struct Options {
    StudyOptions study;
    std::vector<std::string> params, targets, laws, experiments;
    std::string algorithm = "bobyqa", out = "results/fit";
    int max_evals = 60;
    unsigned seed = 1;
    double xtol = 1e-4;
    bool no_analysis = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("fit", "calibrate law parameters against experimental curves (NLopt)");
  cmd->add_option("--param", opt->params,
                  "PART.NAME=START:LO:HI, e.g. plantar_fascia.k=254.02e6:100e6:600e6 (repeatable)")
      ->required();
  cmd->add_option("--target", opt->targets,
                  "comma-separated EXPERIMENT/CASE, CASE or reference curve id (e.g. ker1987_a_intact)")
      ->delimiter(',')
      ->required();
  cmd->add_option("--law", opt->laws, "candidate law the parameters belong to, PART=LAW[:NAME=VALUE,...]");
  cmd->add_option("--algorithm", opt->algorithm, "bobyqa (default), sbplx, neldermead, cobyla; global: crs2, isres, direct, esch");
  cmd->add_option("--max-evals", opt->max_evals, "objective evaluations of the optimiser (default 60)")
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--xtol", opt->xtol, "stop when a step moves every scaled parameter by less (default 1e-4)")
      ->check(positive_number());
  cmd->add_option("--seed", opt->seed, "random seed of the global methods (default 1)");
  cmd->add_option("--experiments", opt->experiments,
                  "experiments the targets come from (default ker1987, yawar2021, welte2018)")
      ->delimiter(',');
  cmd->add_option("--out", opt->out, "output folder (default results/fit)");
  add_study_options(cmd, opt->study, "model override KEY=VALUE (repeatable)");
  cmd->add_flag("--no-analysis", opt->no_analysis, "skip curvature and profiles");
  cmd->callback([opt, &outcome] {
    fit::FitRequest req;
    apply_study_options(opt->study, req.settings);
    const std::vector<std::filesystem::path> files = fit::experiment_files(opt->experiments);
    for (const auto& f : files) req.experiments.push_back(load_experiment(f));
    req.target_tokens = opt->targets;
    for (const std::string& l : opt->laws)
      req.laws.push_back(parse_law_choice(l, std::filesystem::current_path()));
    for (const std::string& p : opt->params) req.parameters.push_back(fit::parse_fit_parameter(p));
    req.options.algorithm = opt->algorithm;
    req.options.max_evals = opt->max_evals;
    req.options.seed = opt->seed;
    req.options.xtol_scaled = opt->xtol;
    req.options.analyse = !opt->no_analysis;
    std::vector<std::filesystem::path> inputs = {req.settings.model_path(), req.settings.reference_path()};
    inputs.insert(inputs.end(), files.begin(), files.end());
    for (const LawChoice& c : req.laws)
      for (const auto& [k, v] : c.text_parameters) inputs.push_back(v);
    OutputDir staged(opt->out, inputs);  // a bad --out is refused before the fit
    std::vector<ExperimentResult> fitted;
    const fit::FitResult r = fit::run_fit(req, &fitted);
    fit::write_fit(staged.path(), req, r, fitted);
    staged.commit();
    std::cout << fit::fit_markdown(req, r);
    std::cout << "wrote " << opt->out << "/fit.md, fit.json, fitted/\n";
    outcome.add(r.shortfalls);
  });
}

}  // namespace footbench::cli
