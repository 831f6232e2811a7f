#include "model/law_choice.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <optional>

#include "io/input_error.hpp"
#include "io/toml_reader.hpp"
#include "laws/registry.hpp"
#include "model/law_defaults.hpp"
#include "model/validate_model.hpp"
#include "util/text_parsing.hpp"
#include "util/trim.hpp"

namespace footbench {
namespace {

constexpr const char* kCommandLine = "command line";

struct PartName {
  LawPart part;
  const char* name;
};
constexpr PartName kParts[] = {
    {LawPart::kPlantarFascia, "plantar_fascia"}, {LawPart::kLongPlantar, "long_plantar"},
    {LawPart::kShortPlantar, "short_plantar"},   {LawPart::kSpring, "spring"},
    {LawPart::kOther, "other"},                  {LawPart::kLigaments, "ligaments"},
    {LawPart::kContact, "contact"},
};

std::string join(const std::vector<std::string>& v) { return join_comma(v); }
std::optional<double> parse_number(const std::string& s) { return parse_finite_number(s); }

std::vector<std::string> law_names(LawPart part) {
  return is_contact(part) ? contact_law_names() : path_force_law_names();
}

std::span<const ParamSpec> law_params(LawPart part, const std::string& law) {
  return is_contact(part) ? contact_law_parameters(law, kCommandLine)
                          : path_force_law_parameters(law, kCommandLine);
}

std::span<const TextParamSpec> law_text_params(LawPart part, const std::string& law) {
  if (is_contact(part)) return contact_law_text_parameters(law, kCommandLine);
  return path_force_law_text_parameters(law, kCommandLine);
}

bool has_param(std::span<const ParamSpec> specs, const std::string& name) {
  for (const ParamSpec& s : specs)
    if (name == s.name) return true;
  return false;
}

std::string known_params(LawPart part, const std::string& law) {
  std::vector<std::string> names;
  for (const ParamSpec& s : law_params(part, law)) names.emplace_back(s.name);
  for (const TextParamSpec& s : law_text_params(part, law)) names.emplace_back(s.name);
  return names.empty() ? "none" : join(names);
}

// The ligament groups a part covers.
bool part_covers_group(LawPart part, const std::string& group) {
  switch (part) {
    case LawPart::kLongPlantar: return group == "long_plantar";
    case LawPart::kShortPlantar: return group == "short_plantar";
    case LawPart::kSpring: return group == "spring";
    case LawPart::kOther: return group == "other";
    case LawPart::kLigaments: return true;
    default: return false;
  }
}

bool parts_overlap(LawPart a, LawPart b) {
  if (a == b) return true;
  const bool la = a != LawPart::kPlantarFascia && !is_contact(a);
  const bool lb = b != LawPart::kPlantarFascia && !is_contact(b);
  return la && lb && (a == LawPart::kLigaments || b == LawPart::kLigaments);
}

// Calls f(element) for every element of `part` in a Model or a ModelDocument (both hold
// plantar_fasciae, ligaments with their group, and contact_spheres, each with a name).
template <typename M, typename F>
void for_each_element(M& m, LawPart part, F f) {
  if (part == LawPart::kPlantarFascia) {
    for (auto& e : m.plantar_fasciae) f(e);
  } else if (is_contact(part)) {
    for (auto& e : m.contact_spheres) f(e);
  } else {
    for (auto& e : m.ligaments)
      if (part_covers_group(part, e.group)) f(e);
  }
}

// InputError unless `part` has an element in `m`, whose file label is `model_file`.
template <typename M>
void require_elements(const M& m, const std::string& model_file, LawPart part, const std::string& key,
                      const std::string& whole) {
  bool any = false;
  for_each_element(m, part, [&](const auto&) { any = true; });
  if (!any)
    throw InputError(kCommandLine, key, quote(whole),
                     std::string("part ") + to_string(part) + " has no element in model " + model_file);
}

template <typename M>
void check_choices(const M& m, const std::string& model_file, const std::vector<LawChoice>& laws) {
  for (std::size_t i = 0; i < laws.size(); ++i) {
    require_elements(m, model_file, laws[i].part, "--law", laws[i].text);
    for (std::size_t j = 0; j < i; ++j)
      if (parts_overlap(laws[i].part, laws[j].part))
        throw InputError(kCommandLine, "--law", quote(laws[i].text),
                         std::string("part ") + to_string(laws[i].part) + " overlaps part " +
                             to_string(laws[j].part) + " of --law " + laws[j].text +
                             ": give each element one law");
  }
}

// `ligaments` first, then the other parts in the order given, the fascia's last (the order of
// the edits that install them; overlapping parts are refused, so the order changes no law).
std::vector<const LawChoice*> install_order(const std::vector<LawChoice>& laws) {
  std::vector<const LawChoice*> order;
  for (const LawChoice& c : laws)
    if (c.part == LawPart::kLigaments) order.push_back(&c);
  for (const LawChoice& c : laws)
    if (c.part != LawPart::kLigaments && c.part != LawPart::kPlantarFascia) order.push_back(&c);
  for (const LawChoice& c : laws)
    if (c.part == LawPart::kPlantarFascia) order.push_back(&c);
  return order;
}

// As `--set KEY.law=LAW` and `--set KEY.parameters.NAME=VALUE` (model/toml_overrides.hpp): a law
// that changes replaces the parameters by its published ones.
void install(DocLaw& law, const std::string& section, const LawChoice& c) {
  if (law.name != c.law) {
    law.name = c.law;
    law.parameters.clear();
    law.text_parameters.clear();
    for (const auto& [name, v] : default_law_parameters(section, c.law)) law.parameters[name] = v;
  }
  for (const auto& [name, v] : c.parameters) law.parameters[name] = v;
  for (const auto& [name, v] : c.text_parameters) law.text_parameters[name] = v;
}

}  // namespace

const char* to_string(LawPart p) {
  for (const PartName& n : kParts)
    if (n.part == p) return n.name;
  return "?";
}

bool is_contact(LawPart p) { return p == LawPart::kContact; }

LawPart parse_law_part(const std::string& text, const std::string& file, const std::string& key,
                       const std::string& whole) {
  for (const PartName& n : kParts)
    if (text == n.name) return n.part;
  std::vector<std::string> names;
  for (const PartName& n : kParts) names.emplace_back(n.name);
  throw InputError(file, key, quote(whole),
                   "unknown part \"" + text + "\" (known: " + join(names) + ")");
}

std::string law_value_text(double v) {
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
  c.part = parse_law_part(std::string(trim(std::string_view(text).substr(0, eq))), kCommandLine, key, text);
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
    if (has_param(specs, name)) {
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

std::string law_choice_text(const LawChoice& c) {
  std::string t = std::string(to_string(c.part)) + "=" + c.law;
  std::string args;
  for (const auto& [k, v] : c.parameters) args += (args.empty() ? "" : ",") + k + "=" + law_value_text(v);
  for (const auto& [k, v] : c.text_parameters) args += (args.empty() ? "" : ",") + k + "=" + v;
  return args.empty() ? t : t + ":" + args;
}

std::vector<std::string> part_elements(const Model& m, LawPart part, const std::string& key,
                                       const std::string& whole) {
  require_elements(m, m.file, part, key, whole);
  std::vector<std::string> out;
  for_each_element(m, part, [&](const auto& e) { out.push_back(e.name); });
  return out;
}

std::vector<std::string> part_laws(const Model& m, LawPart part, const std::vector<LawChoice>& laws) {
  std::vector<std::string> out;
  const std::vector<std::string> names = part_elements(m, part, "--param", to_string(part));
  for (const std::string& n : names) {
    std::string law;
    int group_rank = -1;  // a choice for the element's own group is more specific than `ligaments`
    if (part == LawPart::kPlantarFascia) {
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
            if (c.part == LawPart::kPlantarFascia || is_contact(c.part)) continue;
            if (!part_covers_group(c.part, e.group)) continue;
            const int rank = c.part == LawPart::kLigaments ? 0 : 1;
            if (rank >= group_rank) law = c.law, group_rank = rank;
          }
        }
    }
    if (part == LawPart::kPlantarFascia || is_contact(part))
      for (const LawChoice& c : laws)
        if (c.part == part) law = c.law;
    out.push_back(law);
  }
  return out;
}

void check_law_choices(const Model& m, const std::vector<LawChoice>& laws) { check_choices(m, m.file, laws); }

std::string law_element_key(const Model& m, LawPart part, const std::string& name) {
  if (part == LawPart::kPlantarFascia)
    return m.plantar_fasciae.size() > 1 ? "plantar_fascia[" + name + "]" : "plantar_fascia";
  if (is_contact(part)) return "contact_spheres[" + name + "]";
  return "ligaments[" + name + "]";
}

std::vector<std::string> law_choice_overrides(const std::string& key, const LawChoice& c) {
  std::vector<std::string> out{key + ".law=" + quote(c.law)};
  for (const auto& [pn, v] : c.parameters) out.push_back(key + ".parameters." + pn + "=" + law_value_text(v));
  for (const auto& [pn, v] : c.text_parameters) out.push_back(key + ".parameters." + pn + "=" + quote(v));
  return out;
}

std::vector<std::string> install_law_choices(ModelDocument& doc, const std::vector<LawChoice>& laws) {
  check_choices(doc, doc.file, laws);
  std::vector<std::string> edits;
  for (const LawChoice* c : install_order(laws)) {
    const char* section = c->part == LawPart::kPlantarFascia ? "plantar_fascia"
                          : is_contact(c->part)              ? "contact_spheres"
                                                             : "ligaments";
    for_each_element(doc, c->part, [&](auto& e) {
      install(e.law, section, *c);
      for (std::string& o : law_choice_overrides(e.key, *c)) edits.push_back(std::move(o));
    });
  }
  return edits;
}

}  // namespace footbench
