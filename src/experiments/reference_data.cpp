// Strict reader of footbench-reference-1 files (see reference_data.hpp, reference_data/README.md).
#include "experiments/reference_data.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "io/input_error.hpp"
#include "io/input_file.hpp"

namespace footbench {
namespace {

constexpr std::string_view kFormat = "footbench-reference-1";

// Keys every file has (the unit-suffixed and conditional keys are added per file).
const std::vector<std::string>& always_required_keys() {
  static const std::vector<std::string> keys = {
      "format",      "id",          "curve",         "experiment",   "source",
      "digitised_from", "source_series", "figure",   "condition",    "branch",
      "x_column",    "x_description", "y_column",    "y_description", "force_scale",
      "deformation_scale", "scaling_source", "model_quantity", "points"};
  return keys;
}

// Key families whose name ends in the deformation unit of the file.
const std::vector<std::string>& deformation_unit_key_prefixes() {
  static const std::vector<std::string> prefixes = {"deformation_offset_", "tolerance_rms_",
                                                    "tolerance_max_"};
  return prefixes;
}

std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string out;
  for (size_t i = 0; i < v.size(); ++i) out += (i ? sep : "") + v[i];
  return out;
}

bool valid_key(const std::string& k) {
  if (k.empty() || !(k[0] >= 'a' && k[0] <= 'z')) return false;
  return std::all_of(k.begin(), k.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == 'N';
  });
}

// Whole-text number; nullopt if the text is not exactly one number.
std::optional<double> parse_number(const std::string& s) {
  double v = 0;
  const char* end = s.data() + s.size();
  auto [ptr, ec] = std::from_chars(s.data(), end, v);
  if (ec != std::errc() || ptr != end || s.empty()) return std::nullopt;
  return v;
}

std::optional<long> parse_int(const std::string& s) {
  long v = 0;
  const char* end = s.data() + s.size();
  auto [ptr, ec] = std::from_chars(s.data(), end, v);
  if (ec != std::errc() || ptr != end || s.empty()) return std::nullopt;
  return v;
}

// Unit from a column-name suffix; empty if the suffix is not among `units`.
std::string unit_suffix(const std::string& column, const std::vector<std::string>& units) {
  for (const auto& u : units) {
    const std::string suffix = "_" + u;
    if (column.size() > suffix.size() &&
        column.compare(column.size() - suffix.size(), suffix.size(), suffix) == 0)
      return u;
  }
  return {};
}

std::string branch_name(ReferenceBranch b) {
  switch (b) {
    case ReferenceBranch::kLoading: return "loading";
    case ReferenceBranch::kUnloading: return "unloading";
    case ReferenceBranch::kLoop: return "loop";
  }
  return "?";
}

class Parser {
 public:
  Parser(std::string_view text, const std::filesystem::path& path)
      : text_(text), path_(path), file_(path.string()) {}

  ReferenceCurve parse() {
    split_lines();
    split_metadata();
    check_keys();
    fill_metadata();
    read_data();
    check_rows_and_order();
    return std::move(c_);
  }

 private:
  [[noreturn]] void fail(const std::string& key, const std::string& value,
                         const std::string& rule) const {
    throw InputError(file_, key, value, rule);
  }
  static std::string line_key(size_t line) { return "line " + std::to_string(line); }

  void split_lines() {
    const std::string_view text = text_;
    if (text.empty()) fail("file", "", "is empty");
    size_t start = 0;
    while (start < text.size()) {
      size_t nl = text.find('\n', start);
      if (nl == std::string::npos) nl = text.size();
      lines_.emplace_back(text.substr(start, nl - start));
      start = nl + 1;
    }
    for (size_t i = 0; i < lines_.size(); ++i) {
      if (lines_[i].find('\r') != std::string::npos)
        fail(line_key(i + 1), "", "carriage return found: lines must end in \\n only");
      if (lines_[i].empty()) fail(line_key(i + 1), "", "empty line");
    }
  }

