// The validators' words: what scene refusals and flag refusals both say after their place.
#include "options/checks.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "util/sample_grid.hpp"

namespace toptrace::options {
namespace {

TEST(CheckRange, SaysWhatWasFoundAndTheIntervalWithItsUnit) {
  EXPECT_FALSE(check_range("fps", 240, kFps));
  EXPECT_EQ(check_range("fps", 0, kFps), "found 0, expected 0 < fps <= 240");
  EXPECT_EQ(check_range("fps", 240.5, kFps), "found 240.5, expected 0 < fps <= 240");
  EXPECT_EQ(check_range("duration", 7200, kDuration),
            "found 7200 s, expected 0 < duration <= 3600 s");
  EXPECT_EQ(check_range("fov", 180, Range{0, 180, true, true, "deg"}),
            "found 180 deg, expected 0 < fov < 180 deg");
  EXPECT_EQ(check_range("shininess", -1, Range{0, std::numeric_limits<double>::infinity(), true}),
            "found -1, expected shininess > 0");
  EXPECT_TRUE(check_range("x", std::nan(""), Range{0, 1}));  // NaN is in no interval
}

TEST(CheckImageSize, WantsEvenSidesUpToTheLimit) {
  EXPECT_FALSE(check_image_size(2, 2));
  EXPECT_FALSE(check_image_size(kMaxImageSide, kMaxImageSide));
  EXPECT_EQ(check_image_size(1281, 720),
            "found 1281x720, expected even width and height (H.264 in yuv420p needs them), e.g. "
            "1282x720");
  EXPECT_EQ(check_image_size(0, 720), "found 0x720, expected width and height in 2..8192 px");
  EXPECT_EQ(check_image_size(8194, 2), "found 8194x2, expected width and height in 2..8192 px");
  EXPECT_TRUE(check_image_size(std::int64_t{1} << 40, 2));  // no overflow on the way
}

TEST(CheckMsaa, AcceptsOnlyTheSampleCounts) {
  for (int n : kMsaaSamples) EXPECT_FALSE(check_msaa(n)) << n;
  for (std::int64_t n : {0, 3, 16, -4}) EXPECT_TRUE(check_msaa(n)) << n;
  EXPECT_EQ(check_msaa(3), "found 3, expected 1 (off), 2, 4 or 8 samples per pixel");
}

TEST(CheckAnimation, BoundsTheDurationAndTheFrameCountAsTheFramesAreCounted) {
  AnimationOptions a;
  a.fps = 100;
  a.speed = 1;
  a.duration = 9999.99;
  EXPECT_EQ(check_animation(a, 10)->field, "duration");
  // Exactly kMaxVideoFrames frames pass; one more is refused, the count being frame_count's.
  a.duration = (kMaxVideoFrames - 1) / a.fps;
  ASSERT_FALSE(check_animation(a, 1e5));
  EXPECT_EQ(frame_count(*a.duration, a.fps, a.speed), static_cast<std::int64_t>(kMaxVideoFrames));
  a.duration = kMaxVideoFrames / a.fps;
  const auto problem = check_animation(a, 1e5);
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->field, "frames");
  EXPECT_EQ(problem->message,
            "found fps * duration / speed + 1 = 1000001 frames, expected at most 1000000");
  // A speed so small the count overflows an integer is still refused, not wrapped.
  a.duration = 3600;
  a.speed = 1e-300;
  EXPECT_TRUE(check_animation(a, 3600));
}

TEST(CheckSampleInterval, BoundsDtAndTheSampleCount) {
  EXPECT_FALSE(check_sample_interval(0.01, 1));
  EXPECT_EQ(check_sample_interval(0, 1), "found 0 s, expected 1e-06 s <= dt <= duration (1 s)");
  EXPECT_EQ(check_sample_interval(1e-5, 3600),
            "found dt = 1e-05 s, which gives 360000001 samples, expected at most 10000000");
  EXPECT_EQ(toptrace::sample_count(1, 0.1), 11u);  // 0, 0.1, ..., 1.0 despite 1 / 0.1 = 9.999…
  EXPECT_EQ(toptrace::sample_count(1, 0.3), 4u);
}

TEST(CheckFixedSteps, BoundsTheStepCount) {
  EXPECT_FALSE(check_fixed_steps(100, 1e-7));
  EXPECT_EQ(check_fixed_steps(200, 1e-7),
            "found duration / step = 2000000000 steps, expected at most 1000000000 for a "
            "fixed-step integrator");
}

}  // namespace
}  // namespace toptrace::options
