// The golden comparison must fail for changes a reader notices and pass for ±1 level noise
// (issue 6, "the tests of the tests"), here on a synthetic figure standing in for a render.
#include <gtest/gtest.h>

#include <algorithm>

#include "regression/image_compare.hpp"
#include "regression/image_hash.hpp"
#include "synthetic_frames.hpp"

namespace toptrace::regression {
namespace {

using namespace toptrace::media::testing;

constexpr int kGoldenW = 640, kGoldenH = 480;

GoldenVerdict against(const Image& baseline, const Image& result) {
  const ImageHashes h = hash_image(baseline);
  const GoldenVerdict v = check_golden(result, h.phash, h.dhash, media::thumbnail(baseline));
  std::printf("pHash %2d dHash %2d, thumbnail pixels over 8: %4lld of %lld  %s\n", v.hashes.phash,
              v.hashes.dhash, static_cast<long long>(v.thumbnail_pixels_over),
              static_cast<long long>(v.thumbnail_pixels), v.reason.c_str());
  return v;
}

TEST(GoldenCheck, PassesForUnitNoiseOnEveryPixel) {
  const Image baseline = trace_figure(kGoldenW, kGoldenH);
  for (std::uint32_t seed = 0; seed < 5; ++seed) {
    const GoldenVerdict v = against(baseline, with_unit_noise(baseline, seed));
    EXPECT_TRUE(v.pass) << v.reason;
    EXPECT_EQ(v.thumbnail_pixels_over, 0);
  }
}

TEST(GoldenCheck, PassesForLlvmpipeLikeEdgeJitter) {
  const Image baseline = trace_figure(kGoldenW, kGoldenH);
  const GoldenVerdict v = against(baseline, with_edge_jitter(baseline, 3, 1));
  EXPECT_TRUE(v.pass) << v.reason;
}

TEST(GoldenCheck, FailsForChangesAReaderNotices) {
  const Image baseline = trace_figure(kGoldenW, kGoldenH);
  struct Case {
    const char* name;
    FigureOptions options;
  };
  const Case cases[] = {
      {"trace drawn red", {.trace_rgb = {200, 30, 30}}},
      {"trace drawn grey", {.trace_rgb = {120, 120, 120}}},
      {"camera turned 2 degrees", {.camera_turn_deg = 2}},
      {"camera turned 1 degree", {.camera_turn_deg = 1}},
      {"trace missing", {.draw_trace = false}},
      {"top's sectors gone", {.sectors = false}},
  };
  for (const Case& c : cases) {
    std::printf("%-26s", c.name);
    const GoldenVerdict v = against(baseline, trace_figure(kGoldenW, kGoldenH, c.options));
    EXPECT_FALSE(v.pass) << c.name;
    EXPECT_FALSE(v.reason.empty()) << c.name;
    EXPECT_FALSE(looks_same(trace_figure(kGoldenW, kGoldenH, c.options), baseline)) << c.name;
  }
  std::printf("%-26s", "shifted by 1 pixel");
  EXPECT_FALSE(against(baseline, shifted(baseline, 1)).pass);
}

TEST(GoldenCheck, ThumbnailOfAnotherSizeFailsWithAReason) {
  const Image baseline = trace_figure(kGoldenW, kGoldenH);
  const ImageHashes h = hash_image(baseline);
  const GoldenVerdict v = check_golden(trace_figure(kGoldenW, kGoldenH + 40), h.phash, h.dhash,
                                       media::thumbnail(baseline));
  EXPECT_FALSE(v.pass);
  EXPECT_EQ(v.reason, "thumbnail is 160x130, baseline thumbnail 160x120");
}

// Transparent backgrounds: white or black under alpha 0 look the same (renderers differ in what
// they leave there); a visible change still fails.
TEST(GoldenCheck, TransparentBackgroundComparesOnlyWhatShows) {
  Image white_under = trace_figure(kGoldenW, kGoldenH);
  for (std::size_t i = 0; i < white_under.rgba.size(); i += 4)
    if (white_under.rgba[i] == 255 && white_under.rgba[i + 1] == 255 &&
        white_under.rgba[i + 2] == 255)
      white_under.rgba[i + 3] = 0;
  Image black_under = white_under;
  for (std::size_t i = 0; i < black_under.rgba.size(); i += 4)
    if (black_under.rgba[i + 3] == 0) std::fill_n(black_under.rgba.begin() + i, 3, 0);
  const ImageHashes h = hash_image(white_under);
  const GoldenVerdict same =
      check_golden(black_under, h.phash, h.dhash, media::thumbnail(white_under));
  EXPECT_TRUE(same.pass) << same.reason;
  EXPECT_EQ(same.thumbnail_pixels_over, 0);
  const GoldenVerdict changed =
      check_golden(recoloured(black_under), h.phash, h.dhash, media::thumbnail(white_under));
  EXPECT_FALSE(changed.pass);
}

}  // namespace
}  // namespace toptrace::regression