  // `# key: value` lines first, then the header row.
  void split_metadata() {
    size_t i = 0;
    for (; i < lines_.size() && lines_[i][0] == '#'; ++i) {
      const std::string& l = lines_[i];
      const size_t colon = l.find(": ");
      if (l.size() < 2 || l[1] != ' ' || colon == std::string::npos)
        fail(line_key(i + 1), l, "metadata lines must read '# key: value'");
      const std::string key = l.substr(2, colon - 2);
      const std::string value = l.substr(colon + 2);
      if (!valid_key(key))
        fail(line_key(i + 1), l, "metadata key must be lower case letters, digits and _");
      if (value.empty() || value.front() == ' ' || value.back() == ' ')
        fail(key, value, "value must be non-empty without leading or trailing spaces");
      if (auto it = key_line_.find(key); it != key_line_.end())
        fail(key, value, "duplicate key (first on line " + std::to_string(it->second) + ")");
      key_line_[key] = i + 1;
      c_.metadata.emplace_back(key, value);
    }
    if (c_.metadata.empty()) fail("line 1", lines_[0], "expected '# format: footbench-reference-1'");
    if (i >= lines_.size()) fail("header", "", "missing header row after the metadata");
    header_line_ = i;
  }

  const std::string* find(const std::string& key) const {
    for (const auto& [k, v] : c_.metadata)
      if (k == key) return &v;
    return nullptr;
  }
  const std::string& get(const std::string& key) const {
    const std::string* v = find(key);
    if (!v) fail(key, "", "missing metadata key");
    return *v;
  }

  // The set of keys this file must have follows from branch, x_column and y_column.
  void check_keys() {
    const std::string& format = get("format");
    if (format != kFormat) fail("format", format, "must be " + std::string(kFormat));

    const std::string& branch = get("branch");
    if (branch == "loading") c_.branch = ReferenceBranch::kLoading;
    else if (branch == "unloading") c_.branch = ReferenceBranch::kUnloading;
    else if (branch == "loop") c_.branch = ReferenceBranch::kLoop;
    else fail("branch", branch, "must be loading, unloading or loop");

    c_.x_column = get("x_column");
    c_.deformation_unit = unit_suffix(c_.x_column, {"mm", "1"});
    if (c_.deformation_unit.empty())
      fail("x_column", c_.x_column, "the deformation column name must end in _mm or _1");
    c_.y_column = get("y_column");
    c_.force_unit = unit_suffix(c_.y_column, {"N", "kN", "bw"});
    if (c_.force_unit.empty())
      fail("y_column", c_.y_column, "the force column name must end in _N, _kN or _bw");

    const std::string& u = c_.deformation_unit;
    std::vector<std::string> required = always_required_keys();
    required.push_back("deformation_offset_" + u);
    const bool loop = c_.branch == ReferenceBranch::kLoop;
    const bool compared = c_.branch != ReferenceBranch::kUnloading;
    const bool bw = c_.force_unit == "bw";
    // Conditional keys: name -> (applies, when it applies).
    const std::vector<std::tuple<std::string, bool, std::string>> conditional = {
        {"loading_rows", loop, "branch is loop"},
        {"unloading_rows", loop, "branch is loop"},
        {"tolerance_rms_" + u, compared, "branch is loading or loop (unloading is not compared)"},
        {"tolerance_max_" + u, compared, "branch is loading or loop (unloading is not compared)"},
        {"tolerance_reason", compared, "branch is loading or loop (unloading is not compared)"},
        {"body_weight_N", bw, "the force unit is bw"},
    };
    for (const auto& [k, applies, when] : conditional)
      if (applies) required.push_back(k);
    const std::set<std::string> expected(required.begin(), required.end());

    for (const auto& [k, v] : c_.metadata) {
      if (expected.count(k)) continue;
      for (const auto& [ck, applies, when] : conditional)
        if (k == ck) fail(k, v, "only allowed when " + when + " (branch here: " + branch +
                                    ", y_column: " + c_.y_column + ")");
      for (const auto& p : deformation_unit_key_prefixes())
        if (k.rfind(p, 0) == 0)
          fail(k, v, "unit suffix must be that of x_column " + c_.x_column + ": " + p + u);
      fail(k, v, "unknown metadata key; known keys: " + join(required, ", "));
    }
    for (const auto& k : required)
      if (!find(k)) fail(k, "", "missing metadata key");
  }

