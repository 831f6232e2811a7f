#include "io/storage.hpp"

#include "io/input_file.hpp"
#include "util/trim.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace footbench {

namespace {

constexpr std::string_view kWhitespace = " \t\r\f\v";

std::string in_quotes(std::string_view s) {
  std::string out(1, '"');  // appended piecewise: GCC 12 warns (-Wrestrict) on "\"" + string
  out.append(s);
  out.push_back('"');
  return out;
}

// Shortest text that reads back to the same double.
std::string number_text(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, r.ptr);
}

// Fields separated by runs of whitespace.
std::vector<std::string_view> split_whitespace(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (true) {
    i = s.find_first_not_of(kWhitespace, i);
    if (i == std::string_view::npos) break;
    std::size_t j = s.find_first_of(kWhitespace, i);
    if (j == std::string_view::npos) j = s.size();
    out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

// Header row: tab separated (fields trimmed, one trailing empty field from a trailing tab
// dropped) if it holds a tab, else whitespace separated.
std::vector<std::string_view> split_header(std::string_view s) {
  if (s.find('\t') == std::string_view::npos) return split_whitespace(s);
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t tab = s.find('\t', start);
    out.push_back(trim(s.substr(start, tab == std::string_view::npos ? std::string_view::npos : tab - start)));
    if (tab == std::string_view::npos) break;
    start = tab + 1;
  }
  if (out.size() > 1 && out.back().empty()) out.pop_back();
  return out;
}

// A whole token as a double ("+1.5" accepted); nullopt if it is not a number at all.
std::optional<double> parse_double(std::string_view token) {
  std::string_view t = token;
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  double v = 0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || r.ptr != t.data() + t.size()) return std::nullopt;
  // Out of range: overflow becomes +-inf (reported as non-finite), underflow 0 or subnormal.
  if (r.ec == std::errc::result_out_of_range) return std::strtod(std::string(t).c_str(), nullptr);
  if (r.ec != std::errc()) return std::nullopt;
  return v;
}

std::optional<long long> parse_integer(std::string_view token) {
  long long v = 0;
  const auto r = std::from_chars(token.data(), token.data() + token.size(), v);
  if (token.empty() || r.ec != std::errc() || r.ptr != token.data() + token.size()) return std::nullopt;
  return v;
}

std::string line_key(int line) { return "line " + std::to_string(line); }
std::string cell_key(int line, std::size_t column, const std::string& label) {
  return line_key(line) + ", column " + std::to_string(column + 1) + " (" + label + ")";
}

// The text's lines with their 1-based numbers ('\r' line ends removed).
std::vector<std::pair<int, std::string_view>> lines_of(std::string_view text) {
  std::vector<std::pair<int, std::string_view>> out;
  int number = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    out.emplace_back(++number, line);
    start = end + 1;
  }
  return out;
}

// The count a metadata key (nRows, nColumns) states, checked against the data.
void check_count(const StorageTable& t, const std::string& file, const char* key,
                 long long actual, const char* what) {
  const std::optional<std::string> v = t.find_metadata(key);
  if (!v) return;
  const std::optional<long long> n = parse_integer(*v);
  if (!n) throw InputError(file, key, *v, "must be an integer");
  if (*n != actual)
    throw InputError(file, key, *v,
                     "disagrees with the data: " + std::to_string(actual) + " " + what);
}

}  // namespace

std::optional<Eigen::Index> StorageTable::find_column(std::string_view label) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == label) return static_cast<Eigen::Index>(i);
  return std::nullopt;
}

Eigen::VectorXd StorageTable::column(std::string_view label) const {
  const std::optional<Eigen::Index> i = find_column(label);
  if (!i) throw std::out_of_range("storage table has no column \"" + std::string(label) + "\"");
  return data.col(*i);
}

std::optional<std::string> StorageTable::find_metadata(std::string_view key) const {
  for (const auto& [k, v] : metadata)
    if (k == key) return v;
  return std::nullopt;
}

StorageKind storage_kind_of(const std::filesystem::path& path, const std::string& file) {
  const std::string ext = path.extension().string();
  if (ext == ".mot") return StorageKind::kMotion;
  if (ext == ".sto") return StorageKind::kStorage;
  throw InputError(file, "file", in_quotes(path.filename().string()),
                   "an OpenSim storage file must end in .mot or .sto");
}

