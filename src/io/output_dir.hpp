// Outputs are written whole or not at all, and never over an input.
//
// OutputDir: a results folder (run, validate, fit). The files are written into a staging folder
// next to the target ("DIR.partial-PID"); commit() renames it into place, so that DIR holds
// either the previous complete output or the new one, never a mix of old and new files, and a
// run that fails (bad input, internal error) leaves nothing behind. An existing DIR is replaced as
// a whole only if footbench wrote it (it holds the marker file `.footbench-output`, or the
// manifest.json / report.json / validate.json / fit.json of an older footbench) or it is empty;
// any other existing folder, and a file, is refused, so that `--out .` or `--out ~` cannot delete
// what footbench did not write. A target that is, or contains, an input file is refused too.
//
// StagedFiles: a few files in a folder (a figure's .png, .svg, .pdf, .gp): written into a staging
// folder, then each renamed over its target; other files in the folder are left alone.
//
// Every refusal is an InputError naming the option and the path, raised before any work starts; a
// refused or failed run also removes the parent folders it created for the target (`--out
// OUT/study/case` leaves no empty OUT/study behind).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace footbench {

// Writes `text` to `file`; std::runtime_error naming the file if it cannot (disk full, ...).
void write_output_file(const std::filesystem::path& file, const std::string& text);

// InputError(option) if `target` is one of `inputs` or a folder that contains one of them.
void check_not_an_input(const std::filesystem::path& target,
                        const std::vector<std::filesystem::path>& inputs, const std::string& option);

class OutputDir {
 public:
  inline static const char* const kMarker = ".footbench-output";

  OutputDir(std::filesystem::path target, const std::vector<std::filesystem::path>& inputs,
            const std::string& option = "--out");
  ~OutputDir();  // not committed: the staging folder is removed
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  const std::filesystem::path& path() const { return staging_; }  // write here
  const std::filesystem::path& target() const { return target_; }
  void commit();  // the staging folder becomes the target (an old target is removed)

 private:
  std::filesystem::path target_, staging_;
  std::vector<std::filesystem::path> created_parents_;  // made for the staging folder, deepest first
  bool committed_ = false;
};

// The staging folders of every OutputDir and StagedFiles alive in this process, removed (with the
// parents they created) by remove_live_staging(): what a verb stopped by SIGINT or SIGTERM calls
// before it exits (cli/stop_signal.hpp), so that a stopped run leaves nothing behind. Thread-safe.
void remove_live_staging();

class StagedFiles {
 public:
  // `targets`: the final paths, all in one folder (created if missing).
  StagedFiles(const std::vector<std::filesystem::path>& targets,
              const std::vector<std::filesystem::path>& inputs, const std::string& option = "--out");
  ~StagedFiles();
  StagedFiles(const StagedFiles&) = delete;
  StagedFiles& operator=(const StagedFiles&) = delete;

  const std::filesystem::path& dir() const { return staging_; }  // write the files here, same names
  // Renames every staged file over its target (InputError-free: the checks were made up front).
  void commit();

 private:
  std::vector<std::filesystem::path> targets_;
  std::filesystem::path staging_;
};

}  // namespace footbench
