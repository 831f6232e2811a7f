// footbench gait study STUDY [--cases A,B,...] [--mesh N] [--out DIR] [--tol X] [--max-iter N]
//   [--max-time S] [--threads N|all] [--report-only] [--slurm [--dry-run] [--partition P] [--time T]
//   [--cpus-per-task N]] [--task I]
// A whole gait study (docs/gait-study.md): the bases first, each from its own guess, then every
// condition, from its own guess when the study file says condition_start = "cold", else
// warm-started from its base's solution (predict/gait_study_run.hpp), each case solved
// by `footbench gait predict` in a child process (log DIR/<study>/logs/<case>.log) with all the
// threads it is given; then DIR/<study>/report.md and report.json (report/gait_study_report.hpp).
// Run again, it solves only what is missing, failed or not converged (a stopped solve resumes
// from its .last_iterate; one that ended in an IPOPT failure does not, predict/gait_study_run.hpp
// study_case_starts). A warm start that the case cannot take (another variable layout: e.g. a
// muscle removed) falls back to the base's gait.mot as a data-informed guess, and one that ends in
// an IPOPT failure to the case's own guess, cold; the record says which start it had.
// --slurm: the same as SLURM job arrays (a base array, then per base an array of its conditions,
// each depending on its base's array task, and a report job after them all); --task I runs the
// plan's I-th case alone (what an array task runs).
// Exit status 0 when every case converged, 3 when one did not or failed (each named), 2 for bad input.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/option_checks.hpp"
#include "gait/measured_gait.hpp"
#include "io/input_error.hpp"
#include "io/output_dir.hpp"
#include "io/storage.hpp"
#include "plot/gait_study_figures.hpp"
#include "predict/gait_study.hpp"
#include "predict/gait_study_run.hpp"
#include "report/gait_study_report.hpp"
#include "report/mesh_comparison.hpp"
#include "sweep/atomic_file.hpp"
#include "sweep/process.hpp"
#include "sweep/slurm.hpp"

namespace footbench::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct StudyRequest {
  std::string study;
  std::vector<std::string> cases;
  int mesh = 50;
  std::string out = "results";
  std::optional<double> tolerance, max_time_s;
  std::optional<int> max_iterations;
  int threads = 0;
  bool report_only = false;
  bool slurm = false;
  sweep::SlurmOptions slurm_options;
  std::optional<int> task;
  std::string mesh_reference;  // a solution of one of the study's cases at another mesh
};

std::string last_line(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  return last;
}

// This executable (a rebuild while the study runs leaves /proc/self/exe "... (deleted)": the new
// file at the same path is run).
std::string footbench_executable() {
  std::string exe = sweep::current_executable().string();
  const std::string deleted = " (deleted)";
  if (exe.size() > deleted.size() && exe.compare(exe.size() - deleted.size(), deleted.size(), deleted) == 0)
    exe.resize(exe.size() - deleted.size());
  return exe;
}

json read_json(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return nullptr;
  try {
    return json::parse(in);
  } catch (const json::exception&) {
    return nullptr;
  }
}

class StudyRun {
 public:
  StudyRun(const StudyRequest& r, const GaitStudy& study)
      : r_(r),
        study_(study),
        dir_(fs::path(r.out) / study.name),
        plan_(plan_gait_study(study, r.cases)),
        all_cases_(plan_gait_study(study, {})) {}

  const std::vector<StudyCasePlan>& plan() const { return plan_; }
  bool planned(const std::string& name) const {
    return std::any_of(plan_.begin(), plan_.end(), [&](const StudyCasePlan& p) { return p.name == name; });
  }
  fs::path dir() const { return dir_; }
  fs::path case_dir(const std::string& name) const { return dir_ / name; }
  fs::path record_file(const std::string& name) const { return dir_ / "records" / (name + ".json"); }
  fs::path log_file(const std::string& name) const { return dir_ / "logs" / (name + ".log"); }