StorageTable parse_storage(std::string_view text, const std::string& file, StorageKind kind) {
  const std::vector<std::pair<int, std::string_view>> lines = lines_of(text);
  StorageTable t;
  std::size_t at = 0;
  // Header: free lines and key=value metadata up to `endheader`.
  bool ended = false;
  for (; at < lines.size() && !ended; ++at) {
    const auto [number, raw] = lines[at];
    const std::string_view line = trim(raw);
    if (line.empty()) continue;
    if (line == "endheader") {
      ended = true;
      continue;
    }
    const std::size_t eq = line.find('=');
    if (eq == std::string_view::npos) {
      if (t.name.empty() && t.description.empty() && t.metadata.empty())
        t.name = line;
      else
        t.description.emplace_back(line);
      continue;
    }
    const std::string key(trim(line.substr(0, eq)));
    const std::string value(trim(line.substr(eq + 1)));
    if (key.empty()) throw InputError(file, line_key(number), in_quotes(line), "metadata line without a key");
    if (t.find_metadata(key))
      throw InputError(file, line_key(number), in_quotes(line), "metadata key " + key + " given twice");
    t.metadata.emplace_back(key, value);
  }
  if (!ended)
    throw InputError(file, "endheader", "", "missing: the header must end with a line `endheader`");
  if (const std::optional<std::string> d = t.find_metadata("inDegrees")) {
    if (*d != "yes" && *d != "no") throw InputError(file, "inDegrees", *d, "must be yes or no");
    t.in_degrees = *d == "yes";
  } else if (kind == StorageKind::kMotion) {
    throw InputError(file, "inDegrees", "",
                     "missing: a .mot file must say inDegrees=yes or inDegrees=no");
  }
  // Header row.
  while (at < lines.size() && trim(lines[at].second).empty()) ++at;
  if (at == lines.size())
    throw InputError(file, "header row", "", "missing: no column names after endheader");
  const int header_line = lines[at].first;
  for (const std::string_view label : split_header(lines[at].second)) {
    const std::size_t c = t.columns.size();
    const std::string key = line_key(header_line) + ", column " + std::to_string(c + 1);
    if (label.empty()) throw InputError(file, key, "\"\"", "empty column name");
    if (c == 0 && label != "time")
      throw InputError(file, key, in_quotes(label), "the first column must be named time");
    if (const std::optional<Eigen::Index> prev = t.find_column(label))
      throw InputError(file, key, in_quotes(label),
                       "duplicate column name (also column " + std::to_string(*prev + 1) + ")");
    t.columns.emplace_back(label);
  }
  ++at;
  // Data rows.
  const std::size_t n_columns = t.columns.size();
  std::vector<double> values;
  std::size_t n_rows = 0;
  for (; at < lines.size(); ++at) {
    const auto [number, raw] = lines[at];
    const std::vector<std::string_view> fields = split_whitespace(raw);
    if (fields.empty()) continue;
    if (fields.size() != n_columns)
      throw InputError(file, line_key(number), std::to_string(fields.size()) + " values",
                       "a row must have " + std::to_string(n_columns) +
                           " values, one per column of the header row (line " +
                           std::to_string(header_line) + ")");
    for (std::size_t c = 0; c < n_columns; ++c) {
      const std::optional<double> v = parse_double(fields[c]);
      if (!v) throw InputError(file, cell_key(number, c, t.columns[c]), in_quotes(fields[c]), "must be a number");
      if (!std::isfinite(*v))
        throw InputError(file, cell_key(number, c, t.columns[c]), std::string(fields[c]),
                         "must be a finite number");
      if (c == 0 && n_rows > 0 && !(*v > values[(n_rows - 1) * n_columns]))
        throw InputError(file, cell_key(number, c, "time"), std::string(fields[c]),
                         "time must be strictly increasing (previous row: " +
                             number_text(values[(n_rows - 1) * n_columns]) + ")");
      values.push_back(*v);
    }
    ++n_rows;
  }
  if (n_rows == 0)
    throw InputError(file, line_key(header_line), "", "no data rows after the header row");
  t.data = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      values.data(), static_cast<Eigen::Index>(n_rows), static_cast<Eigen::Index>(n_columns));
  check_count(t, file, "nRows", static_cast<long long>(n_rows), "data rows");
  check_count(t, file, "nColumns", static_cast<long long>(n_columns), "columns (time included)");
  return t;
}

StorageTable read_storage(const std::filesystem::path& path, const std::string& file) {
  const std::string label = file.empty() ? path.string() : file;
  const StorageKind kind = storage_kind_of(path, label);
  // A regular file of at most 64 MiB (io/input_file.hpp): a FIFO or a link to a device is refused
  // before it is opened.
  return parse_storage(read_input_file(path, label), label, kind);
}

namespace {

[[noreturn]] void refuse(const std::string& what) {
  throw std::invalid_argument("storage writer: " + what);
}

// The reader takes any character but '\n' in a header line (tabs, a '\r' inside it).
bool has_newline(std::string_view s) { return s.find('\n') != std::string_view::npos; }

}  // namespace

