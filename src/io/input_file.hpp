// Reading an input file whole, safely: only a regular file (never a directory, FIFO, device or
// socket, which could block or never end), at most a size limit. Every refusal is an InputError
// naming the file: "x.toml: file: is a directory, not a file".
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace footbench {

// Largest input file footbench reads (models, experiments, tables, results, .osim files are
// kilobytes to a few megabytes).
inline constexpr std::uintmax_t kMaxInputFileBytes = 64u << 20;  // 64 MiB

// The text of `path`; `label` names the file in messages (usually the path as given).
std::string read_input_file(const std::filesystem::path& path, const std::string& label,
                            std::uintmax_t max_bytes = kMaxInputFileBytes);

// InputError unless `path` is a regular file of at most `max_bytes` (the checks of
// read_input_file, for readers that open the file themselves).
void check_input_file(const std::filesystem::path& path, const std::string& label,
                      std::uintmax_t max_bytes = kMaxInputFileBytes);

}  // namespace footbench
