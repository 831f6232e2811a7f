// The paper's Fig 2 (D'Hondt, De Groote & Afschrift 2024) from the results of `footbench run`:
//   A  Ker et al. 1987: force (kN) against arch elongation (mm), one colour per tissue condition,
//      the condition table (Ker et al. 1987; D'Hondt et al. 2024 Fig 2A) beside it;
//   B  Yawar et al. 2021: force (BW) against ankle displacement (mm), toes 0° and 15°;
//   C  Welte et al. 2018: force (BW) against normalised arch compression, toes −30° and +30°,
//      activation 0.01 and 0 told apart by the marker.
// Experiments are drawn as full lines (loading branch, then the unloading branch reversed: the
// closed loop of the paper's plot script), simulations as open symbols; failed solves are not
// drawn and the caption line counts them. The data side (Fig2Data) is separate from drawing so
// that `validate` can overlay a candidate law's simulations on the nominal ones.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "io/shortfall.hpp"
#include "plot/figure.hpp"

namespace footbench::plot {

// One simulated case: the converged points of one results file.
struct SimSeries {
  std::string source;     // "ker1987/a_intact_natali.csv" (relative to the results folder)
  std::string label;      // `# label:` of the file
  std::string condition;  // colour key: the reference curve id, or the case when it has none
  std::string variant;    // marker key: "" (default), "compliant fascia", "a = 0", ...
  std::vector<double> x, y;
  std::size_t failed = 0;  // points left out (solve failed)
  std::size_t beyond = 0;  // converged points left out: above the experiment's range (Welte > 1 BW)
  std::size_t total = 0;
  std::vector<std::pair<std::string, std::string>> structures;  // `# structures:` (Ker table)
};

// One experimental hysteresis loop, already in plotted units (Ker: the paper's scaling applied).
struct ExperimentLoop {
  std::string id;     // reference curve id, e.g. "ker1987_a_intact"
  std::string label;  // short name, e.g. "Ker a"
  std::vector<double> x, y;  // loading branch, then the unloading branch reversed
  std::string condition;     // colour key (set by the loader from the cases that name it)
};

// A condition: one colour; the experiment (if any) and every simulation of it share it.
struct Condition {
  std::string key;    // reference id or case name
  std::string label;  // "toes 15°", "Ker a", ...
};

struct Panel {
  std::string experiment;  // "ker1987", "yawar2021", "welte2018"
  std::string letter;      // "A", "B", "C"
  std::string title;       // "Ker et al. 1987"
  std::string x_label, y_label;
  std::vector<Condition> conditions;  // colour order
  std::vector<std::string> variants;  // marker order ("" first when present)
  std::vector<SimSeries> sims;
  std::vector<ExperimentLoop> experiments;
  double x_min_hint = 0, y_min_hint = 0;  // axes include these (0 for forces)
  Shortfalls not_drawn;  // experiment curves that could not be read, with the reason
};

struct Fig2Data {
  std::string name = "simulation";  // legend name of the simulated series ("nominal", a law...)
  std::string description;  // said in the caption (e.g. the candidate's --law texts); may be empty
  Panel ker, yawar, welte;
};

// Reference curve lookup by id (the `# reference:` metadata of a case). Returns the loop in plotted
// units; throws InputError for an unknown id.
using ReferenceLookup = std::function<ExperimentLoop(const std::string& id)>;

// The project's reference curves (reference_data/, scaling applied by the reader).
ReferenceLookup project_reference_lookup();

// Reads DIR/ker1987, DIR/yawar2021, DIR/welte2018. InputError if DIR or one of them is missing,
// or a results file is malformed; a reference curve that cannot be read is left out and listed in
// the panel's `not_drawn`.
Fig2Data load_fig2_data(const std::filesystem::path& results_dir, const ReferenceLookup& refs);
Fig2Data load_fig2_data(const std::filesystem::path& results_dir);
// One panel: experiment "ker1987", "yawar2021" or "welte2018".
Panel load_panel(const std::filesystem::path& results_dir, const std::string& experiment,
                 const ReferenceLookup& refs);

// Draws Fig 2 (png, svg, pdf and the .gp script). `candidate` (may be null) is overlaid as
// filled symbols in the same colours; its experiments are not drawn again.
void draw_fig2(const Fig2Data& nominal, const Fig2Data* candidate, const OutputPaths& out);
// One panel as its own figure (the Ker panel with its condition table). `candidate_description`
// (optional) is said in the caption next to the candidate's legend name.
void draw_panel(const Panel& nominal, const Panel* candidate, const std::string& nominal_name,
                const std::string& candidate_name, const OutputPaths& out,
                const std::string& candidate_description = "");

// Figure sizes (inches; PNG at kPngDpi).
inline constexpr FigureSize kFig2Size{7.5, 5.6};
inline constexpr FigureSize kKerPanelSize{6.0, 3.2};
inline constexpr FigureSize kPanelSize{3.6, 3.2};

}  // namespace footbench::plot
