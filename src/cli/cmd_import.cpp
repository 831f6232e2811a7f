// footbench import-osim FILE.osim [--settings SETTINGS.toml] [--side r] [--root tibia_r] --out OUT.toml
// Imports the tibia-foot subsystem (default) or, with `[import] subsystem = "whole_body"` in the
// settings, the whole model of an OpenSim 4.x model into the footbench model format
// (io/osim_import.hpp, docs/opensim-import.md). The import report goes to stderr and into the
// output file's header comment. Before anything is written the text is read back and validated
// exactly as `summary` and `run` will read it (model/load_model.hpp): a model that would be
// refused is an error naming the .osim, and nothing is written. The output may not be one of the
// inputs, and it is written to a temporary file next to it and renamed into place.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "io/input_error.hpp"
#include "io/osim_import.hpp"
#include "model/law_defaults.hpp"
#include "model/load_model.hpp"

namespace footbench::cli {

namespace {
namespace fs = std::filesystem;

struct ImportArgs {
  std::string osim;
  OsimImportOptions options;
  ImportArgs() { options.law_defaults = default_law_parameters; }
};

// True when `a` and `b` name the same file (existing files by identity, else by normalised path).
bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
}

void refuse_input_as_output(const ImportArgs& args) {
  const std::string& out = args.options.out_path;
  if (same_file(out, args.osim))
    throw InputError(out, "--out", "", "is the input .osim (" + args.osim + "); choose another file");
  if (!args.options.settings_path.empty() && same_file(out, args.options.settings_path))
    throw InputError(out, "--out", "",
                     "is the settings file (" + args.options.settings_path + "); choose another file");
  std::error_code ec;
  if (fs::is_directory(out, ec)) throw InputError(out, "--out", "", "is a directory");
}

// The text as the model reader sees it: every rule of docs/model-format.md checked.
void validate_import(const std::string& text, const ImportArgs& args) {
  try {
    (void)load_model_from_string(text, args.options.out_path);
  } catch (const InputError& e) {
    throw InputError(args.osim, "import", "",
                     "the imported model would be refused by the model reader, nothing written: " +
                         std::string(e.what()));
  }
}

void write_atomically(const std::string& path, const std::string& text) {
  const fs::path target(path);
  fs::path tmp = target;
  tmp += ".tmp-import";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path, "", "", "cannot write file (" + tmp.string() + ")");
    out << text;
    out.close();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw InputError(path, "", "", "write failed");
    }
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw InputError(path, "", "", "cannot replace the file: " + ec.message());
  }
}
}  // namespace

void add_import_command(CLI::App& app) {
  auto args = std::make_shared<ImportArgs>();
  CLI::App* cmd = app.add_subcommand(
      "import-osim",
      "import an OpenSim 4.x model (.osim): the tibia-foot subsystem, or the whole body with "
      "[import] subsystem = \"whole_body\" in the settings");
  cmd->add_option("file", args->osim, "OpenSim model file (.osim)")->required();
  cmd->add_option("--settings", args->options.settings_path,
                  "settings overlay (TOML) with the settings that are not in the .osim");
  cmd->add_option("--side", args->options.side, "side suffix of the subsystem: r or l")
      ->check(CLI::IsMember({"r", "l"}));
  cmd->add_option("--root", args->options.root, "root body of the subsystem (default tibia_<side>)");
  cmd->add_option("--out", args->options.out_path, "output model file (.toml)")->required();
  cmd->callback([args] {
    refuse_input_as_output(*args);
    ImportReport report;
    const std::string text = import_osim_to_text(args->osim, args->options, &report);
    for (const std::string& c : report.checks) std::cerr << "import-osim: check " << c << "\n";
    for (const std::string& u : report.unsupported) std::cerr << "import-osim: " << u << "\n";
    for (const std::string& n : report.not_imported)
      std::cerr << "import-osim: not imported: " << n << "\n";
    for (const std::string& n : report.notes) std::cerr << "import-osim: note: " << n << "\n";
    int ignored = 0;
    for (const auto& [type, n] : report.ignored) ignored += n;
    if (ignored > 0) std::cerr << "import-osim: " << ignored << " elements outside the subsystem ignored\n";
    validate_import(text, *args);
    write_atomically(args->options.out_path, text);
    std::cerr << "import-osim: wrote " << args->options.out_path << "\n";
  });
}

}  // namespace footbench::cli
