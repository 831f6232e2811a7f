// `footbench gait study` end to end on a tiny study (tests/study/tiny_gait_study.toml: gait1018 at
// 10 mesh intervals, tolerance 1e-2, from the measured walking; about 20 s):
//   * the base is solved first from its own guess; stiff_achilles is warm-started from its
//     solution and converges in fewer iterations than the base took; no_tib_ant (another
//     variable layout) is refused the warm start and starts from the base's gait.mot; capped
//     stops at its iteration limit and is reported "not converged" (exit status 3), not dropped;
//     diverging's warm start ends in an IPOPT failure, so it is solved cold next, which fails too
//     (both tried, both recorded as failed starts);
//   * report.json and report.md have one row per case with its quantities, and the claims
//     table (every claim with a verdict; the gait2024 claims are "not evaluated" here, their
//     cases are not in this study);
//   * run again, only capped and diverging are solved again (the others' report.json untouched,
//     their logs not appended to): capped resumed from its stopped solve, diverging neither
//     resumed (its iterate is where IPOPT failed) nor warm-started again, but cold;
//   * a case whose model edit is invalid is reported "failed" with the error, beside the others;
//     a --cases run reports every case of the study and exits by its own cases only.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "predict/gait_study_run.hpp"
#include "../temp_path.hpp"

namespace footbench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

