#include "sweep/sweep_figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sweep/collect.hpp"

namespace footbench::sweep {
namespace {

using plot::gp_number;
using plot::gp_quote;

// "ker1987/1_intact_natali/rms_mm" -> a gnuplot string of two lines, broken at the last '/'.
std::string panel_title(const std::string& r) {
  std::string t(1, '"');
  const std::size_t cut = r.rfind('/');
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (i == cut) {
      t += "\\n";
      continue;
    }
    if (r[i] == '"' || r[i] == '\\') t += '\\';
    t += r[i];
  }
  t += '"';
  return t;
}

struct Layout {
  std::size_t cols, rows;
  double panel_w, panel_h, top, bottom;  // inches
  static constexpr double kRight = 0.35;  // room for the last column's labels
  plot::FigureSize size() const { return {cols * panel_w + kRight, top + rows * panel_h + bottom}; }
};

// Panel (r, c) as screen fractions: origin and size.
void place(plot::Script& s, const Layout& l, std::size_t r, std::size_t c) {
  const plot::FigureSize f = l.size();
  const double w = l.panel_w / f.width_in, h = l.panel_h / f.height_in;
  const double x = c * w, y = (l.bottom + (l.rows - 1 - r) * l.panel_h) / f.height_in;
  s << "set origin " + gp_number(x) + "," + gp_number(y);
  s << "set size " + gp_number(w) + "," + gp_number(h);
}

void caption(plot::Script& s, const Layout& l, const std::string& text) {
  const plot::FigureSize f = l.size();
  double y = (l.bottom - 0.12) / f.height_in;
  for (const std::string& line : plot::wrap_text(text, plot::caption_width(f) * 4 / 5)) {
    s << "set label " + gp_quote(line) + " at screen 0.01," + gp_number(y) + " left font ',7'";
    y -= 0.13 / f.height_in;
  }
}

void draw_indices(const Collected& c, const plot::OutputPaths& out) {
  const std::size_t k = c.plan.parameters.size();
  std::vector<const ResultIndices*> panels;
  for (const ResultIndices& r : c.sobol)
    if (r.computed && panels.size() < kMaxPanels) panels.push_back(&r);
  const std::size_t n = std::max<std::size_t>(panels.size(), 1);
  Layout l{std::min<std::size_t>(n, 4), (n + 3) / 4, std::max(2.2, 0.32 * k + 0.9), 2.9, 0.35, 0.55};
  if (n < 4) l.cols = n;
  plot::Script s(out, l.size(), "footbench sweep collect: Sobol indices of " + c.plan.study_name);
  const int pct = static_cast<int>(std::lround(c.plan.collect.confidence * 100));
  s << "set multiplot";
  std::string legend = "Sobol indices of each result (Saltelli sample, " + std::to_string(c.plan.samples) +
                       " base rows, " + std::to_string(c.plan.tasks.size()) + " tasks): S first order, ST total, bars with " +
                       std::to_string(pct) + " % bootstrap intervals.";
  if (c.sobol.size() > panels.size())
    legend += " " + std::to_string(c.sobol.size() - panels.size()) + " results not drawn (not computed or beyond " +
              std::to_string(kMaxPanels) + " panels): see sweep.md.";
  bool clipped = false;
  for (const ResultIndices* r : panels)
    for (std::size_t i = 0; i < k; ++i)
      clipped = clipped || std::min(r->indices.first[i].lo, r->indices.total[i].lo) < -0.5 ||
                std::max(r->indices.first[i].hi, r->indices.total[i].hi) > 1.5;
  if (clipped) legend += " Intervals beyond [-0.5, 1.5] are cut at the frame (sweep.md has them).";
  caption(s, l, legend);
  s << "set key at screen 0.99," + gp_number(1 - 0.05 / l.size().height_in) + " right top horizontal samplen 1.5";
  s << "set style fill solid 0.85 noborder";
  s << "set boxwidth 0.34 absolute";
  s << "set xrange [0.4:" + gp_number(k + 0.6) + "]";
  std::string tics = "set xtics (";
  for (std::size_t i = 0; i < k; ++i) tics += (i ? ", " : "") + gp_quote(c.plan.parameters[i].name) + " " + std::to_string(i + 1);
  s << tics + ") rotate by 40 right font ',7'";
  s << "unset mxtics";
  s << "set grid noxtics nomxtics ytics lw 0.4 lc '#dddddd'";
  s << "set tmargin 2.4";
  s << "set bmargin 4.6";
  s << "set lmargin 6";
  s << "set rmargin 1";
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const ResultIndices& r = *panels[p];
    place(s, l, p / l.cols, p % l.cols);
    // Indices live in [0, 1]; estimates and intervals of a small sample stray beyond, drawn up
    // to [-0.5, 1.5] and clipped at the frame further out.
    double lo = 0, hi = 1;
    for (std::size_t i = 0; i < k; ++i)
      lo = std::min({lo, r.indices.first[i].lo, r.indices.total[i].lo}),
      hi = std::max({hi, r.indices.first[i].hi, r.indices.total[i].hi});
    const plot::AxisRange y = plot::nice_axis(std::max(lo, -0.5), std::min(hi, 1.5));
    s << "set yrange [" + gp_number(y.lo) + ":" + gp_number(y.hi) + "]";
    s << "set ytics " + gp_number(y.lo) + "," + gp_number(y.step) + "," + gp_number(y.hi) + " font ',7'";
    s << "set title " + panel_title(r.result) + " font ',7'";
    s << "set xzeroaxis lw 0.6";
    s << "plot '-' using 1:2 with boxes lc rgb '" + plot::palette()[0] + "' title " + (p == 0 ? "'S'" : "''") +
             ", '-' using 1:3:(0):($4-$3) with vectors nohead lc rgb '#000000' lw 0.8 notitle" +
             ", '-' using 1:2 with boxes lc rgb '" + plot::palette()[1] + "' title " + (p == 0 ? "'ST'" : "''") +
             ", '-' using 1:3:(0):($4-$3) with vectors nohead lc rgb '#000000' lw 0.8 notitle";
    for (int which = 0; which < 2; ++which) {
      const std::vector<IndexEstimate>& e = which == 0 ? r.indices.first : r.indices.total;
      const double dx = which == 0 ? -0.18 : 0.18;
      for (int block = 0; block < 2; ++block) {
        for (std::size_t i = 0; i < k; ++i)
          s << gp_number(i + 1 + dx) + " " + gp_number(e[i].value) + " " + gp_number(e[i].lo) + " " + gp_number(e[i].hi);
        s << "e";
      }
    }
    if (p == 0) s << "unset key" << "unset label";  // key and caption drawn once
  }
  s << "unset multiplot";
  s.finish();
  plot::render(out);
}

