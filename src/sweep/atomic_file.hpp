// Files that are either absent or complete: written under a temporary name in the same folder
// and renamed into place (rename(2) is atomic within a file system), so a process killed while
// writing leaves only a *.tmp-<host>-<pid> file, never a half-written one under the final name.
// (No fsync: this guards against a killed process, which is what a cancelled task is, not
// against the loss of power.)
#pragma once

#include <filesystem>
#include <string>

namespace footbench::sweep {

// Writes `text` to `file` atomically; std::runtime_error naming the file on failure.
void write_file_atomically(const std::filesystem::path& file, const std::string& text);

// "<name>.tmp-<host>-<pid>" next to `path`: unique per process, even on a shared file system.
std::filesystem::path temporary_sibling(const std::filesystem::path& path);

}  // namespace footbench::sweep
