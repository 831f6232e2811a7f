// The report of a whole gait study (footbench gait study; docs/gait-study.md): DIR/<study>/report.md
// and report.json with one row per case (status, start, iterations, time, objective, the
// quantities of gait/gait_metrics.hpp), each walking case against measured walking
// (gait/measured_gait.hpp), and the claims of D'Hondt, De Groote & Afschrift (2024) beside
// footbench's numbers, each with a verdict:
//   "holds"          the same direction (and within the stated tolerance where the paper gives a number);
//   "does not hold"  footbench's numbers say otherwise (a finding, reported with the numbers);
//   "not evaluated"  a case it needs is missing or not converged, or the data for it are not public.
// Tolerances are stated in each claim's row; they are not tuned to the results.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace footbench {

struct StudyCaseRecord {
  std::string name, base;  // base empty for a base case
  std::string start;       // how the solve was started (cold / warm from the base / fallback)
  std::string first_start; // a resumed solve's: how the solve it continues was started (else start)
  std::string status;      // "converged", "not converged", "failed", "not run"
  std::string message;     // why it failed, or the log's last line
  bool stopped = false;    // not converged and stopped by a limit or a signal (resumable), not failed
  bool ran_now = false;    // solved by this run (false: kept from an earlier run)
  double wall_time_s = 0;
  std::string log;         // the case's log file
  // The starts (predict/gait_study_run.hpp study_start_name) that ended in an IPOPT failure, while
  // the case is not converged: a resumed study does not try them again before the others.
  std::vector<std::string> failed_starts;
  nlohmann::json report;   // its report.json (null if none)
  nlohmann::json measured; // compare_with_measured (null if not compared)
};

struct StudyClaim {
  std::string id, claim, paper, footbench, tolerance, verdict;
};

// The claims evaluated on the study's cases (by the gait2024 case names; a claim whose cases the
// study does not have is "not evaluated").
std::vector<StudyClaim> evaluate_paper_claims(const std::vector<StudyCaseRecord>& cases);

nlohmann::json gait_study_json(const std::string& study, int mesh, const std::vector<StudyCaseRecord>& cases,
                               const std::vector<StudyClaim>& claims, double wall_time_s);
std::string gait_study_markdown(const nlohmann::json& report);

}  // namespace footbench
