#include "fit/law_edits.hpp"

#include <cmath>
#include <cstdio>
#include <charconv>
#include <cstdlib>
#include <algorithm>
#include <filesystem>
#include <optional>

#include "io/input_error.hpp"
#include "io/toml_reader.hpp"
#include "laws/registry.hpp"
#include "util/trim.hpp"

namespace footbench::fit {
namespace {

constexpr const char* kCommandLine = "command line";

struct PartName {
  Part part;
  const char* name;
};
constexpr PartName kParts[] = {
    {Part::kPlantarFascia, "plantar_fascia"}, {Part::kLongPlantar, "long_plantar"},
    {Part::kShortPlantar, "short_plantar"},   {Part::kSpring, "spring"},
    {Part::kOther, "other"},                  {Part::kLigaments, "ligaments"},
    {Part::kContact, "contact"},
};

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

// A finite number filling the whole text, or nothing.
std::optional<double> parse_number(const std::string& s) {
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::vector<std::string> law_names(Part part) {
  return is_contact(part) ? contact_law_names() : path_force_law_names();
}

std::span<const ParamSpec> law_params(Part part, const std::string& law) {
  return is_contact(part) ? contact_law_parameters(law, kCommandLine)
                          : path_force_law_parameters(law, kCommandLine);
}

std::span<const TextParamSpec> law_text_params(Part part, const std::string& law) {
  if (is_contact(part)) return contact_law_text_parameters(law, kCommandLine);
  return path_force_law_text_parameters(law, kCommandLine);
}

const ParamSpec* find_param(std::span<const ParamSpec> specs, const std::string& name) {
  for (const ParamSpec& s : specs)
    if (name == s.name) return &s;
  return nullptr;
}

std::string known_params(Part part, const std::string& law) {
  std::vector<std::string> names;
  for (const ParamSpec& s : law_params(part, law)) names.emplace_back(s.name);
  for (const TextParamSpec& s : law_text_params(part, law)) names.emplace_back(s.name);
  return names.empty() ? "none" : join(names);
}

// The ligament groups a part covers.
bool part_covers_group(Part part, const std::string& group) {
  switch (part) {
    case Part::kLongPlantar: return group == "long_plantar";
    case Part::kShortPlantar: return group == "short_plantar";
    case Part::kSpring: return group == "spring";
    case Part::kOther: return group == "other";
    case Part::kLigaments: return true;
    default: return false;
  }
}

bool parts_overlap(Part a, Part b) {
  if (a == b) return true;
  const bool la = a != Part::kPlantarFascia && !is_contact(a);
  const bool lb = b != Part::kPlantarFascia && !is_contact(b);
  return la && lb && (a == Part::kLigaments || b == Part::kLigaments);
}

// Override key prefix of element `name` of `part`.
// A model with one plantar fascia has the [plantar_fascia] table; the gait models (one per foot)
// have [[plantar_fascia]] entries, selected by name.
std::string element_key(const Model& m, Part part, const std::string& name) {
  if (part == Part::kPlantarFascia)
    return m.plantar_fasciae.size() > 1 ? "plantar_fascia[" + name + "]" : "plantar_fascia";
  if (is_contact(part)) return "contact_spheres[" + name + "]";
  return "ligaments[" + name + "]";
}

}  // namespace

const char* to_string(Part p) {
  for (const PartName& n : kParts)
    if (n.part == p) return n.name;
  return "?";
}

bool is_contact(Part p) { return p == Part::kContact; }

Part parse_part(const std::string& text, const std::string& file, const std::string& key,
                const std::string& whole) {
  for (const PartName& n : kParts)
    if (text == n.name) return n.part;
  std::vector<std::string> names;
  for (const PartName& n : kParts) names.emplace_back(n.name);
  throw InputError(file, key, quote(whole),
                   "unknown part \"" + text + "\" (known: " + join(names) + ")");
}

std::string value_text(double v) {
  // Shortest text that reads back as the same double (TOML reads "3.5e+08" and "254020000").
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

LawChoice parse_law_choice(const std::string& text, const std::filesystem::path& cwd) {
  const std::string key = "--law";
  const auto eq = text.find('=');
  if (eq == std::string::npos)
    throw InputError(kCommandLine, key, quote(text), "must read PART=LAW[:NAME=VALUE,...]");
  LawChoice c;
  c.text = text;
  c.part = parse_part(std::string(trim(std::string_view(text).substr(0, eq))), kCommandLine, key, text);
  const std::string rest = text.substr(eq + 1);
  const auto colon = rest.find(':');
  c.law = trim(std::string_view(rest).substr(0, colon));
  const std::vector<std::string> names = law_names(c.part);
  if (std::find(names.begin(), names.end(), c.law) == names.end())
    throw InputError(kCommandLine, key, quote(text),
                     std::string("unknown ") + (is_contact(c.part) ? "contact" : "path-force") +
                         " law \"" + c.law + "\" for part " + to_string(c.part) +
                         " (known: " + join(names) + ")");
  if (colon == std::string::npos) return c;
  const std::span<const ParamSpec> specs = law_params(c.part, c.law);
  const std::span<const TextParamSpec> text_specs = law_text_params(c.part, c.law);
  std::string list = rest.substr(colon + 1);
  std::size_t start = 0;
  while (start <= list.size()) {
    const auto comma = list.find(',', start);
    const std::string item(trim(std::string_view(list).substr(start, comma == std::string::npos ? std::string::npos
                                                                                 : comma - start)));
    start = comma == std::string::npos ? list.size() + 1 : comma + 1;
    const auto ieq = item.find('=');
    if (ieq == std::string::npos || ieq == 0)
      throw InputError(kCommandLine, key, quote(text),
                       "parameter \"" + item + "\" must read NAME=VALUE");
    const std::string name(trim(std::string_view(item).substr(0, ieq)));
    const std::string value(trim(std::string_view(item).substr(ieq + 1)));
    if (c.parameters.count(name) || c.text_parameters.count(name))
      throw InputError(kCommandLine, key, quote(text), "parameter \"" + name + "\" given twice");
    if (find_param(specs, name)) {
      const auto v = parse_number(value);
      if (!v)
        throw InputError(kCommandLine, key, quote(text),
                         "parameter " + name + " of " + c.law + " = \"" + value +
                             "\": must be a finite number");
      c.parameters[name] = *v;
      continue;
    }
    bool is_text = false;
    for (const TextParamSpec& s : text_specs) is_text |= name == s.name;
    if (!is_text)
      throw InputError(kCommandLine, key, quote(text),
                       "unknown parameter \"" + name + "\" of " + c.law +
                           " (known: " + known_params(c.part, c.law) + ")");
    std::string v = value;
    if (name == "table" && !cwd.empty() && std::filesystem::path(v).is_relative())
      v = (cwd / v).lexically_normal().string();
    c.text_parameters[name] = v;
  }
  return c;
}

FitParameter parse_fit_parameter(const std::string& text) {
  const std::string key = "--param";
  const auto eq = text.find('=');
  const auto dot = text.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq)
    throw InputError(kCommandLine, key, quote(text), "must read PART.NAME=START:LO:HI");
  FitParameter p;
  p.text = text;
  p.part = parse_part(std::string(trim(std::string_view(text).substr(0, dot))), kCommandLine, key, text);
  p.name = trim(std::string_view(text).substr(dot + 1, eq - dot - 1));
  if (p.name.empty()) throw InputError(kCommandLine, key, quote(text), "parameter name is empty");
  const std::string values = text.substr(eq + 1);
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const auto c = values.find(':', start);
    fields.emplace_back(trim(std::string_view(values).substr(start, c == std::string::npos ? std::string::npos : c - start)));
    if (c == std::string::npos) break;
    start = c + 1;
  }
  if (fields.size() != 3)
    throw InputError(kCommandLine, key, quote(text),
                     "must read PART.NAME=START:LO:HI (three numbers separated by ':')");
  const char* what[] = {"START", "LO", "HI"};
  double v[3];
  for (int i = 0; i < 3; ++i) {
    const auto n = parse_number(fields[i]);
    if (!n)
      throw InputError(kCommandLine, key, quote(text),
                       std::string(what[i]) + " = \"" + fields[i] + "\": must be a finite number");
    v[i] = *n;
  }
  p.start = v[0], p.lo = v[1], p.hi = v[2];
  if (!(p.lo < p.hi))
    throw InputError(kCommandLine, key, quote(text),
                     "bounds must satisfy LO < HI (LO = " + value_text(p.lo) + ", HI = " +
                         value_text(p.hi) + ")");
  if (!(p.lo <= p.start && p.start <= p.hi))
    throw InputError(kCommandLine, key, quote(text),
                     "START = " + value_text(p.start) + " is outside the bounds [" +
                         value_text(p.lo) + ", " + value_text(p.hi) + "]");
  return p;
}

std::vector<std::string> part_elements(const Model& m, Part part, const std::string& key,
                                       const std::string& whole) {
  std::vector<std::string> out;
  if (part == Part::kPlantarFascia) {
    for (const PathForceElement& f : m.plantar_fasciae) out.push_back(f.name);
  } else if (is_contact(part)) {
    for (const ContactSphere& s : m.contact_spheres) out.push_back(s.name);
  } else {
    for (const PathForceElement& e : m.ligaments)
      if (part_covers_group(part, e.group)) out.push_back(e.name);
  }
  if (out.empty())
    throw InputError(kCommandLine, key, quote(whole),
                     std::string("part ") + to_string(part) + " has no element in model " + m.file);
  return out;
}

std::vector<std::string> part_laws(const Model& m, Part part, const std::vector<LawChoice>& laws) {
  std::vector<std::string> out;
  const std::vector<std::string> names = part_elements(m, part, "--param", to_string(part));
  for (const std::string& n : names) {
    std::string law;
    int group_rank = -1;  // a choice for the element's own group is more specific than `ligaments`
    if (part == Part::kPlantarFascia) {
      for (const PathForceElement& f : m.plantar_fasciae)
        if (f.name == n) law = f.law_spec.name;
    } else if (is_contact(part)) {
      for (const ContactSphere& s : m.contact_spheres)
        if (s.name == n) law = s.law_spec.name;
    } else {
      for (const PathForceElement& e : m.ligaments)
        if (e.name == n) {
          law = e.law_spec.name;
          for (const LawChoice& c : laws) {
            if (c.part == Part::kPlantarFascia || is_contact(c.part)) continue;
            if (!part_covers_group(c.part, e.group)) continue;
            const int rank = c.part == Part::kLigaments ? 0 : 1;
            if (rank >= group_rank) law = c.law, group_rank = rank;
          }
        }
    }
    if (part == Part::kPlantarFascia || is_contact(part))
      for (const LawChoice& c : laws)
        if (c.part == part) law = c.law;
    out.push_back(law);
  }
  return out;
}

void check_law_choices(const Model& m, const std::vector<LawChoice>& laws) {
  for (std::size_t i = 0; i < laws.size(); ++i) {
    part_elements(m, laws[i].part, "--law", laws[i].text);
    for (std::size_t j = 0; j < i; ++j)
      if (parts_overlap(laws[i].part, laws[j].part))
        throw InputError(kCommandLine, "--law", quote(laws[i].text),
                         std::string("part ") + to_string(laws[i].part) + " overlaps part " +
                             to_string(laws[j].part) + " of --law " + laws[j].text +
                             ": give each element one law");
  }
}

void check_fit_parameter(const Model& m, const std::vector<LawChoice>& laws, FitParameter& p) {
  const std::string key = "--param";
  const std::vector<std::string> elements = part_elements(m, p.part, key, p.text);
  const std::vector<std::string> law_of = part_laws(m, p.part, laws);
  p.law.clear();
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const std::string& law = law_of[i];
    const ParamSpec* s = find_param(law_params(p.part, law), p.name);
    if (!s)
      throw InputError(kCommandLine, key, quote(p.text),
                       "unknown parameter \"" + p.name + "\" of " + law + " (law of " +
                           elements[i] + "; its numeric parameters: " +
                           [&] {
                             std::vector<std::string> names;
                             for (const ParamSpec& q : law_params(p.part, law)) names.emplace_back(q.name);
                             return names.empty() ? std::string("none") : join(names);
                           }() +
                           ")");
    if (p.law.empty()) {
      p.law = law;
      p.unit = s->unit;
      p.law_min = s->min;
      p.law_max = s->max;
    } else if (p.law != law) {
      p.law += "/" + law;  // mixed laws sharing the parameter name: the tightest range applies
      p.law_min = std::max(p.law_min, s->min);
      p.law_max = std::min(p.law_max, s->max);
    }
    const bool lo_ok = s->min_open ? p.lo > s->min : p.lo >= s->min;
    if (!lo_ok || p.hi > s->max)
      throw InputError(kCommandLine, key, quote(p.text),
                       "bounds [" + value_text(p.lo) + ", " + value_text(p.hi) +
                           "] leave the admissible range of " + law + "." + p.name + " (" +
                           (s->min_open ? "> " : ">= ") + value_text(s->min) + ", <= " +
                           value_text(s->max) + ")");
  }
}

