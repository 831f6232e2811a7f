// `footbench validate --law ... --gait STUDY/CASE` end to end, on the planar
// model at 10 mesh intervals: a candidate contact law (stiffness 5 MPa instead of 10 MPa on every
// sphere) through the static Ker 1987 experiment and a gait prediction warm-started from the
// nominal one.
//   * The nominal gait is solved first (no case folder is used when --gait-mesh is given) from the
//     quasi-random guess, into OUT/gait_nominal; the candidate starts from its solution.iterate, in
//     OUT/gait_candidate, with IPOPT's warm-start options and the law's edits on every contact
//     sphere.
//   * The candidate is the same prediction as `gait predict --warm-start` with the same law, guess,
//     mesh and tolerance: its objective is the same to the last bit (both runs are reproducible,
//     and the second solve of a process as the first, docs/gait.md).
//   * gait_comparison.json holds each report's figures side by side, as the reports have them.
//   * The warm start pays: the candidate takes fewer iterations than the nominal from its guess
//     (measured 51 against 456; 46 with IPOPT's defaults), and the law changes the gait (objective
//     29,884 against 35,381).
//   * --gait-nominal reuses a nominal folder (nothing solved again); a folder that is not one is a
//     named error with exit status 2.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace footbench::test {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

json read_json(const fs::path& p) { return json::parse(read_text_file(p)); }

constexpr const char* kLaw = "contact=SmoothHuntCrossleyContact:stiffness=5e6";
const std::string kGait = " --gait gait2024/gait1018 --gait-mesh 10 --gait-tol 1e-3 --threads 1";

TEST(ValidateGait, ACandidateLawIsPredictedFromTheNominalGaitAndComparedWithIt) {
  CliDir d("validate_gait");
  const CliRun r = run_footbench(std::string("validate --law ") + kLaw + " --experiments ker1987 --no-figure" + kGait +
                                     " --out " + d.str("out"),
                                 d.path(), 600);
  ASSERT_EQ(r.status, 0) << r.err << r.out.substr(r.out.size() > 4000 ? r.out.size() - 4000 : 0);
  const fs::path out = d.path() / "out";
  EXPECT_TRUE(read_json(out / "validate.json")["complete"].get<bool>());

  const json nominal = read_json(out / "gait_nominal" / "report.json");
  const json candidate = read_json(out / "gait_candidate" / "report.json");
  EXPECT_TRUE(nominal["converged"].get<bool>());
  EXPECT_TRUE(candidate["converged"].get<bool>());
  EXPECT_EQ(nominal["mesh_intervals"].get<int>(), 10);
  EXPECT_EQ(candidate["mesh_intervals"].get<int>(), 10);
  EXPECT_NE(nominal["guess"].get<std::string>().find("quasi-random"), std::string::npos) << nominal["guess"];
  const std::string start = (out / "gait_nominal" / "solution.iterate").string();
  EXPECT_NE(candidate["guess"].get<std::string>().find(start), std::string::npos) << candidate["guess"];
  EXPECT_NE(candidate["guess"].get<std::string>().find("IPOPT started near it (warm-start options)"), std::string::npos)
      << candidate["guess"];
  EXPECT_EQ(candidate["ipopt_options"]["bound_push"].get<double>(), 1e-8) << candidate["ipopt_options"];
  EXPECT_TRUE(nominal["model_overrides"].empty()) << nominal["model_overrides"];
  // The law on each of gait1018's four contact spheres.
  int edited = 0;
  for (const json& e : candidate["model_overrides"])
    if (e.get<std::string>().find("].parameters.stiffness=5e+06") != std::string::npos) ++edited;
  EXPECT_EQ(edited, 4) << candidate["model_overrides"];

  // Side by side, as the two reports have them.
  const json cmp = read_json(out / "gait_comparison.json");
  for (const char* k : {"converged", "iterations", "objective", "stride_time_s", "stride_length_m", "speed_m_per_s",
                        "stance_percent_r", "cost_of_transport_J_per_kg_m", "peak_ankle_dorsiflexion_stance_deg",
                        "peak_plantar_fascia_force_N", "peak_ankle_power_W_per_kg"}) {
    ASSERT_TRUE(cmp.contains(k)) << k;
    EXPECT_EQ(cmp[k]["nominal"], nominal[k]) << k;
    EXPECT_EQ(cmp[k]["candidate"], candidate[k]) << k;
  }
  const std::string md = read_text_file(out / "gait_comparison.md");
  EXPECT_NE(md.find("| `objective` |"), std::string::npos) << md;
  EXPECT_NE(md.find(kLaw), std::string::npos) << md;
  // The figure draws the nominal gait with the candidate's.
  EXPECT_GT(fs::file_size(out / "gait_candidate" / "gait.png"), 10000u);
  EXPECT_NE(read_text_file(out / "gait_candidate" / "gait.gp").find("nominal"), std::string::npos);

  EXPECT_LT(candidate["iterations"].get<int>(), nominal["iterations"].get<int>());
  const double J0 = nominal["objective"].get<double>(), J1 = candidate["objective"].get<double>();
  EXPECT_GT(std::abs(J1 - J0), 0.01 * J0) << "the law changed nothing: " << J0 << " and " << J1;

  // The same prediction as gait predict's.
  const CliRun g = run_footbench(std::string("gait predict gait2024/gait1018 --law ") + kLaw + " --guess " +
                                     (out / "gait_nominal").string() +
                                     " --warm-start --mesh 10 --tol 1e-3 --threads 1 --out " +
                                     d.str("predict"),
                                 d.path(), 600);
  ASSERT_EQ(g.status, 0) << g.err;
  const json alone = read_json(d.path() / "predict" / "gait2024" / "gait1018" / "report.json");
  EXPECT_EQ(alone["iterations"].get<int>(), candidate["iterations"].get<int>());
  EXPECT_EQ(alone["objective"].get<double>(), J1);

  // --gait-nominal: that folder is the nominal; nothing is solved for it.
  const CliRun again = run_footbench(std::string("validate --law ") + kLaw + " --experiments ker1987 --no-figure" +
                                         kGait + " --gait-nominal " + (out / "gait_nominal").string() + " --out " +
                                         d.str("again"),
                                     d.path(), 600);
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_FALSE(fs::exists(d.path() / "again" / "gait_nominal"));
  const json cmp2 = read_json(d.path() / "again" / "gait_comparison.json");
  EXPECT_EQ(cmp2["objective"]["nominal"], nominal["objective"]);
  EXPECT_EQ(cmp2["objective"]["candidate"], candidate["objective"]);
}

TEST(ValidateGait, ANominalFolderWithoutAGaitPredictionIsANamedError) {
  CliDir d("validate_gait_bad");
  fs::create_directories(d.path() / "empty");
  const CliRun r = run_footbench(std::string("validate --law ") + kLaw + " --experiments ker1987 --no-figure" + kGait +
                                     " --gait-nominal " + d.str("empty") + " --out " + d.str("out"),
                                 d.path(), 300);
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("command line: --gait-nominal = " + d.str("empty") + ": has no report.json of gait predict"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(d.path() / "out" / "gait_candidate" / "report.json"));
}

}  // namespace
}  // namespace footbench::test
