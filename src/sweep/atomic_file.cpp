#include "sweep/atomic_file.hpp"

#include <unistd.h>

#include <climits>
#include <cstdio>
#include <stdexcept>

namespace footbench::sweep {

std::filesystem::path temporary_sibling(const std::filesystem::path& path) {
  char host[HOST_NAME_MAX + 1] = {};
  if (gethostname(host, sizeof host - 1) != 0) host[0] = '\0';
  return path.parent_path() /
         (path.filename().string() + ".tmp-" + std::string(host) + "-" + std::to_string(getpid()));
}

void write_file_atomically(const std::filesystem::path& file, const std::string& text) {
  const std::filesystem::path tmp = temporary_sibling(file);
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw std::runtime_error(file.string() + ": cannot write " + tmp.string());
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fflush(f) == 0;
  if (std::fclose(f) != 0 || !ok) {
    std::remove(tmp.c_str());
    throw std::runtime_error(file.string() + ": write failed");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw std::runtime_error(file.string() + ": cannot rename into place (" + ec.message() + ")");
  }
}

}  // namespace footbench::sweep
