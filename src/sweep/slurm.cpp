#include "sweep/slurm.hpp"

#include <cctype>
#include <ctime>
#include <fstream>
#include <regex>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "io/input_error.hpp"
#include "sweep/atomic_file.hpp"
#include "sweep/process.hpp"
#include "util/trim.hpp"

namespace footbench::sweep {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kCommandLine = "command line";

// A word in single quotes for bash.
std::string sh_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

json options_json(const SlurmOptions& o) {
  return {{"partition", o.partition}, {"time", o.time}, {"cpus_per_task", o.cpus_per_task},
          {"max_running", o.max_running}, {"sbatch_args", o.sbatch_args}};
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return stamp;
}

}  // namespace

std::string array_spec(const std::vector<std::size_t>& idx) {
  std::string s;
  for (std::size_t i = 0; i < idx.size();) {
    std::size_t j = i;
    while (j + 1 < idx.size() && idx[j + 1] == idx[j] + 1) ++j;
    if (!s.empty()) s += ',';
    s += std::to_string(idx[i]);
    if (j > i) {
      s += '-';
      s += std::to_string(idx[j]);
    }
    i = j + 1;
  }
  return s;
}

void check_slurm_options(const SlurmOptions& o) {
  static const std::regex time_re(R"(^(\d+-)?\d{1,3}:\d{2}:\d{2}$)");
  if (!o.time.empty() && !std::regex_match(o.time, time_re))
    throw InputError(kCommandLine, "--time", o.time, "must be HH:MM:SS or D-HH:MM:SS");
  static const std::regex word_re(R"(^[A-Za-z0-9_.,-]+$)");
  if (!o.partition.empty() && !std::regex_match(o.partition, word_re))
    throw InputError(kCommandLine, "--partition", o.partition, "must be a partition name (letters, digits, _ . , -)");
  if (o.cpus_per_task < 1 || o.cpus_per_task > 1024)
    throw InputError(kCommandLine, "--cpus-per-task", std::to_string(o.cpus_per_task), "must be from 1 to 1024");
  if (o.max_running < 0 || o.max_running > 1000000)
    throw InputError(kCommandLine, "--max-running", std::to_string(o.max_running),
                     "must be from 1 to 1000000 (0: no limit)");
  for (const std::string& a : o.sbatch_args)
    if (!a.starts_with("-") || a.find('\n') != std::string::npos)
      throw InputError(kCommandLine, "--sbatch-arg", a, "must be one sbatch option, e.g. --account=lab");
}

std::string sbatch_script(const fs::path& dir, const std::string& study_name, const std::vector<std::size_t>& indices,
                          const fs::path& exe, const SlurmOptions& o, const std::string& script_name) {
  std::string array = array_spec(indices);
  if (o.max_running > 0) array.append("%").append(std::to_string(o.max_running));
  std::string s = "#!/bin/bash\n";
  s += "# footbench sweep " + study_name + ": " + std::to_string(indices.size()) +
       " tasks as a SLURM job array; the array index is the task index (DIR/tasks/<index>/).\n";
  s += "# Written by `footbench sweep slurm` (docs/sweep.md); submit with: sbatch " + (dir / script_name).string() + "\n";
  s += "#SBATCH --job-name=footbench-" + study_name + "\n";
  s += "#SBATCH --array=" + array + "\n";
  s += "#SBATCH --output=" + (dir / "slurm" / "%A_%a.out").string() + "\n";
  s += "#SBATCH --cpus-per-task=" + std::to_string(o.cpus_per_task) + "\n";
  s += "#SBATCH --ntasks=1\n";
  if (!o.time.empty()) s += "#SBATCH --time=" + o.time + "\n";
  if (!o.partition.empty()) s += "#SBATCH --partition=" + o.partition + "\n";
  for (const std::string& a : o.sbatch_args) s += "#SBATCH " + a + "\n";
  s += "exec " + sh_quote(exe.string()) + " sweep task " + sh_quote(dir.string()) +
       " --index \"$SLURM_ARRAY_TASK_ID\" --threads \"${SLURM_CPUS_PER_TASK:-1}\"\n";
  return s;
}

