// footbench plot: figures from the results of `footbench run` and curves of the registered laws
// (docs/plots.md). Every figure is written as NAME.png, NAME.svg, NAME.pdf and the gnuplot
// script NAME.gp that draws them.
//   plot fig2 [--from DIR] [--out FILE]                         the paper's Fig 2 (3 panels)
//   plot ker1987|yawar2021|welte2018 [--from DIR] [--out FILE]  one panel as its own figure
//   plot law NAME[:k=v,...] ... [--param k=v ...] [--range a:b] the curves of registered laws
//   plot result FILE.csv ... --x COLUMN --y COLUMN[,COLUMN...]  any results column
//   plot sto FILE.sto|.mot ... --y COLUMN[,COLUMN...]            any storage column over the gait cycle
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/option_checks.hpp"
#include "plot/fig2.hpp"
#include "plot/gait_plot.hpp"
#include "plot/law_plot.hpp"
#include "plot/result_plot.hpp"
#include "plot/storage_plot.hpp"

namespace footbench::cli {
namespace {

struct PlotOptions {
  std::string from = "results";
  std::string out;
  // law
  std::vector<std::string> laws, params;
  std::string range;
  double slack_length = 0.146, area = 70e-6, radius = 0.032;
  // result
  std::vector<std::string> files;
  std::string x, y;
};

void report(const plot::OutputPaths& out) {
  std::cout << "wrote " << out.png().string() << ", " << out.svg().string() << ", "
            << out.pdf().string() << " (script " << out.script().string() << ")\n";
}

void add_from_out(CLI::App* sub, PlotOptions& o, const std::string& default_out) {
  sub->add_option("--from", o.from, "results folder written by `footbench run`")
      ->capture_default_str();
  sub->add_option("--out", o.out,
                  "output file (.png, .svg or .pdf; all three and the .gp script are written); "
                  "default " + default_out);
}

}  // namespace

void add_plot_command(CLI::App& app, VerbOutcome& outcome) {
  auto o = std::make_shared<PlotOptions>();
  CLI::App* plot = app.add_subcommand("plot", "draw figures (png, svg, pdf) with gnuplot");
  plot->require_subcommand(1);

  CLI::App* fig2 = plot->add_subcommand("fig2", "the paper's Fig 2: Ker 1987, Yawar 2021, Welte 2018");
  add_from_out(fig2, *o, "plots/fig2.png");
  fig2->callback([o, &outcome] {
    const auto out = plot::output_paths(o->out, "plots/fig2.png");
    const plot::Fig2Data d = plot::load_fig2_data(o->from);
    plot::draw_fig2(d, nullptr, out);
    report(out);
    for (const plot::Panel* p : {&d.ker, &d.yawar, &d.welte}) outcome.add(p->not_drawn);
  });

  for (const char* experiment : {"ker1987", "yawar2021", "welte2018"}) {
    const std::string name = experiment;
    CLI::App* sub = plot->add_subcommand(name, "one panel of Fig 2 as its own figure");
    add_from_out(sub, *o, "plots/" + name + ".png");
    sub->callback([o, name, &outcome] {
      const auto out = plot::output_paths(o->out, "plots/" + name + ".png");
      const plot::Panel p = plot::load_panel(o->from, name, plot::project_reference_lookup());
      plot::draw_panel(p, nullptr, "simulation", "", out);
      report(out);
      outcome.add(p.not_drawn);
    });
  }

  CLI::App* law = plot->add_subcommand("law", "curves of registered laws, overlaid");
  law->add_option("name", o->laws, "law name, optionally with parameters: NAME:k=v,k2=v2")
      ->required();
  law->add_option("--param", o->params, "k=v for every named law (repeatable)");
  law->add_option("--range", o->range,
                  "x range a:b in the plotted unit (strain %, indentation mm, angle deg, "
                  "normalised length)");
  law->add_option("--slack-length", o->slack_length, "path-force laws: slack length (m)")
      ->check(positive_number())
      ->capture_default_str();
  law->add_option("--area", o->area, "path-force laws: cross-section (m^2)")
      ->check(positive_number())
      ->capture_default_str();
  law->add_option("--radius", o->radius, "contact laws: sphere radius (m)")
      ->check(positive_number())
      ->capture_default_str();
  law->add_option("--out", o->out, "output file; default plots/law_<NAME>.png");
  law->footer([] {
    std::string names;
    for (const auto& n : plot::plottable_law_names()) names += "  " + n + "\n";
    return "Laws:\n" + names;
  }());
  law->callback([o] {
    std::vector<plot::LawRequest> requests;
    for (const auto& l : o->laws) requests.push_back(plot::parse_law_request(l, o->params));
    plot::LawPlotOptions opt;
    if (!o->range.empty()) opt.range = plot::parse_range(o->range, "--range");
    opt.slack_length = o->slack_length;
    opt.area = o->area;
    opt.radius = o->radius;
    const plot::CurveFigure fig = plot::law_curves(requests, opt);
    std::string stem = "plots/law";
    for (const auto& r : requests) stem += "_" + r.name;
    const auto out = plot::output_paths(o->out, stem + ".png");
    std::string cmd = "footbench plot law";
    for (const auto& l : o->laws) cmd += " " + l;
    for (const auto& p : o->params) cmd += " --param " + p;
    plot::draw_curves(fig, out, cmd);
    report(out);
  });

  CLI::App* result = plot->add_subcommand("result", "any results column against another");
  result->add_option("file", o->files, "results file(s) DIR/<experiment>/<case>.csv")->required();
  result->add_option("--x", o->x, "x column, e.g. load_N")->required();
  result->add_option("--y", o->y, "y column(s), comma-separated, e.g. plantar_fascia_force_N")
      ->required();
  result->add_option("--out", o->out, "output file; default plots/result_<case>.png");
  result->callback([o] {
    std::vector<std::filesystem::path> files(o->files.begin(), o->files.end());
    const plot::CurveFigure fig =
        plot::result_curves(files, o->x, plot::split_columns(o->y, "--y"));
    const auto out = plot::output_paths(o->out, "plots/result_" + files.front().stem().string() + ".png");
    std::string cmd = "footbench plot result";
    for (const auto& f : o->files) cmd += " " + f;
    plot::draw_curves(fig, out, cmd + " --x " + o->x + " --y " + o->y);
    report(out);
  });

  CLI::App* sto = plot->add_subcommand("sto", "any column of .sto/.mot files over the gait cycle, files overlaid");
  sto->add_option("file", o->files, "storage file(s), e.g. DIR/id.sto DIR2/id.sto")->required();
  sto->add_option("--y", o->y, "column(s), comma-separated, e.g. ankle_angle_r_moment")->required();
  sto->add_option("--out", o->out, "output file; default plots/sto_<first column>.png");
  sto->callback([o] {
    std::vector<std::filesystem::path> files(o->files.begin(), o->files.end());
    const std::vector<std::string> columns = plot::split_columns(o->y, "--y");
    const plot::CycleFigure fig = plot::storage_cycle_figure(files, columns);
    const auto out = plot::output_paths(o->out, "plots/sto_" + columns.front() + ".png");
    std::string cmd = "footbench plot sto";
    for (const auto& f : o->files) cmd += " " + f;
    plot::draw_cycle_figure(fig, out, cmd + " --y " + o->y);
    report(out);
  });
}

}  // namespace footbench::cli
