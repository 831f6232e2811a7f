// A law chosen for a part of the model, as the command line and study files give it:
//   PART=LAW[:NAME=VALUE,...]     (--law of validate, fit and gait predict; task.laws of a sweep)
// checked against the law registry, and installed in a model document before validation
// (install_law_choices; model/load_model.hpp loads a model with choices), so that a chosen law
// meets exactly the rules of a law written in the model file. Nothing in the laws is changed in code.
//
// PART is one of
//   plantar_fascia                               every plantar fascia element
//   long_plantar, short_plantar, spring, other   every ligament bundle of that group
//   ligaments                                    every ligament bundle
//   contact                                      every contact sphere (hallux included)
// Path-force laws serve the first three kinds, contact laws the last.
//
// Errors are InputError("command line", "--law", the text given, rule): unknown part, unknown
// law, unknown parameter (with the known ones listed), a value that is not a number, a part with
// no element in the model, parts that overlap. A value outside the law's admissible range is
// refused by validation, naming the model file and the element's key.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "model/model.hpp"

namespace footbench {

struct ModelDocument;

enum class LawPart { kPlantarFascia, kLongPlantar, kShortPlantar, kSpring, kOther, kLigaments, kContact };

const char* to_string(LawPart p);
// "plantar_fascia", ... ; InputError(file, key, quote(whole), rule listing the parts).
LawPart parse_law_part(const std::string& text, const std::string& file, const std::string& key,
                       const std::string& whole);
bool is_contact(LawPart p);

// A law for one part, parameters as given (the law's published ones fill the rest).
struct LawChoice {
  std::string text;  // as given
  LawPart part = LawPart::kPlantarFascia;
  std::string law;
  std::map<std::string, double> parameters;
  std::map<std::string, std::string> text_parameters;  // table laws: table file, extrapolation
};

// Parses and checks "PART=LAW[:NAME=VALUE,...]". VALUE is a number for a numeric parameter and
// text for a text parameter (a table file; a relative path is made absolute against `cwd` so it
// does not depend on the model file's folder). Unknown law or parameter: InputError.
LawChoice parse_law_choice(const std::string& text, const std::filesystem::path& cwd = {});

// The choice as text that parses back to it: "PART=LAW[:NAME=VALUE,...]", parameters by name.
std::string law_choice_text(const LawChoice& c);

// Full-precision text of a law parameter value ("2.5402e+08"), as TOML and the parser read it.
std::string law_value_text(double v);

// Names of the model elements a part covers (fascia names, ligament names, sphere names).
// InputError(command line, key, quote(whole), ...) when the part has no element in the model.
std::vector<std::string> part_elements(const Model& m, LawPart part, const std::string& key,
                                       const std::string& whole);

// The law each element of `part` has once the choices are applied (model law otherwise).
std::vector<std::string> part_laws(const Model& m, LawPart part, const std::vector<LawChoice>& laws);

// Checks the law choices against the model (every part has elements; one choice per part and
// no choice overlapping another, e.g. `ligaments` and `spring`).
void check_law_choices(const Model& m, const std::vector<LawChoice>& laws);

// Key of element `name` of `part` in a model file, as `--set` takes it: [plantar_fascia] for a
// model with one fascia, plantar_fascia[NAME] for one per foot; ligaments[NAME];
// contact_spheres[NAME].
std::string law_element_key(const Model& m, LawPart part, const std::string& name);

// The `--set` edits (model/toml_overrides.hpp) that install choice `c` in the element at `key`:
// KEY.law="LAW", then KEY.parameters.NAME=VALUE for each parameter given.
std::vector<std::string> law_choice_overrides(const std::string& key, const LawChoice& c);

// Installs the choices in a model document before it is validated, as the `--set` edits of
// law_choice_overrides would: each element of a choice's part gets the law (its parameters are
// replaced by the law's published ones when the law changes, model/law_defaults.hpp), then the
// parameters given. Checks the choices as check_law_choices does (the document's elements).
// Returns those edits (`ligaments` first, then the other parts in order, the fascia's last), so
// that a manifest can list what made the model.
std::vector<std::string> install_law_choices(ModelDocument& doc, const std::vector<LawChoice>& laws);

}  // namespace footbench
