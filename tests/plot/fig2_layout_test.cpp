// Every Fig-2-style figure fits its canvas (read back from the SVG, svg_layout.hpp): each text
// element lies inside the canvas, no two text or mark boxes overlap in the Ker condition table, and
// no key entry (text or sample) overlaps a plotted point or experiment line. Drawn from a real
// `run all` and a real `validate` (the README's main command and the candidate overlay), and as
// the single panels `plot ker1987|yawar2021|welte2018` and validate's per-panel overlays.
#include <gtest/gtest.h>

#include <cstdlib>
#include <sys/wait.h>

#include "plot_fixture.hpp"
#include "svg_layout.hpp"

namespace footbench::plot {
namespace {
using namespace footbench::plot::testing;

int run_cli(const std::string& args, const fs::path& log) {
  const std::string cmd = std::string(FOOTBENCH_CLI) + " " + args + " > " + log.string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string where(const SvgText& t) {
  char b[160];
  std::snprintf(b, sizeof b, "\"%s\" at (%.1f, %.1f) box [%.1f, %.1f] x [%.1f, %.1f]", t.text.c_str(), t.x, t.y,
                t.box.x0, t.box.x1, t.box.y0, t.box.y1);
  return b;
}

void expect_texts_inside_canvas(const SvgLayout& l, const std::string& fig) {
  const SvgBox canvas{0, 0, l.width, l.height};
  ASSERT_FALSE(l.texts.empty()) << fig;
  for (const SvgText& t : l.texts) EXPECT_TRUE(t.box.inside(canvas)) << fig << ": " << where(t);
}

// Texts and marks right of the top-left axes and above their bottom: the Ker condition table.
void expect_table_without_overlaps(const SvgLayout& l, const std::string& fig) {
  ASSERT_FALSE(l.axes.empty());
  SvgBox a = l.axes.front();
  for (const SvgBox& b : l.axes)
    if (b.y0 <= a.y0 && b.x0 <= a.x0) a = b;
  const SvgBox region{a.x1 + 8, 0, l.width, a.y1};
  std::vector<SvgBox> texts, marks;
  std::vector<std::string> names;
  for (const SvgText& t : l.texts)
    if (region.contains_point(t.box.x0, t.y)) texts.push_back(t.box), names.push_back(where(t));
  for (const SvgMark& m : l.marks)
    if (region.contains_point(m.x, m.y)) marks.push_back(m.box());
  ASSERT_GE(texts.size(), 10u) << fig << ": no table found";
  ASSERT_GE(marks.size(), 7u) << fig << ": no table symbols found";
  for (std::size_t i = 0; i < texts.size(); ++i) {
    for (std::size_t j = i + 1; j < texts.size(); ++j)
      EXPECT_FALSE(texts[i].overlaps(texts[j])) << fig << ": " << names[i] << " overlaps " << names[j];
    for (const SvgBox& m : marks) EXPECT_FALSE(texts[i].overlaps(m)) << fig << ": " << names[i] << " overlaps a symbol";
    for (const SvgSegment& s : l.mark_lines) {
      if (region.contains_point(s.ax, s.ay)) {
        EXPECT_FALSE(texts[i].meets(s.ax, s.ay, s.bx, s.by)) << fig << ": " << names[i] << " crosses a line";
      }
    }
  }
  for (std::size_t i = 0; i < marks.size(); ++i)
    for (std::size_t j = i + 1; j < marks.size(); ++j)
      EXPECT_FALSE(marks[i].overlaps(marks[j])) << fig << ": two table symbols overlap";
}

// Key entries are the texts and marks inside an axes rectangle (titles, tick and axis labels lie
// outside): none may cover a plotted symbol or cross a plotted line.
void expect_keys_clear_of_the_data(const SvgLayout& l, const std::string& fig) {
  std::size_t entries = 0;
  for (const SvgBox& a : l.axes) {
    std::vector<std::pair<SvgBox, std::string>> key;
    for (const SvgText& t : l.texts)
      if (a.contains_point(0.5 * (t.box.x0 + t.box.x1), t.y)) key.emplace_back(t.box, where(t));
    for (const SvgMark& m : l.marks)
      if (a.contains_point(m.x, m.y)) key.emplace_back(m.box(), "key symbol");
    entries += key.size();
    for (const auto& [box, name] : key) {
      for (const SvgMark& p : l.plotted_points) {
        if (a.contains_point(p.x, p.y)) {
          EXPECT_FALSE(box.overlaps(p.box())) << fig << ": " << name << " covers the point (" << p.x << ", " << p.y << ")";
        }
      }
      for (const SvgSegment& s : l.plotted_lines) {
        if (a.contains_point(s.ax, s.ay) || a.contains_point(s.bx, s.by)) {
          EXPECT_FALSE(box.meets(s.ax, s.ay, s.bx, s.by)) << fig << ": " << name << " crosses a plotted line";
        }
      }
    }
  }
  EXPECT_GE(entries, 3u) << fig << ": no key found";
}

void expect_fits(const fs::path& svg, bool table) {
  const SvgLayout l = read_svg_layout(svg);
  const std::string fig = svg.filename().string();
  expect_texts_inside_canvas(l, fig);
  if (table) expect_table_without_overlaps(l, fig);
  expect_keys_clear_of_the_data(l, fig);
}

TEST(Fig2Layout, TheMainFigureAndItsPanelsFitTheirCanvas) {
  TempDir tmp("layout_run");
  const fs::path results = tmp.path() / "results", log = tmp.path() / "log.txt";
  ASSERT_EQ(run_cli("run all --out " + results.string(), log), 0) << read_file(log);
  ASSERT_EQ(run_cli("plot fig2 --from " + results.string() + " --out " + (tmp.path() / "fig2.svg").string(), log), 0)
      << read_file(log);
  expect_fits(tmp.path() / "fig2.svg", true);
  for (const std::string e : {"ker1987", "yawar2021", "welte2018"}) {
    ASSERT_EQ(run_cli("plot " + e + " --from " + results.string() + " --out " + (tmp.path() / (e + ".svg")).string(),
                      log),
              0)
        << read_file(log);
    expect_fits(tmp.path() / (e + ".svg"), e == "ker1987");
  }
}

TEST(Fig2Layout, ValidateOverlaysFitTheirCanvas) {
  TempDir tmp("layout_validate");
  const fs::path log = tmp.path() / "log.txt";
  ASSERT_EQ(run_cli("validate --law plantar_fascia=PlantarFasciaGefen2002 --out " + (tmp.path() / "v").string(), log),
            0)
      << read_file(log);
  expect_fits(tmp.path() / "v" / "fig2_validate.svg", true);
  // One experiment: the panel alone (fig2<letter>_validate), with a long --name in its key.
  ASSERT_EQ(run_cli("validate --law ligaments=LigamentGefen2002Exponential --experiments welte2018 "
                    "--name exponential_ligaments_everywhere --out " + (tmp.path() / "w").string(),
                    log),
            0)
      << read_file(log);
  expect_fits(tmp.path() / "w" / "fig2C_validate.svg", false);
}

TEST(TextMetrics, WidthsAreDejaVuSansAdvances) {
  // "Ker" = K 656 + e 615 + r 411 = 1682/1000 em; at 10 pt: 16.82 pt.
  EXPECT_NEAR(text_width_pt("Ker", 10), 16.82, 1e-9);
  EXPECT_NEAR(text_width_pt("×", 8), 8 * 0.838, 1e-9);  // two UTF-8 bytes, one character
  EXPECT_NEAR(text_width_pt("\u4e2d", 7), 7.0, 1e-9);   // not in the table: one em
  // Wrapping keeps every line within the width, and cuts a word longer than a line.
  const std::string long_word(200, 'x');
  for (const std::string& line : wrap_text_pt("a b " + long_word + " c", 100, 7))
    EXPECT_LE(text_width_pt(line, 7), 100.0) << line;
}

}  // namespace
}  // namespace footbench::plot
