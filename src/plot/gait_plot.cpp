#include "plot/gait_plot.hpp"

#include <algorithm>
#include <cmath>

#include "plot/text_metrics.hpp"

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

namespace {

struct KeyEntry {
  std::string label, colour;
  int dash;
  bool operator==(const KeyEntry& o) const { return label == o.label && colour == o.colour && dash == o.dash; }
};

std::string colour_of(const CycleCurve& c) {
  const auto& pal = palette();
  return c.colour < 0 ? pal.back() : pal[static_cast<std::size_t>(c.colour) % (pal.size() - 1)];
}

bool constant(const CyclePanel& p) {
  bool any = false;
  for (const CycleCurve& c : p.curves) {
    if (c.y.empty()) continue;
    any = true;
    const auto [lo, hi] = std::minmax_element(c.y.begin(), c.y.end());
    if (*hi - *lo > 1e-9 * (1 + std::abs(*hi))) return false;
  }
  return any;
}

// Curves that start at 0 % and end before 100 % closed with their first value at 100 % (the
// cycle's end is its start).
void close_cycles(CycleFigure& fig) {
  for (CyclePanel& p : fig.panels)
    for (CycleCurve& c : p.curves)
      if (!c.percent.empty() && c.percent.front() <= 1e-9 && c.percent.back() < 100 - 1e-9 && c.y.size() == c.percent.size()) {
        c.percent.push_back(100.0);
        c.y.push_back(c.y.front());
      }
}

// Key entries shared by panels (or all of a one-panel figure's) go to the figure's key; a
// panel's own beside it.
std::vector<KeyEntry> shared_key_entries(const CycleFigure& fig) {
  std::vector<KeyEntry> entries;
  std::vector<int> panels_with;
  for (const CyclePanel& p : fig.panels) {
    std::vector<KeyEntry> here;
    for (const CycleCurve& c : p.curves) {
      const KeyEntry e{c.label, colour_of(c), c.dash};
      if (!c.percent.empty() && std::find(here.begin(), here.end(), e) == here.end()) here.push_back(e);
    }
    for (const KeyEntry& e : here) {
      const auto it = std::find(entries.begin(), entries.end(), e);
      if (it == entries.end()) entries.push_back(e), panels_with.push_back(1);
      else ++panels_with[static_cast<std::size_t>(it - entries.begin())];
    }
  }
  std::vector<KeyEntry> shared;
  for (std::size_t k = 0; k < entries.size(); ++k)
    if (panels_with[k] >= 2 || fig.panels.size() == 1) shared.push_back(entries[k]);
  return shared;
}

bool is_shared(const std::vector<KeyEntry>& shared, const CycleCurve& c) {
  return std::find(shared.begin(), shared.end(), KeyEntry{c.label, colour_of(c), c.dash}) != shared.end();
}

// Where the panels go: a grid of `cols` columns under the title and above the caption, each cell
// narrowed on the right for a panel's own key.
struct PanelGrid {
  int cols = 1, rows = 1;
  double top0 = 1, cell_h = 1, cell_w = 1, own_w = 0;
};

// One panel: its margins in the grid, a y axis that holds its curves, the stance shading, its
// own key if it has one, and the curves.
void draw_panel(Script& s, const CycleFigure& fig, std::size_t p, const PanelGrid& g,
                const std::vector<KeyEntry>& shared) {
  const CyclePanel& panel = fig.panels[p];
  const int cols = g.cols, rows = g.rows;
  bool own = false;
  for (const CycleCurve& cc : panel.curves) own = own || (!cc.percent.empty() && !is_shared(shared, cc));
  const int r = static_cast<int>(p) / cols, c = static_cast<int>(p) % cols;
  const double x0 = c * g.cell_w, y1 = g.top0 - r * g.cell_h;
  const double right = x0 + g.cell_w - 0.02 - (own ? g.own_w : 0.0);
  s << "# panel " + std::to_string(p + 1) + ": " + panel.title;
  s << "set lmargin at screen " + gp_number(x0 + 0.11 * g.cell_w + 0.02) + "; set rmargin at screen " +
           gp_number(right) + "; set tmargin at screen " + gp_number(y1 - 0.06 * g.cell_h) +
           "; set bmargin at screen " + gp_number(y1 - g.cell_h + 0.20 * g.cell_h);
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (const CycleCurve& cc : panel.curves)
    for (double v : cc.y)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!(hi >= lo)) lo = 0, hi = 1;
  if (hi - lo < 1e-9 * (1 + std::abs(hi))) lo -= 1, hi += 1;
  const AxisRange yr = nice_axis(lo, hi);
  s << "set xrange [0:100]; set xtics 20; set yrange [" + gp_number(yr.lo) + ":" + gp_number(yr.hi) +
           "]; set ytics " + gp_number(yr.step);
  s << "set xlabel " + gp_quote(r == rows - 1 || p + cols >= fig.panels.size() ? "gait cycle (%)" : "") +
           " offset 0,0.5 font ',7'";
  s << "set ylabel " + gp_quote(panel.y_label) + " offset 1.2,0 font ',7'";
  s << "set title " + gp_quote(panel.title) + " offset 0,-0.6 font ',8'";
  if (own)
    s << "set key at screen " + gp_number(x0 + g.cell_w - 0.01) + "," + gp_number(y1 - 0.06 * g.cell_h) +
             " right top vertical samplen 1.5 spacing 0.9 font ',6'";
  else
    s << "unset key";
  const char* note = panel.held_fixed ? "held fixed" : constant(panel) ? "constant over the cycle" : nullptr;
  if (note) s << "set label 90 " + gp_quote(note) + " at graph 0.5, graph 0.85 center font ',7' front";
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
    cmd += std::string(drawn++ ? ", " : "") + "'-' using 1:2 with lines lw 1.3 dt " + std::to_string(cc.dash) +
           " lc rgb " + gp_quote(colour_of(cc)) +
           (is_shared(shared, cc) ? std::string(" notitle") : " title " + gp_quote(cc.label));
  }
  if (drawn == 0) cmd += "NaN notitle";
  s << cmd;
  for (const CycleCurve& cc : panel.curves)
    if (!cc.percent.empty()) s.send(cc.percent, cc.y);
  if (note) s << "unset label 90";
  if (p == 0) s << "unset label";  // title and caption are drawn once, with the first panel
}

