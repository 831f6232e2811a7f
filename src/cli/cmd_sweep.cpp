// footbench sweep plan STUDY.toml --out DIR [--force]
// footbench sweep run DIR [--workers N] [--threads T]
// footbench sweep task DIR --index I [--threads T]
// footbench sweep slurm DIR [--dry-run] [--partition P] [--time HH:MM:SS] [--cpus-per-task N]
//                           [--max-running K] [--sbatch-arg ARG ...]
// footbench sweep collect DIR [--no-figure]
// footbench sweep resume DIR [--local | --slurm] [--workers N] [--threads T] [slurm options]
// Studies of many tasks, on this machine or as a SLURM job array (docs/sweep.md, src/sweep/).
// Exit status (cli/exit_status.hpp): 0 every task done; 3 finished, but tasks are missing, failed
// or incomplete (listed at the end, with reasons); 2 bad input; 1 internal error.
#include <filesystem>
#include <iostream>
#include <thread>

#include "cli/commands.hpp"
#include "cli/exit_status.hpp"
#include "cli/option_checks.hpp"
#include "io/input_error.hpp"
#include "sweep/collect.hpp"
#include "sweep/plan.hpp"
#include "sweep/process.hpp"
#include "sweep/slurm.hpp"
#include "sweep/study.hpp"
#include "sweep/task.hpp"

