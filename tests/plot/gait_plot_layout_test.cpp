// The gait-cycle figures' layout (plot/gait_plot.hpp), read back from the SVG (svg_layout.hpp):
//   * every text lies inside the canvas;
//   * no legend lies on the data: the only text inside an axes rectangle is a panel's note
//     ("held fixed", "constant over the cycle"), and it crosses no plotted line;
//   * the curves that several panels share (right, left) are keyed once for the figure; a panel's
//     own curves are keyed beside it, outside every axes rectangle;
//   * the curves reach 100 % of the cycle: in each panel a plotted line ends at the axes' right
//     edge (to 0.5 pt), though the samples stop at 98 %;
//   * plot sto's figure from two files, and the joint moment and power panels (per kg) against
//     the analysis they come from.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "gait/analysis.hpp"
#include "gait/trajectory.hpp"
#include "io/input_error.hpp"
#include "io/storage.hpp"
#include "model/load_model.hpp"
#include "plot/gait_moment_panels.hpp"
#include "plot/gait_plot.hpp"
#include "plot/storage_plot.hpp"
#include "svg_layout.hpp"
#include "../temp_path.hpp"

namespace footbench::plot {
namespace {
using namespace footbench::plot::testing;
namespace fs = std::filesystem;

CycleCurve curve(const std::string& label, int colour, int dash, double phase, double amplitude) {
  CycleCurve c{label, {}, {}, colour, dash};
  for (int i = 0; i < 50; ++i) {
    c.percent.push_back(2.0 * i);  // 0 .. 98 %
    c.y.push_back(amplitude * std::sin(2 * 3.14159265358979 * (2.0 * i / 100.0 + phase)));
  }
  return c;
}

TEST(GaitPlotLayout, KeysStayOffTheDataAndCurvesReachTheCycleEnd) {
  CycleFigure fig;
  fig.title = "layout test";
  fig.columns = 2;
  fig.stance = {{0, 60}};
  fig.caption = {"Grey: right-foot stance."};
  for (const char* t : {"ankle moment", "ankle power"}) {
    CyclePanel p{t, "moment (N m/kg)", {}};
    p.curves.push_back(curve("right", 0, 1, 0.0, 1.5));
    p.curves.push_back(curve("left", 1, 2, 0.5, 1.5));
    fig.panels.push_back(p);
  }
  CyclePanel act{"activations (right)", "activation (1)", {}};
  act.curves.push_back(curve("soleus_r", 0, 1, 0.1, 1));
  act.curves.push_back(curve("tib_ant_r", 1, 1, 0.6, 1));
  fig.panels.push_back(act);
  CyclePanel held{"mtj_angle", "angle (deg)", {}};
  held.held_fixed = true;
  held.curves.push_back(curve("right", 0, 1, 0, 0));
  held.curves.push_back(curve("left", 1, 2, 0, 0));
  fig.panels.push_back(held);
  const fs::path base = test::process_temp_path("footbench_cycle_layout");
  draw_cycle_figure(fig, OutputPaths{base}, "test");
  const SvgLayout l = read_svg_layout(fs::path(base.string() + ".svg"));
  ASSERT_EQ(l.axes.size(), 4u);
  const SvgBox canvas{0, 0, l.width, l.height};
  int right = 0, left = 0, notes = 0, own = 0;
  for (const SvgText& t : l.texts) {
    EXPECT_TRUE(t.box.inside(canvas)) << t.text;
    right += t.text == "right";
    left += t.text == "left";
    const bool note = t.text == "held fixed" || t.text == "constant over the cycle";
    notes += note;
    if (t.text == "soleus_r" || t.text == "tib_ant_r") ++own;
    for (const SvgBox& a : l.axes) {
      if (!t.box.overlaps(a)) continue;
      EXPECT_TRUE(note) << "\"" << t.text << "\" lies on a panel";
      if (note) {
        for (const SvgSegment& s : l.plotted_lines) {
          EXPECT_FALSE(t.box.meets(s.ax, s.ay, s.bx, s.by)) << t.text << " crosses a curve";
        }
      }
    }
  }
  EXPECT_EQ(right, 1) << "one figure key for the shared curves";
  EXPECT_EQ(left, 1);
  EXPECT_EQ(own, 2) << "the activation panel keys its own curves";
  EXPECT_EQ(notes, 1) << "the held-fixed panel says so";
  for (const SvgBox& a : l.axes) {
    double x_max = -1;
    for (const SvgSegment& s : l.plotted_lines)
      for (const auto& [x, y] : {std::pair{s.ax, s.ay}, std::pair{s.bx, s.by}})
        if (a.contains_point(x, y)) x_max = std::max(x_max, x);
    EXPECT_NEAR(x_max, a.x1, 0.5) << "a curve ends at 100 %";
  }
}

// A title that reaches into the key's place beside it puts the key in a band of its own under the
// title: no key text overlaps the title, and none lies on a panel.
TEST(GaitPlotLayout, ALongTitleKeepsTheKeyOffIt) {
  CycleFigure fig;
  fig.title = "Nominal 4- and 3-segment models against measured walking (cf. D'Hondt et al. 2024 Fig 3)";
  fig.columns = 3;
  fig.stance = {{0, 56}};
  fig.stance_label = "nominal_4seg stance";
  fig.caption = {"Black: nominal_4seg."};
  for (const char* t : {"knee angle", "ankle angle", "mtp angle"}) {
    CyclePanel p{t, "angle (deg)", {}};
    p.curves.push_back(curve("nominal_4seg", 0, 1, 0.0, 10));
    p.curves.push_back(curve("nominal_3seg (NOT converged)", 1, 1, 0.2, 10));
    p.curves.push_back(curve("measured mean", 2, 2, 0.4, 10));
    fig.panels.push_back(p);
  }
  const fs::path base = test::process_temp_path("footbench_cycle_layout_long_title");
  draw_cycle_figure(fig, OutputPaths{base}, "test");
  const SvgLayout l = read_svg_layout(fs::path(base.string() + ".svg"));
  const SvgText* title = nullptr;
  for (const SvgText& t : l.texts)
    if (t.text == fig.title) title = &t;
  ASSERT_NE(title, nullptr);
  int keyed = 0;
  for (const SvgText& t : l.texts) {
    const bool key = t.text == "nominal_4seg" || t.text == "nominal_3seg (NOT converged)" ||
                     t.text == "measured mean" || t.text == "nominal_4seg stance";
    if (!key) continue;
    ++keyed;
    EXPECT_FALSE(t.box.overlaps(title->box)) << "\"" << t.text << "\" lies on the title";
    for (const SvgBox& a : l.axes) EXPECT_FALSE(t.box.overlaps(a)) << "\"" << t.text << "\" lies on a panel";
  }
  EXPECT_EQ(keyed, 4) << "each shared curve and the stance keyed once";
}

// plot sto: one panel per column, one curve per file, x in % of each file's cycle (report.json's
// period next to the file: 10 rows 0.1 s apart over a 1 s cycle give 0, 10, ..., 90 %); a missing
// column is a named error listing the columns.
TEST(PlotSto, ColumnsOfSeveralFilesOverTheirCycles) {
  std::vector<fs::path> files;
  for (const char* name : {"a", "b"}) {
    const fs::path dir = test::process_temp_path(std::string("footbench_plot_sto_") + name);
    fs::create_directories(dir);
    StorageTable t;
    t.name = "id";
    t.columns = {"time", "ankle_angle_r_moment", "knee_angle_r_moment"};
    t.data.resize(10, 3);
    for (int i = 0; i < 10; ++i) t.data.row(i) << 0.1 * i, std::sin(i), std::cos(i);
    write_storage(dir / "id.sto", t);
    std::ofstream(dir / "report.json") << "{\"stride_time_s\": 1.0}";
    files.push_back(dir / "id.sto");
  }
  const CycleFigure fig = storage_cycle_figure(files, {"ankle_angle_r_moment", "knee_angle_r_moment"});
  ASSERT_EQ(fig.panels.size(), 2u);
  ASSERT_EQ(fig.panels[0].curves.size(), 2u);
  EXPECT_TRUE(fig.periodic);
  EXPECT_NEAR(fig.panels[0].curves[1].percent[9], 90.0, 1e-9);
  EXPECT_NEAR(fig.panels[1].curves[0].y[3], std::cos(3), 1e-15);
  try {
    storage_cycle_figure(files, {"hip_moment"});
    ADD_FAILURE() << "a missing column was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ankle_angle_r_moment"), std::string::npos) << e.what();
  }
  const fs::path base = test::process_temp_path("footbench_plot_sto_fig");
  draw_cycle_figure(fig, OutputPaths{base}, "test");
  EXPECT_TRUE(fs::exists(base.string() + ".png"));
}

}  // namespace
}  // namespace footbench::plot

