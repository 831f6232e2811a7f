#include "sweep/task.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <ctime>
#include <deque>
#include <fstream>
#include <limits>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "io/input_error.hpp"
#include "sweep/atomic_file.hpp"
#include "sweep/plan.hpp"

namespace footbench::sweep {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string host_name() {
  char host[HOST_NAME_MAX + 1] = {};
  if (gethostname(host, sizeof host - 1) != 0) return "";
  return host;
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return stamp;
}

// The last non-empty line of the log that is not the header this file writes.
std::string last_message(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty() && !line.starts_with("# ")) last = line;
  return last;
}

TaskState state_from(const std::string& s) {
  if (s == "done") return TaskState::kDone;
  if (s == "incomplete") return TaskState::kIncomplete;
  if (s == "failed") return TaskState::kFailed;
  return TaskState::kMissing;
}

// Stale attempts: out/ without result.json, out.tmp-* of killed attempts, an old result.json.
void clean(const fs::path& tdir) {
  std::error_code ec;
  fs::remove(tdir / "result.json", ec);
  fs::remove_all(tdir / "out", ec);
  for (const auto& e : fs::directory_iterator(tdir, ec)) {
    const std::string n = e.path().filename().string();
    if (n.starts_with("out.tmp-") || n.starts_with("result.json.tmp-")) fs::remove_all(e.path(), ec);
  }
}

