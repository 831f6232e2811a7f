// Curves of registered laws for `footbench plot law NAME...` (several laws overlaid, all of one
// kind). What is drawn per kind:
//   path force (ligaments, fascia)  tension (N) against strain l/l_s - 1 (%), at the given slack
//                                   length and cross-section (default the fascia's 0.146 m, 70 mm²)
//   contact                         normal force (N) against indentation (mm), at rest (v_n = 0),
//                                   sphere radius default 0.032 m (the heel sphere)
//   coordinate moment               moment (N·m) against the coordinate angle (°)
//   MuscleDeGroote2016              normalised fibre force against normalised fibre length:
//                                   active a fL(l) fV(0), passive fPE(l) and their sum
//   TendonDeGroote2016              normalised tendon force against tendon strain (%)
// The x range is in the plotted unit (%, mm, °, or normalised length).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "laws/law_common.hpp"
#include "plot/curves.hpp"

namespace footbench::plot {

enum class LawKind { kPathForce, kContact, kCoordinateMoment, kMuscleFiber, kTendon };

// Kind of a registered (or Hill pseudo-) law; InputError listing every known name otherwise.
LawKind law_kind(const std::string& name);
// Every name `plot law` accepts, by kind, for help and messages.
std::vector<std::string> plottable_law_names();

struct LawRequest {
  std::string name;
  std::map<std::string, double> parameters;  // numeric overrides
  TextValues text_parameters;                // table laws: table=FILE, ...
};

struct LawPlotOptions {
  std::optional<std::pair<double, double>> range;  // x range in the plotted unit
  double slack_length = 0.146;  // m, path-force laws (D'Hondt et al. 2024 plantar fascia)
  double area = 70e-6;          // m², path-force laws
  double radius = 0.032;        // m, contact laws (heel sphere, D'Hondt et al. 2024 contact spheres)
  std::size_t samples = 301;
};

// Parses "a:b" (a < b, both finite) for --range; InputError otherwise.
std::pair<double, double> parse_range(const std::string& text, const std::string& option);
// Parses "LAW" or "LAW:k=v,k2=v2" and --param "k=v" items into requests. A value that is not a
// number is a text parameter (e.g. table=pf.csv). `common` applies to every law.
LawRequest parse_law_request(const std::string& text, const std::vector<std::string>& common);

// Evaluates every law on the x range; InputError for mixed kinds, bad parameters or a law that
// gives a non-finite value on the range.
CurveFigure law_curves(const std::vector<LawRequest>& laws, const LawPlotOptions& options);

}  // namespace footbench::plot
