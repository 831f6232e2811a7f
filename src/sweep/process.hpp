// Child processes for a sweep: a task's footbench command (output to its log file), and the SLURM
// commands (sbatch, squeue) whose output is read back. POSIX spawn; the child inherits the
// environment and the process group (so Ctrl-C or a SLURM cancel reaches it too).
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace footbench::sweep {

struct ExitInfo {
  bool exited = false;  // normal exit (code), else killed by `signal`
  int code = 0;
  int signal = 0;
  std::string text() const;  // "exit status 2", "killed by signal 9 (Killed)"
};

class ChildProcess {
 public:
  // Starts argv[0] (looked up on PATH if it has no '/') with stdin /dev/null and stdout and
  // stderr appended to `log`. std::runtime_error if it cannot be started.
  static ChildProcess spawn(const std::vector<std::string>& argv, const std::filesystem::path& log);

  std::optional<ExitInfo> poll();  // finished? (no wait)
  ExitInfo wait();
  pid_t pid() const { return pid_; }

 private:
  explicit ChildProcess(pid_t pid) : pid_(pid) {}
  pid_t pid_;
};

struct Captured {
  ExitInfo exit;
  std::string out, err;
  bool started = true;  // false: the program could not be run (not found)
};

// Runs argv to completion and returns what it printed.
Captured run_captured(const std::vector<std::string>& argv);

// Whether `program` is an executable file on PATH.
bool on_path(const std::string& program);

// The path of the running executable (/proc/self/exe).
std::filesystem::path current_executable();

}  // namespace footbench::sweep
