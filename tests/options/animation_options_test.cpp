#include "options/animation_options.hpp"

#include <gtest/gtest.h>

namespace toptrace::options {
namespace {

// N = round(duration · fps / speed) + 1 frames at t_k = k · speed / fps; the last shows the end.
TEST(FrameCount, LastFrameShowsTheEnd) {
  EXPECT_EQ(frame_count(0.5, 12, 0.5), 13);
  EXPECT_DOUBLE_EQ(frame_time(12, 0.5, 12, 0.5), 0.5);
  EXPECT_EQ(frame_count(10, 60, 1), 601);
  // 29.97 fps for 1 s: 29.97 rounds to 30 intervals, the last frame clamped to the end.
  EXPECT_EQ(frame_count(1, 29.97, 1), 31);
  EXPECT_DOUBLE_EQ(frame_time(30, 1, 29.97, 1), 1.0);
  EXPECT_DOUBLE_EQ(frame_time(1, 1, 29.97, 1), 1 / 29.97);
}

TEST(ShownDuration, IsTheAnimationsElseTheSimulations) {
  AnimationOptions a;
  EXPECT_EQ(shown_duration(a, 4), 4);
  a.duration = 1.5;
  EXPECT_EQ(shown_duration(a, 4), 1.5);
}

}  // namespace
}  // namespace toptrace::options
