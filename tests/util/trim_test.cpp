// util/trim.hpp: the one trim of the project, on hand-written texts.
#include "util/trim.hpp"

#include <gtest/gtest.h>

#include <string>

namespace footbench {
namespace {

TEST(UtilTrim, RemovesAsciiWhitespaceAtBothEnds) {
  EXPECT_EQ(trim("  a b\t"), "a b");
  EXPECT_EQ(trim("\r\n\v\f x \r"), "x");
  EXPECT_EQ(trim("x"), "x");
  EXPECT_EQ(trim("a  b"), "a  b");  // inner whitespace stays
}

TEST(UtilTrim, BlankTextIsEmpty) {
  EXPECT_EQ(trim(""), "");
  EXPECT_EQ(trim(" \t\r\n\v\f"), "");
}

TEST(UtilTrim, KeepsOtherBytes) {
  // NUL, DEL and UTF-8 (U+00A0 no-break space is not ASCII whitespace) stay.
  EXPECT_EQ(trim(std::string_view("\0a\0", 3)), std::string_view("\0a\0", 3));
  EXPECT_EQ(trim(" \x7f "), "\x7f");
  EXPECT_EQ(trim("\xc2\xa0" "a"), "\xc2\xa0" "a");
}

TEST(UtilTrim, IsAViewIntoTheText) {
  const std::string text = "  calcn_r ";
  const std::string_view t = trim(text);
  EXPECT_EQ(t, "calcn_r");
  EXPECT_EQ(t.data(), text.data() + 2);
}

}  // namespace
}  // namespace footbench
