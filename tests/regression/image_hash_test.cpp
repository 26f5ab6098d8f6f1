// Image hashes against independent computations (OpenSSL one-shot, a naive reference
// implementation of the documented algorithms, closed-form dHash patterns).
#include "regression/image_hash.hpp"

#include <gtest/gtest.h>
#include <openssl/sha.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>

#include "media/mp4_writer.hpp"
#include "mp4_probe.hpp"
#include "regression/image_compare.hpp"
#include "synthetic_frames.hpp"
#include "temp_dir.hpp"
#include "util/error.hpp"

namespace toptrace::regression {
namespace {

using namespace toptrace::media::testing;
namespace fs = std::filesystem;

// --- The documented algorithms, written the slow, obvious way in double precision. ---

double ref_grey(const Image& image, int x, int y) {
  const std::uint8_t* p = image.pixel(x, y);
  const double a = p[3] / 255.0;
  double rgb[3];
  for (int c = 0; c < 3; ++c) rgb[c] = p[c] * a + 255.0 * (1 - a);  // over white
  return 0.299 * rgb[0] + 0.587 * rgb[1] + 0.114 * rgb[2];          // Rec. 601
}

// Length of [a0, a1) ∩ [b0, b1).
double overlap(double a0, double a1, double b0, double b1) {
  return std::max(0.0, std::min(a1, b1) - std::max(a0, b0));
}

// Mean of the grey image over each cell of a cols x rows grid (exact box filter).
std::vector<double> ref_resize(const Image& image, int cols, int rows) {
  std::vector<double> out(static_cast<std::size_t>(cols) * rows, 0.0);
  const double cw = static_cast<double>(image.width) / cols,
               ch = static_cast<double>(image.height) / rows;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      double sum = 0;
      for (int y = static_cast<int>(r * ch);
           y < std::min(image.height, static_cast<int>(std::ceil((r + 1) * ch)) + 1); ++y) {
        const double wy = overlap(y, y + 1, r * ch, (r + 1) * ch);
        if (wy == 0) continue;
        for (int x = static_cast<int>(c * cw);
             x < std::min(image.width, static_cast<int>(std::ceil((c + 1) * cw)) + 1); ++x)
          sum += wy * overlap(x, x + 1, c * cw, (c + 1) * cw) * ref_grey(image, x, y);
      }
      out[r * cols + c] = sum / (cw * ch);
    }
  return out;
}

// The 8x8 lowest terms of the full 2-D DCT-II of the 32x32 grey, both sums at once.
std::vector<double> ref_dct_low(const Image& image) {
  const auto g = ref_resize(image, 32, 32);
  std::vector<double> low;
  for (int v = 0; v < 8; ++v)
    for (int u = 0; u < 8; ++u) {
      double sum = 0;
      for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x)
          sum += g[y * 32 + x] * std::cos(std::numbers::pi * v * (2 * y + 1) / 64) *
                 std::cos(std::numbers::pi * u * (2 * x + 1) / 64);
      low.push_back(sum / 1024);
    }
  return low;
}

std::uint64_t ref_phash(const Image& image) {
  const std::vector<double> low = ref_dct_low(image);
  auto sorted = low;
  std::sort(sorted.begin(), sorted.end());
  const double median = (sorted[31] + sorted[32]) / 2;
  std::uint64_t hash = 0;
  for (int i = 0; i < 64; ++i)
    if (low[i] > median + 1e-6) hash |= std::uint64_t{1} << (63 - i);  // first coefficient = MSB
  return hash;
}

std::uint64_t ref_dhash(const Image& image) {
  const auto g = ref_resize(image, 9, 8);
  std::uint64_t hash = 0;
  for (int r = 0; r < 8; ++r)
    for (int c = 0; c < 8; ++c)
      if (g[r * 9 + c + 1] > g[r * 9 + c] + 1e-6) hash |= std::uint64_t{1} << (63 - (r * 8 + c));
  return hash;
}

Image filled(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint8_t a) {
  Image image(w, h);
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    image.rgba[i] = r, image.rgba[i + 1] = g, image.rgba[i + 2] = b, image.rgba[i + 3] = a;
  }
  return image;
}

// --- SHA-256 ---

TEST(PixelSha256, MatchesOpenSslOneShotOverTheRgbaBytes) {
  const Image image = moving_disc_frame(97, 61, 3);
  unsigned char digest[SHA256_DIGEST_LENGTH];
  SHA256(image.rgba.data(), image.rgba.size(), digest);
  char hex[2 * SHA256_DIGEST_LENGTH + 1];
  for (int i = 0; i < SHA256_DIGEST_LENGTH; ++i) std::snprintf(hex + 2 * i, 3, "%02x", digest[i]);
  EXPECT_EQ(pixel_sha256(image), hex);
}

