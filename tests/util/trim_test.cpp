// Blanks around a value read from a line go; blanks inside stay.
#include "util/trim.hpp"

#include <gtest/gtest.h>

namespace toptrace {
namespace {

TEST(Trimmed, RemovesSpacesTabsAndLineEndsAtBothEndsOnly) {
  EXPECT_EQ(trimmed("  \tGenuineIntel\r\n"), "GenuineIntel");
  EXPECT_EQ(trimmed("Fig. 3 a\t b"), "Fig. 3 a\t b");
  EXPECT_EQ(trimmed(" \t\r\n "), "");
  EXPECT_EQ(trimmed(""), "");
  EXPECT_EQ(trimmed("x"), "x");
}

}  // namespace
}  // namespace toptrace
