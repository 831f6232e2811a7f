#include "ocp/iterate_file.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include "io/input_error.hpp"
#include "io/input_file.hpp"

namespace footbench::ocp {
namespace {

constexpr const char* kHeader = "# footbench NLP iterate";

// Appends "v\n" in the shortest form that reads back to the same double.
void append_value(std::string& out, double v) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  (void)ec;  // 32 characters hold any double
  out.append(buffer, end);
  out += '\n';
}

void append_block(std::string& out, const char* key, std::span<const double> values) {
  out += key;
  out += " = " + std::to_string(values.size()) + '\n';
  for (double v : values) append_value(out, v);
}

// The lines of an iterate file, numbered from 1, with the file's name for the errors.
class Lines {
  // Only a regular file of at most 1 GiB (a FIFO would block, a device never end).
  static const std::filesystem::path& opened(const std::filesystem::path& path) {
    check_input_file(path, path.string(), std::uintmax_t{1} << 30);
    return path;
  }

 public:
  explicit Lines(const std::filesystem::path& path) : file_(path.string()), in_(opened(path)) {
    if (!in_) throw InputError(file_, "file", "", "cannot be opened");
  }
  bool next() {
    if (!std::getline(in_, line_)) return false;
    ++number_;
    return true;
  }
  const std::string& line() const { return line_; }
  const std::string& file() const { return file_; }
  std::string key() const { return "line " + std::to_string(number_); }

  // "<name> = <count>" on the current line (a non-negative integer).
  long count(const std::string& name) const {
    const std::string prefix = name + " = ";
    if (line_.rfind(prefix, 0) != 0) throw InputError(file_, key(), line_, "must be \"" + prefix + "<count>\"");
    char* end = nullptr;
    errno = 0;
    const long n = std::strtol(line_.c_str() + prefix.size(), &end, 10);
    if (errno != 0 || *end != '\0' || n < 0)
      throw InputError(file_, key(), line_, "the count must be a non-negative integer");
    return n;
  }

  // Whether the current line is a finite number; its value in v.
  bool number(double& v) const {
    char* end = nullptr;
    errno = 0;
    v = std::strtod(line_.c_str(), &end);
    return end != line_.c_str() && *end == '\0' && !(errno == ERANGE && std::abs(v) > 1) && std::isfinite(v);
  }

  // `count` values, one a line; `block` names them in the errors ("n" for x).
  std::vector<double> values(long count, const std::string& block) {
    std::vector<double> out;
    out.reserve(static_cast<std::size_t>(std::min(count, 1L << 20)));  // a count need not be true
    while (static_cast<long>(out.size()) < count && next()) {
      double v = 0;
      if (!number(v)) throw InputError(file_, key(), line_, "must be a finite number");
      out.push_back(v);
    }
    if (static_cast<long>(out.size()) != count)
      throw InputError(file_, block == "n" ? "values" : block, std::to_string(out.size()),
                       "fewer than " + block + " = " + std::to_string(count));
    return out;
  }

 private:
  std::string file_;
  std::ifstream in_;
  std::string line_;
  int number_ = 0;
};

}  // namespace

void write_iterate(const std::filesystem::path& path, const NlpIterate& iterate,
                   const std::string& comment) {
  std::string text = std::string(kHeader) + '\n';
  std::size_t begin = 0;
  while (!comment.empty() && begin <= comment.size()) {  // one "# " line per comment line
    const std::size_t end = std::min(comment.find('\n', begin), comment.size());
    text += "# " + comment.substr(begin, end - begin) + '\n';
    begin = end + 1;
  }
  const std::size_t values = iterate.x.size() + (iterate.has_state ? iterate.state.z_lower.size() +
                                                                         iterate.state.z_upper.size() +
                                                                         2 * iterate.state.lambda.size()
                                                                   : 0);
  text.reserve(text.size() + 25 * values + 128);
  text += "n = " + std::to_string(iterate.x.size()) + '\n';
  for (double v : iterate.x) append_value(text, v);
  if (iterate.has_state) {
    text += "mu = ";
    append_value(text, iterate.state.mu);
    append_block(text, "z_lower", iterate.state.z_lower);
    append_block(text, "z_upper", iterate.state.z_upper);
    append_block(text, "lambda", iterate.state.lambda);
    text += "objective_scaling = ";
    append_value(text, iterate.state.objective_scaling);
    append_block(text, "constraint_scaling", iterate.state.constraint_scaling);
  }

  std::filesystem::path tmp = path;
  tmp += ".partial";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw std::runtime_error(tmp.string() + ": cannot open for writing");
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.flush();
    if (!out) throw std::runtime_error(tmp.string() + ": write failed");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error(path.string() + ": cannot replace (" + ec.message() + ")");
}

