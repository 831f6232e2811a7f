// Helpers of the importer tests: file text, an entry of an imported document by name, and the
// check that a committed model file is exactly the importer output.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include <toml++/toml.h>

#include "io/osim_import.hpp"
#include "model/law_defaults.hpp"

namespace footbench::test {

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The entry `name` of the array of tables `section` (a failure, and an empty table, if absent).
inline const toml::table& entry(const toml::table& doc, const std::string& section,
                                const std::string& name) {
  static const toml::table empty;
  if (const toml::array* a = doc[section].as_array())
    for (const toml::node& n : *a)
      if ((*n.as_table())["name"].value<std::string>() == name) return *n.as_table();
  ADD_FAILURE() << section << "[" << name << "] not in the import";
  return empty;
}

// FAIL naming the first differing line unless `model_file` is exactly the output of importing
// `osim` with `settings` (and `model_file` as --out, which the header prints).
inline void expect_file_is_importer_output(const std::string& osim, const std::string& settings,
                                           const std::string& model_file) {
  OsimImportOptions opt;
  opt.settings_path = settings;
  opt.out_path = model_file;
  opt.law_defaults = default_law_parameters;
  const std::string text = import_osim_to_text(osim, opt);
  const std::string committed = read_text(model_file);
  if (text == committed) return;
  std::istringstream a(text), b(committed);
  std::string la, lb;
  int line = 1;
  while (std::getline(a, la) && std::getline(b, lb) && la == lb) ++line;
  ADD_FAILURE() << model_file << " differs from the importer output at line " << line
                << ":\n  importer:  " << la << "\n  committed: " << lb
                << "\nregenerate with the command in the file header (docs/opensim-import.md)";
}

}  // namespace footbench::test