TEST(PixelSha256, KnownDigestsOfTinyImages) {
  // Python: hashlib.sha256(bytes(4)) and hashlib.sha256(bytes([1,2,3,4,5,6,7,8])).
  EXPECT_EQ(pixel_sha256(filled(1, 1, 0, 0, 0, 0)),
            "df3f619804a92fdb4057192dc43dd748ea778adc52bc498ce80524c014b81119");
  Image two(2, 1);
  two.rgba = {1, 2, 3, 4, 5, 6, 7, 8};
  EXPECT_EQ(pixel_sha256(two), "66840dda154e8a113c31dd0ad32f7f3a366a80e8136979d8f5a101d3d29d6f72");
}

TEST(PixelSha256, EmptyOrInconsistentImageIsAnInputError) {
  EXPECT_THROW(pixel_sha256(Image{}), InputError);
  Image bad(4, 4);
  bad.rgba.pop_back();
  EXPECT_THROW(hash_image(bad), InputError);
}

// --- perceptual hashes ---

TEST(PerceptualHash, EqualsTheNaiveReferenceImplementation) {
  const Image images[] = {moving_disc_frame(320, 240, 0), moving_disc_frame(97, 61, 5),
                          trace_figure(640, 480), trace_figure(333, 250, {.camera_turn_deg = 10}),
                          moving_disc_frame(20, 10, 2)};  // smaller than 32x32: cells inside pixels
  for (const Image& image : images) {
    SCOPED_TRACE(std::to_string(image.width) + "x" + std::to_string(image.height));
    EXPECT_EQ(hash_hex(phash(image)), hash_hex(ref_phash(image)));
    EXPECT_EQ(hash_hex(dhash(image)), hash_hex(ref_dhash(image)));
    const ImageHashes all = hash_image(image);
    EXPECT_EQ(all.phash, phash(image));
    EXPECT_EQ(all.dhash, dhash(image));
    EXPECT_EQ(all.sha256, pixel_sha256(image));
  }
}

TEST(PerceptualHash, DhashOfRampsHasTheDocumentedBitOrder) {
  Image ramp(90, 80), split(90, 80);
  for (int y = 0; y < 80; ++y)
    for (int x = 0; x < 90; ++x) {
      const auto up = static_cast<std::uint8_t>(2 * x + 10),
                 down = static_cast<std::uint8_t>(200 - 2 * x);
      std::uint8_t* p = ramp.pixel(x, y);
      p[0] = p[1] = p[2] = up, p[3] = 255;
      std::uint8_t* q = split.pixel(x, y);
      q[0] = q[1] = q[2] = y < 40 ? up : down, q[3] = 255;  // rows 0-3 brighten, 4-7 darken
    }
  EXPECT_EQ(hash_hex(dhash(ramp)), "ffffffffffffffff");
  EXPECT_EQ(hash_hex(dhash(split)), "ffffffff00000000");
}

TEST(PerceptualHash, TransparentPixelsCountAsWhite) {
  Image clear = moving_disc_frame(64, 48, 1);
  for (std::size_t i = 3; i < clear.rgba.size(); i += 4) clear.rgba[i] = 0;
  const Image white = filled(64, 48, 255, 255, 255, 255);
  EXPECT_EQ(phash(clear), phash(white));
  EXPECT_EQ(dhash(clear), dhash(white));
  EXPECT_NE(pixel_sha256(clear), pixel_sha256(white));  // the exact hash still sees the bytes
}

