// footbench validate --law PART=LAW[:NAME=VALUE,...] [--law ...] [--experiments ker1987,...]
//                    [--out DIR] [--model FILE] [--set KEY=VALUE ...] [--name TEXT]
//                    [--reference-dir DIR] [--threads N] [--no-figure]
// Runs every experiment with the nominal model and with the candidate laws and prints the
// side-by-side comparison with the experiments (docs/validate-and-fit.md).
#include <filesystem>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/study_options.hpp"
#include "fit/validate.hpp"

namespace footbench::cli {

void add_validate_command(CLI::App& app, VerbOutcome& outcome) {
  struct Options {
    StudyOptions study;
    std::vector<std::string> laws, experiments;
    std::string out = "results/validate", name;
    bool no_figure = false;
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
  cmd->callback([opt, &outcome] {
    fit::ValidateRequest req;
    apply_study_options(opt->study, req.settings);
    req.experiment_files = fit::experiment_files(opt->experiments);
    for (const std::string& l : opt->laws)
      req.laws.push_back(fit::parse_law_choice(l, std::filesystem::current_path()));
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
  });
}

}  // namespace footbench::cli
