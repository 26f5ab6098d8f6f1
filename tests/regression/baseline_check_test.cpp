// One picture against an entry's baselines (regression::check_entry, used by `hash --check` and the
// golden tests): perceptual by default, the SHA-256 in exact mode where the environment matches,
// any baseline passing is a match, `--threshold` is the thumbnail pixels' level threshold.
#include "regression/baseline_check.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "synthetic_frames.hpp"

namespace toptrace::regression {
namespace {

using namespace toptrace::media::testing;

constexpr int kCheckW = 640, kCheckH = 480;
const Environment kCheckHere{"0.1.0",           "22.3.6",       "llvmpipe",
                             "4.5 Mesa 22.3.6", "AuthenticAMD", "osmesa"};
const Environment kElsewhere{"0.1.0",           "23.2.1",       "llvmpipe",
                             "4.5 Mesa 23.2.1", "GenuineIntel", "osmesa"};

struct Recorded {
  LibraryEntry entry;
  std::vector<Image> thumbnails;
};

// An entry with one baseline per image, each recorded in environments[env].
Recorded recorded(const std::vector<Image>& images, int env = 0) {
  Recorded r;
  r.entry.file = "a.png";
  r.entry.kind = "png";
  for (const Image& image : images) {
    const PictureDigest d = digest(image);
    r.entry.baselines.push_back(
        {image.width, image.height, d.hashes.sha256, d.hashes.phash, d.hashes.dhash, "", env});
    r.thumbnails.push_back(d.thumbnail);
  }
  return r;
}

EntryCheck check_recorded(const Recorded& r, const Image& result, CheckMode mode,
                          const GoldenTolerance& tolerance = {}) {
  return check_entry(r.entry, r.thumbnails, digest(result), mode, kCheckHere,
                     {kCheckHere, kElsewhere}, tolerance);
}

TEST(HashCheck, PerceptualModePassesUnitNoiseAndDoesNotRequireTheSha) {
  const Image base = trace_figure(kCheckW, kCheckH);
  const EntryCheck c =
      check_recorded(recorded({base}), with_unit_noise(base, 3), CheckMode::Perceptual);
  EXPECT_TRUE(c.pass) << c.message;
  EXPECT_EQ(c.best.kind, CheckKind::Perceptual);
  EXPECT_FALSE(c.best.sha_equal);
  EXPECT_NE(c.message.find("sha256 differs (not required: perceptual check)"), std::string::npos)
      << c.message;
}

TEST(HashCheck, ExactModeRequiresTheShaOnlyWhereTheEnvironmentMatches) {
  const Image base = trace_figure(kCheckW, kCheckH);
  const Image noisy = with_unit_noise(base, 3);
  const EntryCheck same = check_recorded(recorded({base}, 0), base, CheckMode::Exact);
  EXPECT_TRUE(same.pass);
  EXPECT_EQ(same.best.kind, CheckKind::Exact);
  EXPECT_TRUE(same.best.sha_equal);

  const EntryCheck here = check_recorded(recorded({base}, 0), noisy, CheckMode::Exact);
  EXPECT_FALSE(here.pass);
  EXPECT_EQ(here.best.kind, CheckKind::Exact);
  EXPECT_TRUE(here.best.perceptual.pass);  // it looks the same; the pixels are not
  EXPECT_NE(here.message.find("sha256 differs (required: same environment)"), std::string::npos);

  const EntryCheck elsewhere = check_recorded(recorded({base}, 1), noisy, CheckMode::Exact);
  EXPECT_TRUE(elsewhere.pass) << elsewhere.message;
  EXPECT_EQ(elsewhere.best.kind, CheckKind::Perceptual);
  EXPECT_NE(elsewhere.message.find("(not required: other environment)"), std::string::npos);
}

TEST(HashCheck, AnyBaselinePassingIsAMatchAndTheClosestIsReported) {
  const Image base = trace_figure(kCheckW, kCheckH);
  const Image red = trace_figure(kCheckW, kCheckH, {.trace_rgb = {200, 30, 30}});
  const Recorded two = recorded({red, base});
  const EntryCheck c = check_recorded(two, base, CheckMode::Exact);
  EXPECT_TRUE(c.pass);
  EXPECT_EQ(c.best.baseline, 1u);
  EXPECT_EQ(c.baselines, 2u);
  EXPECT_EQ(c.message.rfind("matches baseline 2 of 2: ", 0), 0u) << c.message;

  // Turned 2 degrees, it matches neither; the closer one is reported.
  const Image turned = trace_figure(kCheckW, kCheckH, {.camera_turn_deg = 2});
  const EntryCheck f = check_recorded(two, turned, CheckMode::Perceptual);
  EXPECT_FALSE(f.pass);
  EXPECT_EQ(f.message.rfind("closest baseline ", 0), 0u) << f.message;
  const BaselineCheck to_red =
      check_baseline(two.entry.baselines[0], two.thumbnails[0], digest(turned), ShaRule::NotAsked);
  const BaselineCheck to_base =
      check_baseline(two.entry.baselines[1], two.thumbnails[1], digest(turned), ShaRule::NotAsked);
  EXPECT_EQ(
      f.best.perceptual.thumbnail_pixels_over,
      std::min(to_red.perceptual.thumbnail_pixels_over, to_base.perceptual.thumbnail_pixels_over));
}

TEST(HashCheck, ASizeDifferenceFailsWithBothSizes) {
  const EntryCheck c = check_recorded(recorded({trace_figure(kCheckW, kCheckH)}),
                                      trace_figure(kCheckW, kCheckH + 40), CheckMode::Perceptual);
  EXPECT_FALSE(c.pass);
  EXPECT_FALSE(c.best.same_size);
  EXPECT_EQ(c.message, "size 640x520, the baseline is 640x480");
}

TEST(HashCheck, TheThresholdIsTheThumbnailPixelsLevel) {
  // A recoloured trace moves the hashes by little (<= 4) and many thumbnail pixels by a lot:
  // it fails at 8 levels and passes when no level difference counts (255).
  const Image base = trace_figure(kCheckW, kCheckH);
  const Image red = trace_figure(kCheckW, kCheckH, {.trace_rgb = {200, 30, 30}});
  const Recorded r = recorded({base});
  const EntryCheck at8 = check_recorded(r, red, CheckMode::Perceptual);
  EXPECT_FALSE(at8.pass);
  EXPECT_LE(at8.best.perceptual.hashes.phash, 4);
  EXPECT_LE(at8.best.perceptual.hashes.dhash, 4);
  GoldenTolerance loose;
  loose.thumbnail_threshold = 255;
  const EntryCheck at255 = check_recorded(r, red, CheckMode::Perceptual, loose);
  EXPECT_TRUE(at255.pass) << at255.message;
  EXPECT_NE(at255.message.find("thumbnail pixels over 255 levels: 0 of 19200"), std::string::npos)
      << at255.message;
}

// The digest overload is the same check as check_golden on the image.
TEST(HashCheck, ADigestChecksAsTheImageDoes) {
  const Image base = trace_figure(kCheckW, kCheckH);
  const Image turned = trace_figure(kCheckW, kCheckH, {.camera_turn_deg = 1});
  const ImageHashes h = hash_image(base);
  const GoldenVerdict a = check_golden(turned, h.phash, h.dhash, media::thumbnail(base));
  const PictureDigest d = digest(turned);
  const GoldenVerdict b =
      check_golden(d.hashes, d.thumbnail, h.phash, h.dhash, media::thumbnail(base));
  EXPECT_EQ(a.pass, b.pass);
  EXPECT_EQ(a.reason, b.reason);
  EXPECT_EQ(a.thumbnail_pixels_over, b.thumbnail_pixels_over);
  EXPECT_EQ(a.hashes.phash, b.hashes.phash);
  EXPECT_GT(a.thumbnail_pixels_over, 0);
}

}  // namespace
}  // namespace toptrace::regression