TEST(PerceptualHash, HexRoundTripAndParseErrors) {
  EXPECT_EQ(hash_hex(0x0123456789abcdefULL), "0123456789abcdef");
  EXPECT_EQ(hash_hex(0), "0000000000000000");
  EXPECT_EQ(parse_hash_hex("0123456789ABCDEF"), 0x0123456789abcdefULL);
  try {
    parse_hash_hex("0123456789abcdeg");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("non-hex digit 'g'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_hash_hex("abc"), InputError);
  EXPECT_EQ(hamming_distance(0, ~std::uint64_t{0}), 64);
  EXPECT_EQ(hamming_distance(0xf0, 0x0f), 8);
}

TEST(PerceptualHash, UnitNoiseOnEveryPixelMovesEachHashByAtMostTwoBits) {
  int worst = 0;
  for (const Image& image : {moving_disc_frame(640, 480, 3), trace_figure(640, 480)}) {
    for (std::uint32_t seed = 0; seed < 20; ++seed) {
      const Image noisy = with_unit_noise(image, seed);
      ASSERT_NE(pixel_sha256(noisy), pixel_sha256(image));
      const HashDistance d = hash_distance(image, noisy);
      worst = std::max({worst, d.phash, d.dhash});
      EXPECT_LE(std::max(d.phash, d.dhash), 4) << "seed " << seed;
    }
  }
  EXPECT_LE(worst, 2);
  RecordProperty("worst_noise_distance", worst);
}

TEST(PerceptualHash, MirroredRecolouredShiftedOrMissingContentIsFar) {
  const Image disc = moving_disc_frame(640, 480, 3), figure = trace_figure(640, 480);
  struct Case {
    const char* name;
    Image a, b;
  };
  const Case cases[] = {
      {"disc mirrored", disc, mirrored(disc)},
      {"disc R<->B", disc, recoloured(disc)},
      {"figure mirrored", figure, mirrored(figure)},
      {"figure shifted 5% of the width", figure, shifted(figure, 32)},
      {"figure without trace", figure, trace_figure(640, 480, {.draw_trace = false})},
  };
  for (const Case& c : cases) {
    const HashDistance d = hash_distance(c.a, c.b);
    std::printf("%-32s pHash %2d  dHash %2d\n", c.name, d.phash, d.dhash);
    EXPECT_GT(std::max(d.phash, d.dhash), 8) << c.name;
    EXPECT_GT(std::max(d.phash, d.dhash), kGoldenMaxHamming) << c.name;
  }
}

// --- Imperceptible noise (issue 20): ±1 on every pixel of a flat white 640x360 still moved
// dHash by 18 bits, because the sign of a zero difference is a coin toss. ---

// What the hashes compare, the slow way: each dHash neighbour difference, and each pHash
// coefficient less the median.
std::vector<double> ref_dhash_differences(const Image& image) {
  const auto g = ref_resize(image, 9, 8);
  std::vector<double> out;
  for (int r = 0; r < 8; ++r)
    for (int c = 0; c < 8; ++c) out.push_back(g[r * 9 + c + 1] - g[r * 9 + c]);
  return out;
}

std::vector<double> ref_phash_margins(const Image& image) {
  std::vector<double> low = ref_dct_low(image);
  auto sorted = low;
  std::sort(sorted.begin(), sorted.end());
  const double median = (sorted[31] + sorted[32]) / 2;
  for (double& x : low) x -= median;
  return low;
}

std::uint64_t ref_sure(const std::vector<double>& values, double dead_zone) {
  std::uint64_t sure = 0;
  for (int i = 0; i < 64; ++i)
    if (std::abs(values[i]) > dead_zone) sure |= std::uint64_t{1} << (63 - i);
  return sure;
}

// A still like a render's: white, with a small grey-blue top in the middle and a thin trace.
Image white_still(int w, int h) {
  Image image = filled(w, h, 255, 255, 255, 255);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double dx = x - w * 0.5, dy = y - h * 0.55;
      std::uint8_t* p = image.pixel(x, y);
      if (dx * dx + dy * dy < (h * 0.12) * (h * 0.12)) p[0] = 90, p[1] = 110, p[2] = 170;
      if (std::abs(std::hypot(dx, dy) - h * 0.3) < 1.0) p[0] = 30, p[1] = 60, p[2] = 200;
    }
  return image;
}

std::vector<std::pair<const char*, Image>> noise_subjects() {
  return {{"white still 640x360", white_still(640, 360)},
          {"white still 64x48", white_still(64, 48)},
          {"plain white 640x360", filled(640, 360, 255, 255, 255, 255)},
          {"trace figure 640x360", trace_figure(640, 360)},
          {"disc frame 320x240", moving_disc_frame(320, 240, 4)}};
}

TEST(PerceptualHash, SureBitsAreThoseOutsideTheDeadZoneOfTheNaiveReference) {
  for (const auto& [name, image] : noise_subjects()) {
    const ImageHashes h = hash_image(with_noise(image, 2, 3));
    const Image noisy = with_noise(image, 2, 3);
    EXPECT_EQ(h.dhash_sure, ref_sure(ref_dhash_differences(noisy), kDhashDeadZone)) << name;
    EXPECT_EQ(h.phash_sure, ref_sure(ref_phash_margins(noisy), kPhashDeadZone)) << name;
  }
}

// The dead zones hold with room to spare: the most ±1 and ±2 noise moves any compared value, on
// pictures of 160x120 to 1280x720, is below half of them (so noise can never carry a value
// across zero and out of its zone); on a 64x48 picture (32x32 cells of 3 pixels) still below.
// Two seeds keep it cheap; the figures in image_hash.hpp were measured with four (the same at
// 160x120, 0.77 instead of 0.61 at 64x48).
TEST(PerceptualHash, NoiseMovesEveryComparedValueByFarLessThanTheDeadZone) {
  const auto worst = [](int w, int h) {
    double dhash = 0, phash = 0;
    for (const Image& image : {white_still(w, h), trace_figure(w, h), moving_disc_frame(w, h, 4)}) {
      const auto d0 = ref_dhash_differences(image), p0 = ref_phash_margins(image);
      for (const int levels : {1, 2})
        for (std::uint32_t seed = 0; seed < 2; ++seed) {
          const Image noisy = with_noise(image, levels, seed);
          const auto d = ref_dhash_differences(noisy), p = ref_phash_margins(noisy);
          for (int i = 0; i < 64; ++i) {
            dhash = std::max(dhash, std::abs(d[i] - d0[i]));
            // The DC term (i = 0) is the mean grey, far above the median in any picture: its
            // margin never comes near the zone, however the clamp at white shifts it.
            if (i > 0) phash = std::max(phash, std::abs(p[i] - p0[i]));
          }
        }
    }
    std::printf(
        "%dx%d: noise moved a dHash difference by at most %.4f levels (dead zone %.2f), "
        "a pHash margin by %.4f (dead zone %.2f)\n",
        w, h, dhash, kDhashDeadZone, phash, kPhashDeadZone);
    return std::pair{dhash, phash};
  };
  for (const auto& [w, h] : {std::pair{160, 120}, {320, 240}, {640, 360}, {1280, 720}}) {
    const auto [dhash, phash] = worst(w, h);
    EXPECT_LT(dhash, kDhashDeadZone / 2) << w << "x" << h;
    EXPECT_LT(phash, kPhashDeadZone / 2) << w << "x" << h;
  }
  const auto [dhash, phash] = worst(64, 48);
  EXPECT_LT(dhash, kDhashDeadZone);
  EXPECT_LT(phash, kPhashDeadZone);
}

TEST(PerceptualHash, OneAndTwoLevelsOfNoiseOnStillsMoveNoCountedBit) {
  int raw_worst = 0;
  for (const auto& [name, image] : noise_subjects())
    for (const int levels : {1, 2})
      for (std::uint32_t seed = 0; seed < 4; ++seed) {
        const Image noisy = with_noise(image, levels, seed);
        const HashDistance d = hash_distance(image, noisy);
        EXPECT_EQ(d.dhash, 0) << name << " ±" << levels << " seed " << seed;
        EXPECT_EQ(d.phash, 0) << name << " ±" << levels << " seed " << seed;
        const ImageHashes h = hash_image(image);
        const GoldenVerdict v = check_golden(noisy, h.phash, h.dhash, media::thumbnail(image));
        EXPECT_TRUE(v.pass) << name << " ±" << levels << ": " << v.reason;
        raw_worst = std::max(raw_worst, hamming_distance(h.dhash, dhash(noisy)));
      }
  // Without the dead zone the same noise flips many bits: the fault is real, and this test
  // would see it.
  std::printf("noise flipped up to %d raw dHash bits\n", raw_worst);
  EXPECT_GT(raw_worst, kGoldenMaxHamming);
}

TEST(PerceptualHash, OneAndTwoLevelsOfNoiseOnDecodedMp4FramesMoveNoCountedBit) {
  const toptrace::testing::TempDir dir("noise-mp4");
  const fs::path mp4 = dir / "v.mp4";
  media::Mp4Options o;
  o.width = 320;
  o.height = 240;
  o.fps = {10, 1};
  {
    media::Mp4Writer writer(mp4, o);
    for (int k = 0; k < 6; ++k)
      writer.write(k % 2 ? white_still(320, 240) : moving_disc_frame(320, 240, k));
    writer.finish();
  }
  const DecodedMp4 decoded = decode_mp4(mp4);
  ASSERT_EQ(decoded.rgba.size(), 6u);
  for (std::size_t k = 0; k < decoded.rgba.size(); ++k) {
    const Image& frame = decoded.rgba[k];
    const ImageHashes h = hash_image(frame);
    for (const int levels : {1, 2})
      for (std::uint32_t seed = 0; seed < 5; ++seed) {
        const Image noisy = with_noise(frame, levels, seed);
        const HashDistance d = hash_distance(frame, noisy);
        EXPECT_EQ(d.dhash, 0) << "frame " << k << " ±" << levels;
        EXPECT_EQ(d.phash, 0) << "frame " << k << " ±" << levels;
        EXPECT_TRUE(check_golden(noisy, h.phash, h.dhash, media::thumbnail(frame)).pass);
      }
  }
}

}  // namespace
}  // namespace toptrace::regression
