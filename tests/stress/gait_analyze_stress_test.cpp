// The stress tier of `gait analyze` (slow: the suite is named Slow*): the measured cycle
// (reference_data/gait/IK_Guess_Full_GC.mot) analysed with gait1018 under kRuns perturbations
// (fixed seeds 1..kRuns):
//   * the model: its physical parameters by up to +-30 % (perturbation.hpp) and every gait contact
//     sphere's radius and law parameters by up to +-30 %;
//   * the trajectory: the pelvis raised or lowered by up to 5 cm, noise of up to 0.5 deg on every
//     rotation, time stretched by 0.8-1.25, a rotation column dropped (and --missing default), the
//     file written in degrees, or labelled with the wrong inDegrees flag;
//   * the options: --filter default, auto, none or 4-12 Hz, --ground-offset none or auto.
// Every run must end in one of the contract's outcomes, each checked:
//   0  report.json complete, every output table finite;
//   3  report.json not complete, with its shortfalls named, and the console's "incomplete:" list;
//   2  a named refusal ("footbench: error: FILE: KEY ...") and no output folder.
// The counts of each outcome (and of the refusals' and shortfalls' kinds) are printed.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

#include "../cli/cli_runner.hpp"
#include "io/storage.hpp"
#include "model/load_model.hpp"
#include "perturbation.hpp"

