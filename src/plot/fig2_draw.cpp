// Drawing Fig 2 and its panels as gnuplot scripts (see fig2.hpp).
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "plot/fig2.hpp"
#include "plot/text_metrics.hpp"

namespace footbench::plot {
namespace {

// Screen rectangle (fractions of the figure).
struct Rect {
  double left, right, bottom, top;
};

constexpr double kLoopWidth = 1.4;     // experiment line width (pt at lw 1)
constexpr double kPointSize = 0.55;    // simulation symbols
constexpr double kPointWidth = 0.9;    // outline width of open symbols
constexpr double kCandidateSize = 0.45;
constexpr double kCaptionFont = 7;     // pt

std::string colour_of(const Panel& p, const std::string& condition) {
  const auto& pal = palette();
  for (std::size_t i = 0; i < p.conditions.size(); ++i)
    if (p.conditions[i].key == condition) return pal[i % (pal.size() - 1)];
  return pal.back();
}

int point_of(const Panel& p, const std::string& variant) {
  for (std::size_t i = 0; i < p.variants.size(); ++i)
    if (p.variants[i] == variant) return open_point_type(i);
  return open_point_type(0);
}

std::string with_variant(const std::string& name, const std::string& variant) {
  return variant.empty() ? name : name + ", " + variant;
}

void extend(double& lo, double& hi, const std::vector<double>& v) {
  for (double x : v) {
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
}

// Ranges over experiments and both sets of simulations, including the axis hints (0).
std::pair<AxisRange, AxisRange> panel_ranges(const Panel& p, const Panel* c) {
  double x0 = p.x_min_hint, x1 = p.x_min_hint, y0 = p.y_min_hint, y1 = p.y_min_hint;
  for (const auto& e : p.experiments) extend(x0, x1, e.x), extend(y0, y1, e.y);
  for (const Panel* q : {&p, c}) {
    if (!q) continue;
    for (const auto& s : q->sims) extend(x0, x1, s.x), extend(y0, y1, s.y);
  }
  return {nice_axis(x0, x1), nice_axis(y0, y1)};
}

// Table rows from `# structures:`: a 0/1 entry gives one row, a named entry (the fascia law)
// one row per distinct value that is not "none".
struct TableRow {
  std::string key, value, label;
};

std::string structure_label(const std::string& key, const std::string& value) {
  static const std::map<std::string, std::string> kNames = {
      {"plantar_fascia", "plantar fascia"}, {"intrinsic", "plantar intrinsic muscles"},
      {"long_plantar", "long plantar ligament"}, {"short_plantar", "short plantar ligament"},
      {"spring", "spring ligament"}, {"other", "dorsal, bifurcate ligaments"}};
  const auto it = kNames.find(key);
  std::string name = it != kNames.end() ? it->second : key;
  if (it == kNames.end())
    for (char& ch : name)
      if (ch == '_') ch = ' ';
  if (value.empty()) return name;
  std::string lower = value;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  if (lower.find("natali") != std::string::npos) return name + " (nominal)";
  if (lower.find("gefen") != std::string::npos) return name + " (compliant)";
  return name + " (" + value + ")";
}

bool boolean_value(const std::string& v) {
  return v == "0" || v == "1" || v == "yes" || v == "no" || v == "true" || v == "false";
}

bool present(const std::string& v) {
  return !(v == "0" || v == "none" || v == "no" || v == "false" || v.empty());
}

std::vector<TableRow> table_rows(const Panel& p) {
  std::vector<TableRow> rows;
  auto add = [&](const std::string& k, const std::string& v) {
    for (const auto& r : rows)
      if (r.key == k && r.value == v) return;
    rows.push_back({k, v, structure_label(k, v)});
  };
  for (const auto& s : p.sims)
    for (const auto& [k, v] : s.structures) {
      if (boolean_value(v)) add(k, "");
      else if (present(v)) add(k, v);
    }
  // Keep every row of one key together (the fascia laws side by side).
  std::stable_sort(rows.begin(), rows.end(), [&](const TableRow& a, const TableRow& b) {
    auto first = [&](const std::string& k) {
      for (std::size_t i = 0; i < rows.size(); ++i)
        if (rows[i].key == k) return i;
      return rows.size();
    };
    return first(a.key) < first(b.key);
  });
  return rows;
}

bool has_structure(const SimSeries& s, const TableRow& r) {
  for (const auto& [k, v] : s.structures)
    if (k == r.key) return r.value.empty() ? present(v) : v == r.value;
  return false;
}

// The Ker condition table: one column per simulated case (colour and symbol as plotted, the Ker
// curve it is compared with), one row per structure, "×" where the structure is present.
void emit_table(Script& s, const Panel& p, const Rect& r, const FigureSize& size) {
  const auto rows = table_rows(p);
  const std::size_t ncol = p.sims.size();
  if (ncol == 0) return;
  // The label column is as wide as its longest label (7 pt) and a gap; the cases share the rest.
  double label_pt = std::max(text_width_pt("symbol", 7), text_width_pt("compared with", 7));
  for (const auto& row : rows) label_pt = std::max(label_pt, text_width_pt(row.label, 7));
  const double label_w = (label_pt + 6.0) / size.width_pt();
  const double col_w = (r.right - r.left - label_w) / static_cast<double>(ncol);
  const std::size_t nrow = rows.size() + 2;  // sample row, Ker-curve row, structures
  const double row_h = std::min((r.top - r.bottom) / static_cast<double>(nrow + 1), 0.045);
  auto col_x = [&](std::size_t j) { return r.left + label_w + (static_cast<double>(j) + 0.5) * col_w; };
  auto row_y = [&](std::size_t i) { return r.top - (static_cast<double>(i) + 1.5) * row_h; };
  auto at = [](double x, double y) { return "at screen " + gp_number(x) + "," + gp_number(y); };

  s << "# Condition table (Ker et al. 1987; D'Hondt et al. 2024 Fig 2A): columns = simulated cases, x = present";
  s << "set label " + gp_quote("Structures in each simulated condition") + " " +
           at(r.left, r.top - 0.4 * row_h) + " left font ',8'";
  s << "set label " + gp_quote("symbol") + " " + at(r.left, row_y(0)) + " left font ',7'";
  s << "set label " + gp_quote("compared with") + " " + at(r.left, row_y(1)) + " left font ',7'";
  for (std::size_t j = 0; j < ncol; ++j) {
    const SimSeries& sim = p.sims[j];
    const std::string col = colour_of(p, sim.condition);
    const double x = col_x(j), y = row_y(0);
    s << "# column " + std::to_string(j + 1) + ": " + sim.source + " (" + sim.label + ")";
    s << "set arrow from screen " + gp_number(x - 0.38 * col_w) + "," + gp_number(y) +
             " to screen " + gp_number(x + 0.38 * col_w) + "," + gp_number(y) + " nohead lw " +
             gp_number(kLoopWidth) + " lc rgb " + gp_quote(col) + " front";
    s << "set label '' " + at(x, y) + " point pt " + std::to_string(point_of(p, sim.variant)) +
             " ps " + gp_number(kPointSize) + " lw " + gp_number(kPointWidth) + " lc rgb " +
             gp_quote(col) + " front";
    std::string ref = "–";
    for (const auto& e : p.experiments)
      if (e.condition == sim.condition) ref = e.label.rfind("Ker ", 0) == 0 ? e.label.substr(4) : e.label;
    s << "set label " + gp_quote(ref) + " " + at(x, row_y(1)) + " center font ',7' textcolor rgb " +
             gp_quote(col);
  }
  const double rule_y = row_y(1) - 0.5 * row_h;
  s << "set arrow from screen " + gp_number(r.left) + "," + gp_number(rule_y) + " to screen " +
           gp_number(r.right) + "," + gp_number(rule_y) + " nohead lw 0.6 lc rgb '#808080'";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double y = row_y(i + 2);
    s << "set label " + gp_quote(rows[i].label) + " " + at(r.left, y) + " left font ',7'";
    for (std::size_t j = 0; j < ncol; ++j)
      if (has_structure(p.sims[j], rows[i]))
        s << "set label " + gp_quote("×") + " " + at(col_x(j), y) + " center font ',8'";
  }
}

// The key, drawn as labels (not gnuplot's key) so that its box is known and can be placed where no
// plotted point or experiment line lies.
struct KeyEntry {
  std::string text;
  int point = -1;  // gnuplot point type; -1: none
  double point_size = 0, point_width = 0;
  double line_width = 0;  // > 0: a line sample
  std::string colour = "black";
};

constexpr double kKeyFont = 7;      // pt
constexpr double kKeyRow = 8.75;    // pt per entry (1.25 lines)
constexpr double kKeySample = 13;   // pt, sample line
constexpr double kKeyGap = 3;       // pt between sample and text
constexpr double kKeyInset = 3;     // pt from the axes
constexpr double kMarkRadius = 2.5; // pt around a plotted symbol

// A rectangle in points from the figure's bottom left.
struct Box {
  double x0, y0, x1, y1;
  bool contains(double x, double y, double pad) const {
    return x >= x0 - pad && x <= x1 + pad && y >= y0 - pad && y <= y1 + pad;
  }
  // Segment (a, b) meets the box (Liang-Barsky clipping).
  bool meets(double ax, double ay, double bx, double by) const {
    double t0 = 0, t1 = 1;
    const double dx = bx - ax, dy = by - ay;
    const double p[4] = {-dx, dx, -dy, dy}, q[4] = {ax - x0, x1 - ax, ay - y0, y1 - ay};
    for (int i = 0; i < 4; ++i) {
      if (p[i] == 0) {
        if (q[i] < 0) return false;
      } else {
        const double t = q[i] / p[i];
        if (p[i] < 0) t0 = std::max(t0, t);
        else t1 = std::min(t1, t);
        if (t0 > t1) return false;
      }
    }
    return true;
  }
};

// Data -> figure points for one panel.
struct PanelMap {
  Rect r;
  AxisRange xr, yr;
  double w, h;  // figure size, pt
  double x(double v) const { return w * (r.left + (v - xr.lo) / (xr.hi - xr.lo) * (r.right - r.left)); }
  double y(double v) const { return h * (r.bottom + (v - yr.lo) / (yr.hi - yr.lo) * (r.top - r.bottom)); }
};

bool key_is_free(const Box& box, const PanelMap& m, const Panel& p, const Panel* cand) {
  for (const auto& e : p.experiments)
    for (std::size_t i = 0; i + 1 < e.x.size(); ++i)
      if (box.meets(m.x(e.x[i]), m.y(e.y[i]), m.x(e.x[i + 1]), m.y(e.y[i + 1]))) return false;
  for (const Panel* q : {&p, cand}) {
    if (!q) continue;
    for (const auto& sim : q->sims)
      for (std::size_t i = 0; i < sim.x.size(); ++i)
        if (box.contains(m.x(sim.x[i]), m.y(sim.y[i]), kMarkRadius)) return false;
  }
  return true;
}

// The key's box: the first free corner (top left, top right, bottom right) of the axes; when
// none is free, the y range grows (the key gets an empty band on top). `yr` may be raised.
Box place_key(const std::vector<KeyEntry>& key, const Panel& p, const Panel* cand, const Rect& r,
              const AxisRange& xr, AxisRange& yr, const FigureSize& size) {
  double text_w = 0;
  for (const auto& k : key) text_w = std::max(text_w, text_width_pt(k.text, kKeyFont));
  const double kw = kKeySample + kKeyGap + text_w, kh = kKeyRow * static_cast<double>(key.size());
  const AxisRange y0 = yr;
  for (double grow : {1.0, 1.15, 1.3, 1.45, 1.6, 1.8, 2.0, 2.3, 2.6, 3.0}) {
    const AxisRange y = grow == 1.0 ? y0 : nice_axis(y0.lo, y0.lo + grow * (y0.hi - y0.lo));
    const PanelMap m{r, xr, y, size.width_pt(), size.height_pt()};
    const double ax0 = m.w * r.left + kKeyInset, ax1 = m.w * r.right - kKeyInset;
    const double ay0 = m.h * r.bottom + kKeyInset, ay1 = m.h * r.top - kKeyInset;
    for (const Box& b : {Box{ax0, ay1 - kh, ax0 + kw, ay1}, Box{ax1 - kw, ay1 - kh, ax1, ay1},
                         Box{ax1 - kw, ay0, ax1, ay0 + kh}})
      if (key_is_free(b, m, p, cand)) {
        yr = y;
        return b;
      }
  }
  // Nothing free: the key's height above the data, on top of the largest range tried.
  const double plot_h = size.height_pt() * (r.top - r.bottom);
  const double band = std::min(0.8, (kh + 2 * kKeyInset + kMarkRadius) / plot_h);
  yr = nice_axis(y0.lo, y0.lo + (y0.hi - y0.lo) / (1.0 - band));
  const double ax0 = size.width_pt() * r.left + kKeyInset, ay1 = size.height_pt() * r.top - kKeyInset;
  return {ax0, ay1 - kh, ax0 + kw, ay1};
}

void emit_key(Script& s, const std::vector<KeyEntry>& key, const Box& box, const FigureSize& size) {
  auto sx = [&](double x) { return gp_number(x / size.width_pt()); };
  auto sy = [&](double y) { return gp_number(y / size.height_pt()); };
  s << "# Key (labels; placed where no plotted point or line lies)";
  for (std::size_t i = 0; i < key.size(); ++i) {
    const KeyEntry& k = key[i];
    const double yc = box.y1 - (static_cast<double>(i) + 0.5) * kKeyRow;
    const double a = box.x0, b = box.x0 + kKeySample;
    if (k.line_width > 0)
      s << "set arrow from screen " + sx(a) + "," + sy(yc) + " to screen " + sx(b) + "," + sy(yc) +
               " nohead lw " + gp_number(k.line_width) + " lc rgb " + gp_quote(k.colour) + " front";
    if (k.point >= 0)
      s << "set label '' at screen " + sx(0.5 * (a + b)) + "," + sy(yc) + " point pt " +
               std::to_string(k.point) + " ps " + gp_number(k.point_size) + " lw " +
               gp_number(k.point_width) + " lc rgb " + gp_quote(k.colour) + " front";
    s << "set label " + gp_quote(k.text) + " at screen " + sx(b + kKeyGap) + "," + sy(yc) +
             " left font '," + gp_number(kKeyFont) + "' front";
  }
}

// Axes, title, key and the plot command with its data blocks.
void emit_panel(Script& s, const Panel& p, const Panel* cand, const std::string& nominal_name,
                const std::string& candidate_name, const Rect& r, bool with_letter,
                const FigureSize& size) {
  auto [xr, yr] = panel_ranges(p, cand);
  // Key: what the symbols mean, then the colours (not for Ker, whose table names them) and the
  // experiment line.
  std::vector<KeyEntry> key;
  for (const auto& v : p.variants)
    key.push_back({with_variant(nominal_name, v), point_of(p, v), kPointSize, kPointWidth});
  if (cand)
    for (const auto& v : cand->variants)
      key.push_back({with_variant(candidate_name, v), filled_point_type(point_of(p, v)), kCandidateSize,
                     kPointWidth});
  if (p.experiment != "ker1987")
    for (const auto& c : p.conditions)
      key.push_back({c.label, open_point_type(0), kPointSize, kPointWidth, kLoopWidth, colour_of(p, c.key)});
  if (!p.experiments.empty())
    key.push_back({p.experiment == "ker1987" ? "experiment (scaled as in the paper)" : "experiment", -1, 0, 0,
                   kLoopWidth});
  const Box key_box = place_key(key, p, cand, r, xr, yr, size);

  s << "";
  s << "# ---- panel " + p.letter + ": " + p.title + " (" + p.experiment + ")";
  s << "set lmargin at screen " + gp_number(r.left) + "; set rmargin at screen " +
           gp_number(r.right) + "; set bmargin at screen " + gp_number(r.bottom) +
           "; set tmargin at screen " + gp_number(r.top);
  s << "set xrange [" + gp_number(xr.lo) + ":" + gp_number(xr.hi) + "]; set xtics " +
           gp_number(xr.step);
  s << "set yrange [" + gp_number(yr.lo) + ":" + gp_number(yr.hi) + "]; set ytics " +
           gp_number(yr.step);
  s << "set xlabel " + gp_quote(p.x_label) + " offset 0,0.3";
  s << "set ylabel " + gp_quote(p.y_label) + " offset 0.8,0";
  // The title starts at the axes' left edge (a gnuplot title is centred on the panel and would
  // run off a right-hand panel).
  const std::string heading = with_letter ? p.letter + "   " + p.title : p.title;
  s << "set label " + gp_quote(heading) + " at screen " + gp_number(r.left) + "," +
           gp_number(r.top + 7.0 / size.height_pt()) + " left font ',9'";
  emit_key(s, key, key_box, size);

  // Series: experiments first (under), then simulations, then the candidate.
  std::vector<std::string> items, comments;
  std::vector<const std::vector<double>*> xs, ys;
  for (const auto& e : p.experiments) {
    comments.push_back("experiment " + e.id + " (" + e.label + "), " + std::to_string(e.x.size()) +
                       " points, condition " + e.condition);
    items.push_back("'-' using 1:2 with lines lw " + gp_number(kLoopWidth) + " lc rgb " +
                    gp_quote(colour_of(p, e.condition)));
    xs.push_back(&e.x), ys.push_back(&e.y);
  }
  for (const Panel* q : {&p, cand}) {
    if (!q) continue;
    const bool is_cand = q == cand;
    for (const auto& sim : q->sims) {
      comments.push_back(std::string(is_cand ? "candidate " : "simulation ") + sim.source + " '" +
                         sim.label + "', " + std::to_string(sim.x.size()) + " points drawn, " +
                         std::to_string(sim.failed) + " failed left out, condition " +
                         sim.condition + (sim.variant.empty() ? "" : ", " + sim.variant));
      if (sim.x.empty()) {
        comments.back() += " (nothing to draw)";
        continue;
      }
      const int pt = point_of(p, sim.variant);
      items.push_back("'-' using 1:2 with points pt " +
                      std::to_string(is_cand ? filled_point_type(pt) : pt) + " ps " +
                      gp_number(is_cand ? kCandidateSize : kPointSize) + " lw " +
                      gp_number(kPointWidth) + " lc rgb " +
                      gp_quote(colour_of(p, sim.condition)));
      xs.push_back(&sim.x), ys.push_back(&sim.y);
    }
  }
  for (std::size_t i = 0; i < comments.size(); ++i)
    s << "# series " + std::to_string(i + 1) + ": " + comments[i];
  std::string cmd = "plot ";
  for (std::size_t i = 0; i < items.size(); ++i)
    cmd += (i ? ", \\\n     " : "") + items[i];
  if (items.empty()) cmd += "NaN notitle";  // axes and key only
  s << cmd;
  for (std::size_t i = 0; i < xs.size(); ++i) s.send(*xs[i], *ys[i]);
  s << "unset label; unset arrow; unset title";
}

// "Left out (solve failed): 3 of 150 simulated points — ker1987/d.csv 2, ..." (wrapped).
std::vector<std::string> caption(const std::vector<const Panel*>& panels,
                                 const std::vector<const Panel*>& candidates,
                                 const std::string& candidate_name,
                                 const std::string& candidate_description, double width_pt) {
  auto count = [](const std::vector<const Panel*>& ps, std::string& detail) {
    std::size_t failed = 0, total = 0;
    for (const Panel* p : ps) {
      if (!p) continue;
      for (const auto& s : p->sims) {
        failed += s.failed;
        total += s.total;
        if (s.failed) detail += (detail.empty() ? "" : ", ") + s.source + " " + std::to_string(s.failed);
      }
    }
    return std::pair{failed, total};
  };
  // Three paragraphs, each starting a line, so that a count is never broken across lines.
  std::string legend, counts, cand_counts;
  bool ker = false;
  for (const Panel* p : panels) ker = ker || (p && p->experiment == "ker1987");
  legend = "Lines: experiments (loading, then unloading)";
  if (ker) legend += "; Ker scaled as in the paper: force × 65/85, elongation × √(65/85) − 1 mm";
  legend += ". Symbols: footbench simulations, converged solves only.";
  bool welte = false;
  for (const Panel* p : panels) welte = welte || (p && p->experiment == "welte2018");
  if (welte) legend += " Welte: a = muscle activation (0.01: the paper's baseline; 0: none).";
  std::string detail;
  const auto [failed, total] = count(panels, detail);
  if (failed == 0)
    counts = "Not drawn: none (all " + std::to_string(total) + " simulated points converged).";
  else
    counts = "Not drawn (solve failed): " + std::to_string(failed) + " of " +
             std::to_string(total) + " simulated points (" + detail + ").";
  bool any_cand = false;
  for (const Panel* c : candidates) any_cand = any_cand || c;
  if (any_cand) {
    std::string cdetail;
    const auto [cf, ct] = count(candidates, cdetail);
    cand_counts = candidate_name +
                  (candidate_description.empty() ? "" : " (" + candidate_description + ")") +
                  ", filled symbols: not drawn " + std::to_string(cf) + " of " +
                  std::to_string(ct) + (cf ? " (" + cdetail + ")." : ".");
  }
  // Converged points outside the range the paper plots (Welte above 1 BW).
  std::size_t beyond = 0;
  for (const std::vector<const Panel*>* ps : {&panels, &candidates})
    for (const Panel* p : *ps)
      if (p)
        for (const auto& s : p->sims) beyond += s.beyond;
  if (beyond)
    counts += " Not drawn (Welte above 1 BW, beyond the paper's range): " +
              std::to_string(beyond) + " converged points.";
  std::vector<std::string> lines;
  for (const std::string* para : {&legend, &counts, &cand_counts})
    for (const auto& l : wrap_text_pt(*para, width_pt, kCaptionFont)) lines.push_back(l);
  return lines;
}

// Width [pt] a caption line may take: the figure less the left indent (a fraction) and 4 pt.
double caption_width_pt(const FigureSize& size, double indent) {
  return size.width_pt() * (1.0 - indent) - 4.0;
}

void emit_caption(Script& s, const std::vector<std::string>& lines, double bottom) {
  s << "# Caption";
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const double y = bottom + 0.028 * static_cast<double>(lines.size() - 1 - i);
    s << "set label " + gp_quote(lines[i]) + " at screen 0.012," + gp_number(y) +
             " left font ',7'";
  }
}

}  // namespace

