// Candidate laws and fitted parameters as edits of the experiments' models: the command-line forms
//   --law   PART=LAW[:NAME=VALUE,...]      (validate, fit; the law choice of model/law_choice.hpp)
//   --param PART.NAME=START:LO:HI          (fit)
// are checked against the law registry and the model, then turned into model overrides
// ("KEY=VALUE", model/toml_overrides.hpp) of the experiment cases, so that a candidate meets
// exactly the rules of a law written in the model file.
//
// The plantar fascia needs care: every experiment case names its own fascia law
// (`plantar_fascia_law`, applied after the run's model overrides). A fascia edit therefore goes
// into the cases whose law is the model's nominal fascia law (PlantarFasciaNatali2010 in the
// nominal model); cases that remove the fascia ("none") or name another law on purpose (Ker's
// `2_intact_gefen`) are left as they are. Ligament and contact edits go into every case.
//
// Errors are InputError("command line", "--law" or "--param", the text given, rule): those of
// model/law_choice.hpp, and for --param a value that is not a number, bounds with lo >= hi or not
// containing the start, bounds outside the law's admissible range.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "experiments/experiment.hpp"
#include "model/law_choice.hpp"
#include "model/model.hpp"

namespace footbench::fit {

// The part of a law choice, under fit's name.
using Part = LawPart;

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

// Checks a fit parameter against the model and the laws: the name must be a numeric parameter
// of the law of every element of the part; [lo, hi] must lie in the law's admissible range.
// Fills unit, law, law_min, law_max.
void check_fit_parameter(const Model& m, const std::vector<LawChoice>& laws, FitParameter& p);

// Model overrides, split by where they go (see the header comment).
struct ModelEdits {
  std::vector<std::string> every_case;          // ligaments, contact spheres
  std::vector<std::string> nominal_fascia_cases;  // the fascia (law and parameters)
  bool empty() const { return every_case.empty() && nominal_fascia_cases.empty(); }
};

// The overrides that install the law choices.
ModelEdits law_choice_edits(const Model& m, const std::vector<LawChoice>& laws);
// Adds the overrides that set parameter `p` to `value` (after any law choice: later edits win).
void add_parameter_edits(const Model& m, const FitParameter& p, double value, ModelEdits& edits);

// The experiment with the edits appended to the model overrides (`set`) of the cases they
// concern. `nominal_fascia_law` is the fascia law of the loaded base model. `changed` (optional)
// receives, per case, whether any edit was added.
Experiment apply_edits(Experiment e, const std::string& nominal_fascia_law, const ModelEdits& edits,
                       std::vector<bool>* changed = nullptr);

}  // namespace footbench::fit
