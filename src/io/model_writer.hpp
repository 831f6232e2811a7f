// Writer of the footbench model format (docs/model-format.md) from a TOML document tree.
// Deterministic and human-readable: sections and keys in the documented order, every float with
// the shortest text that reads back to the same double (always with '.' or an exponent), a unit
// comment after each quantity, long strings wrapped, a header comment given by the caller.
// The schema below (sections, keys, units, required flags) is also used by the settings overlay
// of the OpenSim importer (io/osim_import.hpp) to reject keys that match nothing.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

namespace footbench {

// One key of a model-file table, in documented order.
struct ModelKeySpec {
  const char* key;
  const char* unit;  // unit comment ("" for none; "rad or m" is resolved per coordinate)
  bool required;
};

// A section of the model file: a plain table ([floor]) or an array of tables ([[bodies]]);
// `table_or_array` sections may be either ([plantar_fascia] for one, [[plantar_fascia]] for
// several).
struct ModelSectionSpec {
  const char* name;
  bool is_array;
  std::vector<ModelKeySpec> keys;
  bool table_or_array = false;
};

// Top-level keys (format, name, source, gravity) and then the sections, in file order.
const std::vector<ModelKeySpec>& model_top_level_keys();
const std::vector<ModelSectionSpec>& model_sections();
const ModelSectionSpec* find_model_section(std::string_view name);
const ModelKeySpec* find_model_key(const ModelSectionSpec& section, std::string_view key);
// "name, mass, com, inertia, source" for error messages.
std::string allowed_keys_text(const ModelSectionSpec& section);

// Shortest round-trip text of a finite double that TOML reads as a float: "0.016", "1870.0",
// "1.0e7", "5.5256486373949365e-5". -0.0 is written as 0.0.
std::string format_float(double v);

// The model file text: `header_lines` as "# ..." comment lines, then the document.
// Paths are written one inline point per line, or, when a point moves (OpenSim MovingPathPoint:
// functions with spline knots), as [[SECTION.path]] tables after the entry's keys. A custom
// joint's transform is one inline axis per line.
// Throws std::logic_error for a key that is not in the schema or a missing required key (the
// importer builds documents only from the schema, so this is a programming error).
std::string write_model_toml(const toml::table& doc, const std::vector<std::string>& header_lines);

}  // namespace footbench
