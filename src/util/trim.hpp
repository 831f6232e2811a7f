// Text without the ASCII whitespace (space, \t, \n, \v, \f, \r) at either end.
#pragma once

#include <string_view>

namespace footbench {

// A view into `s` (it lives as long as the text it views): "  a b\t" -> "a b"; "" for blank text.
inline std::string_view trim(std::string_view s) {
  constexpr std::string_view kWhitespace = " \t\n\v\f\r";
  const std::size_t b = s.find_first_not_of(kWhitespace);
  if (b == std::string_view::npos) return {};
  return s.substr(b, s.find_last_not_of(kWhitespace) - b + 1);
}

}  // namespace footbench
