// Ctrl-C (SIGINT) or a batch system's SIGTERM (SLURM's scancel, a job's time limit) during a long
// solve: while a StopOnSignal lives, the first signal sets a flag that the solver checks once per
// iteration (IpoptOptions::stop), so the run ends at the next iteration and still writes its last
// iterate and its report, marked as not converged. A second signal ends the process at once (the
// default action). The previous handlers come back when it goes out of scope.
#pragma once

#include <atomic>
#include <csignal>

namespace footbench::cli {

class StopOnSignal {
 public:
  StopOnSignal() {
    requested().store(false);
    struct sigaction action {};
    action.sa_handler = &StopOnSignal::handle;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND;  // the second signal takes the default action
    sigaction(SIGINT, &action, &previous_int_);
    sigaction(SIGTERM, &action, &previous_term_);
  }
  ~StopOnSignal() {
    sigaction(SIGINT, &previous_int_, nullptr);
    sigaction(SIGTERM, &previous_term_, nullptr);
  }
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

  const std::atomic<bool>* flag() const { return &requested(); }

 private:
  static std::atomic<bool>& requested() {
    static std::atomic<bool> flag{false};
    static_assert(std::atomic<bool>::is_always_lock_free);  // safe to store from a handler
    return flag;
  }
  static void handle(int) { requested().store(true); }

  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
};

}  // namespace footbench::cli
