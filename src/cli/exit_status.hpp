// The exit-status contract, the same for every verb (README, "Exit status"):
//   0  complete: every requested result exists, every load point converged and every requested
//      comparison was made;
//   3  finished but incomplete: some points failed or some comparisons (or figure elements) could
//      not be made; the results are written, and the shortfalls are listed with their reasons at
//      the end of the output and in the verb's JSON report (report.json, validate.json, fit.json);
//   2  bad input (command line, model, experiment, law, results or reference file): a named
//      error "FILE: KEY = VALUE: RULE" on stderr, nothing written;
//   1  internal error (a defect of footbench): nothing written.
// Stopped by SIGINT or SIGTERM (cli/stop_signal.hpp): a solve stops at its next iteration and
// writes its last iterate and report, marked not converged; any other verb removes the output it
// was writing (a previous complete output stays); either way the status is 3.
// A verb registers itself on the CLI11 app (commands.hpp); its callback does the work and records
// what it could not deliver in the VerbOutcome; run_command_line() is the one place where
// exceptions become exit statuses.
#pragma once

#include <CLI/CLI.hpp>

#include <iosfwd>
#include <string>

#include "io/shortfall.hpp"

namespace footbench::cli {

enum class ExitStatus : int { kComplete = 0, kInternalError = 1, kBadInput = 2, kIncomplete = 3 };

// What the verb that ran could not deliver.
class VerbOutcome {
 public:
  void add(const Shortfalls& s) { append(shortfalls_, s); }
  void add(std::string item, std::string reason) { shortfalls_.push_back({std::move(item), std::move(reason)}); }
  const Shortfalls& shortfalls() const { return shortfalls_; }
  ExitStatus status() const { return shortfalls_.empty() ? ExitStatus::kComplete : ExitStatus::kIncomplete; }

 private:
  Shortfalls shortfalls_;
};

// "incomplete: N results missing (exit status 3):\n  - ITEM: REASON\n..." (empty when none).
std::string shortfalls_text(const Shortfalls& s);

// Parses the command line and runs the chosen verb. Prints the outcome's shortfalls at the end of
// `out`; a named error (InputError, a CLI11 parse error, an unknown verb) goes to `err` with
// status 2, any other exception with status 1. --help prints the help with status 0.
int run_command_line(CLI::App& app, int argc, const char* const* argv, const VerbOutcome& outcome,
                     std::ostream& out, std::ostream& err);

}  // namespace footbench::cli
