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

// [animation] length: exactly fps · length frames, the first at 0 and the last at the shown
// duration's end; speed derived unless written, then the duration; all three must agree.
TEST(ResolveLength, GivesExactlyFpsTimesLengthFrames) {
  for (const double fps : {24.0, 25.0, 30.0, 60.0})
    for (const double length : {1.0, 2.0, 6.0, 10.0})
      for (const double duration : {0.3, 2.0, 40.0}) {
        AnimationOptions a;
        a.fps = fps;
        a.length = length;
        ASSERT_FALSE(resolve_length(a, duration)) << fps << " " << length << " " << duration;
        ASSERT_FALSE(check_animation(a, duration));
        EXPECT_EQ(frame_count(shown_duration(a, duration), a.fps, a.speed),
                  std::llround(fps * length))
            << fps << " fps, " << length << " s over " << duration << " s";
        const std::int64_t n = std::llround(fps * length);
        // The last frame shows the end (to round-off).
        EXPECT_NEAR(frame_time(n - 1, duration, a.fps, a.speed), duration, 1e-12 * duration);
        EXPECT_LT(frame_time(n - 2, duration, a.fps, a.speed), duration);
      }
  // The teacher: 6 s at 30 fps of a 6 s motion is 180 frames, speed 6 · 30 / 179.
  AnimationOptions a;
  a.length = 6;
  ASSERT_FALSE(resolve_length(a, 6));
  EXPECT_DOUBLE_EQ(a.speed, 6.0 * 30 / 179);
  EXPECT_EQ(frame_count(6, a.fps, a.speed), 180);
}

TEST(ResolveLength, AWrittenSpeedGivesTheDurationAndThreeMustAgree) {
  AnimationOptions a;
  a.fps = 10;
  a.speed = 0.5;
  a.speed_written = true;
  a.length = 2;  // 20 frames at t = 0, 0.05, …, 0.95 s
  ASSERT_FALSE(resolve_length(a, 5));
  ASSERT_TRUE(a.duration);
  EXPECT_DOUBLE_EQ(*a.duration, 0.95);
  EXPECT_TRUE(a.duration_derived);
  EXPECT_EQ(frame_count(*a.duration, a.fps, a.speed), 20);
  // Again with another fps (a flag): the derived duration is derived again, not kept.
  a.fps = 20;
  ASSERT_FALSE(resolve_length(a, 5));
  EXPECT_DOUBLE_EQ(*a.duration, 39 * 0.5 / 20);
  // Too long for the simulation.
  a.length = 1000;
  auto p = resolve_length(a, 5);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->field, "length");
  EXPECT_EQ(p->message,
            "found length = 1000 s at 20 fps = 20000 frames at speed = 0.5, which shows 499.975 s, "
            "expected at most [simulation].duration (5 s)");
  // Duration, speed and length all written: they must agree.
  AnimationOptions b;
  b.fps = 10;
  b.speed = 0.5;
  b.speed_written = true;
  b.duration = 1.0;  // 21 frames
  b.length = 2.1;
  EXPECT_FALSE(resolve_length(b, 5));
  b.length = 2;
  p = resolve_length(b, 5);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->message,
            "found length = 2 s at 10 fps = 20 frames with speed = 0.5 and duration = 1 s, which "
            "give 21 frames (2.1 s), expected two of duration, speed and length (the third "
            "follows) or three that agree");
}

TEST(ResolveLength, RefusesALengthThatIsNoWholeNumberOfFrames) {
  AnimationOptions a;
  a.length = 6.01;
  auto p = resolve_length(a, 10);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->field, "length");
  EXPECT_EQ(p->message,
            "found length = 6.01 s at 30 fps = 180.3 frames, expected a whole number of frames: "
            "6 s (180 frames) or 6.033333333 s (181 frames)");
  // The lengths it suggests are taken: within kWholeFrameTolerance of a whole number.
  a.length = 6.033333333;
  ASSERT_FALSE(resolve_length(a, 10));
  EXPECT_EQ(frame_count(10, a.fps, a.speed), 181);
  a.length = 0.04;  // 1.2 frames
  p = resolve_length(a, 10);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->message,
            "found length = 0.04 s at 30 fps = 1.2 frames, expected a whole number of frames: "
            "0.06666666667 s (2 frames)");
  a.length = 1.0 / 30;
  p = resolve_length(a, 10);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->message,
            "found length = 0.03333333333 s at 30 fps = 1 frame, expected at least 2 frames (the "
            "first shows t = 0, the last the end), e.g. 0.06666666667 s");
  // A derived speed out of range: 2 frames over an hour.
  a.length = 2.0 / 30;
  p = resolve_length(a, 3600);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->message,
            "found length = 0.06666666667 s at 30 fps = 2 frames over 3600 s, which needs speed = "
            "108000, expected 0 < speed <= 1000");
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
