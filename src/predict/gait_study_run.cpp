#include "predict/gait_study_run.hpp"

#include <algorithm>
#include <fstream>
#include <set>

#include "io/input_error.hpp"

namespace footbench {

std::vector<StudyCasePlan> plan_gait_study(const GaitStudy& study, const std::vector<std::string>& chosen) {
  std::set<std::string> want;
  for (const std::string& c : chosen) {
    if (!study.cases.count(c)) {
      std::string known;
      for (const std::string& n : study.case_names) known += (known.empty() ? "" : ", ") + n;
      throw InputError("command line", "--cases", c, "is no case of study " + study.name + " (" + known + ")");
    }
    want.insert(c);
  }
  if (want.empty()) want.insert(study.case_names.begin(), study.case_names.end());
  const std::string& root = study.case_names.front();
  const GaitCase& root_case = study.cases.at(root);
  // The base a case is a condition of, or "" if it is a base itself.
  const auto named_base = [&](const GaitCase& c) -> std::string {
    if (!c.bases.empty()) return c.bases.front();
    if (c.guess.kind == GuessKind::kCase) return c.guess.case_name;
    return "";
  };
  // Bases by the rules of the header; a condition's base joins the chosen cases.
  std::set<std::string> bases{root};
  bool grew = true;
  while (grew) {
    grew = false;
    for (const std::string& n : std::set<std::string>(want)) {
      const GaitCase& c = study.cases.at(n);
      const std::string b = named_base(c);
      if (!b.empty() && !bases.count(b)) bases.insert(b), grew = true;
      if (!b.empty() && !want.count(b)) want.insert(b), grew = true;
    }
  }
  for (const std::string& n : want) {
    const GaitCase& c = study.cases.at(n);
    if (named_base(c).empty() && (c.model_file != root_case.model_file || !c.lock.empty())) bases.insert(n);
  }
  // A condition without a named base is one of the first case's, which then joins the chosen too.
  for (const std::string& n : std::set<std::string>(want))
    if (!bases.count(n) && named_base(study.cases.at(n)).empty()) want.insert(root);
  std::vector<StudyCasePlan> plan;
  for (int stage = 0; stage < 2; ++stage)
    for (const std::string& n : study.case_names) {
      if (!want.count(n) || (stage == 0) != static_cast<bool>(bases.count(n))) continue;
      StudyCasePlan p;
      p.name = n;
      p.stage = stage;
      if (stage == 1) {
        const std::string b = named_base(study.cases.at(n));
        p.base = b.empty() ? root : b;
      }
      plan.push_back(p);
    }
  return plan;
}

StudyCaseState read_case_state(const std::filesystem::path& dir, int mesh) {
  StudyCaseState s;
  s.status = "missing";
  std::ifstream in(dir / "report.json");
  if (!in) return s;
  try {
    s.report = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    s.status = "missing";  // a damaged report: solved again
    s.report = nullptr;
    return s;
  }
  s.mesh_intervals = s.report.value("mesh_intervals", 0);
  const bool converged = s.report.value("converged", false);
  s.status = !converged ? "not converged" : s.mesh_intervals != mesh ? "other mesh" : "converged";
  s.stopped = !converged && solve_was_stopped(s.report, "ipopt_status");
  return s;
}

bool case_done(const StudyCaseState& s) { return s.status == "converged"; }

bool solve_was_stopped(const nlohmann::json& j, const std::string& status_key) {
  if (!j.is_object()) return false;
  if (j.contains("stopped") && j["stopped"].is_boolean()) return j["stopped"].get<bool>();
  const std::string text = j.value(status_key, std::string());
  for (const char* stop : {"Stopped", "Maximum Number of Iterations Exceeded", "Maximum CPU time exceeded"})
    if (text.rfind(stop, 0) == 0) return true;
  return false;
}

const char* study_start_name(StudyStart s) {
  switch (s) {
    case StudyStart::kResume: return "resume";
    case StudyStart::kWarm: return "warm";
    case StudyStart::kBaseTrajectory: return "base_trajectory";
    case StudyStart::kCold: return "cold";
  }
  return "cold";
}

std::vector<StudyStart> study_case_starts(bool is_condition, bool base_done, const StudyCaseHistory& h,
                                          bool warm_conditions) {
  std::vector<StudyStart> starts;
  const bool failed_before = h.recorded && h.status == "not converged" && !h.stopped;
  if (h.has_last_iterate && !failed_before) starts.push_back(StudyStart::kResume);
  const auto failed = [&](StudyStart s) {
    return std::find(h.failed_starts.begin(), h.failed_starts.end(), study_start_name(s)) != h.failed_starts.end();
  };
  if (is_condition && base_done && warm_conditions) {
    if (!failed(StudyStart::kWarm)) {
      starts.push_back(StudyStart::kWarm);
      starts.push_back(StudyStart::kBaseTrajectory);  // tried only when the warm start is refused
    }
  }
  starts.push_back(StudyStart::kCold);
  return starts;
}

}  // namespace footbench
