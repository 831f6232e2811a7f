#include "sweep/process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace footbench::sweep {
namespace {

namespace fs = std::filesystem;

ExitInfo decode(int status) {
  ExitInfo e;
  if (WIFEXITED(status)) {
    e.exited = true;
    e.code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    e.signal = WTERMSIG(status);
  }
  return e;
}

// posix_spawnp of argv with stdout and stderr to the given files (opened for appending).
pid_t start(const std::vector<std::string>& argv, const fs::path& out, const fs::path& err, int* error) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  pid_t pid = -1;
  *error = posix_spawnp(&pid, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return *error == 0 ? pid : -1;
}

ExitInfo wait_pid(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error("waitpid " + std::to_string(pid) + ": " + std::strerror(errno));
  return decode(status);
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::string ExitInfo::text() const {
  if (exited) return "exit status " + std::to_string(code);
  return "killed by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
}

ChildProcess ChildProcess::spawn(const std::vector<std::string>& argv, const fs::path& log) {
  int error = 0;
  const pid_t pid = start(argv, log, log, &error);
  if (pid < 0) throw std::runtime_error("cannot start " + argv.front() + ": " + std::strerror(error));
  return ChildProcess(pid);
}

std::optional<ExitInfo> ChildProcess::poll() {
  int status = 0;
  const pid_t r = waitpid(pid_, &status, WNOHANG);
  if (r == 0) return std::nullopt;
  if (r < 0) throw std::runtime_error("waitpid " + std::to_string(pid_) + ": " + std::strerror(errno));
  return decode(status);
}

ExitInfo ChildProcess::wait() { return wait_pid(pid_); }

Captured run_captured(const std::vector<std::string>& argv) {
  char out_name[] = "/tmp/footbench-capture-XXXXXX";
  char err_name[] = "/tmp/footbench-capture-XXXXXX";
  const int fo = mkstemp(out_name);
  const int fe = mkstemp(err_name);
  if (fo >= 0) close(fo);
  if (fe >= 0) close(fe);
  if (fo < 0 || fe < 0) throw std::runtime_error("cannot create a temporary file in /tmp");
  Captured c;
  int error = 0;
  const pid_t pid = start(argv, out_name, err_name, &error);
  if (pid < 0) {
    c.started = false;
    c.err = std::strerror(error);
  } else {
    c.exit = wait_pid(pid);
    c.out = slurp(out_name);
    c.err = slurp(err_name);
  }
  unlink(out_name);
  unlink(err_name);
  return c;
}

bool on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::stringstream s(path);
  std::string dir;
  while (std::getline(s, dir, ':')) {
    if (dir.empty()) continue;
    const fs::path p = fs::path(dir) / program;
    if (access(p.c_str(), X_OK) == 0 && fs::is_regular_file(p)) return true;
  }
  return false;
}

fs::path current_executable() { return fs::read_symlink("/proc/self/exe"); }

}  // namespace footbench::sweep
