// util/toml_string.hpp: the one TOML basic-string escaper, against hand-written literals and
// read back by toml++ (an independent TOML 1.0 parser).
#include "util/toml_string.hpp"

#include <gtest/gtest.h>

#include <string>

#include <toml++/toml.h>

namespace footbench {
namespace {

TEST(UtilTomlString, PlainTextIsQuoted) {
  EXPECT_EQ(quote("calcaneus"), "\"calcaneus\"");
  EXPECT_EQ(quote(""), "\"\"");
  EXPECT_EQ(quote("a b'c"), "\"a b'c\"");
}

TEST(UtilTomlString, ShortEscapes) {
  EXPECT_EQ(quote("a\"b"), R"("a\"b")");
  EXPECT_EQ(quote("a\\b"), R"("a\\b")");
  EXPECT_EQ(quote("a\nb\tc\rd"), R"("a\nb\tc\rd")");
}

TEST(UtilTomlString, ControlCharactersAsUnicodeEscapes) {
  EXPECT_EQ(quote(std::string_view("\0", 1)), R"("\u0000")");
  EXPECT_EQ(quote("\x01\x08\x0b\x0c\x1b\x1f"), R"("\u0001\u0008\u000B\u000C\u001B\u001F")");
}

// TOML 1.0 (basic strings): U+007F (DEL) is a control character that must be escaped.
TEST(UtilTomlString, DeleteIsEscaped) {
  EXPECT_EQ(quote("\x7f"), R"("\u007F")");
  EXPECT_EQ(quote("a\x7f" "b"), R"("a\u007Fb")");
  // Unescaped, toml++ refuses it.
  EXPECT_THROW(toml::parse("v = \"\x7f\""), toml::parse_error);
}

TEST(UtilTomlString, Utf8IsKept) {
  EXPECT_EQ(quote("Gefen \xc3\xa9 \xe2\x80\x93"), "\"Gefen \xc3\xa9 \xe2\x80\x93\"");
}

TEST(UtilTomlString, TomlReadsBackTheSameString) {
  std::string every_ascii;
  for (int c = 0; c < 128; ++c) every_ascii += static_cast<char>(c);
  for (const std::string& s : {every_ascii, std::string("a\x7f"), std::string("\xc3\xa9\"\\")}) {
    const toml::table doc = toml::parse("v = " + quote(s));
    ASSERT_TRUE(doc["v"].is_string());
    EXPECT_EQ(doc["v"].value<std::string>().value(), s);
  }
}

}  // namespace
}  // namespace footbench
