// RGBA → yuv420p (BT.709, limited range, chroma the average of 2 × 2 pixels) against the
// definition evaluated in double precision, the standard's colour-bar values, and libswscale.
extern "C" {
#include <libswscale/swscale.h>
}

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "media/rgba_to_yuv420.hpp"
#include "synthetic_frames.hpp"

namespace toptrace::media {
namespace {

struct Yuv {
  int width, height;
  std::vector<std::uint8_t> y, u, v;
  Yuv(int w, int h) : width(w), height(h), y(w * h), u(w * h / 4), v(w * h / 4) {}
  Yuv420Planes planes() { return {y.data(), u.data(), v.data(), width, width / 2, width / 2}; }
};

Yuv convert(const Image& image) {
  Yuv out(image.width, image.height);
  rgba_to_yuv420_bt709(image.rgba.data(), image.width, image.height, image.width * 4, out.planes());
  return out;
}

constexpr double kR = 0.2126, kB = 0.0722, kG = 1.0 - kR - kB;

// The definition: Y = 16 + 219 Y', Cb = 128 + 224 (B' − Y') / 1.8556, Cr = 128 + 224 (R' − Y') /
// 1.5748, chroma from the mean RGB of its 2 × 2 pixels.
struct Exact {
  std::vector<double> y, u, v;
};
Exact exact(const Image& im) {
  const int w = im.width, h = im.height;
  Exact e;
  const auto px = [&](int x, int y, int c) { return im.rgba[4 * (y * w + x) + c] / 255.0; };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      e.y.push_back(16 + 219 * (kR * px(x, y, 0) + kG * px(x, y, 1) + kB * px(x, y, 2)));
  for (int y = 0; y < h / 2; ++y)
    for (int x = 0; x < w / 2; ++x) {
      double rgb[3] = {0, 0, 0};
      for (int row = 2 * y; row < 2 * y + 2; ++row)
        for (int col = 2 * x; col < 2 * x + 2; ++col)
          for (int ch = 0; ch < 3; ++ch) rgb[ch] += px(col, row, ch) / 4;
      const double luma = kR * rgb[0] + kG * rgb[1] + kB * rgb[2];
      e.u.push_back(128 + 224 * (rgb[2] - luma) / (2 * (1 - kB)));
      e.v.push_back(128 + 224 * (rgb[0] - luma) / (2 * (1 - kR)));
    }
  return e;
}

double max_error(const std::vector<std::uint8_t>& got, const std::vector<double>& want) {
  double worst = 0;
  for (std::size_t i = 0; i < got.size(); ++i) worst = std::max(worst, std::abs(got[i] - want[i]));
  return worst;
}

Image random_image(int w, int h, std::uint32_t seed) {
  Image im(w, h);
  std::mt19937 rng(seed);
  for (auto& b : im.rgba) b = static_cast<std::uint8_t>(rng());
  return im;
}

TEST(RgbaToYuv420, MatchesTheDefinitionWithinRounding) {
  // Random pixels (every corner of the fixed-point ranges) and a smooth picture; widths that
  // are not a multiple of the vector length, and the 2-pixel minimum.
  for (const auto& [w, h] : {std::pair{38, 22}, std::pair{2, 2}, std::pair{130, 6}}) {
    const Image im = random_image(w, h, static_cast<std::uint32_t>(w * h));
    const Yuv got = convert(im);
    const Exact want = exact(im);
    // Exact rounding would be 0.5; the 16-bit products add at most a few 1/256 steps.
    EXPECT_LE(max_error(got.y, want.y), 0.55) << w << "x" << h;
    EXPECT_LE(max_error(got.u, want.u), 0.6) << w << "x" << h;
    EXPECT_LE(max_error(got.v, want.v), 0.6) << w << "x" << h;
  }
  const Image smooth = testing::moving_disc_frame(160, 90, 3);
  const Yuv got = convert(smooth);
  const Exact want = exact(smooth);
  EXPECT_LE(max_error(got.y, want.y), 0.55);
  EXPECT_LE(max_error(got.u, want.u), 0.6);
  EXPECT_LE(max_error(got.v, want.v), 0.6);
}

TEST(RgbaToYuv420, GivesTheBt709ColourBarValues) {
  // ITU-R BT.709 limited range: white 235/128/128, black 16/128/128, red 63/102/240, green
  // 173/42/26, blue 32/240/118.
  const struct {
    std::uint8_t r, g, b, y, u, v;
  } bars[] = {{255, 255, 255, 235, 128, 128},
              {0, 0, 0, 16, 128, 128},
              {255, 0, 0, 63, 102, 240},
              {0, 255, 0, 173, 42, 26},
              {0, 0, 255, 32, 240, 118}};
  for (const auto& bar : bars) {
    Image im(4, 2);
    for (std::size_t i = 0; i < im.rgba.size(); i += 4) {
      im.rgba[i] = bar.r;
      im.rgba[i + 1] = bar.g;
      im.rgba[i + 2] = bar.b;
      im.rgba[i + 3] = static_cast<std::uint8_t>(i * 37);  // alpha is ignored
    }
    const Yuv got = convert(im);
    for (auto y : got.y) EXPECT_EQ(y, bar.y);
    for (auto u : got.u) EXPECT_EQ(u, bar.u);
    for (auto v : got.v) EXPECT_EQ(v, bar.v);
  }
}

TEST(RgbaToYuv420, ReadsBottomUpRowsThroughANegativeStride) {
  const Image im = testing::moving_disc_frame(64, 36, 1);
  Image flipped(64, 36);
  const std::size_t row = 64 * 4;
  for (int y = 0; y < 36; ++y)
    std::copy_n(im.rgba.begin() + static_cast<std::ptrdiff_t>(y * row), row,
                flipped.rgba.begin() + static_cast<std::ptrdiff_t>((35 - y) * row));
  Yuv from_bottom(64, 36);
  rgba_to_yuv420_bt709(flipped.rgba.data() + 35 * row, 64, 36, -static_cast<int>(row),
                       from_bottom.planes());
  const Yuv direct = convert(im);
  EXPECT_EQ(from_bottom.y, direct.y);
  EXPECT_EQ(from_bottom.u, direct.u);
  EXPECT_EQ(from_bottom.v, direct.v);
}

TEST(RgbaToYuv420, AgreesWithLibswscale) {
  // The converter it replaced (bicubic, accurate rounding, full chroma input): luma equal within
  // a level; chroma filtered a little differently, so compared as PSNR.
  const int w = 320, h = 180;
  const Image im = testing::moving_disc_frame(w, h, 5);
  const Yuv ours = convert(im);
  SwsContext* sws = sws_getContext(w, h, AV_PIX_FMT_RGBA, w, h, AV_PIX_FMT_YUV420P,
                                   SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INP, nullptr,
                                   nullptr, nullptr);
  ASSERT_NE(sws, nullptr);
  const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
  sws_setColorspaceDetails(sws, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
  Yuv theirs(w, h);
  const std::uint8_t* src[1] = {im.rgba.data()};
  const int src_stride[1] = {w * 4};
  std::uint8_t* dst[3] = {theirs.y.data(), theirs.u.data(), theirs.v.data()};
  const int dst_stride[3] = {w, w / 2, w / 2};
  sws_scale(sws, src, src_stride, 0, h, dst, dst_stride);
  sws_freeContext(sws);
  int worst_luma = 0;
  for (std::size_t i = 0; i < ours.y.size(); ++i)
    worst_luma = std::max(worst_luma, std::abs(ours.y[i] - theirs.y[i]));
  EXPECT_LE(worst_luma, 1);
  EXPECT_GE(testing::psnr(ours.u.data(), theirs.u.data(), ours.u.size(), 1), 40.0);
  EXPECT_GE(testing::psnr(ours.v.data(), theirs.v.data(), ours.v.size(), 1), 40.0);
}

}  // namespace
}  // namespace toptrace::media
