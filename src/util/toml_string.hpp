// A string as a TOML 1.0 basic string literal, for model files and messages.
#pragma once

#include <string>
#include <string_view>

namespace footbench {

// `s` in double quotes with the escapes TOML 1.0 requires in a basic string: \" \\ \n \t \r, and
// \uXXXX (upper-case hex) for the other control characters U+0000-U+001F and U+007F (DEL):
// "calcaneus" -> "\"calcaneus\"", "a\x7f" -> "\"a\\u007F\"". Other bytes (UTF-8 text) are kept.
std::string quote(std::string_view s);

}  // namespace footbench
