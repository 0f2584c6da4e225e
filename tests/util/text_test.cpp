#include "util/text.h"

#include <gtest/gtest.h>

namespace cf {
namespace {

TEST(Text, TrimRemovesAsciiSpaceAtBothEnds) {
  EXPECT_EQ(trim("  a b\t\n"), "a b");
  EXPECT_EQ(trim("\v\f\r x"), "x");
  EXPECT_EQ(trim(""), "");
  EXPECT_EQ(trim(" \n "), "");
  EXPECT_EQ(trim("ab"), "ab");
  // Not space: a no-break space's UTF-8 bytes stay.
  EXPECT_EQ(trim("\xc2\xa0x"), "\xc2\xa0x");
}

TEST(Text, BlankAndLowercase) {
  EXPECT_TRUE(is_blank(""));
  EXPECT_TRUE(is_blank(" \t\r\n"));
  EXPECT_FALSE(is_blank(" x "));
  EXPECT_EQ(lowercase(".SVG"), ".svg");
  EXPECT_EQ(lowercase("Mixed-Case_09"), "mixed-case_09");
  EXPECT_EQ(lowercase("\xc3\x89"), "\xc3\x89");  // only ASCII letters change
}

TEST(Text, ShortListNamesTheFirstFewAndCountsTheRest) {
  EXPECT_EQ(short_list({}), "");
  EXPECT_EQ(short_list({"a"}), "a");
  EXPECT_EQ(short_list({"a", "b", "c"}, 3), "a, b, c");
  EXPECT_EQ(short_list({"a", "b", "c", "d"}, 2), "a, b and 2 more");
  EXPECT_EQ(short_list({"1", "2", "3", "4", "5", "6", "7"}), "1, 2, 3, 4, 5 and 2 more");
}

TEST(Text, IndexRangesJoinsRunsInOrder) {
  EXPECT_EQ(index_ranges({}), "");
  EXPECT_EQ(index_ranges({7}), "7");
  EXPECT_EQ(index_ranges({56, 54, 55, 67, 69, 70, 55}), "54-56, 67, 69-70");
  EXPECT_EQ(index_ranges({0, 1, 2, 30}, ","), "0-2,30");
}

TEST(Text, LineAtCountsTheNewlinesBeforeTheOffset) {
  const std::string t = "a\nbc\n\nd";
  EXPECT_EQ(line_at(t, 0), 1);
  EXPECT_EQ(line_at(t, 1), 1);  // the newline itself is on its line
  EXPECT_EQ(line_at(t, 2), 2);
  EXPECT_EQ(line_at(t, 5), 3);
  EXPECT_EQ(line_at(t, 6), 4);
  EXPECT_EQ(line_at(t, 1000), 4);  // past the end: the last line
  EXPECT_EQ(line_at("", 0), 1);
}

}  // namespace
}  // namespace cf
