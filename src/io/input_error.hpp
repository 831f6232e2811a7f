// Errors in user input (model, experiment, reference, law files and command-line values).
// Every message names the file, the key and the value, and the rule that was broken.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace footbench {

class InputError : public std::runtime_error {
 public:
  // "FILE: KEY = VALUE: RULE", e.g. "model.toml: body[2].mass = -1: must be > 0". The VALUE is
  // kept to one line (short_value): an input of megabytes is never echoed whole.
  InputError(const std::string& file, const std::string& key, const std::string& value,
             const std::string& rule)
      : std::runtime_error(format(file, short_value(key, kMaxKeyChars), short_value(value), rule)),
        file_(file), key_(short_value(key, kMaxKeyChars)), value_(short_value(value)), rule_(rule) {}

  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }
  const std::string& value() const { return value_; }
  const std::string& rule() const { return rule_; }

  // The value as a message shows it: its first line, at most kMaxValueChars bytes (cut at a
  // character boundary of UTF-8), followed by "..." when anything was left out. A key path,
  // which can hold names from the input ("cases.NAME.speed"), is cut the same way, longer.
  static constexpr std::size_t kMaxValueChars = 60, kMaxKeyChars = 400;
  static std::string short_value(const std::string& value, std::size_t max_chars = kMaxValueChars) {
    std::size_t end = value.find_first_of("\r\n");
    bool cut = end != std::string::npos;
    if (!cut) end = value.size();
    if (end > max_chars) {
      end = max_chars;
      // Back to the start of a character: UTF-8 continuation bytes are 10xxxxxx.
      while (end > 0 && (static_cast<unsigned char>(value[end]) & 0xC0) == 0x80) --end;
      cut = true;
    }
    return cut ? value.substr(0, end) + "..." : value;
  }

  static std::string format(const std::string& file, const std::string& key,
                            const std::string& value, const std::string& rule) {
    std::ostringstream s;
    s << (file.empty() ? "<input>" : file) << ": " << key;
    if (!value.empty()) s << " = " << value;
    s << ": " << rule;
    return s.str();
  }

 private:
  std::string file_, key_, value_, rule_;
};

// Shortest round-trip text of a number, for messages.
inline std::string to_text(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

}  // namespace footbench
