// footbench: a testbench for the mechanics of the human foot. Exit status: cli/exit_status.hpp.
#include <iostream>

#include "cli/commands.hpp"
#include "cli/exit_status.hpp"
#include "cli/stop_signal.hpp"

int main(int argc, char** argv) {
  footbench::cli::start_signal_watch();  // SIGINT, SIGTERM: cli/stop_signal.hpp
  CLI::App app{"footbench: a testbench for the mechanics of the human foot"};
  app.require_subcommand(1);
  footbench::cli::VerbOutcome outcome;
  footbench::cli::add_summary_command(app);
  footbench::cli::add_import_command(app);
  footbench::cli::add_run_command(app, outcome);
  footbench::cli::add_plot_command(app, outcome);
  footbench::cli::add_validate_command(app, outcome);
  footbench::cli::add_fit_command(app, outcome);
  footbench::cli::add_gait_command(app, outcome);
  footbench::cli::add_sweep_command(app, outcome);
  return footbench::cli::run_command_line(app, argc, argv, outcome, std::cout, std::cerr);
}
