// Golden-file regression of the three experiments: every load point of every case (converged
// flag, the experiment's measure and a few key quantities) against tests/golden/<experiment>.csv.
//
// Regenerate after an intended change of the model, the laws or the solver with
//   FOOTBENCH_UPDATE_GOLDEN=1 build-X/footbench_tests --gtest_filter='SlowGolden*'
// (the test then rewrites the files and reports itself skipped; review the diff and commit it).
//
// Tolerances (kColumns below) and why: the solver stops with every residual below 1e-6 N or
// 1e-6 N m (SolveOptions) and, LM being quadratically convergent at the end, usually far below.
// Through the stiffnesses of the foot (contact ~1e5 N/m, fascia ~1e5 N/m, midtarsal >= ~10 N m/rad
// where loaded) a residual of 1e-6 moves lengths by < 1e-10 m and angles by < 1e-7 rad. Measured:
// rerunning with 100x tighter solver tolerances changes no golden column by more than the value
// stated in the report of this test's author (docs in the commit). The tolerances are set ~10x
// above such changes, so that rounding differences between compilers or Eigen/Ceres versions pass
// while any change of the model (e.g. a law parameter in its 4th digit) fails.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "experiment_runs.hpp"

namespace footbench {
namespace {

struct GoldenColumn {
  const char* name;
  double tolerance;  // absolute, in the column's unit
};

// The experiment's measure first, then the key quantities shared by all experiments.
std::vector<GoldenColumn> columns_of(const std::string& experiment) {
  std::vector<GoldenColumn> c;
  if (experiment == "ker1987") {
    c = {{"elongation_mm", 1e-6}, {"arch_length_mm", 1e-6}};
  } else if (experiment == "yawar2021") {
    c = {{"displacement_mm", 1e-6}, {"ankle_height_mm", 1e-6}};
  } else {
    // Normalised compression: a drop of mm divided by the group's largest drop (~mm): 1e-6.
    c = {{"compression_norm_1", 1e-6}, {"compression_norm_published_1", 1e-6},
         {"compression_mm", 1e-6}};
  }
  c.push_back({"plantar_fascia_force_N", 1e-4});
  c.push_back({"q_mtj_angle_r_rad", 1e-8});
  c.push_back({"q_ankle_angle_r_rad", 1e-8});
  c.push_back({"tibia_ty_m", 1e-9});
  c.push_back({"heel_indentation_mm", 1e-6});
  return c;
}

std::filesystem::path golden_path(const std::string& experiment) {
  return std::filesystem::path(FOOTBENCH_SOURCE_DIR) / "tests" / "golden" / (experiment + ".csv");
}

struct GoldenRow {
  std::string case_name;
  double load = 0;
  int converged = 0;
  std::vector<double> values;
};

std::string format_number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

std::vector<GoldenRow> rows_of(const ExperimentResult& er, const std::vector<GoldenColumn>& cols) {
  std::vector<GoldenRow> out;
  for (const CaseResult& cr : er.cases) {
    for (std::size_t i = 0; i < cr.points.size(); ++i) {
      GoldenRow g;
      g.case_name = cr.experiment_case->name;
      g.load = cr.points[i].load;
      g.converged = cr.points[i].converged ? 1 : 0;
      for (const GoldenColumn& c : cols) g.values.push_back(cr.rows[i].get(c.name));
      out.push_back(g);
    }
  }
  return out;
}

void write_golden(const std::string& experiment, const std::vector<GoldenColumn>& cols,
                  const std::vector<GoldenRow>& rows) {
  std::ofstream out(golden_path(experiment));
  out << "# footbench golden file: experiments/" << experiment
      << ".toml on models/dhondt2024_4seg.toml, default solver settings\n"
      << "# written by tests/experiments/golden_test.cpp with FOOTBENCH_UPDATE_GOLDEN=1; every load point, failed ones too\n"
      << "case,load_N,converged";
  for (const GoldenColumn& c : cols) out << "," << c.name;
  out << "\n";
  for (const GoldenRow& r : rows) {
    out << r.case_name << "," << format_number(r.load) << "," << r.converged;
    for (double v : r.values) out << "," << format_number(v);
    out << "\n";
  }
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream s(line);
  std::string x;
  while (std::getline(s, x, ',')) f.push_back(x);
  return f;
}

void check_golden(const std::string& experiment) {
  const std::vector<GoldenColumn> cols = columns_of(experiment);
  const std::vector<GoldenRow> now = rows_of(test::experiment_run(experiment), cols);
  const char* update = std::getenv("FOOTBENCH_UPDATE_GOLDEN");
  if (update && std::string(update) == "1") {
    write_golden(experiment, cols, now);
    GTEST_SKIP() << "FOOTBENCH_UPDATE_GOLDEN=1: rewrote " << golden_path(experiment);
  }
  std::ifstream in(golden_path(experiment));
  ASSERT_TRUE(in) << "missing " << golden_path(experiment) << " (run with FOOTBENCH_UPDATE_GOLDEN=1)";
  std::string line;
  std::vector<std::string> header;
  std::vector<GoldenRow> gold;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto f = split(line);
    if (header.empty()) {
      header = f;
      continue;
    }
    ASSERT_EQ(f.size(), header.size()) << "malformed golden line: " << line;
    GoldenRow g;
    g.case_name = f[0];
    g.load = std::stod(f[1]);
    g.converged = std::stoi(f[2]);
    for (std::size_t k = 3; k < f.size(); ++k) g.values.push_back(std::stod(f[k]));
    gold.push_back(g);
  }
  ASSERT_EQ(header.size(), cols.size() + 3) << "golden columns changed: regenerate";
  for (std::size_t k = 0; k < cols.size(); ++k) ASSERT_EQ(header[k + 3], cols[k].name);
  ASSERT_EQ(now.size(), gold.size()) << "number of load points changed";
  std::map<std::string, double> worst;  // column -> largest |difference|, for the log
  for (std::size_t i = 0; i < now.size(); ++i) {
    const GoldenRow &a = now[i], &g = gold[i];
    ASSERT_EQ(a.case_name, g.case_name) << "row " << i;
    ASSERT_EQ(a.load, g.load) << a.case_name;
    EXPECT_EQ(a.converged, g.converged) << a.case_name << " at " << a.load << " N";
    if (!a.converged || !g.converged) continue;  // a failed point's numbers are a last iterate
    for (std::size_t k = 0; k < cols.size(); ++k) {
      const double d = std::abs(a.values[k] - g.values[k]);
      if (std::isnan(a.values[k]) != std::isnan(g.values[k]) || d > cols[k].tolerance)
        ADD_FAILURE() << experiment << "/" << a.case_name << " at " << a.load << " N: "
                      << cols[k].name << " = " << format_number(a.values[k]) << ", golden "
                      << format_number(g.values[k]) << " (tolerance " << cols[k].tolerance << ")";
      if (std::isfinite(d)) worst[cols[k].name] = std::max(worst[cols[k].name], d);
    }
  }
  for (const auto& [name, d] : worst) std::cout << "[ golden ] " << experiment << " " << name << ": largest difference " << d << "\n";
}

TEST(SlowGolden, Ker1987EveryLoadPointMatchesTheGoldenFile) { check_golden("ker1987"); }
TEST(SlowGolden, Yawar2021EveryLoadPointMatchesTheGoldenFile) { check_golden("yawar2021"); }
TEST(SlowGolden, Welte2018EveryLoadPointMatchesTheGoldenFile) { check_golden("welte2018"); }

}  // namespace
}  // namespace footbench