void draw_fig2(const Fig2Data& nominal, const Fig2Data* candidate, const OutputPaths& final_out) {
  const FigureSize size = kFig2Size;
  write_figure(final_out, [&](const OutputPaths& out) {
    {
      Script s(out, size, "footbench plot fig2 -> " + final_out.base.string() + ".{png,svg,pdf}");
      const Panel* ck = candidate ? &candidate->ker : nullptr;
      const Panel* cy = candidate ? &candidate->yawar : nullptr;
      const Panel* cw = candidate ? &candidate->welte : nullptr;
      const std::string cname = candidate ? candidate->name : "";
      s << "set multiplot";
      // Caption and condition table are labels: set them before the first plot command.
      const auto lines =
          caption({&nominal.ker, &nominal.yawar, &nominal.welte}, {ck, cy, cw}, cname,
                  candidate ? candidate->description : "", caption_width_pt(size, 0.012));
      emit_caption(s, lines, 0.018);
      emit_table(s, nominal.ker, {0.60, 0.995, 0.60, 0.955}, size);
      emit_panel(s, nominal.ker, ck, nominal.name, cname, {0.085, 0.53, 0.61, 0.945}, true, size);
      const double bottom = 0.13 + 0.028 * static_cast<double>(lines.size() - 1);
      emit_panel(s, nominal.yawar, cy, nominal.name, cname, {0.085, 0.47, bottom, 0.47}, true, size);
      emit_panel(s, nominal.welte, cw, nominal.name, cname, {0.605, 0.985, bottom, 0.47}, true, size);
      s << "unset multiplot";
      s.finish();
    }
    render(out);
  });
}

