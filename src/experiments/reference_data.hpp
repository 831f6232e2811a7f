// Digitised experimental curves (reference_data/*.csv, format footbench-reference-1; see
// reference_data/README.md). One file holds one digitised series: `# key: value` metadata lines
// (source, figure, condition, branch, units, the paper's scaling, agreement tolerances), then a
// header row `x_column,y_column` and the numbers exactly as digitised.
//
// Columns: x = deformation (unit from the column suffix: `_mm`, or `_1` for dimensionless),
// y = force (`_N`, `_kN` or `_bw`). The raw numbers are kept as read; the curve "as the paper
// compares it" applies the scaling stored in the metadata:
//   force'       = y * force_scale
//   deformation' = x * deformation_scale + deformation_offset_<x unit>
// (Ker 1987: force_scale = 65/85, deformation_scale = sqrt(65/85), offset -1 mm, from
// Lars-DHondt-KUL/3dpredictsim Plots/plot_paper_figure_static.m @73fe6359; the others: 1, 1, 0.)
//
// Reading is strict: unknown, missing or duplicate keys, non-finite numbers, a wrong column count
// and a loading branch that runs backwards in deformation all raise InputError naming the file,
// the line or key and the value.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace footbench {

// Body weight the paper divides the model's force by: 62 kg * 9.81 m/s^2 = 608.22 N
// (3dpredictsim GetDefaultSettings.m default mass; Yawar et al. 2021; D'Hondt et al. 2024 Fig 2B;
// reference_data/README.md).
inline constexpr double kPaperBodyWeight_N = 62.0 * 9.81;

// A force-deformation curve with its units, points in the order given (load order for a
// simulation, digitiser order for an experiment).
struct ForceDeformationCurve {
  std::string name;              // for messages: reference id or simulated case
  std::string force_unit;        // "N", "kN" or "bw"
  std::string deformation_unit;  // "mm" or "1"
  std::vector<double> force;
  std::vector<double> deformation;
};

enum class ReferenceBranch {
  kLoading,    // the whole file is the loading branch (low to high deformation)
  kUnloading,  // the whole file is the unloading (return) branch
  kLoop,       // a whole hysteresis loop; loading_rows / unloading_rows pick the branches
};

struct ReferenceCurve {
  std::string file;  // path as given to the reader, for messages
  std::vector<std::pair<std::string, std::string>> metadata;  // every `# key: value`, file order

  std::string id;          // = file name without .csv, e.g. ker1987_a_intact_loading
  std::string curve;       // the curve the branch belongs to, e.g. ker1987_a_intact
  std::string experiment;  // e.g. ker1987
  ReferenceBranch branch = ReferenceBranch::kLoading;
  std::string x_column, y_column;   // header names, e.g. elongation_mm, force_kN
  std::string deformation_unit;     // "mm" or "1" (suffix of x_column)
  std::string force_unit;           // "N", "kN" or "bw" (suffix of y_column)
  double force_scale = 1;           // force' = y * force_scale
  double deformation_scale = 1;     // deformation' = x * deformation_scale + deformation_offset
  double deformation_offset = 0;    // in deformation_unit
  std::optional<double> body_weight_N;  // N per BW on the model side; only for force unit bw
  std::vector<int> loading_rows;    // loop only: 1-based data rows of the loading branch, in order
  std::vector<int> unloading_rows;  // loop only: 1-based data rows of the unloading branch
  // Agreement tolerances of the regression tests, in deformation_unit; nullopt = "TBD" (not yet
  // measured). Absent (nullopt) for unloading branches, which are not compared.
  std::optional<double> tolerance_rms, tolerance_max;
  std::string tolerance_reason;     // empty for unloading branches
  std::vector<double> x, y;         // raw numbers as in the file: deformation, force

  // Value of a metadata key; InputError when the file has no such key.
  const std::string& meta(std::string_view key) const;
  // Every row, scaled as the paper compares it, in file order.
  ForceDeformationCurve compared() const;
  // The loading branch, scaled: all rows of a loading file, loading_rows of a loop file.
  // InputError for an unloading file.
  ForceDeformationCurve loading_branch() const;
  // The unloading branch, scaled: all rows of an unloading file, unloading_rows of a loop file.
  // InputError for a loading file.
  ForceDeformationCurve unloading_branch() const;
};

// Read and validate one file (strict; InputError on any fault).
ReferenceCurve read_reference_curve(const std::filesystem::path& path);
// The same for the text of a file; `path` gives the id (its stem) and labels the messages.
ReferenceCurve parse_reference_curve(std::string_view text, const std::filesystem::path& path);

// The file <dir>/<id>.csv. InputError naming the available ids when there is none.
ReferenceCurve find_reference_curve(const std::filesystem::path& dir, const std::string& id);

// The loading branch file of curve `curve` (e.g. "ker1987_a_intact", the `reference:` of a
// results file): <curve>_loading.csv or <curve>_loop.csv. InputError when neither or both exist.
ReferenceCurve find_loading_reference(const std::filesystem::path& dir, const std::string& curve);

// Every *.csv in dir, read strictly, sorted by id.
std::vector<ReferenceCurve> read_reference_directory(const std::filesystem::path& dir);

// <source tree>/reference_data.
std::filesystem::path default_reference_data_dir();

// Newtons per unit of force: N 1, kN 1000, bw body_weight_N. InputError for another unit.
double newtons_per_force_unit(const std::string& unit, double body_weight_N = kPaperBodyWeight_N);

// The same curve with its force expressed in `unit` (N, kN or bw).
ForceDeformationCurve with_force_unit(const ForceDeformationCurve& curve, const std::string& unit,
                                      double body_weight_N = kPaperBodyWeight_N);

}  // namespace footbench