  // Solves one case unless it is done; writes its record.
  void solve(const StudyCasePlan& p, std::ostream& progress) {
    const StudyCaseState before = read_case_state(case_dir(p.name), r_.mesh);
    if (case_done(before)) {
      progress << "gait study: " << p.name << " done (converged at " << r_.mesh << " intervals), kept\n";
      return;
    }
    fs::create_directories(dir_ / "logs");
    fs::create_directories(dir_ / "records");
    const fs::path log = log_file(p.name);
    std::vector<std::string> argv{footbench_executable(), "gait", "predict",
                                  fs::absolute(study_.file).string() + "/" + p.name,
                                  "--mesh", std::to_string(r_.mesh),
                                  "--out", r_.out};
    if (r_.tolerance) argv.insert(argv.end(), {"--tol", json(*r_.tolerance).dump()});
    if (r_.max_iterations) argv.insert(argv.end(), {"--max-iter", std::to_string(*r_.max_iterations)});
    if (r_.max_time_s) argv.insert(argv.end(), {"--max-time", json(*r_.max_time_s).dump()});
    if (r_.threads > 0) argv.insert(argv.end(), {"--threads", std::to_string(r_.threads)});
    const fs::path last_iterate = fs::path(case_dir(p.name).string() + ".last_iterate");
    const json saved = read_json(record_file(p.name));
    StudyCaseHistory history;
    history.has_last_iterate = fs::exists(last_iterate);
    history.recorded = saved.is_object();
    if (history.recorded) {
      history.status = saved.value("status", std::string());
      history.message = saved.value("message", std::string());
      history.stopped = solve_was_stopped(saved, "message");
      if (saved.contains("failed_starts") && saved["failed_starts"].is_array())
        for (const json& f : saved["failed_starts"])
          if (f.is_string()) history.failed_starts.push_back(f.get<std::string>());
      history.first_start = saved.value("first_start", saved.value("start", std::string()));
    }
    const StudyCaseState base = p.base.empty() ? StudyCaseState{} : read_case_state(case_dir(p.base), r_.mesh);
    const bool base_done = !p.base.empty() && case_done(base);
    const std::string own_guess = study_.cases.at(p.name).guess.text();
    struct Start {
      StudyStart kind;
      std::string description;
      std::vector<std::string> args;
    };
    std::vector<Start> starts;
    for (const StudyStart kind : study_case_starts(!p.base.empty(), base_done, history, study_.warm_conditions)) {
      switch (kind) {
        case StudyStart::kResume:
          starts.push_back({kind,
                            "resumed from its stopped solve (" + last_iterate.filename().string() +
                                (history.first_start.empty() ? "" : "; begun " + history.first_start) + ")",
                            {"--guess", last_iterate.string()}});
          break;
        case StudyStart::kWarm:
          starts.push_back({kind, "warm from " + p.base, {"--guess", case_dir(p.base).string(), "--warm-start"}});
          break;
        case StudyStart::kBaseTrajectory:
          starts.push_back({kind, "from " + p.base + "'s gait.mot (data-informed; the warm start did not fit)",
                            {"--guess", even_guess(p.base).string(), "--guess-missing", "default"}});
          break;
        case StudyStart::kCold: {
          std::string why;
          if (!p.base.empty() && !base_done) why = "; base " + p.base + " " + base.status;
          else if (!p.base.empty() && std::find(history.failed_starts.begin(), history.failed_starts.end(), "warm") !=
                                          history.failed_starts.end())
            why = "; its warm start from " + p.base + " failed before";
          else if (!p.base.empty() && !study_.warm_conditions)
            why = "; the study starts its conditions cold";
          // A case whose own guess is another case's solution (guess = "case:X") starts from its x.
          const bool own_is_solution = study_.cases.at(p.name).guess.kind == GuessKind::kCase;
          starts.push_back({kind,
                            own_is_solution ? "from its own guess (" + own_guess + ": that case's solution, x only" + why + ")"
                                            : "cold (own guess: " + own_guess + why + ")",
                            {}});
          break;
        }
      }
    }
    StudyCaseRecord rec;
    rec.name = p.name;
    rec.base = p.base;
    rec.log = log.string();
    rec.ran_now = true;
    const auto t0 = std::chrono::steady_clock::now();
    sweep::ExitInfo exit;
    std::vector<std::string> failed_now;
    std::string after_failure;  // "after <start> ended not converged (<status>)"
    for (std::size_t k = 0; k < starts.size();) {
      std::vector<std::string> a = argv;
      a.insert(a.end(), starts[k].args.begin(), starts[k].args.end());
      {
        std::ofstream l(log, std::ios::app);
        l << "\n== gait study: " << p.name << ", start " << starts[k].description << "\n==";
        for (const std::string& w : a) l << " " << w;
        l << "\n";
      }
      progress << "gait study: " << p.name << " at " << r_.mesh << " intervals, " << starts[k].description << " ...\n"
               << std::flush;
      exit = sweep::ChildProcess::spawn(a, log).wait();
      rec.start = starts[k].description + after_failure;
      rec.first_start = starts[k].kind == StudyStart::kResume && !history.first_start.empty() ? history.first_start
                                                                                               : rec.start;
      // A refused start (exit 2: e.g. an iterate of another layout) tries the next one; one that
      // ended in an IPOPT failure (not a stop) the next that is not the base's gait.mot.
      const bool refused = exit.exited && exit.code == 2;
      const StudyCaseState now = read_case_state(case_dir(p.name), r_.mesh);
      const std::string status = now.report.is_object() ? now.report.value("ipopt_status", std::string()) : "";
      const bool failed = exit.exited && exit.code == 3 && now.status == "not converged" && !now.stopped;
      if (!refused && !failed) break;
      std::size_t next = k + 1;
      if (failed) {
        failed_now.push_back(study_start_name(starts[k].kind));
        while (next < starts.size() && starts[next].kind == StudyStart::kBaseTrajectory) ++next;
      }
      if (next >= starts.size()) break;
      if (failed) {
        after_failure = " after " + starts[k].description + " ended not converged (" + status + ")";
        progress << "gait study: " << p.name << ": that start ended not converged (" << status << "), next\n";
      } else {
        progress << "gait study: " << p.name << ": that start was refused (" << last_line(log) << "), next\n";
      }
      k = next;
    }
    rec.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const StudyCaseState after = read_case_state(case_dir(p.name), r_.mesh);
    if (!case_done(after)) {
      rec.failed_starts = history.failed_starts;
      for (const std::string& f : failed_now)
        if (std::find(rec.failed_starts.begin(), rec.failed_starts.end(), f) == rec.failed_starts.end())
          rec.failed_starts.push_back(f);
    }
    if (exit.exited && exit.code == 0 && case_done(after)) {
      rec.status = "converged";
    } else if (exit.exited && exit.code == 3 && after.status == "not converged") {
      rec.status = "not converged";
      rec.message = after.report.value("ipopt_status", std::string());
      rec.stopped = after.stopped;
    } else {
      rec.status = "failed";
      rec.message = exit.text() + ": " + last_line(log);
    }
    progress << "gait study: " << p.name << ": " << rec.status << (rec.message.empty() ? "" : " (" + rec.message + ")")
             << ", " << static_cast<long>(rec.wall_time_s) << " s\n";
    sweep::write_file_atomically(record_file(p.name), record_json(rec).dump(2) + "\n");
    solved_now_.push_back(p.name);
  }

