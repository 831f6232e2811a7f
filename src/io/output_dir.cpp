#include "io/output_dir.hpp"

#include <unistd.h>

#include <fstream>
#include <map>
#include <mutex>
#include <stdexcept>
#include <system_error>

#include "io/input_error.hpp"

namespace footbench {
namespace fs = std::filesystem;

namespace {

fs::path absolute_normal(const fs::path& p) {
  std::error_code ec;
  fs::path a = fs::weakly_canonical(fs::absolute(p), ec);
  if (ec) a = fs::absolute(p).lexically_normal();
  return a;
}

// `inner` is `outer` or lies inside it.
bool is_within(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i) {
    if (o->empty()) continue;  // trailing separator
    if (i == inner.end() || *i != *o) return false;
  }
  return true;
}

std::string quoted(const fs::path& p) { return "\"" + p.string() + "\""; }

// A sibling of `target` that no other process uses: "NAME.TAG-PID".
fs::path sibling(const fs::path& target, const std::string& tag) {
  const fs::path abs = absolute_normal(target);
  return abs.parent_path() / (abs.filename().string() + "." + tag + "-" + std::to_string(::getpid()));
}

bool written_by_footbench(const fs::path& dir) {
  for (const char* f : {OutputDir::kMarker, "manifest.json", "report.json", "validate.json", "fit.json"})
    if (fs::exists(dir / f)) return true;
  return fs::is_empty(dir);
}

// Live staging folders (see remove_live_staging) and the parents each created.
std::mutex& live_mutex() {
  static std::mutex m;
  return m;
}
std::map<fs::path, std::vector<fs::path>>& live_staging() {
  static std::map<fs::path, std::vector<fs::path>> live;
  return live;
}
void register_staging(const fs::path& staging, const std::vector<fs::path>& parents) {
  const std::lock_guard<std::mutex> lock(live_mutex());
  live_staging()[staging] = parents;
}
void unregister_staging(const fs::path& staging) {
  const std::lock_guard<std::mutex> lock(live_mutex());
  live_staging().erase(staging);
}
void remove_with_parents(const fs::path& staging, const std::vector<fs::path>& parents) {
  std::error_code ec;
  fs::remove_all(staging, ec);
  for (const fs::path& p : parents) fs::remove(p, ec);  // only if empty
}

// The missing ancestors of `dir` (deepest first), which create_directories(dir) will make.
std::vector<fs::path> missing_ancestors(const fs::path& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (fs::path p = absolute_normal(dir).parent_path(); !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    out.push_back(p);
    if (p == p.parent_path()) break;
  }
  return out;
}

void make_dir(const fs::path& dir, const fs::path& target, const std::string& option) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError("command line", option, quoted(target), "cannot create " + dir.string() + ": " + ec.message());
}

}  // namespace

void write_output_file(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

void check_not_an_input(const fs::path& target, const std::vector<fs::path>& inputs, const std::string& option) {
  const fs::path t = absolute_normal(target);
  for (const fs::path& in : inputs) {
    if (in.empty()) continue;
    if (is_within(absolute_normal(in), t))
      throw InputError("command line", option, quoted(target),
                       (absolute_normal(in) == t ? "is an input of this run (" : "contains an input of this run (") +
                           in.string() + "): choose another output");
  }
}

void remove_live_staging() {
  const std::lock_guard<std::mutex> lock(live_mutex());
  for (const auto& [staging, parents] : live_staging()) remove_with_parents(staging, parents);
  live_staging().clear();
}

OutputDir::OutputDir(fs::path target, const std::vector<fs::path>& inputs, const std::string& option)
    : target_(std::move(target)) {
  if (target_.empty()) throw InputError("command line", option, "\"\"", "must name a folder");
  check_not_an_input(target_, inputs, option);
  std::error_code ec;
  if (fs::exists(target_, ec)) {
    if (!fs::is_directory(target_))
      throw InputError("command line", option, quoted(target_), "exists and is not a folder");
    if (!written_by_footbench(target_))
      throw InputError("command line", option, quoted(target_),
                       "exists and was not written by footbench (no " + std::string(kMarker) +
                           " in it): remove it or choose another folder");
  }
  staging_ = sibling(target_, "partial");
  fs::remove_all(staging_, ec);
  created_parents_ = missing_ancestors(staging_);
  register_staging(staging_, created_parents_);
  try {
    make_dir(staging_, target_, option);
  } catch (...) {
    unregister_staging(staging_);
    remove_with_parents(staging_, created_parents_);
    throw;
  }
}

OutputDir::~OutputDir() {
  if (committed_) return;
  unregister_staging(staging_);
  remove_with_parents(staging_, created_parents_);
}

void OutputDir::commit() {
  { std::ofstream(staging_ / kMarker) << "written by footbench; replaced as a whole by the next run\n"; }
  const fs::path old = sibling(target_, "old");
  std::error_code ec;
  fs::remove_all(old, ec);
  const bool had_target = fs::exists(target_);
  if (had_target) fs::rename(target_, old);
  fs::rename(staging_, target_);
  committed_ = true;
  unregister_staging(staging_);
  if (had_target) fs::remove_all(old, ec);
}

StagedFiles::StagedFiles(const std::vector<fs::path>& targets, const std::vector<fs::path>& inputs,
                         const std::string& option)
    : targets_(targets) {
  if (targets_.empty()) throw std::logic_error("StagedFiles: no targets");
  const fs::path dir = absolute_normal(targets_.front()).parent_path();
  for (const fs::path& t : targets_) {
    check_not_an_input(t, inputs, option);
    if (absolute_normal(t).parent_path() != dir) throw std::logic_error("StagedFiles: targets in different folders");
    if (fs::is_directory(t)) throw InputError("command line", option, quoted(t), "is a folder, not a file");
  }
  make_dir(dir, targets_.front(), option);
  std::string hidden = ".";  // (not "." + name: a false -Wrestrict of GCC 12)
  hidden += targets_.front().filename().string();
  staging_ = sibling(dir / hidden, "partial");
  std::error_code ec;
  fs::remove_all(staging_, ec);
  register_staging(staging_, {});
  make_dir(staging_, targets_.front(), option);
}

StagedFiles::~StagedFiles() {
  unregister_staging(staging_);
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void StagedFiles::commit() {
  for (const fs::path& t : targets_) fs::rename(staging_ / t.filename(), t);
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

}  // namespace footbench
