// OpenSim storage files: .mot (motion) and .sto (storage), read strictly and written so that
// they read back (docs/results-format.md; OpenSim Storage / STOFileAdapter layout):
//
//   IK_average.mot            <- name line (free text; further free lines are kept as description)
//   version=1                 <- key=value metadata (any keys; these four are checked)
//   nRows=100                    (optional; if present must equal the number of data rows)
//   nColumns=32                  (optional; if present must equal the number of columns, time incl.)
//   inDegrees=no                 ("yes" or "no"; required in a .mot file, optional in a .sto)
//   endheader
//   time<TAB>pelvis_tilt<TAB>... <- header row: first column "time", names unique, tab separated
//                                   (or whitespace separated if the row has no tab); a trailing
//                                   tab is allowed
//   0.0<TAB>0.0205777<TAB>...    <- one row per time, numbers separated by tabs and/or spaces
//
// Every violation is an InputError "FILE: KEY = VALUE: RULE" naming the line (and column):
// no `endheader`; a metadata key twice; inDegrees missing (.mot) or not yes/no; nRows/nColumns
// not an integer or disagreeing with the data; no header row; first column not `time`; an empty
// or duplicated column name; a value that is not a number, or NaN/inf; a row with too few or
// too many values; time not strictly increasing; no data rows. Lines that hold only whitespace
// are skipped everywhere; '\r' line ends are accepted.
//
// The writer writes the name line (none for an empty name), version=1, nRows, nColumns, inDegrees=yes|no (when set; a .mot
// table must set it), the other metadata, endheader, the tab-separated header row and rows with the shortest text that reads
// back to the same double (std::to_chars). It refuses (std::invalid_argument) a table the reader
// would refuse, so every written file reads back equal.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "io/input_error.hpp"

namespace footbench {

// .mot requires inDegrees; .sto does not.
enum class StorageKind { kMotion, kStorage };

struct StorageTable {
  std::string name;                      // first free header line ("" if none was read)
  std::vector<std::string> description;  // further free header lines, in order
  // key=value metadata in file order, as read (version, nRows, nColumns, inDegrees included).
  // The writer writes version, nRows, nColumns and inDegrees itself and the others from here.
  std::vector<std::pair<std::string, std::string>> metadata;
  std::optional<bool> in_degrees;        // inDegrees=yes -> true, no -> false, absent -> nullopt
  std::vector<std::string> columns;      // column labels; columns[0] == "time"
  Eigen::MatrixXd data;                  // rows x columns, data.col(0) = time [s]

  Eigen::Index rows() const { return data.rows(); }
  // Index of a column by its label, or nullopt.
  std::optional<Eigen::Index> find_column(std::string_view label) const;
  // A column's values; std::out_of_range naming the label if there is no such column.
  Eigen::VectorXd column(std::string_view label) const;
  Eigen::VectorXd time() const { return data.col(0); }
  // A metadata value by key, or nullopt.
  std::optional<std::string> find_metadata(std::string_view key) const;
};

// The kind a file name implies: ".mot" or ".sto"; anything else is an InputError.
StorageKind storage_kind_of(const std::filesystem::path& path, const std::string& file);

// Parse the text of a storage file; `file` labels the messages.
StorageTable parse_storage(std::string_view text, const std::string& file, StorageKind kind);

// Read a .mot or .sto file (kind from the extension); `file` labels the messages (default: the
// path as given).
StorageTable read_storage(const std::filesystem::path& path, const std::string& file = "");

// The text the writer writes (see the header comment) for a file of that kind.
std::string storage_text(const StorageTable& table, StorageKind kind = StorageKind::kMotion);

// Write the table to `path` (a .sto file when the extension is .sto, else a .mot); an empty name line becomes the file name (OpenSim's habit).
// std::runtime_error if the file cannot be written.
void write_storage(const std::filesystem::path& path, const StorageTable& table);

}  // namespace footbench
