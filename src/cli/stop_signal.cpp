#include "cli/stop_signal.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <thread>

#include "io/output_dir.hpp"

namespace footbench::cli {
namespace {

int pipe_fds[2] = {-1, -1};

void on_signal(int sig) {
  if (StopOnSignal::request_stop()) return;  // the solve stops at its next iteration
  const unsigned char byte = static_cast<unsigned char>(sig);
  (void)!write(pipe_fds[1], &byte, 1);
}

}  // namespace

void start_signal_watch() {
  if (pipe(pipe_fds) != 0) return;  // no watch: the default actions stay
  fcntl(pipe_fds[0], F_SETFD, FD_CLOEXEC);
  fcntl(pipe_fds[1], F_SETFD, FD_CLOEXEC);
  std::thread([] {
    unsigned char byte = 0;
    while (read(pipe_fds[0], &byte, 1) != 1) {
    }
    remove_live_staging();
    const char* name = byte == SIGINT ? "SIGINT" : "SIGTERM";
    char text[200];
    const int n = std::snprintf(text, sizeof text,
                                "footbench: stopped by %s: the output being written was removed "
                                "(a previous complete output is kept) (exit status 3)\n",
                                name);
    if (n > 0) (void)!write(STDERR_FILENO, text, static_cast<std::size_t>(n));
    _exit(3);
  }).detach();
  StopOnSignal::watching().store(true);
  struct sigaction action {};
  action.sa_handler = &on_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

}  // namespace footbench::cli