  // The base's gait.mot on evenly spaced times (its rows may be collocation points; a .mot
  // guess is filtered, which needs even steps), linearly interpolated: DIR/<study>/guesses/.
  fs::path even_guess(const std::string& base) const {
    const StorageTable t = read_storage(case_dir(base) / "gait.mot");
    const Eigen::Index n = t.rows();
    StorageTable e = t;
    const double t0 = t.data(0, 0), t1 = t.data(n - 1, 0);
    for (Eigen::Index k = 0; k < n; ++k) {
      const double x = t0 + (t1 - t0) * static_cast<double>(k) / static_cast<double>(n - 1);
      Eigen::Index i = 0;
      while (i + 2 < n && t.data(i + 1, 0) <= x) ++i;
      const double w = (x - t.data(i, 0)) / (t.data(i + 1, 0) - t.data(i, 0));
      e.data.row(k) = t.data.row(i) + w * (t.data.row(i + 1) - t.data.row(i));
      e.data(k, 0) = x;
    }
    e.description.push_back("gait study: " + base + "'s gait.mot on evenly spaced times (linear interpolation)");
    fs::create_directories(dir_ / "guesses");
    const fs::path file = dir_ / "guesses" / (base + "_even.mot");
    write_storage(file, e);
    return file;
  }

