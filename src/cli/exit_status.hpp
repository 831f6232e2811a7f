// The exit status contract of every footbench verb (README, "Exit status"):
//   0  every requested result exists, converged and was compared
//   3  finished, but some points, tasks or comparisons failed; they are listed, with reasons, at
//      the end of the output
//   2  bad input (a named error; nothing written)
//   1  internal error
// A verb that finishes with failures calls set_exit_status(kExitIncomplete); main() returns it.
// Minimal version written with the sweep verbs (issue 11); the hardening work (issue 12) applies
// it to the other verbs.
#pragma once

namespace footbench::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitInternalError = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitIncomplete = 3;

namespace detail {
inline int& exit_status_slot() {
  static int status = kExitOk;
  return status;
}
}  // namespace detail

// Raises the status to `s` (never lowers it).
inline void set_exit_status(int s) {
  int& slot = detail::exit_status_slot();
  if (s > slot) slot = s;
}
inline int exit_status() { return detail::exit_status_slot(); }

}  // namespace footbench::cli
