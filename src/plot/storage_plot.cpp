#include "plot/storage_plot.hpp"

#include <fstream>

#include <nlohmann/json.hpp>

#include "io/input_error.hpp"
#include "io/storage.hpp"

namespace footbench::plot {
namespace fs = std::filesystem;

namespace {

// report.json's cycle next to the file, or 0.
double cycle_of(const fs::path& file) {
  const fs::path report = file.parent_path() / "report.json";
  std::ifstream in(report);
  if (!in) return 0.0;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    for (const char* key : {"stride_time_s", "period_s"})
      if (j.contains(key) && j[key].is_number() && j[key].get<double>() > 0) return j[key].get<double>();
  } catch (const std::exception&) {
  }
  return 0.0;
}

}  // namespace

CycleFigure storage_cycle_figure(const std::vector<fs::path>& files, const std::vector<std::string>& columns) {
  if (files.empty()) throw InputError("", "file", "none", "give at least one .sto or .mot file");
  if (columns.empty()) throw InputError("", "--y", "none", "give at least one column");
  CycleFigure fig;
  fig.columns = columns.size() == 1 ? 1 : 2;
  fig.title = "plot sto: " + (files.size() == 1 ? files.front().string() : std::to_string(files.size()) + " files");
  for (const std::string& c : columns) fig.panels.push_back(CyclePanel{c, c, {}});
  for (std::size_t f = 0; f < files.size(); ++f) {
    const StorageTable t = read_storage(files[f]);
    const double period = cycle_of(files[f]);
    const Eigen::VectorXd time = t.time();
    const double t0 = time[0], span = period > 0 ? period : time[time.size() - 1] - t0;
    fig.periodic = fig.periodic && period > 0;
    std::vector<double> pct;
    for (Eigen::Index i = 0; i < time.size(); ++i) pct.push_back(span > 0 ? 100.0 * (time[i] - t0) / span : 0.0);
    std::string label = files[f].parent_path().filename().string();
    if (label.empty() || files.size() == 1) label = files[f].filename().string();
    for (std::size_t g = 0; g < files.size(); ++g)
      if (g != f && files[g].parent_path().filename() == files[f].parent_path().filename()) {
        label += '/';
        label.append(files[f].filename().string());
        break;
      }
    for (std::size_t k = 0; k < columns.size(); ++k) {
      const auto col = t.find_column(columns[k]);
      if (!col) {
        std::string names;
        for (std::size_t i = 1; i < t.columns.size() && i < 40; ++i) {
          if (!names.empty()) names += ", ";
          names += t.columns[i];
        }
        throw InputError(files[f].string(), "--y", columns[k], "no such column (columns: " + names +
                                                                  (t.columns.size() > 40 ? ", ..." : "") + ")");
      }
      CycleCurve c{label, pct, {}, static_cast<int>(f), 1};
      for (Eigen::Index i = 0; i < t.rows(); ++i) c.y.push_back(t.data(i, *col));
      fig.panels[k].curves.push_back(c);
    }
  }
  fig.caption.push_back(fig.periodic ? "x: % of each file's cycle (report.json's stride or period), closed at 100 %."
                                     : "x: % of each file's rows (first 0 %, last 100 %).");
  return fig;
}

}  // namespace footbench::plot