  // Every case of the study as the folders and records say now (a --cases run reports them all; its
  // exit status is that of its own cases).
  std::vector<StudyCaseRecord> records() const {
    std::vector<StudyCaseRecord> out;
    std::optional<MeasuredGait> measured;
    try {
      measured = read_measured_gait(default_measured_gait_dir());
    } catch (const InputError& e) {
      measured_error_ = e.what();
    }
    for (const StudyCasePlan& p : all_cases_) {
      StudyCaseRecord rec;
      rec.name = p.name;
      rec.base = p.base;
      const json saved = read_json(record_file(p.name));
      if (saved.is_object()) {
        rec.start = saved.value("start", std::string());
        rec.status = saved.value("status", std::string());
        rec.message = saved.value("message", std::string());
        rec.wall_time_s = saved.value("wall_time_s", 0.0);
        rec.log = saved.value("log", std::string());
      }
      const StudyCaseState s = read_case_state(case_dir(p.name), r_.mesh);
      rec.report = s.report;
      rec.ran_now = std::find(solved_now_.begin(), solved_now_.end(), p.name) != solved_now_.end();
      if (case_done(s)) rec.status = "converged";
      else if (rec.status.empty() || rec.status == "converged") rec.status = s.status == "missing" ? "not run" : s.status;
      if (rec.start.empty()) rec.start = rec.report.is_object() ? "earlier run: " + rec.report.value("guess", std::string()) : "—";
      const double speed = study_.cases.at(p.name).ocp.speed;
      if (measured && rec.report.is_object() && speed < 2.0 && fs::exists(case_dir(p.name) / "gait.mot")) {
        try {
          rec.measured = compare_with_measured(case_dir(p.name), *measured, rec.report.value("body_mass_kg", 62.0),
                                               rec.report.value("stride_time_s", 0.0));
        } catch (const InputError& e) {
          rec.measured = {{"error", e.what()}};
        }
      }
      out.push_back(rec);
    }
    return out;
  }

  std::string measured_error() const { return measured_error_; }
  const StudyRequest& request() const { return r_; }

  static json record_json(const StudyCaseRecord& r) {
    return {{"case", r.name}, {"base", r.base}, {"start", r.start}, {"first_start", r.first_start},
            {"status", r.status}, {"stopped", r.stopped},
            {"message", r.message}, {"wall_time_s", r.wall_time_s}, {"log", r.log},
            {"failed_starts", r.failed_starts}};
  }

 private:
  const StudyRequest& r_;
  const GaitStudy& study_;
  fs::path dir_;
  std::vector<StudyCasePlan> plan_;       // the chosen cases (--cases) with their bases, solved
  std::vector<StudyCasePlan> all_cases_;  // every case of the study, reported
  mutable std::string measured_error_;
  std::vector<std::string> solved_now_;  // the cases this run solved
};

// --mesh-reference is checked before anything is solved: a converged solution of one of the
// study's cases at a mesh other than the study's.
// A report's "case" ("" when it has none or it is not a string).
std::string case_of(const json& report) {
  const auto it = report.find("case");
  return it != report.end() && it->is_string() ? it->get<std::string>() : std::string();
}

void check_mesh_reference(const std::string& reference, const GaitStudy& study, int mesh) {
  const json other = read_solution_report(reference);
  const std::string name = case_of(other);
  if (study.cases.count(name) == 0)
    throw InputError(reference, "case", name.empty() ? "(none)" : name, "must be a case of study " + study.name);
  const auto converged = other.find("converged");
  if (converged == other.end() || !converged->is_boolean() || !converged->get<bool>())
    throw InputError(reference, "converged", converged == other.end() ? "(none)" : converged->dump(),
                     "must be a converged solution");
  const auto m = other.find("mesh_intervals");
  if (m == other.end() || !m->is_number_integer() || m->get<long long>() == mesh)
    throw InputError(reference, "mesh_intervals", m == other.end() ? "(none)" : m->dump(),
                     "must be a whole number of mesh intervals other than the study's --mesh " +
                         std::to_string(mesh));
}