SlurmSubmission submit_array(const fs::path& dir_in, const std::vector<std::size_t>& indices, const fs::path& exe,
                             const SlurmOptions& o, const std::string& script_name) {
  check_slurm_options(o);
  const fs::path dir = fs::absolute(dir_in).lexically_normal();
  if (!o.dry_run && !on_path("sbatch"))
    throw InputError(kCommandLine, "sweep slurm", dir_in.string(),
                     "sbatch is not on PATH: run this on a SLURM login node (or give --dry-run to write the script only)");
  SlurmSubmission sub;
  sub.script = dir / script_name;
  sub.array = array_spec(indices);
  sub.sbatch_command = "sbatch --parsable " + sub.script.string();
  std::string study_name = dir.filename().string();
  {
    std::ifstream in(dir / "plan.json");
    try {
      study_name = json::parse(in).at("study").at("name").get<std::string>();
    } catch (const std::exception&) {
    }
  }
  fs::create_directories(dir / "slurm");
  write_file_atomically(sub.script, sbatch_script(dir, study_name, indices, exe, o, script_name));
  fs::permissions(sub.script, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
  if (o.dry_run) return sub;

  const Captured c = run_captured({"sbatch", "--parsable", sub.script.string()});
  if (!c.started || !c.exit.exited || c.exit.code != 0) {
    std::error_code ec;
    fs::remove(sub.script, ec);
    throw std::runtime_error("sbatch failed (" + (c.started ? c.exit.text() : "not started: " + c.err) + "): " + std::string(trim(c.err)));
  }
  const std::string out(trim(c.out));
  sub.job_id = out.substr(0, out.find(';'));  // "<id>" or "<id>;<cluster>"
  json record = json::object();
  {
    std::ifstream in(dir / "slurm.json");
    if (in) {
      try {
        record = json::parse(in);
      } catch (const std::exception&) {
        record = json::object();
      }
    }
  }
  if (!record.contains("submissions")) record["submissions"] = json::array();
  record["submissions"].push_back({{"job_id", sub.job_id}, {"array", sub.array}, {"script", sub.script.string()},
                                   {"submitted_utc", utc_now()}, {"options", options_json(o)}});
  write_file_atomically(dir / "slurm.json", record.dump(2) + "\n");
  return sub;
}

SlurmRecord read_slurm_record(const fs::path& dir) {
  SlurmRecord r;
  std::ifstream in(dir / "slurm.json");
  if (!in) return r;
  try {
    const json j = json::parse(in);
    for (const json& s : j.at("submissions")) {
      r.job_ids.push_back(s.at("job_id").get<std::string>());
      const json& o = s.at("options");
      r.last_options.partition = o.at("partition").get<std::string>();
      r.last_options.time = o.at("time").get<std::string>();
      r.last_options.cpus_per_task = o.at("cpus_per_task").get<int>();
      r.last_options.max_running = o.at("max_running").get<int>();
      r.last_options.sbatch_args = o.at("sbatch_args").get<std::vector<std::string>>();
      ++r.submissions;
    }
  } catch (const std::exception& e) {
    throw InputError((dir / "slurm.json").string(), "submissions", "", std::string("unreadable (") + e.what() + ")");
  }
  return r;
}

std::vector<std::string> active_jobs(const std::vector<std::string>& job_ids) {
  std::vector<std::string> out;
  if (!on_path("squeue")) return out;
  for (const std::string& id : job_ids) {
    const Captured c = run_captured({"squeue", "-h", "-o", "%i", "-j", id});
    if (c.started && c.exit.exited && c.exit.code == 0 && !trim(c.out).empty()) out.push_back(id);
  }
  return out;
}

}  // namespace footbench::sweep
