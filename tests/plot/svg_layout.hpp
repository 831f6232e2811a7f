// The geometry of a gnuplot SVG (terminal svg, the figures' third format), read back for layout
// tests: every text element with its box (anchor, font size, rotation; widths from
// plot/text_metrics.hpp), the plotted symbols and line vertices inside the `gnuplot_plot_*`
// groups, the marks drawn outside them (label points and arrows: key samples, table symbols),
// and the axes rectangles. Coordinates in pt, y down (SVG).
#pragma once

#include <pugixml.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "plot/text_metrics.hpp"

namespace footbench::plot::testing {

struct SvgBox {
  double x0, y0, x1, y1;
  bool overlaps(const SvgBox& o, double tol = 0.05) const {
    return x0 < o.x1 - tol && o.x0 < x1 - tol && y0 < o.y1 - tol && o.y0 < y1 - tol;
  }
  bool inside(const SvgBox& o) const { return x0 >= o.x0 && x1 <= o.x1 && y0 >= o.y0 && y1 <= o.y1; }
  bool contains_point(double x, double y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
  // Segment (a, b) meets the box (Liang-Barsky).
  bool meets(double ax, double ay, double bx, double by) const {
    double t0 = 0, t1 = 1;
    const double dx = bx - ax, dy = by - ay;
    const double p[4] = {-dx, dx, -dy, dy}, q[4] = {ax - x0, x1 - ax, ay - y0, y1 - ay};
    for (int i = 0; i < 4; ++i) {
      if (p[i] == 0) {
        if (q[i] < 0) return false;
        continue;
      }
      const double t = q[i] / p[i];
      if (p[i] < 0) t0 = std::max(t0, t);
      else t1 = std::min(t1, t);
      if (t0 > t1) return false;
    }
    return true;
  }
};

struct SvgText {
  std::string text;
  SvgBox box;
  double x = 0, y = 0, font = 0;
};

struct SvgMark {  // a symbol: centre and radius
  double x, y, r;
  SvgBox box() const { return {x - r, y - r, x + r, y + r}; }
};

struct SvgSegment {
  double ax, ay, bx, by;
};

struct SvgLayout {
  double width = 0, height = 0;
  std::vector<SvgText> texts;
  std::vector<SvgMark> plotted_points;     // data symbols
  std::vector<SvgSegment> plotted_lines;   // data lines (experiment loops)
  std::vector<SvgMark> marks;              // symbols outside the plot groups (key samples, table)
  std::vector<SvgSegment> mark_lines;      // lines outside the plot groups (arrows: samples, rules)
  std::vector<SvgBox> axes;                // the panels' axes rectangles
};

namespace svg_detail {

inline std::vector<double> numbers(const std::string& s) {
  std::vector<double> v;
  const char* p = s.c_str();
  while (*p) {
    char* end = nullptr;
    const double d = std::strtod(p, &end);
    if (end == p) {
      ++p;
      continue;
    }
    v.push_back(d);
    p = end;
  }
  return v;
}

// The polylines of a path's d (M/L/Z only, as gnuplot writes them).
inline std::vector<std::vector<std::pair<double, double>>> polylines(const std::string& d) {
  std::vector<std::vector<std::pair<double, double>>> out;
  std::size_t i = 0;
  while (i < d.size()) {
    const char c = d[i];
    if (c == 'M') out.emplace_back();
    if (c == 'M' || c == 'L') {
      char* end = nullptr;
      const double x = std::strtod(d.c_str() + i + 1, &end);
      const double y = std::strtod(end + 1, &end);
      if (!out.empty()) out.back().emplace_back(x, y);
      i = static_cast<std::size_t>(end - d.c_str());
      continue;
    }
    if (c == 'Z' && !out.empty() && !out.back().empty()) out.back().push_back(out.back().front());
    ++i;
  }
  return out;
}

inline bool is_rectangle(const std::vector<std::pair<double, double>>& p, SvgBox& box) {
  if (p.size() != 6 && p.size() != 5) return false;
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& [x, y] : p) x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  for (std::size_t k = 0; k + 1 < p.size(); ++k)
    if (p[k].first != p[k + 1].first && p[k].second != p[k + 1].second) return false;
  if (x1 - x0 < 20 || y1 - y0 < 20) return false;
  box = {x0, y0, x1, y1};
  return true;
}

inline void walk(const pugi::xml_node& n, bool in_plot, SvgLayout& out) {
  for (const pugi::xml_node& c : n.children()) {
    const std::string name = c.name();
    if (name == "g") {
      const std::string id = c.attribute("id").value();
      const std::string tr = c.attribute("transform").value();
      const pugi::xml_node text = c.child("text");
      if (!tr.empty() && text) {
        const std::vector<double> t = numbers(tr);  // translate(x,y) [rotate(a)]
        if (tr.rfind("translate(", 0) != 0 || t.size() < 2) continue;
        SvgText st;
        st.text = text.text().get();
        if (st.text.empty()) continue;  // a label that only draws its point (a key or table symbol)
        st.x = t.at(0), st.y = t.at(1);
        st.font = c.attribute("font-size").as_double(8);
        const double rot = t.size() > 2 ? t[2] : 0;
        const std::string anchor = c.attribute("text-anchor").value();
        const double w = text_width_pt(st.text, st.font);
        const double a = anchor == "end" ? -w : anchor == "middle" ? -w / 2 : 0;
        const double up = kAscentEm * st.font, down = kDescentEm * st.font;
        if (std::abs(std::remainder(rot, 180)) > 1) {  // vertical (rotate 90 / 270)
          const bool ccw = std::abs(std::remainder(rot - 270, 360)) < 1;
          st.box = ccw ? SvgBox{st.x - up, st.y - a - w, st.x + down, st.y - a}
                       : SvgBox{st.x - down, st.y + a, st.x + up, st.y + a + w};
        } else {
          st.box = {st.x + a, st.y - up, st.x + a + w, st.y + down};
        }
        out.texts.push_back(st);
        continue;
      }
      walk(c, in_plot || id.rfind("gnuplot_plot_", 0) == 0, out);
    } else if (name == "use") {
      const std::string tr = c.attribute("transform").value();
      if (tr.empty()) continue;  // the symbol definitions
      const std::vector<double> t = numbers(tr);  // translate(x,y) scale(s)
      if (t.size() < 2) continue;
      const SvgMark m{t.at(0), t.at(1), t.size() > 2 ? 1.33 * t[2] : 1.0};
      (in_plot ? out.plotted_points : out.marks).push_back(m);
    } else if (name == "path") {
      for (const auto& line : polylines(c.attribute("d").value())) {
        SvgBox b;
        if (!in_plot && is_rectangle(line, b)) {
          bool known = false;
          for (const SvgBox& a : out.axes) known = known || (a.x0 == b.x0 && a.y0 == b.y0 && a.x1 == b.x1);
          if (!known) out.axes.push_back(b);
          continue;
        }
        for (std::size_t k = 0; k + 1 < line.size(); ++k)
          (in_plot ? out.plotted_lines : out.mark_lines)
              .push_back({line[k].first, line[k].second, line[k + 1].first, line[k + 1].second});
      }
    } else {
      walk(c, in_plot, out);
    }
  }
}

}  // namespace svg_detail

inline SvgLayout read_svg_layout(const std::filesystem::path& file) {
  pugi::xml_document doc;
  const pugi::xml_parse_result ok = doc.load_file(file.c_str());
  if (!ok) throw std::runtime_error(file.string() + ": not XML: " + ok.description());
  SvgLayout out;
  const pugi::xml_node svg = doc.child("svg");
  out.width = svg.attribute("width").as_double();
  out.height = svg.attribute("height").as_double();
  svg_detail::walk(svg, false, out);
  return out;
}

}  // namespace footbench::plot::testing
