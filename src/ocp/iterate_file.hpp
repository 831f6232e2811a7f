// An NLP iterate on disk, e.g. written every so many iterations from the solver's hook during a
// long solve, and read back as a warm start. Text, one value a line at full precision:
//   # footbench NLP iterate
//   # <free comment lines>
//   n = <count>
//   <x_0>
//   ...
// The file is replaced atomically (written next to it, then renamed), so an interrupted write
// leaves the previous iterate intact.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace footbench::ocp {

// Throws std::runtime_error naming the file if it cannot be written.
void write_iterate(const std::filesystem::path& path, std::span<const double> x,
                   const std::string& comment = "");

// Throws InputError (io/input_error.hpp) naming the file, the line and the value for a missing
// header, a count other than expected_size (if >= 0), a missing, extra or non-finite value.
std::vector<double> read_iterate(const std::filesystem::path& path, int expected_size = -1);

}  // namespace footbench::ocp