ModelEdits law_choice_edits(const Model& m, const std::vector<LawChoice>& laws) {
  ModelEdits edits;
  // `ligaments` first, then the groups, so that a group's choice would win (overlaps are
  // rejected by check_law_choices anyway).
  std::vector<const LawChoice*> order;
  for (const LawChoice& c : laws)
    if (c.part == Part::kLigaments) order.push_back(&c);
  for (const LawChoice& c : laws)
    if (c.part != Part::kLigaments) order.push_back(&c);
  for (const LawChoice* c : order) {
    std::vector<std::string>& out =
        c->part == Part::kPlantarFascia ? edits.nominal_fascia_cases : edits.every_case;
    for (const std::string& name : part_elements(m, c->part, "--law", c->text)) {
      const std::string k = element_key(m, c->part, name);
      out.push_back(k + ".law=" + quote(c->law));
      for (const auto& [pn, v] : c->parameters) out.push_back(k + ".parameters." + pn + "=" + value_text(v));
      for (const auto& [pn, v] : c->text_parameters) out.push_back(k + ".parameters." + pn + "=" + quote(v));
    }
  }
  return edits;
}

std::vector<std::string> model_law_overrides(const Model& m, const std::vector<std::string>& law_texts,
                                             const std::filesystem::path& cwd) {
  std::vector<LawChoice> choices;
  for (const std::string& text : law_texts) choices.push_back(parse_law_choice(text, cwd));
  check_law_choices(m, choices);
  const ModelEdits edits = law_choice_edits(m, choices);
  std::vector<std::string> out = edits.every_case;
  out.insert(out.end(), edits.nominal_fascia_cases.begin(), edits.nominal_fascia_cases.end());
  return out;
}

void add_parameter_edits(const Model& m, const FitParameter& p, double value, ModelEdits& edits) {
  std::vector<std::string>& out =
      p.part == Part::kPlantarFascia ? edits.nominal_fascia_cases : edits.every_case;
  for (const std::string& name : part_elements(m, p.part, "--param", p.text))
    out.push_back(element_key(m, p.part, name) + ".parameters." + p.name + "=" + value_text(value));
}

Experiment apply_edits(Experiment e, const std::string& nominal_fascia_law, const ModelEdits& edits,
                       std::vector<bool>* changed) {
  if (changed) changed->assign(e.cases.size(), false);
  for (std::size_t i = 0; i < e.cases.size(); ++i) {
    ExperimentCase& c = e.cases[i];
    const std::size_t before = c.model_overrides.size();
    c.model_overrides.insert(c.model_overrides.end(), edits.every_case.begin(), edits.every_case.end());
    if (c.plantar_fascia_law == nominal_fascia_law)
      c.model_overrides.insert(c.model_overrides.end(), edits.nominal_fascia_cases.begin(),
                               edits.nominal_fascia_cases.end());
    if (changed) (*changed)[i] = c.model_overrides.size() != before;
  }
  return e;
}

}  // namespace footbench::fit
