// SIGINT (Ctrl-C) and SIGTERM (SLURM's scancel, a job's time limit), for every verb:
//
//   * start_signal_watch(), called by main(), installs a handler for both signals (any thread may
//     take them: libraries such as OpenBLAS start threads before main) that hands them to one
//     thread of its own through a pipe.
//   * During a long solve a StopOnSignal lives: the first signal sets a flag that the solver checks
//     once per iteration (IpoptOptions::stop), so the run ends at the next iteration and still
//     writes its last iterate and its report, marked as not converged (exit status 3).
//   * Otherwise, or at the second signal, the staging folders of the outputs being written are
//     removed (io/output_dir.hpp: a previous complete output stays as it was) and the process
//     exits with status 3, saying on stderr which signal stopped it and that nothing was written.
// Without the watch (in-process tests), StopOnSignal installs a handler of its own, and a second
// signal takes the default action.
#pragma once

#include <atomic>
#include <csignal>

namespace footbench::cli {

void start_signal_watch();

class StopOnSignal {
 public:
  StopOnSignal() {
    requested().store(false);
    active().fetch_add(1);
    if (watching().load()) return;  // the watch's handler asks request_stop()
    installed_ = true;
    struct sigaction action {};
    action.sa_handler = &StopOnSignal::handle;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND;  // the second signal takes the default action
    sigaction(SIGINT, &action, &previous_int_);
    sigaction(SIGTERM, &action, &previous_term_);
  }
  ~StopOnSignal() {
    if (installed_) {
      sigaction(SIGINT, &previous_int_, nullptr);
      sigaction(SIGTERM, &previous_term_, nullptr);
    }
    active().fetch_sub(1);
  }
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

  const std::atomic<bool>* flag() const { return &requested(); }

  // For the watch (async-signal-safe): asks a living StopOnSignal's solve to stop; false if none
  // lives or one was already asked (then the process is to end).
  static bool request_stop() {
    if (active().load() == 0) return false;
    return !requested().exchange(true);
  }
  static std::atomic<bool>& watching() {
    static std::atomic<bool> on{false};
    return on;
  }

 private:
  static std::atomic<bool>& requested() {
    static std::atomic<bool> flag{false};
    static_assert(std::atomic<bool>::is_always_lock_free);  // safe to store from a handler
    return flag;
  }
  static std::atomic<int>& active() {
    static std::atomic<int> count{0};
    return count;
  }
  static void handle(int) { requested().store(true); }

  bool installed_ = false;
  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
};

}  // namespace footbench::cli
