// footbench: static-equilibrium testbench of the D'Hondt et al. (2024) tibia-foot model.
#include <exception>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/exit_status.hpp"
#include "io/input_error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"footbench: a testbench for the mechanics of the human foot"};
  app.require_subcommand(1);
  footbench::cli::add_summary_command(app);
  footbench::cli::add_import_command(app);
  footbench::cli::add_run_command(app);
  footbench::cli::add_plot_command(app);
  footbench::cli::add_validate_command(app);
  footbench::cli::add_fit_command(app);
  footbench::cli::add_gait_command(app);
  footbench::cli::add_sweep_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const footbench::InputError& e) {
    std::cerr << "footbench: error: " << e.what() << "\n";
    return footbench::cli::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "footbench: failed: " << e.what() << "\n";
    return footbench::cli::kExitInternalError;
  }
  return footbench::cli::exit_status();
}
