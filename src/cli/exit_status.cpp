#include "cli/exit_status.hpp"

#include <exception>
#include <new>
#include <ostream>

#include "io/input_error.hpp"
#include "io/toml_reader.hpp"

namespace footbench::cli {
namespace {

int code(ExitStatus s) { return static_cast<int>(s); }

// The first argument that is not an option names the verb (and, for a verb with verbs of its own
// such as `plot`, the next one names its verb): refuse an unknown one by name. CLI11 alone would
// say "A subcommand is required" or "arguments were not expected".
void check_verb(const CLI::App& app, const std::string& path, int first, int argc,
                const char* const* argv) {
  for (int i = first; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.empty() || a[0] == '-') continue;
    std::string verbs;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
      if (sub->check_name(a)) {
        if (!sub->get_subcommands([](const CLI::App*) { return true; }).empty())
          check_verb(*sub, path + " " + a, i + 1, argc, argv);
        return;
      }
      verbs += (verbs.empty() ? "" : ", ") + sub->get_name();
    }
    throw InputError("command line", "verb", quote(path + " " + a),
                     "unknown verb (verbs of " + path + ": " + verbs + ")");
  }
}

// Well-formed UTF-8 (no overlong forms, surrogates or code points above U+10FFFF).
bool is_utf8(const std::string& s) {
  const auto* p = reinterpret_cast<const unsigned char*>(s.data());
  const std::size_t n = s.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned c = p[i];
    std::size_t len;
    unsigned cp;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xE0) == 0xC0) {
      len = 2, cp = c & 0x1F;
    } else if ((c & 0xF0) == 0xE0) {
      len = 3, cp = c & 0x0F;
    } else if ((c & 0xF8) == 0xF0) {
      len = 4, cp = c & 0x07;
    } else {
      return false;
    }
    if (i + len > n) return false;
    for (std::size_t k = 1; k < len; ++k) {
      if ((p[i + k] & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (p[i + k] & 0x3F);
    }
    const unsigned min = len == 2 ? 0x80 : len == 3 ? 0x800 : 0x10000;
    if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
    i += len;
  }
  return true;
}

// Every argument is text: file names, keys and values end up in JSON reports and messages.
void check_arguments(int argc, const char* const* argv) {
  for (int i = 1; i < argc; ++i)
    if (!is_utf8(argv[i]))
      throw InputError("command line", "argument " + std::to_string(i), "", "is not valid UTF-8");
}

}  // namespace

std::string shortfalls_text(const Shortfalls& s) {
  if (s.empty()) return "";
  std::string t = "incomplete: " + std::to_string(s.size()) + (s.size() == 1 ? " result" : " results") +
                  " missing (exit status 3):\n";
  for (const Shortfall& f : s) t += "  - " + f.item + ": " + f.reason + "\n";
  return t;
}

int run_command_line(CLI::App& app, int argc, const char* const* argv, const VerbOutcome& outcome,
                     std::ostream& out, std::ostream& err) {
  try {
    check_arguments(argc, argv);
    check_verb(app, "footbench", 1, argc, argv);
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help
    return app.exit(e, out, err);
  } catch (const CLI::ParseError& e) {
    // CLI11's message holds the value it could not take: at most a line of it.
    err << "footbench: error: command line: " << InputError::short_value(e.what(), 300) << "\n"
        << "Run with --help for more information.\n";
    return code(ExitStatus::kBadInput);
  } catch (const InputError& e) {
    err << "footbench: error: " << e.what() << "\n";
    return code(ExitStatus::kBadInput);
  } catch (const std::bad_alloc&) {
    err << "footbench: internal error: out of memory\n";
    return code(ExitStatus::kInternalError);
  } catch (const std::exception& e) {
    err << "footbench: internal error: " << InputError::short_value(e.what(), 300) << "\n";
    return code(ExitStatus::kInternalError);
  } catch (...) {
    err << "footbench: internal error: unknown exception\n";
    return code(ExitStatus::kInternalError);
  }
  out << shortfalls_text(outcome.shortfalls());
  out.flush();
  if (outcome.status() == ExitStatus::kIncomplete)
    err << "footbench: incomplete: " << outcome.shortfalls().size()
        << (outcome.shortfalls().size() == 1 ? " requested result" : " requested results")
        << " missing (listed at the end of the output)\n";
  return code(outcome.status());
}

}  // namespace footbench::cli
