// Candidate laws and fitted parameters as edits of the model: the command-line forms
//   --law   PART=LAW[:NAME=VALUE,...]      (validate, fit)
//   --param PART.NAME=START:LO:HI          (fit)
// are checked against the law registry and the model, then turned into model overrides
// ("KEY=VALUE", model/toml_overrides.hpp) so that a candidate meets exactly the rules of a law
// written in the model file. Nothing in the model or the laws is changed in code.
//
// PART is one of
//   plantar_fascia                               the [plantar_fascia] element
//   long_plantar, short_plantar, spring, other   every ligament bundle of that group
//   ligaments                                    every ligament bundle
//   contact                                      every contact sphere (hallux included)
// Path-force laws serve the first three kinds, contact laws the last.
//
// The plantar fascia needs care: every experiment case names its own fascia law
// (`plantar_fascia_law`, applied after the run's model overrides). A fascia edit therefore goes
// into the cases whose law is the model's nominal fascia law (PlantarFasciaNatali2010 in the
// nominal model); cases that remove the fascia ("none") or name another law on purpose (Ker's
// `2_intact_gefen`) are left as they are. Ligament and contact edits go into every case.
//
// Errors are InputError("command line", "--law" or "--param", the text given, rule): unknown
// part, unknown law, unknown parameter (with the known ones listed), a value that is not a
// number, bounds with lo >= hi or not containing the start, bounds outside the law's admissible
// range, a part with no element in the model.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "experiments/experiment.hpp"
#include "model/model.hpp"

namespace footbench::fit {

enum class Part { kPlantarFascia, kLongPlantar, kShortPlantar, kSpring, kOther, kLigaments, kContact };

const char* to_string(Part p);
// "plantar_fascia", ... ; InputError(file, key, quote(text), rule listing the parts).
Part parse_part(const std::string& text, const std::string& file, const std::string& key,
                const std::string& whole);
bool is_contact(Part p);

// A candidate law for one part, parameters as given (defaults of the law fill the rest).
struct LawChoice {
  std::string text;  // as given on the command line
  Part part = Part::kPlantarFascia;
  std::string law;
  std::map<std::string, double> parameters;
  std::map<std::string, std::string> text_parameters;  // table laws: table file, extrapolation
};

// Parses and checks "PART=LAW[:NAME=VALUE,...]". VALUE is a number for a numeric parameter and
// text for a text parameter (a table file; a relative path is made absolute against `cwd` so it
// does not depend on the model file's folder). Unknown law or parameter: InputError.
LawChoice parse_law_choice(const std::string& text, const std::filesystem::path& cwd = {});

// One fitted parameter: a numeric parameter of the law of every element of `part`.
struct FitParameter {
  std::string text;  // as given
  Part part = Part::kPlantarFascia;
  std::string name;
  double start = 0, lo = 0, hi = 0;
  std::string unit;  // from the law's declaration
  std::string law;   // law of the part's elements (after the --law choices)
  double law_min = 0, law_max = 0;  // admissible range declared by the law
  std::string label() const { return std::string(to_string(part)) + "." + name; }
};

// Parses "PART.NAME=START:LO:HI" (syntax and bounds only; see check_fit_parameter).
FitParameter parse_fit_parameter(const std::string& text);

// Names of the model elements a part covers (fascia name, ligament names, sphere names).
// InputError when the part has no element in the model.
std::vector<std::string> part_elements(const Model& m, Part part, const std::string& key,
                                       const std::string& whole);

// The law each element of `part` has once the choices are applied (model law otherwise).
std::vector<std::string> part_laws(const Model& m, Part part, const std::vector<LawChoice>& laws);

// Checks a fit parameter against the model and the laws: the name must be a numeric parameter
// of the law of every element of the part; [lo, hi] must lie in the law's admissible range.
// Fills unit, law, law_min, law_max.
void check_fit_parameter(const Model& m, const std::vector<LawChoice>& laws, FitParameter& p);

// Checks the law choices against the model (every part has elements; one choice per part and
// no choice overlapping another, e.g. `ligaments` and `spring`).
void check_law_choices(const Model& m, const std::vector<LawChoice>& laws);

// Model overrides, split by where they go (see the header comment).
struct ModelEdits {
  std::vector<std::string> every_case;          // ligaments, contact spheres
  std::vector<std::string> nominal_fascia_cases;  // the fascia (law and parameters)
  bool empty() const { return every_case.empty() && nominal_fascia_cases.empty(); }
};

// The overrides that install the law choices.
ModelEdits law_choice_edits(const Model& m, const std::vector<LawChoice>& laws);
// For a model without experiment cases (gait): parses and checks the "--law" texts against `m`
// and returns every override that installs them (the fascia's included).
std::vector<std::string> model_law_overrides(const Model& m, const std::vector<std::string>& law_texts,
                                             const std::filesystem::path& cwd = {});
// Adds the overrides that set parameter `p` to `value` (after any law choice: later edits win).
void add_parameter_edits(const Model& m, const FitParameter& p, double value, ModelEdits& edits);

// The experiment with the edits appended to the model overrides (`set`) of the cases they
// concern. `nominal_fascia_law` is the fascia law of the loaded base model. `changed` (optional)
// receives, per case, whether any edit was added.
Experiment apply_edits(Experiment e, const std::string& nominal_fascia_law, const ModelEdits& edits,
                       std::vector<bool>* changed = nullptr);

// Full-precision text of a parameter value for an override ("2.5402e+08").
std::string value_text(double v);

}  // namespace footbench::fit