namespace footbench {
namespace {

namespace fs = std::filesystem;

constexpr int kRuns = 120;  // seeds 1..kRuns, in kBatches tests (run in parallel by ctest)
constexpr int kBatches = 4;
constexpr double kPi = 3.14159265358979323846;

struct Tally {
  int runs = 0, ok = 0, incomplete = 0, refused = 0, other = 0;
  std::map<std::string, int> shortfalls, refusals;
};

// The measured cycle as rows of numbers under its column names.
struct Mot {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
};

Mot read_measured_cycle() {
  std::ifstream in(fs::path(FOOTBENCH_SOURCE_DIR) / "reference_data" / "gait" / "IK_Guess_Full_GC.mot");
  std::string line;
  while (std::getline(in, line) && line.find("endheader") == std::string::npos) {
  }
  Mot m;
  std::getline(in, line);
  std::istringstream h(line);
  for (std::string c; h >> c;) m.columns.push_back(c);
  while (std::getline(in, line)) {
    std::istringstream r(line);
    std::vector<double> row;
    for (double v; r >> v;) row.push_back(v);
    if (row.size() == m.columns.size()) m.rows.push_back(row);
  }
  return m;
}

bool is_translation(const std::string& c) { return c == "time" || c.starts_with("pelvis_t"); }

std::string mot_text(const Mot& m, bool write_degrees, bool label_degrees) {
  std::ostringstream s;
  s.precision(10);
  s << "stress\nversion=1\nnRows=" << m.rows.size() << "\nnColumns=" << m.columns.size()
    << "\ninDegrees=" << (label_degrees ? "yes" : "no") << "\nendheader\n";
  for (std::size_t j = 0; j < m.columns.size(); ++j) s << (j ? "\t" : "") << m.columns[j];
  s << "\n";
  for (const auto& row : m.rows) {
    for (std::size_t j = 0; j < row.size(); ++j)
      s << (j ? "\t" : "") << (write_degrees && !is_translation(m.columns[j]) ? row[j] * 180 / kPi : row[j]);
    s << "\n";
  }
  return s.str();
}

// Every number of every output table (.mot/.sto) of the folder is finite.
void expect_finite_tables(const fs::path& dir, const std::string& where) {
  int tables = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string ext = e.path().extension().string();
    if (ext != ".mot" && ext != ".sto") continue;
    const StorageTable t = parse_storage(test::read_text_file(e.path()), e.path().string(),
                                         ext == ".mot" ? StorageKind::kMotion : StorageKind::kStorage);
    EXPECT_TRUE(t.data.allFinite()) << where << ": " << e.path().filename();
    ++tables;
  }
  EXPECT_GT(tables, 0) << where << ": no output table";
}

std::string first_words(const std::string& s, std::size_t n = 48) { return s.substr(0, std::min(n, s.find(':'))); }

void check_run(std::uint32_t seed, const Model& model, const Mot& measured, const test::CliDir& dir, Tally& t) {
  std::mt19937 rng(seed * 7919u + 13u);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), u01(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  // The model.
  std::vector<std::string> set = test::perturbed_overrides(model, seed, 0.30, 0.03);
  for (const ContactSphere& s : model.contact_spheres) {
    if (s.in_static_tests) continue;  // perturbation.hpp has those
    const std::string key = "contact_spheres[" + s.name + "]";
    set.push_back(key + ".radius=" + number_text(s.radius * (1 + 0.3 * unit(rng))));
    for (const auto& [name, v] : s.law_spec.parameters)
      set.push_back(key + ".parameters." + name + "=" + number_text(v * (1 + 0.3 * unit(rng))));
  }
  // The trajectory.
  Mot m = measured;
  const double lift = 0.05 * unit(rng), noise_deg = 0.5 * u01(rng), stretch = std::exp(std::log(1.25) * unit(rng));
  for (auto& row : m.rows)
    for (std::size_t j = 0; j < row.size(); ++j) {
      const std::string& c = m.columns[j];
      if (c == "time") row[j] *= stretch;
      else if (c == "pelvis_ty") row[j] += lift;
      else if (!is_translation(c)) row[j] += noise_deg * kPi / 180 * gauss(rng);
    }
  const double which = u01(rng);
  bool write_degrees = false, label_degrees = false, missing_default = false;
  if (which < 0.15) write_degrees = label_degrees = true;  // a degree file
  else if (which < 0.22) label_degrees = true;             // radians labelled degrees
  else if (which < 0.29) write_degrees = true;             // degrees labelled radians
  else if (which < 0.4) {                                  // a column dropped
    const std::vector<std::string> droppable = {"lumbar_extension", "knee_angle_l", "ankle_angle_r"};
    const std::string drop = droppable[static_cast<std::size_t>(u01(rng) * 3) % 3];
    const auto it = std::find(m.columns.begin(), m.columns.end(), drop);
    if (it != m.columns.end()) {
      const std::size_t j = static_cast<std::size_t>(it - m.columns.begin());
      m.columns.erase(it);
      for (auto& row : m.rows) row.erase(row.begin() + static_cast<std::ptrdiff_t>(j));
      missing_default = u01(rng) < 0.7;
    }
  }
  const fs::path mot = dir.path() / ("seed" + std::to_string(seed) + ".mot");
  std::ofstream(mot) << mot_text(m, write_degrees, label_degrees);
  // The options.
  std::string args = "gait analyze " + mot.string() + " --model " +
                     (fs::path(FOOTBENCH_SOURCE_DIR) / "models" / "gait1018.toml").string();
  for (const std::string& s : set) args += " --set '" + s + "'";
  const double f = u01(rng);
  if (f < 0.25) args += " --filter auto";
  else if (f < 0.4) args += " --filter none";
  else if (f < 0.7) args += " --filter " + number_text(std::round(4 + 8 * u01(rng)));
  if (u01(rng) < 0.5) args += " --ground-offset auto";
  if (missing_default) args += " --missing default";
  const fs::path out = dir.path() / ("out" + std::to_string(seed));
  args += " --out " + out.string();

  const std::string where = "seed " + std::to_string(seed) + " (lift " + number_text(lift) + " m, noise " +
                            number_text(noise_deg) + " deg, time x" + number_text(stretch) +
                            (write_degrees ? ", written in degrees" : "") + (label_degrees ? ", labelled degrees" : "") + ")";
  const test::CliRun r = test::run_footbench(args, dir.path(), 120);
  ++t.runs;
  if (r.status == 0) {
    ++t.ok;
    const nlohmann::json report = nlohmann::json::parse(test::read_text_file(out / "report.json"));
    EXPECT_TRUE(report.value("complete", false)) << where;
    EXPECT_TRUE(report.value("shortfalls", nlohmann::json::array()).empty()) << where;
    expect_finite_tables(out, where);
  } else if (r.status == 3) {
    ++t.incomplete;
    EXPECT_THAT(r.out, ::testing::HasSubstr("incomplete: ")) << where;
    const nlohmann::json report = nlohmann::json::parse(test::read_text_file(out / "report.json"));
    EXPECT_FALSE(report.value("complete", true)) << where;
    const nlohmann::json shortfalls = report.value("shortfalls", nlohmann::json::array());
    EXPECT_FALSE(shortfalls.empty()) << where;
    for (const auto& s : shortfalls) {
      EXPECT_FALSE(s.value("reason", std::string()).empty()) << where;
      ++t.shortfalls[s.value("item", std::string("?"))];
    }
    expect_finite_tables(out, where);
  } else if (r.status == 2) {
    ++t.refused;
    EXPECT_THAT(r.err, ::testing::HasSubstr("footbench: error: ")) << where;
    EXPECT_FALSE(fs::exists(out)) << where << ": a refusal wrote " << out;
    const std::size_t at = r.err.find("footbench: error: ");
    const std::string msg = at == std::string::npos ? r.err : r.err.substr(at + 18);
    // "FILE: KEY = VALUE: RULE" -> "KEY: RULE's first words" (the file and the value differ by seed).
    const std::size_t colon = msg.find(": ");
    std::string kind = colon == std::string::npos ? msg : msg.substr(colon + 2);
    const std::size_t eq = kind.find(" = ");
    if (eq != std::string::npos) {
      const std::size_t rule = kind.find(": ", eq);
      kind = kind.substr(0, eq) + ": " + (rule == std::string::npos ? "" : kind.substr(rule + 2));
    }
    for (char& c : kind)
      if (c >= '0' && c <= '9') c = '#';
    ++t.refusals[first_words(kind.substr(0, kind.find('\n')), 70)];
  } else {
    ++t.other;
    ADD_FAILURE() << where << ": exit status " << r.status << "\n" << r.err.substr(0, 2000);
  }
  std::error_code ec;
  fs::remove_all(out, ec);
  fs::remove(mot, ec);
}

class SlowGaitAnalyzeStress : public ::testing::TestWithParam<int> {};

TEST_P(SlowGaitAnalyzeStress, PerturbedModelsAndTrajectoriesEndInAnOutcomeOfTheContract) {
  const Model model = load_model(fs::path(FOOTBENCH_SOURCE_DIR) / "models" / "gait1018.toml");
  const Mot measured = read_measured_cycle();
  ASSERT_GT(measured.rows.size(), 50u);
  const test::CliDir dir("gait_stress_" + std::to_string(GetParam()));
  Tally t;
  for (int seed = 1 + GetParam(); seed <= kRuns; seed += kBatches)
    check_run(static_cast<std::uint32_t>(seed), model, measured, dir, t);
  std::cout << "gait analyze stress batch " << GetParam() << ": " << t.runs << " runs: exit 0 " << t.ok
            << ", exit 3 " << t.incomplete << ", exit 2 " << t.refused << ", other " << t.other << "\n";
  for (const auto& [k, n] : t.shortfalls) std::cout << "  shortfall " << n << ": " << k << "\n";
  for (const auto& [k, n] : t.refusals) std::cout << "  refused " << n << ": " << k << "\n";
  EXPECT_EQ(t.other, 0);
}

INSTANTIATE_TEST_SUITE_P(Batches, SlowGaitAnalyzeStress, ::testing::Range(0, kBatches));

}  // namespace
}  // namespace footbench