void write_iterate(const std::filesystem::path& path, std::span<const double> x,
                   const std::string& comment) {
  NlpIterate it;
  it.x.assign(x.begin(), x.end());
  write_iterate(path, it, comment);
}

NlpIterate read_iterate_file(const std::filesystem::path& path, int expected_size,
                             int expected_constraints) {
  Lines in(path);
  const std::string& file = in.file();
  if (!in.next() || in.line() != kHeader)
    throw InputError(file, "line 1", in.line(), std::string("must be \"") + kHeader + "\"");
  bool more = in.next();
  while (more && in.line().rfind("#", 0) == 0) more = in.next();
  const long n = in.count("n");
  if (expected_size >= 0 && n != expected_size)
    throw InputError(file, "n", std::to_string(n),
                     "the problem has " + std::to_string(expected_size) + " variables");
  NlpIterate it;
  it.x = in.values(n, "n");
  if (!in.next()) return it;  // x only

  double v = 0;
  if (in.number(v)) throw InputError(file, in.key(), in.line(), "more values than n = " + std::to_string(n));
  if (in.line().rfind("mu = ", 0) != 0)
    throw InputError(file, in.key(), in.line(), "must be \"mu = <value>\" (the solver's state) or the end of the file");
  const auto missing = [&](const char* name) {
    return InputError(file, name, "",
                      "missing: a solver state needs mu, z_lower, z_upper, lambda, objective_scaling and "
                      "constraint_scaling");
  };
  // "<name> = <positive number>" on the current line.
  const auto positive = [&](const char* name) {
    const std::string prefix = std::string(name) + " = ";
    if (in.line().rfind(prefix, 0) != 0) throw InputError(file, in.key(), in.line(), "must be \"" + prefix + "<value>\"");
    const char* begin = in.line().c_str() + prefix.size();
    char* end = nullptr;
    const double value = std::strtod(begin, &end);
    if (end == begin || *end != '\0' || !std::isfinite(value) || !(value > 0))
      throw InputError(file, name, in.line().substr(prefix.size()), "must be a positive finite number");
    return value;
  };
  it.state.mu = positive("mu");
  const auto block = [&](const char* name, long expected, const std::string& what) {
    if (!in.next()) throw missing(name);
    const long count = in.count(name);
    if (expected >= 0 && count != expected)
      throw InputError(file, name, std::to_string(count), "the problem has " + std::to_string(expected) + " " + what);
    return in.values(count, name);
  };
  it.state.z_lower = block("z_lower", n, "variables");
  it.state.z_upper = block("z_upper", n, "variables");
  it.state.lambda = block("lambda", -1, "constraints");  // counted against the problem at the end
  if (!in.next()) throw missing("objective_scaling");
  it.state.objective_scaling = positive("objective_scaling");
  it.state.constraint_scaling =
      block("constraint_scaling", static_cast<long>(it.state.lambda.size()), "constraints (lambda)");
  for (std::size_t i = 0; i < it.state.constraint_scaling.size(); ++i)
    if (!(it.state.constraint_scaling[i] > 0))
      throw InputError(file, "constraint_scaling[" + std::to_string(i) + "]",
                       std::to_string(it.state.constraint_scaling[i]), "a scaling factor must be > 0");
  for (const auto* z : {&it.state.z_lower, &it.state.z_upper})
    for (std::size_t i = 0; i < z->size(); ++i)
      if ((*z)[i] < 0)
        throw InputError(file, (z == &it.state.z_lower ? "z_lower[" : "z_upper[") + std::to_string(i) + "]",
                         std::to_string((*z)[i]), "a bound multiplier must be >= 0");
  if (in.next())
    throw InputError(file, in.key(), in.line(),
                     "more values than constraint_scaling = " + std::to_string(it.state.constraint_scaling.size()));
  it.has_state = true;
  if (expected_constraints >= 0) check_constraint_count(it, path, expected_constraints);
  return it;
}

void check_constraint_count(const NlpIterate& iterate, const std::filesystem::path& path, int constraints) {
  if (iterate.has_state && static_cast<long>(iterate.state.lambda.size()) != constraints)
    throw InputError(path.string(), "lambda", std::to_string(iterate.state.lambda.size()),
                     "the problem has " + std::to_string(constraints) + " constraints");
}

std::vector<double> read_iterate(const std::filesystem::path& path, int expected_size) {
  return read_iterate_file(path, expected_size).x;
}

}  // namespace footbench::ocp
