// excerpt(): values quoted in error messages are escaped and cut, never raw binary or 1 MB.
#include "core/excerpt.h"

#include <gtest/gtest.h>

#include <string>

namespace tgf {
namespace {

TEST(Excerpt, PrintableTextIsKept) {
  EXPECT_EQ(excerpt("KLM123 FL350"), "KLM123 FL350");
  EXPECT_EQ(excerpt(""), "");
}

TEST(Excerpt, ControlBytesBinaryAndBackslashAreEscaped) {
  EXPECT_EQ(excerpt(std::string("a\0b", 3)), "a\\x00b");
  EXPECT_EQ(excerpt("tab\there\n"), "tab\\x09here\\x0a");
  EXPECT_EQ(excerpt("\xff\xfe"), "\\xff\\xfe");
  EXPECT_EQ(excerpt("c:\\x"), "c:\\\\x");
  // UTF-8 is escaped byte by byte: a terminal never receives a partial sequence.
  EXPECT_EQ(excerpt("\xc3\xa9"), "\\xc3\\xa9");
}

TEST(Excerpt, LongValuesAreCutWithTheirSize) {
  const std::string big(1 << 20, 'x');
  const std::string e = excerpt(big);
  EXPECT_EQ(e, std::string(kExcerptChars, 'x') + "... (1048576 bytes)");
  EXPECT_EQ(excerpt("abcdef", 3), "abc... (6 bytes)");
  EXPECT_EQ(excerpt("abc", 3), "abc");
  // An escape may take the excerpt a few characters past the limit, never mid-escape.
  EXPECT_EQ(excerpt(std::string("ab\x01" "cd"), 3), "ab\\x01... (5 bytes)");
}

}  // namespace
}  // namespace tgf
