// footbench run <ker1987|yawar2021|welte2018|all|FILE.toml> [--model FILE] [--set KEY=VALUE ...]
//               [--law PART=LAW[:k=v,...] ...] [--case-set KEY=VALUE ...] [--out DIR] [--threads N]
// Solves every case of the experiments, writes DIR/<experiment>/<case>.csv, DIR/report.md,
// DIR/report.json and DIR/manifest.json, and prints the comparison table.
#include <chrono>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/option_checks.hpp"
#include "experiments/runner.hpp"
#include "fit/study.hpp"
#include "model/load_model.hpp"
#include "report/report.hpp"

namespace footbench::cli {

void add_run_command(CLI::App& app, VerbOutcome& outcome) {
  struct Options {
    std::string which;
    std::string model;
    std::vector<std::string> set, case_set, laws;
    std::string out = "results";
    int threads = 0;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("run", "solve the experiments and compare them with the data");
  cmd->add_option("experiment", opt->which,
                  "ker1987, yawar2021, welte2018, all, or an experiment file (.toml)")
      ->required();
  cmd->add_option("--model", opt->model, "model file (default models/dhondt2024_4seg.toml)");
  cmd->add_option("--set", opt->set, "model override KEY=VALUE (repeatable)");
  cmd->add_option("--law", opt->laws,
                  "candidate law PART=LAW[:NAME=VALUE,...] as in validate, in the cases it concerns (repeatable)");
  cmd->add_option("--case-set", opt->case_set,
                  "experiment-file override KEY=VALUE, e.g. defaults.toe_hold=fixed_orientation");
  cmd->add_option("--out", opt->out, "output folder (default: results)");
  add_threads_option(cmd, opt->threads);
  cmd->callback([opt, &outcome] {
    check_out_folder(opt->out);  // before anything is read
    const auto t0 = std::chrono::steady_clock::now();
    RunRequest req;
    req.settings.model_file = opt->model.empty() ? default_model_path() : std::filesystem::path(opt->model);
    req.settings.model_overrides = opt->set;
    req.settings.threads = opt->threads;
    req.experiment_overrides = opt->case_set;
    req.out_dir = opt->out;
    if (!opt->laws.empty()) {
      std::vector<LawChoice> laws;
      for (const std::string& l : opt->laws) laws.push_back(parse_law_choice(l, std::filesystem::current_path()));
      fit::StudySettings st;
      st.model_file = req.settings.model_file;
      st.model_overrides = opt->set;
      const fit::CandidateLaws candidate = fit::check_candidate_laws(st, laws);
      req.edit_experiment = [candidate](Experiment e) { return candidate.apply(std::move(e)); };
    }
    if (opt->which == "all") {
      req.experiment_files = {experiment_path("ker1987"), experiment_path("yawar2021"),
                              experiment_path("welte2018")};
    } else if (opt->which.ends_with(".toml")) {
      req.experiment_files = {opt->which};
    } else {
      const auto p = experiment_path(opt->which);
      if (!std::filesystem::exists(p))
        throw InputError("command line", "experiment", "\"" + opt->which + "\"",
                         "no experiment of that name in " + default_experiments_dir().string() +
                             " (ker1987, yawar2021, welte2018, all, or a .toml file)");
      req.experiment_files = {p};
    }
    const RunOutcome run = run_and_report(req);
    std::cout << run.summary_text;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cout << "wrote " << opt->out << "/ (" << run.points << " load points, " << run.failed
              << " failed) in " << s << " s\n";
    outcome.add(run.shortfalls);
  });
}

}  // namespace footbench::cli
