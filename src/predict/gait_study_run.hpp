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
  nlohmann::json report;  // report.json (null when missing)
};
StudyCaseState read_case_state(const std::filesystem::path& case_dir, int mesh);
bool case_done(const StudyCaseState& s);

}  // namespace footbench
