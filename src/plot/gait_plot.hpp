// Multi-panel figures of quantities over the gait cycle (gait analyze's analysis.png, gait
// predict's gait.png): a grid of panels sharing the x axis (% of the cycle), each with curves for
// the right and left side (or compared trajectories), the right stance phase shaded in every
// panel, drawn through the figure machinery of figure.hpp.
#pragma once

#include <string>
#include <vector>

#include "plot/figure.hpp"

namespace footbench::plot {

struct CycleCurve {
  std::string label;
  std::vector<double> percent, y;  // x: % of the cycle
  int colour = 0;                  // palette index (-1: black, e.g. the nominal case)
  int dash = 1;
};

struct CyclePanel {
  std::string title, y_label;
  std::vector<CycleCurve> curves;
};

struct CycleFigure {
  std::string title;
  std::vector<CyclePanel> panels;  // drawn row by row, `columns` per row
  int columns = 2;
  // Right-foot stance intervals [start, end] in % of the cycle, shaded.
  std::vector<std::pair<double, double>> stance;
  std::string stance_label = "right stance";
  std::vector<std::string> caption;
};

// Writes OUT.gp and draws OUT.png / .svg / .pdf.
void draw_cycle_figure(const CycleFigure& fig, const OutputPaths& out, const std::string& command);

// Intervals [start, end] (in %) where `in_stance` holds, from samples at `percent` (closing at
// 100 when the last sample is in stance).
std::vector<std::pair<double, double>> stance_intervals(const std::vector<double>& percent,
                                                        const std::vector<bool>& in_stance);

}  // namespace footbench::plot
