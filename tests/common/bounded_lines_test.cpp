#include "soarsim/common/bounded_lines.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

namespace soarsim {
namespace {

TEST(BoundedLines, ReadsLinesAsGetlineDoesWithinTheBounds) {
  std::istringstream in("first\n\nthird\nlast without newline");
  BoundedLines lines(in, 100, 1000);
  std::string line;
  ASSERT_TRUE(lines.next(line));
  EXPECT_EQ(line, "first");
  ASSERT_TRUE(lines.next(line));
  EXPECT_EQ(line, "");
  ASSERT_TRUE(lines.next(line));
  EXPECT_EQ(line, "third");
  ASSERT_TRUE(lines.next(line));
  EXPECT_EQ(line, "last without newline");
  EXPECT_FALSE(lines.next(line));
  std::istringstream empty("");
  EXPECT_FALSE(BoundedLines(empty, 10, 10).next(line));
}

TEST(BoundedLines, ALineOrAnInputPastItsBoundIsAnError) {
  std::string line;
  std::istringstream exact("12345\n");  // five bytes are allowed, six are not
  EXPECT_TRUE(BoundedLines(exact, 5, 100).next(line));
  std::istringstream long_line("123456\n");
  EXPECT_THROW(BoundedLines(long_line, 5, 100).next(line), LineBoundError);
  std::istringstream many("a\nb\nc\nd\n");  // 8 bytes in all
  BoundedLines lines(many, 5, 7);
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(lines.next(line));
  EXPECT_THROW(lines.next(line), LineBoundError);
}

}  // namespace
}  // namespace soarsim
