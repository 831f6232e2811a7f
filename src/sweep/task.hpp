// Running one task, locally or as a SLURM array task, and reading its state back.
//
// A task is its footbench command (sweep/task_kinds.hpp) run as a child process of the same
// footbench executable, not a call into the library inside this process, because
//   * a task that crashes, aborts, hangs or exhausts memory is that task's failure, never the
//     sweep's: the other tasks and the bookkeeping go on;
//   * the task is exactly the command a user can run by hand (task.json holds its command line)
//     and its outcome is that command's exit status (0 ok, 3 finished with failures, 2 bad input,
//     1 internal error), so a sweep result is by construction the result `footbench run` gives;
//   * a SLURM array task, `scancel` or a time limit kills a process; a process is the unit that
//     can be killed and cleaned up after;
//   * a long gait solve (hours, its own solver state) fits the same mould.
// The cost, one process start and one model read per task (a few ms), is small beside a solve.
//
// Files of task <id> (DIR/tasks/<id>/):
//   task.json        the manifest (written by plan)
//   out/             the command's output folder, complete
//   result.json      the task's outcome (state, exit status, reason, key results), written last
//   log.txt          what the command printed (stdout and stderr) on its last attempt
// The command writes into out.tmp-<host>-<pid>/; only when it has finished is that folder renamed
// to out/ and then result.json written (under a temporary name, renamed): a task killed at any
// moment leaves no result.json, so it counts as missing and is run again.
//
// States: done (exit 0, every point converged, every comparison made), incomplete (finished but
// some load points failed or comparisons could not be made: the results that exist are kept and
// the reasons listed), failed (no results: the exit status and the command's last message),
// missing (never finished). Done and incomplete tasks are complete (skipped when run again; a
// rerun of a deterministic solve would give the same); failed and missing ones are rerun.
#pragma once

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "sweep/process.hpp"

namespace footbench::sweep {

inline constexpr const char* kResultFormat = "footbench-sweep-result-1";

enum class TaskState { kMissing, kDone, kIncomplete, kFailed };
const char* to_string(TaskState s);

struct TaskStatus {
  TaskState state = TaskState::kMissing;
  std::string reason;                 // failed: why; incomplete: the problems joined
  std::vector<std::string> problems;  // incomplete: each failed point or comparison
  std::vector<std::pair<std::string, double>> results;  // key results (NaN where not computed)
  int exit_status = -1;
  double wall_time_s = 0;
  std::string host;
  bool complete() const { return state == TaskState::kDone || state == TaskState::kIncomplete; }
};

// The state of task `index` of the sweep in `dir` (missing when result.json is absent).
TaskStatus read_task_status(const std::filesystem::path& dir, std::size_t index);

// One attempt at a task. start() returns nothing when the task is complete already (skipped).
class TaskAttempt {
 public:
  // threads: cases in parallel inside the command (0: the study's). `exe`: footbench.
  static std::optional<TaskAttempt> start(const std::filesystem::path& dir, std::size_t index,
                                          const std::filesystem::path& exe, int threads);
  // Non-blocking: the outcome once the command has finished (files then in place).
  std::optional<TaskStatus> poll();
  TaskStatus wait();
  std::size_t index() const { return index_; }

 private:
  TaskAttempt(std::filesystem::path dir, std::size_t index, std::filesystem::path tmp, ChildProcess child,
              double started);
  TaskStatus finish(const ExitInfo& exit);
  std::filesystem::path dir_;
  std::size_t index_;
  std::filesystem::path tmp_;
  ChildProcess child_;
  double started_;
};

struct LocalRunSummary {
  std::size_t skipped = 0;  // complete before
  std::vector<std::pair<std::size_t, TaskStatus>> finished;  // in the order they finished
};

// Runs the given tasks (every task if `indices` is empty) with up to `workers` at once; a line
// per finished task goes to `progress`.
LocalRunSummary run_tasks(const std::filesystem::path& dir, const std::vector<std::size_t>& indices,
                          const std::filesystem::path& exe, int workers, int threads,
                          std::ostream& progress);

}  // namespace footbench::sweep
