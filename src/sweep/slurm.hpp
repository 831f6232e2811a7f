// SLURM job arrays for a sweep: DIR/sweep.sbatch (or DIR/resume-<n>.sbatch for a resume), an
// array whose index is the task index, each array task running
//   footbench sweep task DIR --index $SLURM_ARRAY_TASK_ID --threads $SLURM_CPUS_PER_TASK
// and its submission with `sbatch --parsable`. Each submission is recorded in DIR/slurm.json
// (job id, array, options), which `sweep resume` reads to resubmit with the same options and to
// refuse while an earlier array still has tasks queued or running (squeue).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace footbench::sweep {

struct SlurmOptions {
  bool dry_run = false;
  std::string partition;             // --partition (empty: the cluster's default)
  std::string time;                  // --time, [D-]HH:MM:SS (empty: the partition's default)
  int cpus_per_task = 1;             // --cpus-per-task, also the task's --threads
  int max_running = 0;               // array throttle %K (0: none)
  std::vector<std::string> sbatch_args;  // further sbatch options, one per line of #SBATCH
};

struct SlurmSubmission {
  std::filesystem::path script;
  std::string array;   // "0-19", "3,7"
  std::string job_id;  // empty for a dry run
  std::string sbatch_command;
};

// "0-3,7,9-10" for sorted unique indices.
std::string array_spec(const std::vector<std::size_t>& indices);

// Checks the options (InputError naming the option): time format, partition name, numbers.
void check_slurm_options(const SlurmOptions& o);

// The batch script of an array over `indices`.
std::string sbatch_script(const std::filesystem::path& dir, const std::string& study_name,
                          const std::vector<std::size_t>& indices, const std::filesystem::path& exe,
                          const SlurmOptions& o, const std::string& script_name = "sweep.sbatch");

// Writes the script (DIR/<script_name>) and, unless a dry run, submits it and records the job in
// DIR/slurm.json. sbatch missing from PATH: InputError (nothing written); sbatch failing:
// std::runtime_error with its message (the script is removed).
SlurmSubmission submit_array(const std::filesystem::path& dir, const std::vector<std::size_t>& indices,
                             const std::filesystem::path& exe, const SlurmOptions& o,
                             const std::string& script_name);

// Submissions recorded in DIR/slurm.json (empty if none).
struct SlurmRecord {
  std::vector<std::string> job_ids;
  SlurmOptions last_options;
  std::size_t submissions = 0;
};
SlurmRecord read_slurm_record(const std::filesystem::path& dir);

// Job ids among `job_ids` that squeue still lists (queued or running tasks).
std::vector<std::string> active_jobs(const std::vector<std::string>& job_ids);

}  // namespace footbench::sweep
