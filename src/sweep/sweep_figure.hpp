// The figure of a collected sweep (plot/figure.hpp machinery, gnuplot): for a Saltelli sample one
// panel per shown result with the first-order and total Sobol indices of each parameter as bars
// and their bootstrap intervals; otherwise each shown result (rows) against each numeric
// parameter (columns), one mark per task with a value. At most kMaxPanels panels; the caption
// says how many were left out (sweep.md has them all).
#pragma once

#include "plot/figure.hpp"

namespace footbench::sweep {

struct Collected;

inline constexpr std::size_t kMaxPanels = 24;

void draw_sweep_figure(const Collected& c, const plot::OutputPaths& out);

}  // namespace footbench::sweep