  double number_key(const std::string& key, bool positive) const {
    const std::string& s = get(key);
    const auto v = parse_number(s);
    if (!v || !std::isfinite(*v)) fail(key, s, "must be a finite number");
    if (positive && !(*v > 0)) fail(key, s, "must be > 0");
    return *v;
  }

  std::optional<double> tolerance_key(const std::string& key) const {
    const std::string& s = get(key);
    if (s == "TBD") return std::nullopt;
    const auto v = parse_number(s);
    if (!v || !std::isfinite(*v) || !(*v > 0))
      fail(key, s, "must be TBD or a finite number > 0 (in " + c_.deformation_unit + ")");
    return v;
  }

  long positive_int_key(const std::string& key) const {
    const std::string& s = get(key);
    const auto v = parse_int(s);
    if (!v || *v < 1) fail(key, s, "must be a positive integer");
    return *v;
  }

  void fill_metadata() {
    c_.file = file_;
    c_.id = get("id");
    const std::string stem = path_.stem().string();
    if (c_.id != stem) fail("id", c_.id, "must equal the file name without .csv (" + stem + ")");
    c_.curve = get("curve");
    c_.experiment = get("experiment");
    if (c_.curve.rfind(c_.experiment + "_", 0) != 0)
      fail("curve", c_.curve, "must start with the experiment '" + c_.experiment + "_'");
    const std::string expected_id = c_.curve + "_" + branch_name(c_.branch);
    if (c_.id != expected_id)
      fail("id", c_.id, "must be <curve>_<branch> = " + expected_id);
    positive_int_key("source_series");
    c_.force_scale = number_key("force_scale", true);
    c_.deformation_scale = number_key("deformation_scale", true);
    c_.deformation_offset = number_key("deformation_offset_" + c_.deformation_unit, false);
    if (c_.force_unit == "bw") c_.body_weight_N = number_key("body_weight_N", true);
    points_ = positive_int_key("points");
    if (points_ < 2) fail("points", get("points"), "a curve needs at least 2 points");
    if (c_.branch != ReferenceBranch::kUnloading) {
      c_.tolerance_rms = tolerance_key("tolerance_rms_" + c_.deformation_unit);
      c_.tolerance_max = tolerance_key("tolerance_max_" + c_.deformation_unit);
      if (c_.tolerance_rms && c_.tolerance_max && *c_.tolerance_max < *c_.tolerance_rms)
        fail("tolerance_max_" + c_.deformation_unit, get("tolerance_max_" + c_.deformation_unit),
             "must be >= tolerance_rms_" + c_.deformation_unit);
      c_.tolerance_reason = get("tolerance_reason");
    }
  }

