// Command-line edits of a TOML document (`--set KEY=VALUE`), applied before the document is read
// and validated, so an edited value meets exactly the same rules as one written in the file.
// Works on any TOML document (model, experiment, ...).
//
// KEY uses the syntax of the error messages: dotted table keys, and [SEL] to pick an array entry,
// by its `name` (an array of tables) or else by its 0-based index:
//   plantar_fascia.area=2.4e-5        coordinates[mtj_angle_r].locked=true
//   ligaments[LongPlantar1_r].path[1].body=calcn_r      bodies[calcn_r].com[0]=0.04
// VALUE is parsed as a TOML value (true, 1.5, [0, 1, 0], "text"); a bare word made of letters,
// digits and _ + - . that is not a TOML value is taken as a string (PlantarFasciaGefen2002, -y).
// KEY must exist in the document, except a key directly under a table named `parameters` (law
// parameters, which the law checks when the document is read; that table is created if absent)
// and, in a model document (format "footbench-model-1"), an optional key of the model format in
// a section entry (`muscles[soleus_r].activation_time`, `joints[ankle_r].orientation_in_parent`).
// In a model document, `ELEMENT.law=NAME` that changes the element's law also replaces its
// `parameters` by the new law's published ones, written out (model/law_defaults.hpp); edits of
// ELEMENT.parameters.NAME after it then change them.
// Errors: InputError(file, KEY, VALUE, rule).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

namespace footbench {

// Apply "KEY=VALUE" edits in order (a later edit of the same key wins).
void apply_overrides(toml::table& root, const std::vector<std::string>& overrides,
                     const std::string& file);
void apply_override(toml::table& root, std::string_view assignment, const std::string& file);

}  // namespace footbench
