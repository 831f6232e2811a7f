// `footbench plot sto FILE.sto|.mot ... --y COLUMN[,COLUMN...]` (docs/plots.md): any column of
// OpenSim storage files over the gait cycle, one panel per column, the files overlaid (one colour
// each), drawn as the gait figures are (gait_plot.hpp). The cycle of a file is report.json's
// stride_time_s or period_s in the file's folder (then the curve is closed at 100 %), else the
// span of its rows (first row 0 %, last 100 %).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "plot/gait_plot.hpp"

namespace footbench::plot {

// InputError naming the file and column when a file cannot be read or lacks a column (the message
// lists its columns).
CycleFigure storage_cycle_figure(const std::vector<std::filesystem::path>& files,
                                 const std::vector<std::string>& columns);

}  // namespace footbench::plot
