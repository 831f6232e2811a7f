#include "plot/curves.hpp"

#include <algorithm>
#include <cmath>

namespace footbench::plot {

void draw_curves(const CurveFigure& fig, const OutputPaths& final_out, const std::string& command) {
  const FigureSize size = kCurveSize;
  write_figure(final_out, [&](const OutputPaths& out) {
    {
      Script s(out, size, command);
      double x0 = HUGE_VAL, x1 = -HUGE_VAL, y0 = 0, y1 = 0;  // force axes start at 0
      for (const auto& c : fig.curves) {
        for (double v : c.x) x0 = std::min(x0, v), x1 = std::max(x1, v);
        for (double v : c.y) y0 = std::min(y0, v), y1 = std::max(y1, v);
      }
      if (!(x1 >= x0)) x0 = 0, x1 = 1;
      const AxisRange xr = nice_axis(x0, x1), yr = nice_axis(y0, y1);
      // Caption lines at the bottom, plot area above them.
      std::vector<std::string> lines;
      for (const auto& c : fig.caption)
        for (const auto& l : wrap_text(c, caption_width(size))) lines.push_back(l);
      const double line_h = 0.045 * 3.2 / size.height_in;
      const double n = static_cast<double>(lines.size());
      s << "# Caption";
      for (std::size_t i = 0; i < lines.size(); ++i)
        s << "set label " + gp_quote(lines[i]) + " at screen 0.02," +
                 gp_number(0.025 + line_h * (n - 1 - static_cast<double>(i))) + " left font ',7'";
      const double bottom = 0.025 + line_h * n + 0.10;
      s << "set lmargin at screen 0.15; set rmargin at screen 0.97; set bmargin at screen " +
               gp_number(bottom) + "; set tmargin at screen 0.90";
      s << "set xrange [" + gp_number(xr.lo) + ":" + gp_number(xr.hi) + "]; set xtics " +
               gp_number(xr.step);
      s << "set yrange [" + gp_number(yr.lo) + ":" + gp_number(yr.hi) + "]; set ytics " +
               gp_number(yr.step);
      s << "set xlabel " + gp_quote(fig.x_label) + " offset 0,0.3";
      s << "set ylabel " + gp_quote(fig.y_label) + " offset 0.8,0";
      s << "set title " + gp_quote(fig.title) + " left offset 0,-0.4 font ',9'";
      s << "set key top left Left reverse samplen 2.2 spacing 1.05 font ',7' width -1";
      if (x0 < 0 && x1 > 0)
        s << "set arrow from 0, graph 0 to 0, graph 1 nohead lw 0.5 lc rgb '#b0b0b0' back";
      if (yr.lo < 0)
        s << "set arrow from graph 0, first 0 to graph 1, first 0 nohead lw 0.5 lc rgb '#b0b0b0' "
             "back";
      const auto& pal = palette();
      std::string cmd = "plot ";
      std::size_t drawn = 0;
      for (std::size_t i = 0; i < fig.curves.size(); ++i) {
        const Curve& c = fig.curves[i];
        s << "# series " + std::to_string(i + 1) + ": " + c.label + ", " +
                 std::to_string(c.x.size()) + " points";
        if (c.x.empty()) continue;
        const std::size_t ci = c.colour >= 0 ? static_cast<std::size_t>(c.colour) : i;
        cmd += std::string(drawn++ ? ", \\\n     " : "") + "'-' using 1:2 with " +
               (c.points ? "linespoints pt 6 ps 0.5" : "lines") + " lw 1.4 dt " +
               std::to_string(c.dash) + " lc rgb " + gp_quote(pal[ci % (pal.size() - 1)]) +
               " title " + gp_quote(c.label);
      }
      if (drawn == 0) cmd += "NaN notitle";
      s << cmd;
      for (const auto& c : fig.curves)
        if (!c.x.empty()) s.send(c.x, c.y);
      s.finish();
    }
    render(out);
  });
}

}  // namespace footbench::plot
