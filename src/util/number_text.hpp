// Numbers as table text for report.md, validate.md and fit.md: "–" for a value that is not finite.
#pragma once

#include <cmath>
#include <sstream>
#include <string>

namespace footbench {

// Fixed-point with `digits` decimals ("2.116").
inline std::string fixed_text(double v, int digits = 3) {
  if (!std::isfinite(v)) return "–";
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

}  // namespace footbench