bool same_value(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

// Why the outputs of a complete task can no longer be trusted, or "" when they can: its out/
// folder exists, its command's results read from it again (every file they rely on present,
// complete and finite: sweep/task_kinds.hpp) and equal those result.json recorded.
std::string output_damage(const fs::path& dir, std::size_t index, const TaskStatus& s) {
  const fs::path out = task_dir(dir, index) / "out";
  std::error_code ec;
  if (!fs::is_directory(out, ec)) return out.string() + " is missing";
  try {
    const TaskManifest m = read_task_manifest(dir, index);
    const TaskKind* kind = find_task_kind(m.spec.command);
    if (!kind) return "task.json names no known command";
    const KeyResults r = kind->results(out);
    for (const auto& result : s.results) {
      const std::string& name = result.first;
      const double recorded = result.second;
      const auto it = std::find_if(r.values.begin(), r.values.end(), [&](const auto& v) { return v.first == name; });
      if (it == r.values.end()) return "result " + name + " is no longer in " + out.string();
      if (!same_value(it->second, recorded))
        return "result " + name + " reads " + to_text(it->second) + " from " + out.string() + ", result.json has " +
               to_text(recorded);
    }
    if (r.values.size() != s.results.size())
      return out.string() + " gives " + std::to_string(r.values.size()) + " results, result.json " +
             std::to_string(s.results.size());
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace

const char* to_string(TaskState s) {
  switch (s) {
    case TaskState::kMissing: return "missing";
    case TaskState::kDone: return "done";
    case TaskState::kIncomplete: return "incomplete";
    case TaskState::kFailed: return "failed";
  }
  return "";
}

TaskStatus read_task_status(const fs::path& dir, std::size_t index) {
  TaskStatus s;
  const fs::path file = task_dir(dir, index) / "result.json";
  std::ifstream in(file);
  if (!in) {
    s.reason = "not run, or stopped before it finished";
    return s;
  }
  try {
    const json j = json::parse(in);
    if (j.at("format").get<std::string>() != kResultFormat) throw std::runtime_error("format");
    s.state = state_from(j.at("state").get<std::string>());
    s.reason = j.at("reason").get<std::string>();
    s.problems = j.at("problems").get<std::vector<std::string>>();
    s.exit_status = j.at("exit_status").get<int>();
    s.wall_time_s = j.at("wall_time_s").get<double>();
    s.host = j.at("host").get<std::string>();
    for (const auto& r : j.at("results"))
      s.results.emplace_back(r.at(0).get<std::string>(),
                             r.at(1).is_null() ? std::numeric_limits<double>::quiet_NaN() : r.at(1).get<double>());
  } catch (const std::exception& e) {
    s = TaskStatus{};
    s.reason = file.string() + " unreadable (" + e.what() + ")";
    return s;
  }
  // A complete task is done only while its outputs still are: otherwise it is failed, with the
  // reason, and run again by `sweep resume` / `sweep run`.
  if (s.complete()) {
    const std::string damage = output_damage(dir, index, s);
    if (!damage.empty()) {
      s.state = TaskState::kFailed;
      s.reason = "its outputs changed after it finished: " + damage + " (sweep resume runs it again)";
      s.problems.clear();
      s.results.clear();
    }
  }
  return s;
}

TaskAttempt::TaskAttempt(fs::path dir, std::size_t index, fs::path tmp, ChildProcess child, double started)
    : dir_(std::move(dir)), index_(index), tmp_(std::move(tmp)), child_(child), started_(started) {}

std::optional<TaskAttempt> TaskAttempt::start(const fs::path& dir, std::size_t index, const fs::path& exe,
                                              int threads) {
  const TaskManifest m = read_task_manifest(dir, index);
  if (read_task_status(dir, index).complete()) return std::nullopt;
  const fs::path tdir = task_dir(dir, index);
  clean(tdir);
  const fs::path tmp = temporary_sibling(tdir / "out");
  const TaskKind& kind = *find_task_kind(m.spec.command);
  std::vector<std::string> argv = {exe.string()};
  for (std::string& a : kind.arguments(m.spec, m.edits, threads > 0 ? threads : m.spec.threads, tmp))
    argv.push_back(std::move(a));
  {
    std::ofstream log(tdir / "log.txt", std::ios::trunc);
    log << "# footbench sweep task " << task_id(index) << " on " << host_name() << " at " << utc_now() << ":";
    for (const std::string& a : argv) log << " " << a;
    log << "\n";
  }
  const double t0 = now_s();
  return TaskAttempt(dir, index, tmp, ChildProcess::spawn(argv, tdir / "log.txt"), t0);
}

std::optional<TaskStatus> TaskAttempt::poll() {
  const std::optional<ExitInfo> e = child_.poll();
  if (!e) return std::nullopt;
  return finish(*e);
}

TaskStatus TaskAttempt::wait() { return finish(child_.wait()); }

TaskStatus TaskAttempt::finish(const ExitInfo& exit) {
  const fs::path tdir = task_dir(dir_, index_);
  const TaskManifest m = read_task_manifest(dir_, index_);
  TaskStatus s;
  s.exit_status = exit.exited ? exit.code : 128 + exit.signal;
  s.wall_time_s = now_s() - started_;
  s.host = host_name();
  std::error_code ec;
  const bool finished = exit.exited && (exit.code == 0 || exit.code == 3) && fs::is_directory(tmp_, ec);
  if (finished) {
    try {
      KeyResults r = find_task_kind(m.spec.command)->results(tmp_);
      s.results = std::move(r.values);
      s.problems = std::move(r.problems);
      if (exit.code == 3 && s.problems.empty()) s.problems.push_back("exit status 3: " + last_message(tdir / "log.txt"));
      s.state = s.problems.empty() ? TaskState::kDone : TaskState::kIncomplete;
      for (const std::string& p : s.problems) s.reason += (s.reason.empty() ? "" : "; ") + p;
    } catch (const std::exception& e) {
      s.state = TaskState::kFailed;
      s.reason = std::string("results unreadable: ") + e.what();
    }
  } else {
    s.state = TaskState::kFailed;
    const std::string msg = last_message(tdir / "log.txt");
    s.reason = exit.text() + (msg.empty() ? "" : ": " + msg);
    if (exit.exited && (exit.code == 0 || exit.code == 3)) s.reason += " (no output folder)";
  }
  if (s.complete()) {
    fs::remove_all(tdir / "out", ec);
    fs::rename(tmp_, tdir / "out");
  } else {
    fs::remove_all(tmp_, ec);
  }
  json results = json::array();
  for (const auto& [k, v] : s.results) results.push_back({k, std::isfinite(v) ? json(v) : json(nullptr)});
  const json j = {{"format", kResultFormat}, {"index", index_}, {"id", task_id(index_)},
                  {"state", to_string(s.state)}, {"exit_status", s.exit_status}, {"reason", s.reason},
                  {"problems", s.problems}, {"results", results}, {"wall_time_s", s.wall_time_s},
                  {"host", s.host}, {"finished_utc", utc_now()}};
  write_file_atomically(tdir / "result.json", j.dump(1) + "\n");
  return s;
}

LocalRunSummary run_tasks(const fs::path& dir, const std::vector<std::size_t>& indices_in, const fs::path& exe,
                          int workers, int threads, std::ostream& progress) {
  std::deque<std::size_t> queue(indices_in.begin(), indices_in.end());
  if (indices_in.empty())
    for (std::size_t i = 0; i < read_plan(dir).tasks.size(); ++i) queue.push_back(i);
  const std::size_t total = queue.size();
  LocalRunSummary summary;
  std::vector<TaskAttempt> running;
  while (!queue.empty() || !running.empty()) {
    while (!queue.empty() && static_cast<int>(running.size()) < std::max(workers, 1)) {
      const std::size_t i = queue.front();
      queue.pop_front();
      std::optional<TaskAttempt> a = TaskAttempt::start(dir, i, exe, threads);
      if (a) running.push_back(std::move(*a));
      else ++summary.skipped;
    }
    bool any = false;
    for (std::size_t r = 0; r < running.size();) {
      std::optional<TaskStatus> s = running[r].poll();
      if (!s) {
        ++r;
        continue;
      }
      any = true;
      const std::size_t i = running[r].index();
      std::ostringstream line;
      line << "task " << task_id(i) << " " << to_string(s->state);
      if (!s->reason.empty()) line << ": " << s->reason;
      line.precision(3);
      line << " (" << s->wall_time_s << " s)";
      summary.finished.emplace_back(i, *s);
      progress << "[" << summary.finished.size() + summary.skipped << "/" << total << "] " << line.str() << "\n";
      running.erase(running.begin() + static_cast<std::ptrdiff_t>(r));
    }
    if (!any && !running.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return summary;
}

}  // namespace footbench::sweep