std::string storage_text(const StorageTable& t, StorageKind kind) {
  // Refuse what the reader would refuse.
  const std::string_view name = trim(t.name);
  if (name != t.name || t.name.find('=') != std::string::npos || has_newline(t.name) ||
      t.name == "endheader")
    refuse("the name line " + in_quotes(t.name) + " must be free text without '=' or line breaks");
  for (const std::string& d : t.description)
    if (trim(d).empty() || trim(d) != d || d.find('=') != std::string::npos || has_newline(d) || d == "endheader")
      refuse("description line " + in_quotes(d) + " must be non-empty free text without '='");
  if (!t.in_degrees && kind == StorageKind::kMotion) refuse("inDegrees must be set (yes or no) in a .mot file");
  if (t.columns.empty() || t.columns[0] != "time") refuse("the first column must be named time");
  if (static_cast<std::size_t>(t.data.cols()) != t.columns.size())
    refuse(std::to_string(t.columns.size()) + " column names for " + std::to_string(t.data.cols()) + " data columns");
  if (t.data.rows() == 0) refuse("no data rows");
  for (std::size_t c = 0; c < t.columns.size(); ++c) {
    const std::string& label = t.columns[c];
    // The header row is written tab separated, so a name may hold spaces (the reader takes them).
    if (label.empty() || trim(label) != label || label.find_first_of("\t\n") != std::string::npos)
      refuse("column name " + in_quotes(label) + " must be non-empty, without tabs or surrounding whitespace");
    for (std::size_t p = 0; p < c; ++p)
      if (t.columns[p] == label) refuse("duplicate column name " + in_quotes(label));
  }
  for (Eigen::Index r = 0; r < t.data.rows(); ++r) {
    for (Eigen::Index c = 0; c < t.data.cols(); ++c)
      if (!std::isfinite(t.data(r, c)))
        refuse("row " + std::to_string(r + 1) + ", column " + t.columns[static_cast<std::size_t>(c)] +
               " = " + number_text(t.data(r, c)) + " is not finite");
    if (r > 0 && !(t.data(r, 0) > t.data(r - 1, 0)))
      refuse("time must be strictly increasing (row " + std::to_string(r + 1) + ")");
  }
  static const char* const kOwn[] = {"version", "nRows", "nColumns", "inDegrees"};
  std::map<std::string, int> seen;
  for (const auto& [k, v] : t.metadata) {
    if (trim(k).empty() || trim(k) != k || k.find('=') != std::string::npos || has_newline(k) ||
        has_newline(v) || trim(v) != v)
      refuse("metadata " + in_quotes(k) + "=" + in_quotes(v) + " must be key=value text on one line");
    if (++seen[k] > 1) refuse("metadata key " + k + " given twice");
  }
  // Header.
  // Without a name the file starts with its metadata, and free lines after it are description
  // (as the reader takes them).
  std::string out = t.name.empty() ? "version=1\n" : t.name + "\n";
  for (const std::string& d : t.description) out += d + "\n";
  if (!t.name.empty()) out += "version=1\n";
  out += "nRows=" + std::to_string(t.data.rows()) + "\n";
  out += "nColumns=" + std::to_string(t.data.cols()) + "\n";
  if (t.in_degrees) out += std::string("inDegrees=") + (*t.in_degrees ? "yes" : "no") + "\n";
  for (const auto& [k, v] : t.metadata) {
    bool own = false;
    for (const char* o : kOwn) own = own || k == o;
    if (!own) out += k + "=" + v + "\n";
  }
  out += "endheader\n";
  // Table.
  for (std::size_t c = 0; c < t.columns.size(); ++c) {
    if (c) out += '\t';
    out += t.columns[c];
  }
  out += '\n';
  for (Eigen::Index r = 0; r < t.data.rows(); ++r) {
    for (Eigen::Index c = 0; c < t.data.cols(); ++c) {
      if (c) out += '\t';
      out += number_text(t.data(r, c));
    }
    out += '\n';
  }
  return out;
}

void write_storage(const std::filesystem::path& path, const StorageTable& table) {
  const StorageKind kind = path.extension() == ".sto" ? StorageKind::kStorage : StorageKind::kMotion;
  std::string text;
  if (table.name.empty()) {
    StorageTable named = table;
    named.name = path.filename().string();
    text = storage_text(named, kind);
  } else {
    text = storage_text(table, kind);
  }
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error(path.string() + ": cannot open for writing");
  out << text;
  if (!out) throw std::runtime_error(path.string() + ": write failed");
}

}  // namespace footbench