  void read_data() {
    const std::string expected_header = c_.x_column + "," + c_.y_column;
    const std::string& header = lines_[header_line_];
    if (header != expected_header)
      fail(line_key(header_line_ + 1) + " (header)", header,
           "must be x_column,y_column = " + expected_header);
    for (size_t i = header_line_ + 1; i < lines_.size(); ++i) {
      const std::string& l = lines_[i];
      if (l[0] == '#') fail(line_key(i + 1), l, "metadata lines must come before the header");
      std::vector<std::string> fields;
      size_t start = 0;
      while (true) {
        const size_t comma = l.find(',', start);
        fields.push_back(l.substr(start, comma == std::string::npos ? std::string::npos
                                                                    : comma - start));
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
      if (fields.size() != 2)
        fail(line_key(i + 1), l,
             "expected 2 comma-separated columns (" + expected_header + "), found " +
                 std::to_string(fields.size()));
      const std::string* names[2] = {&c_.x_column, &c_.y_column};
      double values[2] = {0, 0};
      for (int k = 0; k < 2; ++k) {
        const auto v = parse_number(fields[k]);
        if (!v || !std::isfinite(*v))
          fail(line_key(i + 1) + " " + *names[k], fields[k], "must be a finite number");
        values[k] = *v;
      }
      c_.x.push_back(values[0]);
      c_.y.push_back(values[1]);
      data_line_.push_back(i + 1);
    }
    if (static_cast<long>(c_.x.size()) != points_)
      fail("points", get("points"),
           "the file has " + std::to_string(c_.x.size()) + " data rows");
  }

  // "19-21,2-9" -> 19 20 21 2 3 ... 9; each row 1..points, no repeats.
  std::vector<int> parse_rows(const std::string& key) const {
    const std::string& s = get(key);
    std::vector<int> rows;
    std::set<int> seen;
    size_t start = 0;
    while (start <= s.size()) {
      size_t comma = s.find(',', start);
      if (comma == std::string::npos) comma = s.size();
      const std::string item = s.substr(start, comma - start);
      const size_t dash = item.find('-');
      const auto a = parse_int(item.substr(0, dash));
      const auto b = dash == std::string::npos ? a : parse_int(item.substr(dash + 1));
      if (!a || !b)
        fail(key, s, "must be a comma-separated list of data rows or ranges a-b, e.g. 19-21,2-9");
      if (*a > *b) fail(key, s, "range " + item + " runs backwards (write rows in order a <= b)");
      for (long r = *a; r <= *b; ++r) {
        if (r < 1 || r > points_)
          fail(key, s, "row " + std::to_string(r) + " is outside 1.." + std::to_string(points_));
        if (!seen.insert(static_cast<int>(r)).second)
          fail(key, s, "row " + std::to_string(r) + " listed twice");
        rows.push_back(static_cast<int>(r));
      }
      start = comma + 1;
    }
    if (rows.size() < 2) fail(key, s, "a branch needs at least 2 rows");
    return rows;
  }

  // The loading branch must run from low to high deformation (the digitised branches do;
  // spec reference_data/README.md). The unloading branch has no order rule: the digitiser may
  // step back round the loop tip.
  void check_rows_and_order() {
    std::vector<int> loading;
    if (c_.branch == ReferenceBranch::kLoop) {
      c_.loading_rows = parse_rows("loading_rows");
      c_.unloading_rows = parse_rows("unloading_rows");
      loading = c_.loading_rows;
    } else if (c_.branch == ReferenceBranch::kLoading) {
      for (int r = 1; r <= static_cast<int>(c_.x.size()); ++r) loading.push_back(r);
    }
    for (size_t k = 1; k < loading.size(); ++k) {
      const size_t prev = static_cast<size_t>(loading[k - 1] - 1);
      const size_t cur = static_cast<size_t>(loading[k] - 1);
      if (c_.x[cur] < c_.x[prev])
        fail(line_key(data_line_[cur]) + " " + c_.x_column, to_text(c_.x[cur]),
             "the loading branch must not decrease in deformation (previous loading row, line " +
                 std::to_string(data_line_[prev]) + ": " + to_text(c_.x[prev]) + ")");
    }
  }

  std::string_view text_;
  std::filesystem::path path_;
  std::string file_;
  std::vector<std::string> lines_;
  std::map<std::string, size_t> key_line_;
  size_t header_line_ = 0;
  std::vector<size_t> data_line_;  // file line of each data row
  long points_ = 0;
  ReferenceCurve c_;
};

ForceDeformationCurve scaled_rows(const ReferenceCurve& c, const std::vector<int>& rows,
                                  const std::string& name) {
  ForceDeformationCurve out;
  out.name = name;
  out.force_unit = c.force_unit;
  out.deformation_unit = c.deformation_unit;
  for (int r : rows) {
    const size_t i = static_cast<size_t>(r - 1);
    out.force.push_back(c.y[i] * c.force_scale);
    out.deformation.push_back(c.x[i] * c.deformation_scale + c.deformation_offset);
  }
  return out;
}

std::vector<int> all_rows(const ReferenceCurve& c) {
  std::vector<int> rows(c.x.size());
  for (size_t i = 0; i < rows.size(); ++i) rows[i] = static_cast<int>(i + 1);
  return rows;
}

std::vector<std::string> csv_stems(const std::filesystem::path& dir) {
  std::vector<std::string> stems;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.is_regular_file() && e.path().extension() == ".csv") stems.push_back(e.path().stem().string());
  if (ec) throw InputError(dir.string(), "directory", "", "cannot be listed: " + ec.message());
  std::sort(stems.begin(), stems.end());
  return stems;
}

}  // namespace

