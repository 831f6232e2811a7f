// Strict reading of TOML documents (toml++), shared by the model, experiment and reference-data
// readers. Every table is read through a TableReader that knows the table's full key path
// ("bodies[calcn_r]") and the keys it may hold; any other key, a missing key, a wrong type, a
// wrong array length or a non-finite number is an InputError "FILE: KEY = VALUE: RULE":
//   models/x.toml: bodies[calcn_r].colour: unknown key (allowed: name, mass, com, inertia, source)
//   models/x.toml: bodies[calcn_r].mass: missing key
//   models/x.toml: bodies[calcn_r].mass = "heavy": must be a number
//   models/x.toml: bodies[calcn_r].com = [1, 2]: must be an array of 3 numbers
// Entries of an array of tables are labelled by their `name` when it is a valid name not used by
// an earlier entry of the same array, otherwise by their 0-based index (`bodies[3]`).
// Integers are accepted where floats are expected; floats are never accepted as integers.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "io/input_error.hpp"
#include "util/toml_string.hpp"  // quote(): a string in TOML basic-string quotes, for messages

namespace footbench {

// Shortest text that reads back to the same double: "-1", "0.5", "2.4e-05", "inf".
std::string number_text(double v);
// "[a, b, c]" of numbers, for messages.
std::string numbers_text(const double* v, std::size_t n);
inline std::string vec3_text(const Eigen::Vector3d& v) { return numbers_text(v.data(), 3); }
// Text of a TOML node for messages, in TOML syntax: -1, 1.5, "text", true, [0, 0, 0],
// {a = 1}. Long texts are cut at about 80 characters and end in "...".
std::string node_text(const toml::node& n);

// Parse a TOML document. A syntax error is InputError(file, "line L, column C", "",
// "invalid TOML: <what the parser says>").
toml::table parse_toml(std::string_view text, const std::string& file);
// Read and parse a file; `file` is the label used in messages (usually the path as given).
toml::table parse_toml_file(const std::filesystem::path& path, const std::string& file);

// "a.b" (or "b" when a is empty) and "a[i]".
std::string join_key(std::string_view prefix, std::string_view key);
std::string index_key(std::string_view key, std::size_t index);

// A name that can label an entry in a key path: non-empty, no whitespace and none of . [ ] = "
bool is_label_name(std::string_view name);

// A name from an input file that becomes a file or folder name (an experiment, its cases, a gait
// study, its cases, a sweep study): 1 to 64 of A-Z a-z 0-9 _ . -, starting with a letter or a
// digit, without "..". Such a name can never be a path: no separator, not "." or "..", no
// leading "-" (an option) and not longer than any file system allows.
bool is_identifier(std::string_view name);
inline constexpr const char* kIdentifierRule =
    "must be 1 to 64 letters, digits, _ . or -, starting with a letter or a digit, without \"..\" "
    "(it names a file or folder)";

class TableReader;

// One entry of an array of tables, with its key path ("bodies[calcn_r]" or "bodies[3]").
struct TableEntry {
  const toml::table* table = nullptr;
  std::string path;
  std::size_t index = 0;
};

class TableReader {
 public:
  // `path` is the full key path of the table ("" for the document root). `allowed` lists every
  // key the table may hold, in the order they are documented; any other key throws here.
  TableReader(const toml::table& table, std::string file, std::string path,
              std::vector<std::string> allowed);

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  const toml::table& table() const { return *table_; }
  std::string key(std::string_view k) const { return join_key(path_, k); }
  bool has(std::string_view k) const { return table_->contains(k); }

  // The node of a required key ("missing key" otherwise).
  const toml::node& node(std::string_view k) const;

  // Typed getters of required keys. Numbers must be finite.
  double get_float(std::string_view k) const;
  std::int64_t get_int(std::string_view k) const;
  bool get_bool(std::string_view k) const;
  std::string get_string(std::string_view k) const;
  Eigen::Vector3d get_vec3(std::string_view k) const;
  std::vector<double> get_floats(std::string_view k, std::size_t n) const;  // exactly n numbers
  std::vector<std::int64_t> get_ints(std::string_view k, std::size_t n) const;  // exactly n
  std::vector<std::string> get_strings(std::string_view k) const;  // any length
  const toml::table& get_table(std::string_view k) const;
  TableReader get_table(std::string_view k, std::vector<std::string> allowed) const;
  // A table whose keys are free names mapping to numbers (law parameters): name -> value.
  std::vector<std::pair<std::string, double>> get_float_table(std::string_view k) const;

  // Entries of an array of tables, labelled as described above. A missing key is an error
  // unless `optional` (then: no entries).
  std::vector<TableEntry> get_table_array(std::string_view k, bool optional = false) const;

  // Throw InputError(file, key(k), node_text(value), rule) for a present key.
  [[noreturn]] void fail(std::string_view k, const std::string& rule) const;

 private:
  const toml::table* table_;
  std::string file_, path_;
  std::vector<std::string> allowed_;
};

// Typed conversions of a single node whose key path is `key` (used by TableReader and by readers
// of arrays and free-form tables).
double node_float(const toml::node& n, const std::string& file, const std::string& key);
std::int64_t node_int(const toml::node& n, const std::string& file, const std::string& key);
std::string node_string(const toml::node& n, const std::string& file, const std::string& key);
// Exactly `n` numbers (n == 0: any length, possibly empty).
std::vector<double> node_floats(const toml::node& n, std::size_t count, const std::string& file,
                                const std::string& key);

}  // namespace footbench