// The study's solution of the reference's case beside the reference (a solution at another mesh),
// or why they are not compared (the case not converged here).
json mesh_comparison(const std::string& reference, const std::vector<StudyCaseRecord>& recs) {
  const json other = read_solution_report(reference);
  const std::string name = case_of(other);
  for (const StudyCaseRecord& r : recs) {
    if (r.name != name) continue;
    if (r.status != "converged" || !r.report.is_object())
      return {{"case", name}, {"not_compared", "the study's " + name + " is " + r.status}};
    return mesh_comparison_json(compare_meshes(r.report, other, reference));
  }
  return {{"case", name}, {"not_compared", "the study ran no case " + name}};
}

void write_report(const StudyRun& run, const GaitStudy& study, int mesh, double wall, VerbOutcome& outcome,
                  std::ostream& out) {
  std::vector<StudyCaseRecord> recs = run.records();
  for (StudyCaseRecord& r : recs)
    if (r.measured.is_object() && r.measured.contains("error")) r.measured = nullptr;
  const std::vector<StudyClaim> claims = evaluate_paper_claims(recs);
  json report = gait_study_json(study.name, mesh, recs, claims, wall);
  if (!run.request().mesh_reference.empty()) report["mesh_comparison"] = mesh_comparison(run.request().mesh_reference, recs);
  fs::create_directories(run.dir());
  sweep::write_file_atomically(run.dir() / "report.json", report.dump(2) + "\n");
  const std::string md = gait_study_markdown(report);
  sweep::write_file_atomically(run.dir() / "report.md", md);
  out << md << "\nwritten: " << (run.dir() / "report.md").string() << ", " << (run.dir() / "report.json").string()
      << "\n";
  if (!run.measured_error().empty()) out << "not compared with measured walking: " << run.measured_error() << "\n";
  try {
    std::optional<MeasuredGait> measured;
    try {
      measured = read_measured_gait(default_measured_gait_dir());
    } catch (const InputError&) {
    }
    const auto figures = plot::draw_gait_study_figures(run.dir(), measured ? &*measured : nullptr,
                                                       "footbench gait study " + study.name);
    for (const fs::path& f : figures) out << "figure: " << f.string() << "\n";
  } catch (const std::exception& e) {
    outcome.add(study.name + " figures", e.what());
  }
  for (const StudyCaseRecord& r : recs)
    if (r.status != "converged" && run.planned(r.name))
      outcome.add(study.name + "/" + r.name, r.status + (r.message.empty() ? "" : ": " + r.message));
}

