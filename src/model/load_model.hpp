// Loading a model file (docs/model-format.md, format "footbench-model-1"): parse the TOML, apply
// the command-line overrides ("KEY=VALUE", model/toml_overrides.hpp), read strictly, install the
// law choices (model/law_choice.hpp) and validate (model/validate_model.hpp). Every problem is an
// InputError "FILE: KEY = VALUE: RULE".
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "model/law_choice.hpp"
#include "model/model.hpp"

namespace footbench {

// The nominal model: models/dhondt2024_4seg.toml in the source tree.
std::filesystem::path default_model_path();

// `file` is also the label of every message (as given, e.g. "models/x.toml").
Model load_model(const std::filesystem::path& file, const std::vector<std::string>& overrides = {},
                 const std::vector<LawChoice>& laws = {});

Model load_model_from_string(std::string_view toml_text, const std::string& file_label,
                             const std::vector<std::string>& overrides = {},
                             const std::vector<LawChoice>& laws = {});

// The two steps of a loader that edits the document itself (a gait study case,
// predict/gait_study.hpp): the file parsed, with the SHA-256 of the bytes read ...
struct ModelFileDocument {
  toml::table root;
  std::string sha256;
};
ModelFileDocument parse_model_file(const std::filesystem::path& file, const std::string& label);
// ... and the edited document made a Model: read strictly, the law choices installed, validated
// (Model::file_sha256 = `sha256`, Model::law_overrides = the choices' edits).
Model model_from_document(const toml::table& root, const std::string& label, const std::string& sha256,
                          const std::vector<LawChoice>& laws = {});

}  // namespace footbench
