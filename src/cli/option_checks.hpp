// Checks of numeric command-line values shared by the verbs: a bad value is a named error
// ("--xtol: must be a finite number > 0, not 0"; exit status 2) before any work starts.
#pragma once

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdlib>
#include <string>

namespace footbench::cli {

// A finite number > 0 (tolerances, lengths, areas).
inline CLI::Validator positive_number() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(s.c_str(), &end);
        if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v) || v <= 0)
          return "must be a finite number > 0, not \"" + s + "\"";
        return "";
      },
      "NUMBER > 0");
}

// --threads N (N >= 1) or "all" (every core; stored as 0).
inline CLI::Option* add_threads_option(CLI::App* cmd, int& threads) {
  return cmd
      ->add_option("--threads", threads, "cases solved in parallel: N >= 1 or all (default: all cores)")
      ->transform(CLI::Validator(
          [](std::string& s) -> std::string {
            if (s == "all") {
              s = "0";
              return "";
            }
            char* end = nullptr;
            const long v = std::strtol(s.c_str(), &end, 10);
            if (s.empty() || end != s.c_str() + s.size() || v < 1 || v > 4096)
              return "must be an integer from 1 to 4096 or \"all\", not \"" + s + "\"";
            return "";
          },
          "N|all"));
}

}  // namespace footbench::cli
