// Paths in the system's temporary folder that belong to this test process alone.
// ctest runs every test in its own process, several at once (-j), and CI may run two build
// trees' tests on one machine: under a fixed name such as /tmp/footbench_x one test would
// truncate a file while another reads it. The process id in the name keeps them apart, and
// every path handed out is removed when the process exits normally.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <mutex>
#include <string>
#include <system_error>
#include <vector>

namespace footbench::test {

class ProcessTempPaths {
 public:
  static ProcessTempPaths& instance() {
    static ProcessTempPaths paths;
    return paths;
  }
  std::filesystem::path make(const std::string& stem, const std::string& extension) {
    const std::filesystem::path p =
        std::filesystem::temp_directory_path() / (stem + "_" + std::to_string(::getpid()) + extension);
    const std::lock_guard<std::mutex> lock(mutex_);
    handed_out_.push_back(p);
    return p;
  }
  ~ProcessTempPaths() {
    std::error_code ignored;
    for (const std::filesystem::path& p : handed_out_) std::filesystem::remove_all(p, ignored);
  }

 private:
  std::mutex mutex_;
  std::vector<std::filesystem::path> handed_out_;
};

// temp/<stem>_<pid><extension>; nothing is created.
inline std::filesystem::path process_temp_path(const std::string& stem, const std::string& extension = "") {
  return ProcessTempPaths::instance().make(stem, extension);
}

}  // namespace footbench::test
