// Checks of numeric command-line values shared by the verbs: a bad value is a named error
// ("--xtol: must be a finite number > 0, not 0"; exit status 2) before any work starts.
#pragma once

#include <CLI/CLI.hpp>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>

#include "io/input_error.hpp"

namespace footbench::cli {

// A finite number > 0 (tolerances, lengths, areas).
inline CLI::Validator positive_number() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(s.c_str(), &end);
        if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v) || v <= 0)
          return "must be a finite number > 0, not \"" + InputError::short_value(s) + "\"";
        return "";
      },
      "NUMBER > 0");
}

// A finite number in [lo, hi] (a plausible range, stated in the option's refusal).
inline CLI::Validator number_in(double lo, double hi, const std::string& unit) {
  const auto text = [](double v) {
    std::ostringstream t;
    t << v;
    return t.str();
  };
  const std::string range = "[" + text(lo) + ", " + text(hi) + "]" + (unit.empty() ? "" : " " + unit);
  return CLI::Validator(
      [lo, hi, range](std::string& s) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(s.c_str(), &end);
        if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v) || v < lo || v > hi)
          return "must be a number in " + range + ", not \"" + InputError::short_value(s) + "\"";
        return "";
      },
      "NUMBER in " + range);
}

// An integer in [lo, hi].
inline CLI::Validator integer_in(long lo, long hi) {
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& s) -> std::string {
        char* end = nullptr;
        errno = 0;
        const long v = std::strtol(s.c_str(), &end, 10);
        if (s.empty() || end != s.c_str() + s.size() || errno != 0 || v < lo || v > hi)
          return "must be an integer in " + range + ", not \"" + InputError::short_value(s) + "\"";
        return "";
      },
      "INTEGER in " + range);
}

// An output folder must be named: `--out ""` is refused before anything is read or written.
inline void check_out_folder(const std::string& out, const char* option = "--out") {
  if (out.empty()) throw InputError("command line", option, "\"\"", "must name a folder");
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
              return "must be an integer from 1 to 4096 or \"all\", not \"" + InputError::short_value(s) + "\"";
            return "";
          },
          "N|all"));
}

}  // namespace footbench::cli