// One axis of a scatter panel: values shown divided by a power of ten (said in the axis label,
// "(×1e7)") so that tic labels stay short; a nice linear range and step, or on a log axis tics at
// the ends and the geometric middle.
struct Axis {
  double scale = 1;
  std::string suffix;    // " (×1e7)" or ""
  std::string commands;  // gnuplot set commands
};

Axis make_axis(const char* name, const std::vector<double>& values, bool log) {
  Axis a;
  double lo = *std::min_element(values.begin(), values.end());
  double hi = *std::max_element(values.begin(), values.end());
  const double big = std::max(std::abs(lo), std::abs(hi));
  if (big > 0 && (big >= 1e3 || big < 1e-2)) {
    const int e = static_cast<int>(std::floor(std::log10(big)));
    a.scale = std::pow(10.0, e);
    a.suffix = " (×1e" + std::to_string(e) + ")";
  }
  lo /= a.scale;
  hi /= a.scale;
  const std::string n(name);
  if (!log) {
    const double pad = 0.04 * (hi - lo);  // no mark on the frame
    const plot::AxisRange r = plot::nice_axis(lo - pad, hi + pad);
    a.commands = "unset logscale " + n + "\nset " + n + "range [" + gp_number(r.lo) + ":" + gp_number(r.hi) + "]\nset " +
                 n + "tics " + gp_number(r.lo) + "," + gp_number(r.step) + "," + gp_number(r.hi);
    return a;
  }
  std::string tics;
  for (double x : {lo, std::sqrt(lo * hi), hi}) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2g", x);
    if (!tics.empty()) tics += ", ";
    tics += gp_quote(buf) + " " + gp_number(x);
  }
  a.commands = "set logscale " + n + "\nset " + n + "range [" + gp_number(lo / 1.15) + ":" + gp_number(hi * 1.15) +
               "]\nset " + n + "tics (" + tics + ")";
  return a;
}

