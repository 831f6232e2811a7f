#include "laws/law_common.hpp"

#include <charconv>
#include <set>

namespace footbench {

std::string shortest_text(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, r.ptr);
}

ParamValues resolve_parameters(std::span<const ParamSpec> specs,
                               const std::map<std::string, double>& overrides,
                               const std::string& law_name, const std::string& file,
                               const std::string& key) {
  ParamValues values;
  values.reserve(specs.size());
  std::set<std::string> known;
  for (const ParamSpec& s : specs) known.insert(s.name);
  for (const auto& [name, value] : overrides) {
    if (!known.count(name)) {
      std::string list;
      for (const ParamSpec& s : specs) list += (list.empty() ? "" : ", ") + std::string(s.name);
      throw InputError(file, key + "." + name, to_text(value),
                       "law " + law_name + " has no parameter '" + name + "' (it has: " +
                           (list.empty() ? "none" : list) + ")");
    }
  }
  for (const ParamSpec& s : specs) {
    auto it = overrides.find(s.name);
    const double v = it == overrides.end() ? s.default_value : it->second;
    const std::string k = key + "." + s.name;
    if (!std::isfinite(v)) throw InputError(file, k, to_text(v), "must be a finite number");
    if (s.min_open ? !(v > s.min) : !(v >= s.min))
      throw InputError(file, k, to_text(v),
                       std::string("must be ") + (s.min_open ? "> " : ">= ") + to_text(s.min));
    if (!(v <= s.max)) throw InputError(file, k, to_text(v), "must be <= " + to_text(s.max));
    if (!(std::abs(v) <= s.magnitude))
      throw InputError(file, k, to_text(v),
                       "outside the plausible range [-" + shortest_text(s.magnitude) + ", " + shortest_text(s.magnitude) + "] " +
                           s.unit + " (parameter of law " + law_name + "; a unit slip?)");
    values.push_back(v);
  }
  return values;
}

}  // namespace footbench

namespace footbench {

TextValues resolve_text_parameters(std::span<const TextParamSpec> specs, const TextValues& given,
                                   const std::string& law_name, const std::string& file,
                                   const std::string& key) {
  for (const auto& [name, value] : given) {
    bool known = false;
    for (const TextParamSpec& s : specs) known = known || name == s.name;
    if (!known) {
      std::string list;
      for (const TextParamSpec& s : specs) list += (list.empty() ? "" : ", ") + std::string(s.name);
      throw InputError(file, key + "." + name, "\"" + value + "\"",
                       "law " + law_name + " has no text parameter '" + name + "' (it has: " +
                           (list.empty() ? "none" : list) + ")");
    }
  }
  TextValues out;
  for (const TextParamSpec& s : specs) {
    auto it = given.find(s.name);
    if (it != given.end()) {
      out[s.name] = it->second;
    } else if (s.default_value != nullptr) {
      out[s.name] = s.default_value;
    } else {
      throw InputError(file, key + "." + s.name, "",
                       "missing; law " + law_name + " requires it (" + s.meaning + ")");
    }
  }
  return out;
}

}  // namespace footbench
