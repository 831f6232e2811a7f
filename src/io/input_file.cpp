#include "io/input_file.hpp"

#include <fstream>
#include <system_error>

#include "io/input_error.hpp"

namespace footbench {
namespace fs = std::filesystem;

namespace {

std::string size_text(std::uintmax_t bytes) {
  if (bytes >= (1u << 20)) return std::to_string(bytes >> 20) + " MiB";
  return std::to_string(bytes) + " bytes";
}

}  // namespace

void check_input_file(const fs::path& path, const std::string& label, std::uintmax_t max_bytes) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw InputError(label, "file", "", "no such file");
  if (fs::is_directory(st)) throw InputError(label, "file", "", "is a directory, not a file");
  if (!fs::is_regular_file(st))
    throw InputError(label, "file", "", "is not a regular file (a FIFO, device or socket is not read)");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw InputError(label, "file", "", "cannot be read (" + ec.message() + ")");
  if (size > max_bytes)
    throw InputError(label, "file", "", "is " + size_text(size) + ", larger than the limit of " +
                                            size_text(max_bytes) + " for an input file");
}

std::string read_input_file(const fs::path& path, const std::string& label, std::uintmax_t max_bytes) {
  check_input_file(path, label, max_bytes);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(label, "file", "", "cannot be opened for reading");
  std::string text;
  text.resize(static_cast<std::size_t>(fs::file_size(path)));
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad() || static_cast<std::size_t>(in.gcount()) != text.size())
    throw InputError(label, "file", "", "cannot be read (changed while it was read?)");
  // Grown since the size was taken: read the rest, still within the limit.
  char extra[4096];
  while (in.read(extra, sizeof extra) || in.gcount() > 0) {
    text.append(extra, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes)
      throw InputError(label, "file", "", "grew past the limit of " + size_text(max_bytes) + " while it was read");
  }
  return text;
}

}  // namespace footbench
