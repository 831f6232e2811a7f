// A whole gait study as one run (footbench gait study; docs/gait-study.md): which cases are solved
// from their own guess (the bases) and which are warm-started from a base's solution (the
// conditions), in what order, and what each case's folder says about it (to resume).
//
// Bases: the study's first case (gait2024: nominal_4seg, which is the study's [defaults]), every
// case another chosen case names as its `base` or as its guess (`guess = "case:X"`), and every
// case on another model file than the first case's or with locked coordinates (sagittal_4seg,
// gait1018, nominal_3seg). The others are conditions of their nearest base: their own `base` if
// they have one (compliant_contact_3seg -> nominal_3seg, insole_running -> running), else the
// case of their `guess = "case:X"`, else the first case. A condition's base is always solved
// (added to the chosen cases), and before it.
//
// A case is done when DIR/<study>/<case>/report.json says converged at the study's mesh; every
// other case (missing, failed, not converged, another mesh) is solved again by a resumed study.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "predict/gait_study.hpp"

namespace footbench {

struct StudyCasePlan {
  std::string name;
  std::string base;  // empty for a base (solved from the case's own guess)
  int stage = 0;     // 0: bases, 1: conditions
};

// The cases to solve, bases first, in the study file's order within a stage. `chosen` empty: all
// cases. InputError("command line", "--cases", ...) for an unknown case.
std::vector<StudyCasePlan> plan_gait_study(const GaitStudy& study, const std::vector<std::string>& chosen);

// What a case's folder holds: "converged", "not converged", "missing" (no report.json),
// "other mesh" (converged at another mesh).
struct StudyCaseState {
  std::string status;
  int mesh_intervals = 0;
  bool stopped = false;   // not converged and stopped (report.json's "stopped"), not failed
  nlohmann::json report;  // report.json (null when missing)
};
StudyCaseState read_case_state(const std::filesystem::path& case_dir, int mesh);
bool case_done(const StudyCaseState& s);

// A report.json's or a record's "stopped" (ocp::SolveResult::stopped): the solve that ended
// unconverged was stopped (a signal, its iteration limit, its time budget), so that its
// .last_iterate resumes it; false for IPOPT's failures ("Restoration Failed!", "Iterates diverging
// ...", ...), from which resuming repeats the failure. A file written before the field existed is
// read from its status text ("Stopped by the user.", "Stopped: wall-clock budget ...", "Maximum
// Number of Iterations Exceeded.", "Maximum CPU time exceeded.").
bool solve_was_stopped(const nlohmann::json& report_or_record, const std::string& status_key);

// How a case's solve is started: its stopped solve resumed (its .last_iterate), warm from its
// base's solution (--warm-start), from its base's gait.mot (data-informed: when the warm start
// does not fit the case's variables), or cold from the case's own guess.
enum class StudyStart { kResume, kWarm, kBaseTrajectory, kCold };
const char* study_start_name(StudyStart s);  // "resume", "warm", "base_trajectory", "cold"

// What the study knows of a case's last attempt (DIR/<study>/records/<case>.json).
struct StudyCaseHistory {
  bool has_last_iterate = false;          // DIR/<study>/<case>.last_iterate exists
  bool recorded = false;                  // a record exists
  std::string status, message;            // the record's ("not converged", IPOPT's status text)
  bool stopped = false;                   // the record's "stopped" (solve_was_stopped)
  std::vector<std::string> failed_starts; // study_start_name of the starts that ended in an IPOPT failure
  std::string first_start;                // how the solve that a resume continues was started
};

// The starts to try, in order. A stopped solve (or one without a record) is resumed first; one that
// ended in an IPOPT failure is not (its iterate is where it failed). A condition whose base is
// solved then starts warm, then from the base's gait.mot, then cold (only cold if its warm start
// failed before); a base, or a condition whose base is not solved, cold. The study tries the next start
// when one is refused (another variable layout), and after an IPOPT failure the next that is not
// the base's gait.mot: so a condition whose warm start fails is solved cold. A study whose
// conditions start cold (warm_conditions false, the study's condition_start) tries neither the
// warm start nor the base's gait.mot.
std::vector<StudyStart> study_case_starts(bool is_condition, bool base_done, const StudyCaseHistory& history,
                                          bool warm_conditions = true);

}  // namespace footbench
