// Cells of the sweep's CSV files (plan.csv, sweep.csv): quoted only when they hold a comma, a
// quote or a line break (RFC 4180).
#pragma once

#include <string>

namespace footbench::sweep {

inline std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// Appends ",cell" to a row.
inline void append_cell(std::string& row, const std::string& cell) {
  row += ',';
  row += csv_cell(cell);
}

}  // namespace footbench::sweep