void draw_panel(const Panel& nominal, const Panel* candidate, const std::string& nominal_name,
                const std::string& candidate_name, const OutputPaths& final_out,
                const std::string& candidate_description) {
  const bool ker = nominal.experiment == "ker1987";
  const FigureSize size = ker ? kKerPanelSize : kPanelSize;
  write_figure(final_out, [&](const OutputPaths& out) {
    {
      Script s(out, size,
               "footbench plot " + nominal.experiment + " -> " + final_out.base.string() +
                   ".{png,svg,pdf}");
      s << "set multiplot";
      const auto lines = caption({&nominal}, {candidate}, candidate_name, candidate_description,
                                 caption_width_pt(size, 0.02));
      const double line_h = 0.028 * kFig2Size.height_in / size.height_in;
      // Caption lines are line_h apart here (same print spacing as in Fig 2).
      s << "# Caption";
      for (std::size_t i = 0; i < lines.size(); ++i)
        s << "set label " + gp_quote(lines[i]) + " at screen 0.02," +
                 gp_number(0.03 + line_h * static_cast<double>(lines.size() - 1 - i)) +
                 " left font ',7'";
      const double bottom = 0.03 + line_h * static_cast<double>(lines.size()) + 0.15;
      if (ker) {
        emit_table(s, nominal, {0.63, 0.995, bottom, 0.93}, size);
        emit_panel(s, nominal, candidate, nominal_name, candidate_name, {0.11, 0.57, bottom, 0.91},
                   false, size);
      } else {
        emit_panel(s, nominal, candidate, nominal_name, candidate_name, {0.19, 0.965, bottom, 0.91},
                   false, size);
      }
      s << "unset multiplot";
      s.finish();
    }
    render(out);
  });
}

}  // namespace footbench::plot