// Where the figure's key goes: beside the title, right-aligned, from 35 % of the width; or, when
// the title reaches into that, in a band of its own under the title, across the whole width.
struct KeyPlace {
  bool own_band = false;
  double band_in = 0;  // the band's height [in] (0 beside the title)
};

// The key's entries as gnuplot lays out a horizontal key: columns of the widest entry (its label
// at 7 pt, the sample and the gaps), as many as the width holds.
int key_rows(const std::vector<std::string>& labels, double width_in, double& key_width_in) {
  double widest_pt = 0;
  for (const std::string& l : labels) widest_pt = std::max(widest_pt, text_width_pt(l, 7.0));
  const double entry_in = (widest_pt + 30.0) / 72.0;
  const int n = static_cast<int>(labels.size());
  const int cols = std::clamp(static_cast<int>(width_in / entry_in), 1, std::max(1, n));
  key_width_in = cols * entry_in;
  return (n + cols - 1) / cols;
}

KeyPlace place_key(const CycleFigure& fig, const std::vector<KeyEntry>& shared, double width_in) {
  std::vector<std::string> labels;
  for (const KeyEntry& e : shared) labels.push_back(e.label);
  if (!fig.stance.empty()) labels.push_back(fig.stance_label);
  KeyPlace k;
  if (labels.empty()) return k;
  double key_in = 0;
  key_rows(labels, 0.63 * width_in, key_in);
  const double title_end_in = 0.02 * width_in + text_width_pt(fig.title, 10.0) / 72.0 + 0.15;
  if (title_end_in <= 0.98 * width_in - key_in) return k;
  k.own_band = true;
  k.band_in = 0.13 * key_rows(labels, 0.96 * width_in, key_in) + 0.06;
  return k;
}

