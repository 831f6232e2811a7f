// Multi-panel figures of quantities over the gait cycle (gait analyze's analysis.png, gait
// predict's gait.png, plot sto): a grid of panels sharing the x axis (% of the cycle), each with
// curves for the right and left side (or compared trajectories), the right stance phase shaded in
// every panel, drawn through the figure machinery of figure.hpp.
// Legends never lie on the data: the curves that several panels share (by label, colour and
// dash: right, left, compared cases) are keyed once, in one row under the figure's title; a
// panel's own curves (e.g. muscles) are keyed beside the panel, in a margin kept for them.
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
  // A coordinate held fixed (locked): the panel says so. A panel whose every curve is constant
  // says "constant over the cycle" by itself.
  bool held_fixed = false;
};

struct CycleFigure {
  std::string title;
  std::vector<CyclePanel> panels;  // drawn row by row, `columns` per row
  int columns = 2;
  // Right-foot stance intervals [start, end] in % of the cycle, shaded.
  std::vector<std::pair<double, double>> stance;
  std::string stance_label = "right stance";
  std::vector<std::string> caption;
  // One cycle: every curve that starts at 0 % and ends before 100 % is closed with its first
  // value at 100 % (false for a trajectory that does not repeat).
  bool periodic = true;
};

// Writes OUT.gp and draws OUT.png / .svg / .pdf.
void draw_cycle_figure(const CycleFigure& fig, const OutputPaths& out, const std::string& command);

// Intervals [start, end] (in %) where `in_stance` holds, from samples at `percent` (closing at
// 100 when the last sample is in stance).
std::vector<std::pair<double, double>> stance_intervals(const std::vector<double>& percent,
                                                        const std::vector<bool>& in_stance);

}  // namespace footbench::plot