int run(const std::string& args, const fs::path& log) {
  const std::string cmd = std::string(FOOTBENCH_CLI) + " " + args + " > " + log.string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string text(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

const json& row(const json& report, const std::string& name) {
  for (const json& c : report["cases"])
    if (c["case"] == name) return c;
  throw std::runtime_error("no row " + name);
}

TEST(GaitStudyRun, ATinyStudyRunsWarmStartsReportsAndResumesOnlyWhatFailed) {
  const fs::path out = test::process_temp_path("footbench_gait_study_test");
  fs::remove_all(out);
  const std::string measured_guess = std::string(FOOTBENCH_SOURCE_DIR) + "/reference_data/gait/IK_Guess_Full_GC.mot";
  const fs::path log = test::process_temp_path("footbench_gait_study_test", ".log");
  const std::string study = std::string(FOOTBENCH_SOURCE_DIR) + "/tests/study/tiny_gait_study.toml";
  const std::string args = "gait study " + study + " --mesh 10 --threads 2 --out " + out.string();
  ASSERT_EQ(run(args, log), 3) << text(log);  // capped did not converge
  const fs::path dir = out / "tiny";
  const json r = json::parse(text(dir / "report.json"));
  ASSERT_EQ(r["cases"].size(), 5u);
  EXPECT_EQ(r["cases"][0]["case"], "nominal");  // the base first
  const json& nominal = row(r, "nominal");
  EXPECT_EQ(nominal["status"], "converged");
  EXPECT_TRUE(nominal["base"].is_null());
  EXPECT_NE(nominal["start"].get<std::string>().find("cold"), std::string::npos);
  const json& stiff = row(r, "stiff_achilles");
  EXPECT_EQ(stiff["status"], "converged");
  EXPECT_EQ(stiff["base"], "nominal");
  EXPECT_EQ(stiff["start"], "warm from nominal");
  EXPECT_LT(stiff["iterations"].get<int>(), nominal["iterations"].get<int>());
  EXPECT_NE(stiff["guess"].get<std::string>().find("warm start from a previous solution"), std::string::npos);
  const json& no_ta = row(r, "no_tib_ant");
  EXPECT_EQ(no_ta["status"], "converged");
  EXPECT_NE(no_ta["start"].get<std::string>().find("gait.mot"), std::string::npos);
  const json& capped = row(r, "capped");
  EXPECT_EQ(capped["status"], "not converged");
  EXPECT_EQ(capped["iterations"].get<int>(), 3);
  const json& diverging = row(r, "diverging");
  EXPECT_EQ(diverging["status"], "not converged");
  EXPECT_EQ(diverging["message"], "Iterates diverging; problem might be unbounded.");
  EXPECT_EQ(diverging["start"], "cold (own guess: trajectory:" + measured_guess +
                                    ") after warm from nominal ended not converged (Iterates diverging; problem might be "
                                    "unbounded.)");
  EXPECT_EQ(count(text(dir / "logs" / "diverging.log"), "== gait study: diverging, start warm from nominal"), 1);
  EXPECT_EQ(count(text(dir / "logs" / "diverging.log"), "== gait study: diverging, start cold"), 1);
  const json diverging_record = json::parse(text(dir / "records" / "diverging.json"));
  EXPECT_EQ(diverging_record["failed_starts"], json::array({"warm", "cold"}));
  EXPECT_FALSE(diverging_record["stopped"].get<bool>());  // an IPOPT failure
  EXPECT_EQ(json::parse(text(dir / "records" / "capped.json"))["failed_starts"], json::array());
  // Quantities of every case with a report (the capped one's too, marked by its status).
  for (const char* name : {"nominal", "stiff_achilles", "no_tib_ant", "capped"}) {
    const json& q = row(r, name)["quantities"];
    EXPECT_GT(q["stride_time_s"].get<double>(), 0.0) << name;
    EXPECT_GT(q["cost_of_transport_J_per_kg_m"].get<double>(), 0.0) << name;
    EXPECT_TRUE(q["midtarsal_range_stance_deg"].is_null()) << name;  // gait1018 has no midtarsal joint
    EXPECT_GT(q["achilles_energy_stored_J"].get<double>(), 0.0) << name;
  }
  // The claims table: every claim with a verdict; this study has none of gait2024's cases.
  ASSERT_GE(r["claims"].size(), 20u);
  for (const json& c : r["claims"]) {
    const std::string v = c["verdict"];
    EXPECT_TRUE(v == "holds" || v == "does not hold" || v.rfind("not evaluated", 0) == 0) << v;
    EXPECT_EQ(v.rfind("not evaluated", 0), 0u) << c["id"];
  }
  const std::string md = text(dir / "report.md");
  EXPECT_NE(md.find("| capped | nominal |"), std::string::npos);
  EXPECT_NE(md.find("**not converged**"), std::string::npos);
  EXPECT_NE(md.find("## The paper's claims"), std::string::npos);
  EXPECT_NE(md.find("| `achilles_energy_stored_J` |"), std::string::npos);
  EXPECT_NE(text(log).find("tiny/capped: not converged"), std::string::npos) << text(log);

  // Resume: only capped again.
  const auto stamp = [&](const char* name) { return fs::last_write_time(dir / name / "report.json"); };
  const auto t_nominal = stamp("nominal"), t_stiff = stamp("stiff_achilles"), t_no_ta = stamp("no_tib_ant");
  ASSERT_EQ(run(args, log), 3) << text(log);
  EXPECT_EQ(stamp("nominal"), t_nominal);
  EXPECT_EQ(stamp("stiff_achilles"), t_stiff);
  EXPECT_EQ(stamp("no_tib_ant"), t_no_ta);
  EXPECT_EQ(count(text(dir / "logs" / "nominal.log"), "== gait study: nominal"), 1);
  EXPECT_EQ(count(text(dir / "logs" / "stiff_achilles.log"), "== gait study: stiff_achilles"), 1);
  EXPECT_EQ(count(text(dir / "logs" / "capped.log"), "== gait study: capped"), 2);
  EXPECT_EQ(count(text(dir / "logs" / "capped.log"), "== gait study: capped, start resumed from its stopped solve"), 1);
  EXPECT_EQ(count(text(dir / "logs" / "diverging.log"), "== gait study: diverging"), 3);
  EXPECT_EQ(count(text(dir / "logs" / "diverging.log"), "start resumed"), 0);
  EXPECT_EQ(count(text(dir / "logs" / "diverging.log"), "== gait study: diverging, start warm"), 1);
  EXPECT_EQ(count(text(dir / "logs" / "diverging.log"), "== gait study: diverging, start cold (own guess: trajectory:" +
                                                        measured_guess + "; its warm start from nominal failed before)"),
            1);
  EXPECT_NE(text(log).find("nominal done"), std::string::npos);
  const json r2 = json::parse(text(dir / "report.json"));
  EXPECT_EQ(row(r2, "capped")["status"], "not converged");
  EXPECT_TRUE(row(r2, "capped")["ran_now"].get<bool>());
  EXPECT_FALSE(row(r2, "nominal")["ran_now"].get<bool>());
  EXPECT_EQ(row(r2, "stiff_achilles")["start"], "warm from nominal");  // kept from the first run
  // The resumed case's record names the start its stopped solve began from.
  const json capped_record = json::parse(text(dir / "records" / "capped.json"));
  EXPECT_EQ(capped_record["start"], "resumed from its stopped solve (capped.last_iterate; begun warm from nominal)");
  EXPECT_EQ(capped_record["first_start"], "warm from nominal");
  EXPECT_TRUE(capped_record["stopped"].get<bool>());  // by its iteration limit

  // --mesh-reference: nominal beside a solution "at 20 intervals" (its report with the objective
  // 1 % higher and the stride time 0.1 s longer): the differences are the study's minus those.
  {
    json other = json::parse(text(dir / "nominal" / "report.json"));
    const double objective = other["objective"].get<double>(), stride = other["stride_time_s"].get<double>();
    other["mesh_intervals"] = 20;
    other["objective"] = 1.01 * objective;
    other["stride_time_s"] = stride + 0.1;
    fs::create_directories(out / "nominal_mesh20");
    std::ofstream(out / "nominal_mesh20" / "report.json") << other.dump();
    ASSERT_EQ(run(args + " --report-only --mesh-reference " + (out / "nominal_mesh20").string(), log), 3) << text(log);
    const json m = json::parse(text(dir / "report.json"))["mesh_comparison"];
    ASSERT_TRUE(m.is_object()) << text(log);
    EXPECT_EQ(m["case"], "nominal");
    EXPECT_EQ(m["study_mesh_intervals"], 10);
    EXPECT_EQ(m["other_mesh_intervals"], 20);
    std::map<std::string, json> by_key;
    for (const json& q : m["quantities"]) by_key[q["quantity"].get<std::string>()] = q;
    ASSERT_TRUE(by_key.count("objective"));
    EXPECT_NEAR(by_key["objective"]["relative"].get<double>(), 1.0 / 1.01 - 1.0, 1e-12);
    ASSERT_TRUE(by_key.count("stride_time_s"));
    EXPECT_NEAR(by_key["stride_time_s"]["difference"].get<double>(), -0.1, 1e-12);
    EXPECT_NE(text(dir / "report.md").find("## Mesh: nominal at 10 and 20 intervals"), std::string::npos);
    // The study's own mesh, or a case the study does not have, is refused before anything runs.
    other["mesh_intervals"] = 10;
    std::ofstream(out / "nominal_mesh20" / "report.json") << other.dump();
    EXPECT_EQ(run(args + " --report-only --mesh-reference " + (out / "nominal_mesh20").string(), log), 2);
    EXPECT_NE(text(log).find("mesh_intervals"), std::string::npos) << text(log);
    other["mesh_intervals"] = "twenty";
    std::ofstream(out / "nominal_mesh20" / "report.json") << other.dump();
    EXPECT_EQ(run(args + " --report-only --mesh-reference " + (out / "nominal_mesh20").string(), log), 2);
    EXPECT_NE(text(log).find("\"twenty\""), std::string::npos) << text(log);
    other["mesh_intervals"] = 20;
    other["converged"] = "yes";
    std::ofstream(out / "nominal_mesh20" / "report.json") << other.dump();
    EXPECT_EQ(run(args + " --report-only --mesh-reference " + (out / "nominal_mesh20").string(), log), 2);
    EXPECT_NE(text(log).find("converged"), std::string::npos) << text(log);
    other["case"] = "no_such_case";
    std::ofstream(out / "nominal_mesh20" / "report.json") << other.dump();
    EXPECT_EQ(run(args + " --report-only --mesh-reference " + (out / "nominal_mesh20").string(), log), 2);
    EXPECT_NE(text(log).find("no_such_case"), std::string::npos) << text(log);
    EXPECT_EQ(run(args + " --report-only --mesh-reference " + (out / "missing").string(), log), 2);
    EXPECT_NE(text(log).find("missing"), std::string::npos) << text(log);
  }

  // A case that cannot be solved at all: reported failed, with the error, the others kept.
  const fs::path broken = out / "broken_study.toml";
  {
    std::string s = text(study);
    for (std::size_t at = s.find("../../"); at != std::string::npos; at = s.find("../../"))
      s.replace(at, 6, std::string(FOOTBENCH_SOURCE_DIR) + "/");
    s += "\n[cases.broken]\ndescription = \"a negative tendon stiffness\"\nset = [\"muscles[soleus_r].tendon_stiffness=-5\"]\n";
    std::ofstream(broken) << s;
  }
  // --cases broken alone: its base (the first case, done) joins the run and is kept; the report
  // has every case of the study as its folder says, the exit status only the chosen ones'.
  ASSERT_EQ(run("gait study " + broken.string() + " --cases broken --mesh 10 --threads 2 --out " + out.string(), log), 3)
      << text(log);
  EXPECT_NE(text(log).find("2 cases at 10 mesh intervals: nominal broken<-nominal"), std::string::npos) << text(log);
  const json r3 = json::parse(text(dir / "report.json"));
  ASSERT_EQ(r3["cases"].size(), 6u);
  EXPECT_EQ(row(r3, "nominal")["status"], "converged");
  EXPECT_EQ(row(r3, "stiff_achilles")["status"], "converged");
  EXPECT_EQ(row(r3, "capped")["status"], "not converged");
  EXPECT_EQ(row(r3, "broken")["status"], "failed");
  EXPECT_NE(text(log).find("tiny/broken: failed"), std::string::npos) << text(log);
  EXPECT_EQ(text(log).find("tiny/capped: not converged"), std::string::npos) << text(log);  // not chosen
  // The chosen cases all converged: exit 0, whatever the others.
  EXPECT_EQ(run("gait study " + broken.string() + " --cases stiff_achilles --mesh 10 --threads 2 --out " + out.string(), log), 0)
      << text(log);
  EXPECT_NE(row(r3, "broken")["message"].get<std::string>().find("tendon_stiffness"), std::string::npos)
      << row(r3, "broken")["message"];
  EXPECT_EQ(stamp("nominal"), t_nominal);
  fs::remove_all(out);
}

// The starts of a case: a stopped solve is resumed, a failed one is not; a condition's warm start,
// then its base's gait.mot, then cold; only cold once its warm start has failed; a base cold.
TEST(GaitStudyRun, TheStartsOfACaseFollowHowItsLastAttemptEnded) {
  using S = StudyStart;
  // A report's "stopped" decides; a file written before it is read by its status text.
  EXPECT_TRUE(solve_was_stopped(json{{"stopped", true}, {"ipopt_status", "Restoration Failed!"}}, "ipopt_status"));
  EXPECT_FALSE(solve_was_stopped(json{{"stopped", false}, {"ipopt_status", "Stopped by the user."}}, "ipopt_status"));
  EXPECT_FALSE(solve_was_stopped(nullptr, "ipopt_status"));
  for (const char* stop : {"Stopped by the user.", "Stopped: wall-clock budget of 2400 s reached.",
                           "Maximum Number of Iterations Exceeded.", "Maximum CPU time exceeded."})
    EXPECT_TRUE(solve_was_stopped(json{{"message", stop}}, "message")) << stop;
  for (const char* failure : {"Restoration Failed!", "Iterates diverging; problem might be unbounded.",
                              "Error in step computation (regularization becomes too large?)!", ""})
    EXPECT_FALSE(solve_was_stopped(json{{"message", failure}}, "message")) << failure;
  StudyCaseHistory none;
  EXPECT_EQ(study_case_starts(false, false, none), std::vector<S>{S::kCold});
  EXPECT_EQ(study_case_starts(true, true, none), (std::vector<S>{S::kWarm, S::kBaseTrajectory, S::kCold}));
  EXPECT_EQ(study_case_starts(true, false, none), std::vector<S>{S::kCold});
  StudyCaseHistory stopped{true, true, "not converged", "Stopped by the user.", true, {}, ""};
  EXPECT_EQ(study_case_starts(true, true, stopped), (std::vector<S>{S::kResume, S::kWarm, S::kBaseTrajectory, S::kCold}));
  StudyCaseHistory unrecorded{true, false, "", "", false, {}, ""};  // a solve killed before its record was written
  EXPECT_EQ(study_case_starts(false, false, unrecorded), (std::vector<S>{S::kResume, S::kCold}));
  StudyCaseHistory failed{true, true, "not converged", "Restoration Failed!", false, {"warm"}, ""};
  EXPECT_EQ(study_case_starts(true, true, failed), std::vector<S>{S::kCold});
  failed.failed_starts.clear();  // a failed resume of a warm start: warm again, not the iterate
  EXPECT_EQ(study_case_starts(true, true, failed), (std::vector<S>{S::kWarm, S::kBaseTrajectory, S::kCold}));
  // A study whose conditions start cold (condition_start = "cold"): a stopped solve still resumes.
  EXPECT_EQ(study_case_starts(true, true, none, false), std::vector<S>{S::kCold});
  EXPECT_EQ(study_case_starts(true, true, stopped, false), (std::vector<S>{S::kResume, S::kCold}));
}

TEST(GaitStudyRun, BadCommandLinesGetNamedErrors) {
  const fs::path log = test::process_temp_path("footbench_gait_study_bad", ".log");
  const std::string study = std::string(FOOTBENCH_SOURCE_DIR) + "/tests/study/tiny_gait_study.toml";
  EXPECT_EQ(run("gait study " + study + " --cases nominal,nope --report-only", log), 2);
  EXPECT_NE(text(log).find("nope"), std::string::npos) << text(log);
  EXPECT_EQ(run("gait study " + study + " --mesh 1 --report-only", log), 2);
  EXPECT_NE(text(log).find("--mesh"), std::string::npos) << text(log);
  EXPECT_EQ(run("gait study no_such_study --report-only", log), 2);
}

}  // namespace
}  // namespace footbench
