#include "plot/gait_plot.hpp"

#include <algorithm>
#include <cmath>

namespace footbench::plot {

std::vector<std::pair<double, double>> stance_intervals(const std::vector<double>& percent,
                                                        const std::vector<bool>& in_stance) {
  std::vector<std::pair<double, double>> out;
  for (std::size_t i = 0; i < percent.size(); ++i) {
    if (!in_stance[i]) continue;
    const double start = percent[i];
    std::size_t k = i;
    while (k + 1 < percent.size() && in_stance[k + 1]) ++k;
    out.push_back({start, k + 1 < percent.size() ? percent[k + 1] : 100.0});
    i = k;
  }
  return out;
}

void draw_cycle_figure(const CycleFigure& fig, const OutputPaths& out, const std::string& command) {
  const int cols = std::max(1, fig.columns);
  const int rows = static_cast<int>((fig.panels.size() + cols - 1) / cols);
  const FigureSize size{3.3 * cols, 2.0 * rows + 0.9};
  {
    Script s(out, size, command);
    std::vector<std::string> lines;
    for (const auto& c : fig.caption)
      for (const auto& l : wrap_text(c, caption_width(size))) lines.push_back(l);
    const double line_h = 0.13 / size.height_in;
    const double bottom0 = 0.02 + line_h * static_cast<double>(lines.size()) + 0.25 / size.height_in;
    const double top0 = 1.0 - 0.35 / size.height_in;
    s << "set multiplot";
    s << "set label 1 " + gp_quote(fig.title) + " at screen 0.02," + gp_number(1.0 - 0.18 / size.height_in) +
             " left font ',10'";
    for (std::size_t i = 0; i < lines.size(); ++i)
      s << "set label " + std::to_string(2 + i) + " " + gp_quote(lines[i]) + " at screen 0.02," +
               gp_number(0.02 + line_h * static_cast<double>(lines.size() - 1 - i)) + " left font ',7'";
    const double cell_h = (top0 - bottom0) / rows, cell_w = 1.0 / cols;
    const auto& pal = palette();
    for (std::size_t p = 0; p < fig.panels.size(); ++p) {
      const CyclePanel& panel = fig.panels[p];
      const int r = static_cast<int>(p) / cols, c = static_cast<int>(p) % cols;
      const double x0 = c * cell_w, y1 = top0 - r * cell_h;
      s << "# panel " + std::to_string(p + 1) + ": " + panel.title;
      s << "set lmargin at screen " + gp_number(x0 + 0.11 * cell_w + 0.02) + "; set rmargin at screen " +
               gp_number(x0 + cell_w - 0.02) + "; set tmargin at screen " + gp_number(y1 - 0.06 * cell_h) +
               "; set bmargin at screen " + gp_number(y1 - cell_h + 0.20 * cell_h);
      double lo = HUGE_VAL, hi = -HUGE_VAL;
      for (const CycleCurve& cc : panel.curves)
        for (double v : cc.y)
          if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
      if (!(hi >= lo)) lo = 0, hi = 1;
      if (hi - lo < 1e-9) lo -= 1, hi += 1;
      const AxisRange yr = nice_axis(lo, hi);
      s << "set xrange [0:100]; set xtics 20; set yrange [" + gp_number(yr.lo) + ":" + gp_number(yr.hi) +
               "]; set ytics " + gp_number(yr.step);
      s << "set xlabel " + gp_quote(r == rows - 1 || p + cols >= fig.panels.size() ? "gait cycle (%)" : "") +
               " offset 0,0.5 font ',7'";
      s << "set ylabel " + gp_quote(panel.y_label) + " offset 1.2,0 font ',7'";
      s << "set title " + gp_quote(panel.title) + " offset 0,-0.6 font ',8'";
      s << "set key top right samplen 1.5 spacing 0.9 font ',6' opaque box lc rgb '#ffffff'";
      s << "unset object";
      int obj = 1;
      for (const auto& [a, b] : fig.stance)
        s << "set object " + std::to_string(obj++) + " rect from " + gp_number(a) + ", graph 0 to " +
                 gp_number(b) + ", graph 1 fc rgb '#e8e8e8' fs solid noborder behind";
      if (yr.lo < 0 && yr.hi > 0)
        s << "set arrow 1 from graph 0, first 0 to graph 1, first 0 nohead lw 0.5 lc rgb '#a0a0a0' back";
      else
        s << "unset arrow 1";
      std::string cmd = "plot ";
      int drawn = 0;
      for (const CycleCurve& cc : panel.curves) {
        if (cc.percent.empty()) continue;
        cmd += std::string(drawn++ ? ", " : "") + "'-' using 1:2 with lines lw 1.3 dt " +
               std::to_string(cc.dash) + " lc rgb " +
               gp_quote(cc.colour < 0 ? pal.back() : pal[static_cast<std::size_t>(cc.colour) % (pal.size() - 1)]) + " title " +
               gp_quote(cc.label);
      }
      if (p == 0 && !fig.stance.empty())
        cmd += std::string(drawn++ ? ", " : "") + "NaN with boxes fs solid fc rgb '#e8e8e8' title " +
               gp_quote(fig.stance_label);
      if (drawn == 0) cmd += "NaN notitle";
      s << cmd;
      for (const CycleCurve& cc : panel.curves)
        if (!cc.percent.empty()) s.send(cc.percent, cc.y);
      if (p == 0) s << "unset label";  // title and caption are drawn once, with the first panel
    }
    s << "unset multiplot";
    s.finish();
  }
  render(out);
}

}  // namespace footbench::plot
