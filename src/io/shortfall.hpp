// What a finished run could not deliver: a load point that did not converge, a comparison that
// could not be made (a reference curve missing, unreadable or malformed; too few converged points
// in the force range), a figure element that could not be drawn. Each names the item and the
// reason. A run with shortfalls still writes its results; the command exits with status 3
// (src/cli/exit_status.hpp) and lists them at the end of its output and in its JSON report.
#pragma once

#include <string>
#include <vector>

namespace footbench {

struct Shortfall {
  std::string item;    // "ker1987/1_intact_natali at 1200 N", "ker1987/1_intact_natali vs ker1987_a_intact"
  std::string reason;  // "residual above tolerance: ...", "reference_data/x.csv: file: cannot be opened"
  bool operator==(const Shortfall&) const = default;
};

using Shortfalls = std::vector<Shortfall>;

inline void append(Shortfalls& to, const Shortfalls& from) { to.insert(to.end(), from.begin(), from.end()); }

}  // namespace footbench