void draw_scatter(const Collected& c, const plot::OutputPaths& out) {
  std::vector<std::size_t> params;
  for (std::size_t i = 0; i < c.plan.parameters.size(); ++i) {
    bool numeric = !c.plan.tasks.empty();
    for (const PlannedTask& t : c.plan.tasks) numeric = numeric && t.values[i].numeric;
    if (numeric && params.size() < 6) params.push_back(i);
  }
  const std::size_t k = std::max<std::size_t>(params.size(), 1);
  // Panels result by result, each result's parameters side by side; up to 4 columns when the
  // parameters are few (two results per row for two parameters).
  const std::size_t cols = k <= 4 ? k * (4 / k) : k;
  const std::size_t results = std::min(c.shown.size(), std::max<std::size_t>(kMaxPanels / k, 1));
  const std::size_t panels = std::max<std::size_t>(results * params.size(), 1);
  Layout l{std::min(cols, panels), (panels + cols - 1) / cols, 2.3, 2.1, 0.1, 0.55};
  plot::Script s(out, l.size(), "footbench sweep collect: results of " + c.plan.study_name);
  s << "set multiplot";
  std::string legend = "Sweep " + c.plan.study_name + " (" + to_string(c.plan.method) + ", " +
                       std::to_string(c.plan.tasks.size()) + " tasks): each result against each parameter, one mark per task with a value.";
  if (c.shown.size() > results)
    legend += " " + std::to_string(c.shown.size() - results) + " more results in sweep.csv and sweep.md.";
  caption(s, l, legend);
  s << "set tmargin 2.4";
  s << "set bmargin 3.4";
  s << "set lmargin 6.5";
  s << "set rmargin 3";
  s << "set tics font ',7'";
  s << "set format '%.3g'";
  std::size_t panel = 0;
  for (std::size_t r = 0; r < results; ++r) {
    for (std::size_t ci = 0; ci < params.size(); ++ci, ++panel) {
      if (panel > 0) s << "unset label";  // the caption is drawn with the first panel only
      const std::size_t pi = params[ci];
      const Parameter& p = c.plan.parameters[pi];
      place(s, l, panel / l.cols, panel % l.cols);
      std::vector<double> x, y;
      for (const PlannedTask& t : c.plan.tasks) {
        const double v = c.value(t.index, c.shown[r]);
        if (std::isfinite(v) && std::isfinite(t.values[pi].number)) x.push_back(t.values[pi].number), y.push_back(v);
      }
      s << "set title " + panel_title(c.shown[r]) + " font ',7'";
      if (x.empty()) {
        s << "set xlabel " + gp_quote(p.column()) + " font ',7' offset 0,0.3";
        s << "unset logscale x\nset xrange [0:1]\nset yrange [0:1]\nset xtics 0,0.5,1\nset ytics 0,0.5,1";
        s << "set label 1 'no values' at graph 0.5, graph 0.5 center";
        s << "plot NaN notitle";
        s << "unset label 1";
        continue;
      }
      const Axis ax = make_axis("x", x, p.distribution == Distribution::kLogUniform);
      const Axis ay = make_axis("y", y, false);
      for (double& v : x) v /= ax.scale;
      for (double& v : y) v /= ay.scale;
      s << ax.commands << ay.commands;
      s << "set xlabel " + gp_quote(p.column() + ax.suffix) + " font ',7' offset 0,0.3";
      s << "set ylabel " + gp_quote(ay.suffix.empty() ? "" : ay.suffix.substr(1)) + " font ',7' offset 1,0";
      s << "plot '-' using 1:2 with points pt 7 ps 0.45 lc rgb '" + plot::palette()[ci % plot::palette().size()] + "' notitle";
      s.send(x, y);
    }
  }
  s << "unset multiplot";
  s.finish();
  plot::render(out);
}

}  // namespace

void draw_sweep_figure(const Collected& c, const plot::OutputPaths& out) {
  if (c.plan.method == Method::kSaltelli) draw_indices(c, out);
  else draw_scatter(c, out);
}

}  // namespace footbench::sweep
