// Two-column law tables (CSV) for the table-based laws, and their validation.
//
// File format (docs/laws.md): optional comment lines starting with '#' (source, units, how the
// numbers were made), then one header line naming both columns with their SI unit, then >= 2
// data rows "x,y". Blank lines are ignored; every other line must be a data row. Headers:
//   kStressStrain   strain_unitless,stress_Pa     (strain = l / l_s - 1; engineering stress)
//   kForceStrain    strain_unitless,force_N
//   kMomentAngle    angle_rad,moment_Nm           (coordinate angle; moment in the +q sense)
// Rules: every value finite, x strictly increasing, and for the two tension kinds y
// non-decreasing (a passive tension that never drops with stretch; the PCHIP interpolant then
// stays monotone too). Violations are InputError naming file, row (and line), column and value.
#pragma once

#include <string>
#include <vector>

#include "laws/law_common.hpp"

namespace footbench {

enum class LawTableKind { kStressStrain, kForceStrain, kMomentAngle };

// The expected header names of a kind, e.g. {"strain_unitless", "stress_Pa"}.
struct LawTableColumns {
  const char* x;
  const char* y;
};
LawTableColumns law_table_columns(LawTableKind kind);

struct LawTable {
  std::string file;                   // where it came from (or a description for in-memory data)
  std::vector<std::string> comments;  // the '#' lines, without the '#'
  std::vector<double> x, y;
  std::vector<int> lines;             // 1-based file line of each row (empty for in-memory data)
};

// Reads and validates a law table of the given kind. Throws InputError for an unreadable file,
// a wrong header, a malformed or non-finite value, too few rows, or a monotonicity violation.
LawTable read_law_table(const std::string& path, LawTableKind kind);
// The same for the text of a file; `path` labels the messages.
LawTable parse_law_table(const std::string& text, const std::string& path, LawTableKind kind);

// The checks read_law_table applies to its rows, for tables built in memory (rows named
// "row i" then, 1-based).
void validate_law_table(const LawTable& table, LawTableKind kind);

}  // namespace footbench
