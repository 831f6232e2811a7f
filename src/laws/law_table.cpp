#include "laws/law_table.hpp"

#include "io/input_file.hpp"
#include "util/trim.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace footbench {

LawTableColumns law_table_columns(LawTableKind kind) {
  switch (kind) {
    case LawTableKind::kStressStrain: return {"strain_unitless", "stress_Pa"};
    case LawTableKind::kForceStrain: return {"strain_unitless", "force_N"};
    case LawTableKind::kMomentAngle: return {"angle_rad", "moment_Nm"};
  }
  return {"?", "?"};
}

namespace {

// Splits at commas, trimming each field.
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    out.emplace_back(trim(std::string_view(line).substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

// "row 3 (line 7), column 2 (stress_Pa)" or "row 3, column 2 (stress_Pa)".
std::string where(std::size_t row, int line, int column, const char* name) {
  std::string s = "row " + std::to_string(row + 1);
  if (line > 0) s += " (line " + std::to_string(line) + ")";
  return s + ", column " + std::to_string(column) + " (" + name + ")";
}

bool is_tension(LawTableKind kind) { return kind != LawTableKind::kMomentAngle; }

}  // namespace

void validate_law_table(const LawTable& t, LawTableKind kind) {
  const LawTableColumns cols = law_table_columns(kind);
  const std::size_t n = t.x.size();
  if (t.y.size() != n)
    throw InputError(t.file, "rows", std::to_string(t.y.size()) + " y values",
                     "must match the " + std::to_string(n) + " x values");
  if (n < 2)
    throw InputError(t.file, "rows", std::to_string(n), "a law table needs >= 2 data rows");
  auto line = [&](std::size_t i) { return t.lines.empty() ? 0 : t.lines[i]; };
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(t.x[i]))
      throw InputError(t.file, where(i, line(i), 1, cols.x), shortest_text(t.x[i]), "must be a finite number");
    if (!std::isfinite(t.y[i]))
      throw InputError(t.file, where(i, line(i), 2, cols.y), shortest_text(t.y[i]), "must be a finite number");
    if (i == 0) continue;
    if (!(t.x[i] > t.x[i - 1]))
      throw InputError(t.file, where(i, line(i), 1, cols.x), shortest_text(t.x[i]),
                       "must be > " + shortest_text(t.x[i - 1]) + " of the previous row (" + cols.x +
                           " strictly increasing)");
    if (is_tension(kind) && t.y[i] < t.y[i - 1])
      throw InputError(t.file, where(i, line(i), 2, cols.y), shortest_text(t.y[i]),
                       "must be >= " + shortest_text(t.y[i - 1]) + " of the previous row (" + cols.y +
                           " non-decreasing: a passive tension may not drop with stretch)");
  }
}

LawTable read_law_table(const std::string& path, LawTableKind kind) {
  return parse_law_table(read_input_file(path, path), path, kind);
}

LawTable parse_law_table(const std::string& text, const std::string& path, LawTableKind kind) {
  const LawTableColumns cols = law_table_columns(kind);
  const std::string header = std::string(cols.x) + "," + cols.y;
  std::istringstream in(text);
  LawTable t;
  t.file = path;
  bool have_header = false;
  std::string raw;
  int line_no = 0;
  while (std::getline(in, raw)) {
    ++line_no;
    const std::string line(trim(raw));
    if (line.empty()) continue;
    if (line[0] == '#') {
      if (!have_header) {
        t.comments.emplace_back(trim(std::string_view(line).substr(1)));
        continue;
      }
      throw InputError(path, "line " + std::to_string(line_no), "\"" + line + "\"",
                       "comments are allowed only before the header");
    }
    const std::vector<std::string> f = split(line);
    if (!have_header) {
      const char* expected[2] = {cols.x, cols.y};
      if (f.size() != 2)
        throw InputError(path, "header (line " + std::to_string(line_no) + ")", "\"" + line + "\"",
                         "must be \"" + header + "\" (two columns, SI units)");
      for (int c = 0; c < 2; ++c)
        if (f[c] != expected[c])
          throw InputError(path, "header (line " + std::to_string(line_no) + "), column " +
                                     std::to_string(c + 1),
                           "\"" + f[c] + "\"",
                           std::string("must be \"") + expected[c] + "\" (header \"" + header +
                               "\", SI units)");
      have_header = true;
      continue;
    }
    const std::size_t row = t.x.size();
    if (f.size() != 2)
      throw InputError(path, "row " + std::to_string(row + 1) + " (line " + std::to_string(line_no) + ")",
                       "\"" + line + "\"", "must have 2 comma-separated values");
    double v[2];
    for (int c = 0; c < 2; ++c) {
      const std::string& s = f[c];
      const char* begin = s.data() + (!s.empty() && s[0] == '+' ? 1 : 0);
      const char* end = s.data() + s.size();
      const auto [ptr, ec] = std::from_chars(begin, end, v[c]);
      if (s.empty() || ec != std::errc() || ptr != end)
        throw InputError(path, where(row, line_no, c + 1, c == 0 ? cols.x : cols.y), "\"" + s + "\"",
                         "must be a number");
    }
    t.x.push_back(v[0]);
    t.y.push_back(v[1]);
    t.lines.push_back(line_no);
  }
  if (!have_header)
    throw InputError(path, "header", "", "missing; the first non-comment line must be \"" + header + "\"");
  validate_law_table(t, kind);
  return t;
}

}  // namespace footbench
