#include "fit/law_edits.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <optional>

#include "util/text_parsing.hpp"
#include "io/input_error.hpp"
#include "io/toml_reader.hpp"
#include "laws/registry.hpp"
#include "util/trim.hpp"

namespace footbench::fit {
namespace {

constexpr const char* kCommandLine = "command line";

std::string join(const std::vector<std::string>& v) { return join_comma(v); }
std::optional<double> parse_number(const std::string& s) { return parse_finite_number(s); }

std::span<const ParamSpec> law_params(Part part, const std::string& law) {
  return is_contact(part) ? contact_law_parameters(law, kCommandLine)
                          : path_force_law_parameters(law, kCommandLine);
}

const ParamSpec* find_param(std::span<const ParamSpec> specs, const std::string& name) {
  for (const ParamSpec& s : specs)
    if (name == s.name) return &s;
  return nullptr;
}

}  // namespace

FitParameter parse_fit_parameter(const std::string& text) {
  const std::string key = "--param";
  const auto eq = text.find('=');
  const auto dot = text.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq)
    throw InputError(kCommandLine, key, quote(text), "must read PART.NAME=START:LO:HI");
  FitParameter p;
  p.text = text;
  p.part = parse_law_part(std::string(trim(std::string_view(text).substr(0, dot))), kCommandLine, key, text);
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
                     "bounds must satisfy LO < HI (LO = " + law_value_text(p.lo) + ", HI = " +
                         law_value_text(p.hi) + ")");
  if (!(p.lo <= p.start && p.start <= p.hi))
    throw InputError(kCommandLine, key, quote(text),
                     "START = " + law_value_text(p.start) + " is outside the bounds [" +
                         law_value_text(p.lo) + ", " + law_value_text(p.hi) + "]");
  return p;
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
                       "bounds [" + law_value_text(p.lo) + ", " + law_value_text(p.hi) +
                           "] leave the admissible range of " + law + "." + p.name + " (" +
                           (s->min_open ? "> " : ">= ") + law_value_text(s->min) + ", <= " +
                           law_value_text(s->max) + ")");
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
    for (const std::string& name : part_elements(m, c->part, "--law", c->text))
      for (std::string& o : law_choice_overrides(law_element_key(m, c->part, name), *c)) out.push_back(std::move(o));
  }
  return edits;
}

void add_parameter_edits(const Model& m, const FitParameter& p, double value, ModelEdits& edits) {
  std::vector<std::string>& out =
      p.part == Part::kPlantarFascia ? edits.nominal_fascia_cases : edits.every_case;
  for (const std::string& name : part_elements(m, p.part, "--param", p.text))
    out.push_back(law_element_key(m, p.part, name) + ".parameters." + p.name + "=" + law_value_text(value));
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