// A single-quoted word for bash.
std::string sh(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

void submit_slurm(const StudyRun& run, const StudyRequest& r, const GaitStudy& study, std::ostream& out) {
  sweep::check_slurm_options(r.slurm_options);
  if (!r.slurm_options.dry_run && !sweep::on_path("sbatch"))
    throw InputError("command line", "--slurm", "sbatch", "is not on PATH (--dry-run writes the scripts only)");
  const fs::path dir = run.dir();
  fs::create_directories(dir / "logs");
  const std::string exe = footbench_executable();
  std::string common = " --mesh " + std::to_string(r.mesh) + " --out " + sh(fs::absolute(r.out).string());
  if (!r.cases.empty()) {
    std::string list;
    for (const std::string& c : r.cases) list += (list.empty() ? "" : ",") + c;
    common += " --cases " + sh(list);
  }
  if (r.tolerance) common += " --tol " + json(*r.tolerance).dump();
  if (r.max_iterations) common += " --max-iter " + std::to_string(*r.max_iterations);
  if (r.max_time_s) common += " --max-time " + json(*r.max_time_s).dump();
  const std::string study_arg = sh(fs::absolute(study.file).string());
  const auto script = [&](const std::string& name, const std::string& array, const std::string& body) {
    std::ostringstream s;
    s << "#!/bin/bash\n#SBATCH --job-name=" << study.name << "-" << name << "\n";
    if (!array.empty()) s << "#SBATCH --array=" << array << "\n";
    s << "#SBATCH --cpus-per-task=" << r.slurm_options.cpus_per_task << "\n";
    if (!r.slurm_options.partition.empty()) s << "#SBATCH --partition=" << r.slurm_options.partition << "\n";
    if (!r.slurm_options.time.empty()) s << "#SBATCH --time=" << r.slurm_options.time << "\n";
    for (const std::string& a : r.slurm_options.sbatch_args) s << "#SBATCH " << a << "\n";
    s << "#SBATCH --output=" << (dir / "logs").string() << "/slurm-%A_%a.out\n" << body << "\n";
    const fs::path file = dir / (name + ".sbatch");
    sweep::write_file_atomically(file, s.str());
    return file;
  };
  const auto submit = [&](const fs::path& file, const std::string& dependency) -> std::string {
    std::vector<std::string> argv{"sbatch", "--parsable"};
    if (!dependency.empty()) argv.push_back("--dependency=" + dependency);
    argv.push_back(file.string());
    std::string cmd;
    for (const std::string& a : argv) cmd += (cmd.empty() ? "" : " ") + a;
    out << (r.slurm_options.dry_run ? "would run: " : "") << cmd << "\n";
    if (r.slurm_options.dry_run) return "DRYRUN";
    const sweep::Captured c = sweep::run_captured(argv);
    if (!c.exit.exited || c.exit.code != 0) throw std::runtime_error("sbatch failed: " + c.err + c.out);
    std::string id = c.out.substr(0, c.out.find_first_of(";\n"));
    return id;
  };
  const std::vector<StudyCasePlan>& plan = run.plan();
  std::vector<std::size_t> base_idx;
  for (std::size_t i = 0; i < plan.size(); ++i)
    if (plan[i].stage == 0) base_idx.push_back(i);
  const std::string task_body = exe + " gait study " + study_arg + common +
                                " --threads ${SLURM_CPUS_PER_TASK:-1} --task $SLURM_ARRAY_TASK_ID";
  json record = {{"study", study.name}, {"jobs", json::array()}};
  std::vector<std::string> all;
  const std::string bases_job = submit(script("bases", sweep::array_spec(base_idx), task_body), "");
  record["jobs"].push_back({{"job", bases_job}, {"array", sweep::array_spec(base_idx)}, {"what", "bases"}});
  all.push_back(bases_job);
  // The position of each base's task in the bases array is its plan index (the array's index).
  for (std::size_t b : base_idx) {
    std::vector<std::size_t> conds;
    for (std::size_t i = 0; i < plan.size(); ++i)
      if (plan[i].stage == 1 && plan[i].base == plan[b].name) conds.push_back(i);
    if (conds.empty()) continue;
    const std::string id = submit(script("conditions-of-" + plan[b].name, sweep::array_spec(conds), task_body),
                                  "afterany:" + bases_job + "_" + std::to_string(b));
    record["jobs"].push_back({{"job", id}, {"array", sweep::array_spec(conds)}, {"what", "conditions of " + plan[b].name},
                              {"after", bases_job + "_" + std::to_string(b)}});
    all.push_back(id);
  }
  std::string dep = "afterany";
  for (const std::string& j : all) dep += ":" + j;
  const std::string report_job = submit(script("report", "", exe + " gait study " + study_arg + common + " --report-only"), dep);
  record["jobs"].push_back({{"job", report_job}, {"what", "report"}, {"after", dep}});
  sweep::write_file_atomically(dir / "slurm.json", record.dump(2) + "\n");
  out << "gait study " << study.name << ": " << plan.size() << " cases as SLURM arrays; the report after them (job "
      << report_job << "); " << (dir / "slurm.json").string() << "\n";
}

}  // namespace

