#include "ocp/iterate_file.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include "io/input_error.hpp"

namespace footbench::ocp {
namespace {
constexpr const char* kHeader = "# footbench NLP iterate";
}

void write_iterate(const std::filesystem::path& path, std::span<const double> x,
                   const std::string& comment) {
  std::filesystem::path tmp = path;
  tmp += ".partial";
  {
    std::ofstream out(tmp);
    if (!out) throw std::runtime_error(tmp.string() + ": cannot open for writing");
    out << kHeader << '\n';
    std::size_t begin = 0;
    while (!comment.empty() && begin <= comment.size()) {  // one "# " line per comment line
      const std::size_t end = std::min(comment.find('\n', begin), comment.size());
      out << "# " << comment.substr(begin, end - begin) << '\n';
      begin = end + 1;
    }
    out << "n = " << x.size() << '\n';
    out.precision(17);
    for (double v : x) out << v << '\n';
    out.flush();
    if (!out) throw std::runtime_error(tmp.string() + ": write failed");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error(path.string() + ": cannot replace (" + ec.message() + ")");
}

std::vector<double> read_iterate(const std::filesystem::path& path, int expected_size) {
  const std::string file = path.string();
  std::ifstream in(path);
  if (!in) throw InputError(file, "file", "", "cannot be opened");
  std::string line;
  if (!std::getline(in, line) || line != kHeader)
    throw InputError(file, "line 1", line, std::string("must be \"") + kHeader + "\"");
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.rfind("#", 0) != 0) break;
  }
  const std::string key = "line " + std::to_string(number);
  if (line.rfind("n = ", 0) != 0) throw InputError(file, key, line, "must be \"n = <count>\"");
  char* end = nullptr;
  errno = 0;
  const long count = std::strtol(line.c_str() + 4, &end, 10);
  if (errno != 0 || *end != '\0' || count < 0)
    throw InputError(file, key, line, "the count must be a non-negative integer");
  if (expected_size >= 0 && count != expected_size)
    throw InputError(file, "n", std::to_string(count),
                     "the problem has " + std::to_string(expected_size) + " variables");
  std::vector<double> x;
  x.reserve(static_cast<std::size_t>(count));
  while (std::getline(in, line)) {
    ++number;
    if (static_cast<long>(x.size()) == count)
      throw InputError(file, "line " + std::to_string(number), line,
                       "more values than n = " + std::to_string(count));
    errno = 0;
    const double v = std::strtod(line.c_str(), &end);
    if (end == line.c_str() || *end != '\0' || (errno == ERANGE && std::abs(v) > 1) || !std::isfinite(v))
      throw InputError(file, "line " + std::to_string(number), line, "must be a finite number");
    x.push_back(v);
  }
  if (static_cast<long>(x.size()) != count)
    throw InputError(file, "values", std::to_string(x.size()),
                     "fewer than n = " + std::to_string(count));
  return x;
}

}  // namespace footbench::ocp
