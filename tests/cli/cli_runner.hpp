// Running the footbench executable (FOOTBENCH_CLI) as a user does, for the command-line tests:
// exit status, stdout and stderr, in a temporary folder of its own.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "../temp_path.hpp"

namespace footbench::test {

class CliDir {
 public:
  explicit CliDir(const std::string& name)
      : path_(process_temp_path("footbench_cli_" + name)) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~CliDir() { std::filesystem::remove_all(path_); }
  CliDir(const CliDir&) = delete;
  CliDir& operator=(const CliDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::string str(const std::string& child = "") const { return (path_ / child).string(); }

 private:
  std::filesystem::path path_;
};

inline std::string read_text_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct CliRun {
  int status = -1;  // exit status (-1: killed by a signal)
  std::string out, err;
};

// `footbench ARGS` (ARGS already shell-safe), stdout and stderr kept in `dir`; `timeout_s` > 0
// kills it after that many seconds (status -1), so that a hang fails the test instead of CI.
inline CliRun run_footbench(const std::string& args, const std::filesystem::path& dir, int timeout_s = 300) {
  const std::filesystem::path out = dir / "cli_stdout.txt", err = dir / "cli_stderr.txt";
  const std::string cmd = (timeout_s > 0 ? "timeout -s KILL " + std::to_string(timeout_s) + " " : std::string()) +
                          FOOTBENCH_CLI + " " + args + " > " + out.string() + " 2> " + err.string();
  const int rc = std::system(cmd.c_str());
  CliRun r;
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  if (r.status == 137) r.status = -1;  // killed by timeout
  r.out = read_text_file(out);
  r.err = read_text_file(err);
  return r;
}

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace footbench::test