void add_gait_study_command(CLI::App& gait, VerbOutcome& outcome) {
  auto r = std::make_shared<StudyRequest>();
  CLI::App* cmd = gait.add_subcommand(
      "study", "a whole gait study: the base cases, then each condition, cold or warm-started from its base's "
               "solution as the study file says, "
               "a report with the paper's claims (resumes what is missing, failed or not converged)");
  cmd->add_option("study", r->study, "a study name (experiments/<name>.toml) or file, e.g. gait2024")->required();
  cmd->add_option("--cases", r->cases, "only these cases (and their bases), comma separated")->delimiter(',');
  cmd->add_option("--mesh", r->mesh, "mesh intervals of every case (the paper's: 100)")->capture_default_str();
  cmd->add_option("--out", r->out, "output root: writes OUT/<study>/<case>/ and OUT/<study>/report.md")
      ->capture_default_str();
  cmd->add_option("--tol", r->tolerance, "IPOPT tolerance of every case (the case's otherwise)")->check(positive_number());
  cmd->add_option("--max-iter", r->max_iterations, "IPOPT iteration limit of every case");
  cmd->add_option("--max-time", r->max_time_s, "wall-clock budget of each solve [s]")->check(positive_number());
  add_threads_option(cmd, r->threads)->description("threads of each solve: N >= 1 or all (default: all cores)");
  cmd->add_flag("--report-only", r->report_only, "solve nothing: the report from the case folders as they are");
  cmd->add_flag("--slurm", r->slurm, "submit the study as SLURM job arrays instead of running it here");
  cmd->add_flag("--dry-run", r->slurm_options.dry_run, "with --slurm: write the batch scripts, submit nothing");
  cmd->add_option("--partition", r->slurm_options.partition, "with --slurm: the partition");
  cmd->add_option("--time", r->slurm_options.time, "with --slurm: each task's time limit, [D-]HH:MM:SS");
  cmd->add_option("--cpus-per-task", r->slurm_options.cpus_per_task, "with --slurm: cores of each task")
      ->capture_default_str();
  cmd->add_option("--mesh-reference", r->mesh_reference,
                  "a converged solution of one of the study's cases at another mesh (its folder or report.json), "
                  "e.g. nominal_4seg at 100 intervals: the report states how far the study's solution is from it");
  cmd->add_option("--task", r->task, "solve only the plan's case of this index (a SLURM array task)");
  cmd->callback([r, &outcome] {
    if (r->mesh < 2 || r->mesh > 1000)
      throw InputError("command line", "--mesh", std::to_string(r->mesh), "must be from 2 to 1000");
    if (r->max_iterations && *r->max_iterations < 1)
      throw InputError("command line", "--max-iter", std::to_string(*r->max_iterations), "must be >= 1");
    const GaitStudy study = read_gait_study(gait_study_path(r->study));
    if (!r->mesh_reference.empty()) check_mesh_reference(r->mesh_reference, study, r->mesh);
    StudyRun run(*r, study);
    const auto t0 = std::chrono::steady_clock::now();
    if (r->slurm) {
      submit_slurm(run, *r, study, std::cout);
      return;
    }
    if (r->task) {
      if (*r->task < 0 || *r->task >= static_cast<int>(run.plan().size()))
        throw InputError("command line", "--task", std::to_string(*r->task),
                         "must be a plan index from 0 to " + std::to_string(run.plan().size() - 1));
      const StudyCasePlan& p = run.plan()[static_cast<std::size_t>(*r->task)];
      run.solve(p, std::cout);
      const StudyCaseState s = read_case_state(run.case_dir(p.name), r->mesh);
      if (!case_done(s)) outcome.add(study.name + "/" + p.name, s.status);
      return;
    }
    if (!r->report_only) {
      std::cout << "gait study " << study.name << ": " << run.plan().size() << " cases at " << r->mesh
                << " mesh intervals:";
      for (const StudyCasePlan& p : run.plan()) std::cout << " " << p.name << (p.base.empty() ? "" : "<-" + p.base);
      std::cout << "\n";
      for (const StudyCasePlan& p : run.plan()) run.solve(p, std::cout);
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    write_report(run, study, r->mesh, wall, outcome, std::cout);
  });
}

}  // namespace footbench::cli