namespace footbench::plot {
namespace {

// The moment and power panels: id.sto's moment and moment x speed, per kg, right and left, in
// the order moments then powers; a locked coordinate's panels say held fixed.
TEST(GaitMomentPanels, MomentAndPowerPerKgOfTheAnalysis) {
  const fs::path model = fs::path(FOOTBENCH_SOURCE_DIR) / "models" / "dhondt2024_4seg_gait.toml";
  const fs::path ik = fs::path(FOOTBENCH_SOURCE_DIR) / "reference_data" / "gait" / "IK_Guess_Full_GC.mot";
  if (!fs::exists(model) || !fs::exists(ik)) GTEST_SKIP() << "no gait model or IK data";
  const Model m = load_model(model, {"coordinates[mtj_angle_r].locked=true", "coordinates[mtj_angle_l].locked=true"});
  TrajectoryOptions opt;
  opt.hold_missing_at_default = true;
  CoordinateTrajectory t = read_coordinate_trajectory(ik, m, opt);
  differentiate(t, m, opt);
  const GaitAnalysis a = analyze_gait(m, t);
  std::vector<double> pct;
  for (Eigen::Index i = 0; i < t.time.size(); ++i) pct.push_back(100.0 * i / static_cast<double>(t.time.size()));
  const std::vector<CyclePanel> panels = joint_moment_power_panels(m, a, t.qdot, pct, {"ankle_angle", "mtj_angle", "no_such"});
  ASSERT_EQ(panels.size(), 4u);
  EXPECT_EQ(panels[0].title, "ankle_angle moment");
  EXPECT_EQ(panels[3].title, "mtj_angle power");
  EXPECT_FALSE(panels[0].held_fixed);
  EXPECT_TRUE(panels[1].held_fixed);
  EXPECT_TRUE(panels[3].held_fixed);
  const int ankle_l = m.coordinate_index("ankle_angle_l");
  ASSERT_EQ(panels[2].curves.size(), 2u);
  for (int i : {0, 37, 99}) {
    const double tau = a.samples[static_cast<std::size_t>(i)].tau_id[static_cast<std::size_t>(ankle_l)];
    EXPECT_DOUBLE_EQ(panels[0].curves[1].y[static_cast<std::size_t>(i)], tau / a.body_mass_kg);
    EXPECT_DOUBLE_EQ(panels[2].curves[1].y[static_cast<std::size_t>(i)], tau * t.qdot(i, ankle_l) / a.body_mass_kg);
  }
}

}  // namespace
}  // namespace footbench::plot
