// Drawing Fig 2 and its panels as gnuplot scripts (see fig2.hpp).
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "plot/fig2.hpp"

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
void emit_table(Script& s, const Panel& p, const Rect& r) {
  const auto rows = table_rows(p);
  const std::size_t ncol = p.sims.size();
  if (ncol == 0) return;
  const double label_w = (r.right - r.left) * 0.53;
  const double col_w = (r.right - r.left - label_w) / static_cast<double>(ncol);
  const std::size_t nrow = rows.size() + 2;  // sample row, Ker-curve row, structures
  const double row_h = std::min((r.top - r.bottom) / static_cast<double>(nrow + 1), 0.045);
  auto col_x = [&](std::size_t j) { return r.left + label_w + (static_cast<double>(j) + 0.5) * col_w; };
  auto row_y = [&](std::size_t i) { return r.top - (static_cast<double>(i) + 1.5) * row_h; };
  auto at = [](double x, double y) { return "at screen " + gp_number(x) + "," + gp_number(y); };

  s << "# Condition table (spec experiments.md §2): columns = simulated cases, x = present";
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

// Axes, title, key and the plot command with its data blocks.
void emit_panel(Script& s, const Panel& p, const Panel* cand, const std::string& nominal_name,
                const std::string& candidate_name, const Rect& r, bool with_letter) {
  auto [xr, yr] = panel_ranges(p, cand);
  // A key of more than five rows (Welte with a candidate: two activations x nominal/candidate,
  // two toe angles, the experiment) would cover the curves: give it an empty band on top.
  const std::size_t key_rows = p.variants.size() + (cand ? cand->variants.size() : 0) +
                               (p.experiment != "ker1987" ? p.conditions.size() : 0) +
                               (p.experiments.empty() ? 0 : 1);
  if (key_rows > 5) yr = nice_axis(yr.lo, yr.lo + 1.45 * (yr.hi - yr.lo));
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
  const std::string heading = with_letter ? p.letter + "   " + p.title : p.title;
  s << "set title " + gp_quote(heading) + " left offset 0,-0.4 font ',9'";
  s << "set key top left Left reverse samplen 1.6 spacing 1.05 font ',7' width -1";

  // Key: what the symbols mean (the longest entries, on top, where the curves have not risen
  // yet), then the colours (not for Ker, whose table names them) and the experiment line.
  std::vector<std::string> items, comments;
  std::vector<const std::vector<double>*> xs, ys;
  for (const auto& v : p.variants)
    items.push_back("keyentry with points pt " + std::to_string(point_of(p, v)) + " ps " +
                    gp_number(kPointSize) + " lw " + gp_number(kPointWidth) +
                    " lc rgb 'black' title " + gp_quote(with_variant(nominal_name, v)));
  if (cand)
    for (const auto& v : cand->variants)
      items.push_back("keyentry with points pt " + std::to_string(filled_point_type(point_of(p, v))) +
                      " ps " + gp_number(kCandidateSize) + " lc rgb 'black' title " +
                      gp_quote(with_variant(candidate_name, v)));
  if (p.experiment != "ker1987")
    for (const auto& c : p.conditions)
      items.push_back("keyentry with linespoints lw " + gp_number(kLoopWidth) + " pt " +
                      std::to_string(open_point_type(0)) + " ps " + gp_number(kPointSize) +
                      " lc rgb " + gp_quote(colour_of(p, c.key)) + " title " + gp_quote(c.label));
  if (!p.experiments.empty())
    items.push_back("keyentry with lines lw " + gp_number(kLoopWidth) + " lc rgb 'black' title " +
                    gp_quote(p.experiment == "ker1987" ? "experiment (scaled as in the paper)"
                                                       : "experiment"));

  // Series: experiments first (under), then simulations, then the candidate.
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
  if (xs.empty()) cmd += ", NaN notitle";  // axes and key only
  s << cmd;
  for (std::size_t i = 0; i < xs.size(); ++i) s.send(*xs[i], *ys[i]);
  s << "unset label; unset arrow; unset title";
}

// "Left out (solve failed): 3 of 150 simulated points — ker1987/d.csv 2, ..." (wrapped).
std::vector<std::string> caption(const std::vector<const Panel*>& panels,
                                 const std::vector<const Panel*>& candidates,
                                 const std::string& candidate_name,
                                 const std::string& candidate_description, std::size_t width) {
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
    for (const auto& l : wrap_text(*para, width)) lines.push_back(l);
  return lines;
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
                  candidate ? candidate->description : "", caption_width(size));
      emit_caption(s, lines, 0.018);
      emit_table(s, nominal.ker, {0.60, 0.995, 0.60, 0.955});
      emit_panel(s, nominal.ker, ck, nominal.name, cname, {0.085, 0.53, 0.61, 0.945}, true);
      const double bottom = 0.13 + 0.028 * static_cast<double>(lines.size() - 1);
      emit_panel(s, nominal.yawar, cy, nominal.name, cname, {0.085, 0.47, bottom, 0.47}, true);
      emit_panel(s, nominal.welte, cw, nominal.name, cname, {0.605, 0.99, bottom, 0.47}, true);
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
                                 caption_width(size));
      const double line_h = 0.028 * kFig2Size.height_in / size.height_in;
      // Caption lines are line_h apart here (same print spacing as in Fig 2).
      s << "# Caption";
      for (std::size_t i = 0; i < lines.size(); ++i)
        s << "set label " + gp_quote(lines[i]) + " at screen 0.02," +
                 gp_number(0.03 + line_h * static_cast<double>(lines.size() - 1 - i)) +
                 " left font ',7'";
      const double bottom = 0.03 + line_h * static_cast<double>(lines.size()) + 0.15;
      if (ker) {
        emit_table(s, nominal, {0.63, 0.995, bottom, 0.93});
        emit_panel(s, nominal, candidate, nominal_name, candidate_name, {0.11, 0.57, bottom, 0.91},
                   false);
      } else {
        emit_panel(s, nominal, candidate, nominal_name, candidate_name, {0.19, 0.975, bottom, 0.91},
                   false);
      }
      s << "unset multiplot";
      s.finish();
    }
    render(out);
  });
}

}  // namespace footbench::plot