namespace footbench::cli {
namespace {

namespace fs = std::filesystem;

void check_sweep_dir(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_regular_file(fs::path(dir) / "plan.json", ec))
    throw InputError("command line", "DIR", dir, "not a sweep folder (no plan.json; make one with `footbench sweep plan`)");
}

// "1 task", "3 tasks".
std::string counted(std::size_t n, const std::string& noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

int default_workers() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

// --workers and --threads: 1 to 4096 (as --threads of the other verbs), 0 the default.
void check_positive(int v, const char* option) {
  if (v < 0 || v > 4096)
    throw InputError("command line", option, std::to_string(v), "must be from 1 to 4096 (0: the default)");
}

// The tasks that are not complete (missing or failed).
std::vector<std::size_t> unfinished_tasks(const fs::path& dir) {
  const sweep::Plan plan = sweep::read_plan(dir);
  std::vector<std::size_t> out;
  for (const sweep::PlannedTask& t : plan.tasks)
    if (!sweep::read_task_status(dir, t.index).complete()) out.push_back(t.index);
  return out;
}

// The verb's outcome (cli/exit_status.hpp): tasks not done are its shortfalls (exit status 3).
VerbOutcome*& sweep_outcome_slot() {
  static VerbOutcome* outcome = nullptr;
  return outcome;
}
void add_problems(const sweep::Collected& c) {
  sweep_outcome_slot()->add(sweep::task_problems(c));
}

// Prints the outcome of a local run; the tasks not done are the verb's shortfalls.
void report_local_run(const fs::path& dir, const sweep::LocalRunSummary& s) {
  std::size_t done = 0, incomplete = 0, failed = 0;
  for (const auto& [i, st] : s.finished) {
    done += st.state == sweep::TaskState::kDone;
    incomplete += st.state == sweep::TaskState::kIncomplete;
    failed += st.state == sweep::TaskState::kFailed;
  }
  std::cout << "ran " << counted(s.finished.size(), "task") << " (done " << done << ", incomplete " << incomplete
            << ", failed " << failed << "), skipped " << s.skipped << (s.skipped == 1 ? " complete one\n" : " complete ones\n");
  const sweep::Collected c = sweep::gather(dir);
  if (!c.all_done()) {
    std::cout << "not done: " << c.incomplete + c.failed + c.missing << " of " << counted(c.plan.tasks.size(), "task") << "\n";
    add_problems(c);
  }
  std::cout << "next: footbench sweep collect " << dir.string() << "\n";
}

struct SlurmFlags {
  sweep::SlurmOptions o;
  void add(CLI::App* cmd) {
    cmd->add_flag("--dry-run", o.dry_run, "write the batch script but do not submit it");
    cmd->add_option("--partition", o.partition, "SLURM partition (default: the cluster's)");
    cmd->add_option("--time", o.time, "time limit per task, HH:MM:SS or D-HH:MM:SS");
    cmd->add_option("--cpus-per-task", o.cpus_per_task, "CPUs per task, also its --threads (default 1)");
    cmd->add_option("--max-running", o.max_running, "at most K array tasks at once (default: no limit)");
    cmd->add_option("--sbatch-arg", o.sbatch_args, "further sbatch option, e.g. --sbatch-arg=--account=lab (repeatable)");
  }
};

void print_submission(const sweep::SlurmSubmission& s, bool dry_run, std::size_t tasks) {
  std::cout << "wrote " << s.script.string() << " (array " << s.array << ", " << tasks << " tasks)\n";
  if (dry_run) std::cout << "dry run: submit with " << s.sbatch_command << "\n";
  else std::cout << "submitted job " << s.job_id << "; when it has finished: footbench sweep collect "
                 << s.script.parent_path().string() << "\n";
}

// sweep plan STUDY --out DIR: the study expanded into tasks.
void add_sweep_plan(CLI::App& verb) {
  struct Options {
    std::string study, out;
    bool force = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = verb.add_subcommand("plan", "expand a study file into tasks (DIR/plan.csv, DIR/tasks/<id>/)");
  cmd->add_option("study", opt->study, "study file (.toml, docs/sweep.md)")->required();
  cmd->add_option("--out", opt->out, "sweep folder to create")->required();
  cmd->add_flag("--force", opt->force, "replace an existing sweep folder as a whole");
  cmd->callback([opt] {
    check_out_folder(opt->out);
    const sweep::Study study = sweep::load_study(opt->study);
    const sweep::Plan plan = sweep::make_plan(study);
    sweep::write_plan(plan, study.text, opt->out, opt->force);
    std::cout << "planned " << counted(plan.tasks.size(), "task") << " (" << sweep::to_string(plan.method) << ", "
              << counted(plan.parameters.size(), "parameter") << ", task: " << plan.task.command << ") in " << opt->out
              << "/: plan.csv, plan.json, tasks/\n"
              << "next: footbench sweep run " << opt->out << "   or   footbench sweep slurm " << opt->out << "\n";
  });
}

// sweep run DIR: the tasks not complete, on this machine.
void add_sweep_run(CLI::App& verb) {
  struct Options {
    std::string dir;
    int workers = 0, threads = 0;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = verb.add_subcommand("run", "run the tasks that are not complete on this machine");
  cmd->add_option("dir", opt->dir, "sweep folder")->required();
  cmd->add_option("--workers", opt->workers, "tasks at once (default: all cores)");
  cmd->add_option("--threads", opt->threads, "cases in parallel inside a task (default: the study's, 1)");
  cmd->callback([opt] {
    check_sweep_dir(opt->dir);
    check_positive(opt->workers, "--workers");
    check_positive(opt->threads, "--threads");
    const auto s = sweep::run_tasks(opt->dir, {}, sweep::current_executable(),
                                    opt->workers > 0 ? opt->workers : default_workers(), opt->threads, std::cout);
    report_local_run(opt->dir, s);
  });
}

// sweep task DIR --index I: one task (what each SLURM array task runs).
void add_sweep_task(CLI::App& verb) {
  struct Options {
    std::string dir;
    long long index = -1;
    int threads = 0;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = verb.add_subcommand("task", "run one task (what each SLURM array task runs)");
  cmd->add_option("dir", opt->dir, "sweep folder")->required();
  cmd->add_option("--index", opt->index, "task index (0-based; the SLURM array index)")->required();
  cmd->add_option("--threads", opt->threads, "cases in parallel inside the task (default: the study's)");
  cmd->callback([opt] {
    check_sweep_dir(opt->dir);
    check_positive(opt->threads, "--threads");
    const std::size_t n = sweep::read_plan(opt->dir).tasks.size();
    if (opt->index < 0 || static_cast<std::size_t>(opt->index) >= n)
      throw InputError("command line", "--index", std::to_string(opt->index),
                       "must be a task index from 0 to " + std::to_string(n - 1));
    const std::size_t i = static_cast<std::size_t>(opt->index);
    std::optional<sweep::TaskAttempt> a = sweep::TaskAttempt::start(opt->dir, i, sweep::current_executable(), opt->threads);
    const sweep::TaskStatus s = a ? a->wait() : sweep::read_task_status(opt->dir, i);
    std::cout << "task " << sweep::task_id(i) << " " << sweep::to_string(s.state) << (a ? "" : " (complete before: skipped)");
    if (!s.reason.empty()) std::cout << ": " << s.reason;
    std::cout << "\n";
    if (s.state != sweep::TaskState::kDone)
      sweep_outcome_slot()->add("task " + sweep::task_id(i), std::string(sweep::to_string(s.state)) +
                                                                 (s.reason.empty() ? "" : ": " + s.reason));
  });
}

// sweep slurm DIR: every task as one SLURM job array.
void add_sweep_slurm(CLI::App& verb) {
  struct Options {
    std::string dir;
    SlurmFlags slurm;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = verb.add_subcommand("slurm", "write DIR/sweep.sbatch (a job array over the tasks) and submit it");
  cmd->add_option("dir", opt->dir, "sweep folder")->required();
  opt->slurm.add(cmd);
  cmd->callback([opt] {
    check_sweep_dir(opt->dir);
    const std::size_t n = sweep::read_plan(opt->dir).tasks.size();
    std::vector<std::size_t> all(n);
    for (std::size_t i = 0; i < n; ++i) all[i] = i;
    const auto s = sweep::submit_array(opt->dir, all, sweep::current_executable(), opt->slurm.o, "sweep.sbatch");
    print_submission(s, opt->slurm.o.dry_run, n);
  });
}

// sweep collect DIR: every task gathered into the tables and the figure.
void add_sweep_collect(CLI::App& verb) {
  struct Options {
    std::string dir;
    bool no_figure = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = verb.add_subcommand("collect", "gather every task into DIR/sweep.csv, DIR/sweep.md and the figure");
  cmd->add_option("dir", opt->dir, "sweep folder")->required();
  cmd->add_flag("--no-figure", opt->no_figure, "skip DIR/sweep.png");
  cmd->callback([opt] {
    check_sweep_dir(opt->dir);
    const sweep::Collected c = sweep::collect(opt->dir, !opt->no_figure);
    std::cout << counted(c.plan.tasks.size(), "task") << ": done " << c.done << ", incomplete " << c.incomplete << ", failed "
              << c.failed << ", missing " << c.missing << "; " << counted(c.result_names.size(), "result") << " per task\nwrote";
    for (const std::string& f : c.files) std::cout << " " << f;
    std::cout << "\n";
    if (!c.all_done()) {
      std::cout << "rerun the tasks not done: footbench sweep resume " << opt->dir << "\n";
      add_problems(c);
    }
  });
}

// sweep resume DIR: the missing and failed tasks again, locally or on SLURM.
void add_sweep_resume(CLI::App& verb) {
  struct Options {
    std::string dir;
    bool local = false, slurm_mode = false;
    int workers = 0, threads = 0;
    SlurmFlags slurm;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = verb.add_subcommand(
      "resume", "rerun only the missing and failed tasks: locally, or as a new SLURM array if the sweep was submitted");
  cmd->add_option("dir", opt->dir, "sweep folder")->required();
  auto* local = cmd->add_flag("--local", opt->local, "run them on this machine");
  auto* slurm = cmd->add_flag("--slurm", opt->slurm_mode, "submit them as a SLURM array");
  local->excludes(slurm);
  cmd->add_option("--workers", opt->workers, "local: tasks at once (default: all cores)");
  cmd->add_option("--threads", opt->threads, "local: cases in parallel inside a task");
  opt->slurm.add(cmd);
  cmd->callback([opt, cmd] {
    check_sweep_dir(opt->dir);
    check_positive(opt->workers, "--workers");
    check_positive(opt->threads, "--threads");
    const sweep::SlurmRecord record = sweep::read_slurm_record(opt->dir);
    const bool use_slurm = opt->slurm_mode || (!opt->local && record.submissions > 0);
    if (use_slurm) {
      const std::vector<std::string> active = sweep::active_jobs(record.job_ids);
      if (!active.empty())
        throw InputError("command line", "sweep resume", opt->dir,
                         "job " + active.front() + " still has tasks queued or running (squeue): wait for it, or scancel it, then resume");
    }
    const std::vector<std::size_t> todo = unfinished_tasks(opt->dir);
    if (todo.empty()) {
      std::cout << "every task is complete: nothing to resume\n";
      const sweep::Collected c = sweep::gather(opt->dir);
      if (!c.all_done()) add_problems(c);
      return;
    }
    std::cout << "resuming " << counted(todo.size(), "task") << ": " << sweep::array_spec(todo) << "\n";
    if (!use_slurm) {
      const auto s = sweep::run_tasks(opt->dir, todo, sweep::current_executable(),
                                      opt->workers > 0 ? opt->workers : default_workers(), opt->threads, std::cout);
      report_local_run(opt->dir, s);
      return;
    }
    // The earlier submission's options, unless given now; a hold belonged to that submission.
    sweep::SlurmOptions o = record.last_options;
    std::erase_if(o.sbatch_args, [](const std::string& a) { return a == "--hold" || a == "-H"; });
    const sweep::SlurmOptions& given = opt->slurm.o;
    o.dry_run = given.dry_run;
    if (cmd->count("--partition")) o.partition = given.partition;
    if (cmd->count("--time")) o.time = given.time;
    if (cmd->count("--cpus-per-task")) o.cpus_per_task = given.cpus_per_task;
    if (cmd->count("--max-running")) o.max_running = given.max_running;
    if (cmd->count("--sbatch-arg")) o.sbatch_args = given.sbatch_args;
    const auto s = sweep::submit_array(opt->dir, todo, sweep::current_executable(), o,
                                       "resume-" + std::to_string(record.submissions) + ".sbatch");
    print_submission(s, o.dry_run, todo.size());
  });
}

}  // namespace

void add_sweep_command(CLI::App& app, VerbOutcome& outcome) {
  sweep_outcome_slot() = &outcome;
  CLI::App* sweep = app.add_subcommand("sweep", "studies of many tasks: plan, run locally or on SLURM, collect");
  sweep->require_subcommand(1);
  add_sweep_plan(*sweep);
  add_sweep_run(*sweep);
  add_sweep_task(*sweep);
  add_sweep_slurm(*sweep);
  add_sweep_collect(*sweep);
  add_sweep_resume(*sweep);
}

}  // namespace footbench::cli