// The figure's key: one row beside the title, right-aligned, or its own band under the title.
void draw_figure_key(Script& s, const CycleFigure& fig, const std::vector<KeyEntry>& shared, const FigureSize& size,
                     const KeyPlace& place) {
  s << "# the figure's key";
  s << "unset object; unset arrow 1; unset title; unset xlabel; unset ylabel; unset border; unset tics";
  const double top_in = place.own_band ? 0.26 : 0.04;
  s << "set lmargin at screen " + std::string(place.own_band ? "0.02" : "0.35") +
           "; set rmargin at screen 0.98; set tmargin at screen " + gp_number(1.0 - top_in / size.height_in) +
           "; set bmargin at screen " + gp_number(1.0 - (top_in + 0.28 + place.band_in) / size.height_in);
  s << "set xrange [0:1]; set yrange [0:1]";
  s << "set key at screen 0.98," + gp_number(1.0 - (top_in + 0.03) / size.height_in) +
           " right top horizontal samplen 1.5 spacing 0.9 width 1 font ',7'";
  std::string cmd = "plot ";
  int drawn = 0;
  for (const KeyEntry& e : shared)
    cmd += std::string(drawn++ ? ", " : "") + "NaN with lines lw 1.3 dt " + std::to_string(e.dash) + " lc rgb " +
           gp_quote(e.colour) + " title " + gp_quote(e.label);
  if (!fig.stance.empty())
    cmd += std::string(drawn++ ? ", " : "") + "NaN with boxes fs solid fc rgb '#e8e8e8' title " + gp_quote(fig.stance_label);
  s << cmd;
}

}  // namespace

void draw_cycle_figure(const CycleFigure& fig_in, const OutputPaths& out, const std::string& command) {
  CycleFigure fig = fig_in;
  if (fig.periodic) close_cycles(fig);
  const std::vector<KeyEntry> shared = shared_key_entries(fig);
  PanelGrid grid;
  grid.cols = std::max(1, fig.columns);
  grid.rows = static_cast<int>((fig.panels.size() + grid.cols - 1) / grid.cols);
  // A margin for a panel's own key: its longest label at 6 pt (about 3.4 pt a character) and the
  // sample.
  std::size_t own_chars = 0;
  for (const CyclePanel& p : fig.panels)
    for (const CycleCurve& c : p.curves)
      if (!is_shared(shared, c)) own_chars = std::max(own_chars, c.label.size());
  const double own_in = own_chars > 0 ? (3.4 * static_cast<double>(own_chars) + 26.0) / 72.0 : 0.0;
  const double width_in = 3.3 * grid.cols + (own_in > 0 ? 0.5 * own_in * grid.cols : 0.0);
  const KeyPlace key_place = place_key(fig, shared, width_in);
  const FigureSize size{width_in, 2.0 * grid.rows + 1.05 + key_place.band_in};
  {
    Script s(out, size, command);
    std::vector<std::string> lines;
    for (const auto& c : fig.caption)
      for (const auto& l : wrap_text(c, caption_width(size))) lines.push_back(l);
    const double line_h = 0.13 / size.height_in;
    const double bottom0 = 0.02 + line_h * static_cast<double>(lines.size()) + 0.25 / size.height_in;
    grid.top0 = 1.0 - (0.50 + key_place.band_in) / size.height_in;
    s << "set multiplot";
    s << "set label 1 " + gp_quote(fig.title) + " at screen 0.02," + gp_number(1.0 - 0.18 / size.height_in) +
             " left font ',10'";
    for (std::size_t i = 0; i < lines.size(); ++i)
      s << "set label " + std::to_string(2 + i) + " " + gp_quote(lines[i]) + " at screen 0.02," +
               gp_number(0.02 + line_h * static_cast<double>(lines.size() - 1 - i)) + " left font ',7'";
    grid.cell_h = (grid.top0 - bottom0) / grid.rows;
    grid.cell_w = 1.0 / grid.cols;
    grid.own_w = own_in / size.width_in;
    for (std::size_t p = 0; p < fig.panels.size(); ++p) draw_panel(s, fig, p, grid, shared);
    if (!shared.empty() || !fig.stance.empty()) draw_figure_key(s, fig, shared, size, key_place);
    s << "unset multiplot";
    s.finish();
  }
  render(out);
}

}  // namespace footbench::plot