const std::string& ReferenceCurve::meta(std::string_view key) const {
  for (const auto& [k, v] : metadata)
    if (k == key) return v;
  throw InputError(file, std::string(key), "", "no such metadata key in this reference file");
}

ForceDeformationCurve ReferenceCurve::compared() const {
  return scaled_rows(*this, all_rows(*this), id);
}

ForceDeformationCurve ReferenceCurve::loading_branch() const {
  switch (branch) {
    case ReferenceBranch::kLoading: return scaled_rows(*this, all_rows(*this), id);
    case ReferenceBranch::kLoop:
      return scaled_rows(*this, loading_rows, id + " (loading_rows " + meta("loading_rows") + ")");
    case ReferenceBranch::kUnloading: break;
  }
  throw InputError(file, "branch", "unloading", "an unloading file has no loading branch");
}

ForceDeformationCurve ReferenceCurve::unloading_branch() const {
  switch (branch) {
    case ReferenceBranch::kUnloading: return scaled_rows(*this, all_rows(*this), id);
    case ReferenceBranch::kLoop:
      return scaled_rows(*this, unloading_rows,
                         id + " (unloading_rows " + meta("unloading_rows") + ")");
    case ReferenceBranch::kLoading: break;
  }
  throw InputError(file, "branch", "loading", "a loading file has no unloading branch");
}

ReferenceCurve parse_reference_curve(std::string_view text, const std::filesystem::path& path) {
  return Parser(text, path).parse();
}

ReferenceCurve read_reference_curve(const std::filesystem::path& path) {
  return parse_reference_curve(read_input_file(path, path.string()), path);
}

ReferenceCurve find_reference_curve(const std::filesystem::path& dir, const std::string& id) {
  const auto path = dir / (id + ".csv");
  if (!std::filesystem::is_regular_file(path))
    throw InputError(dir.string(), "id", id,
                     "no reference curve with this id; available: " + join(csv_stems(dir), ", "));
  return read_reference_curve(path);
}

ReferenceCurve find_loading_reference(const std::filesystem::path& dir, const std::string& curve) {
  const auto loading = dir / (curve + "_loading.csv");
  const auto loop = dir / (curve + "_loop.csv");
  const bool has_loading = std::filesystem::is_regular_file(loading);
  const bool has_loop = std::filesystem::is_regular_file(loop);
  if (has_loading && has_loop)
    throw InputError(dir.string(), "curve", curve,
                     "both " + curve + "_loading.csv and " + curve + "_loop.csv exist");
  if (!has_loading && !has_loop)
    throw InputError(dir.string(), "curve", curve,
                     "no " + curve + "_loading.csv or " + curve + "_loop.csv; available: " +
                         join(csv_stems(dir), ", "));
  ReferenceCurve c = read_reference_curve(has_loading ? loading : loop);
  if (c.curve != curve)
    throw InputError(c.file, "curve", c.curve, "must be " + curve + " (the file name's curve)");
  return c;
}

std::vector<ReferenceCurve> read_reference_directory(const std::filesystem::path& dir) {
  std::vector<ReferenceCurve> out;
  for (const auto& stem : csv_stems(dir)) out.push_back(read_reference_curve(dir / (stem + ".csv")));
  return out;
}

std::filesystem::path default_reference_data_dir() {
  return std::filesystem::path(FOOTBENCH_SOURCE_DIR) / "reference_data";
}

double newtons_per_force_unit(const std::string& unit, double body_weight_N) {
  if (unit == "N") return 1.0;
  if (unit == "kN") return 1000.0;
  if (unit == "bw") {
    if (!(body_weight_N > 0) || !std::isfinite(body_weight_N))
      throw InputError("", "body_weight_N", to_text(body_weight_N), "must be a finite number > 0");
    return body_weight_N;
  }
  throw InputError("", "force unit", unit, "must be N, kN or bw");
}

ForceDeformationCurve with_force_unit(const ForceDeformationCurve& curve, const std::string& unit,
                                      double body_weight_N) {
  const double factor = newtons_per_force_unit(curve.force_unit, body_weight_N) /
                        newtons_per_force_unit(unit, body_weight_N);
  ForceDeformationCurve out = curve;
  out.force_unit = unit;
  for (double& f : out.force) f *= factor;
  return out;
}

}  // namespace footbench
