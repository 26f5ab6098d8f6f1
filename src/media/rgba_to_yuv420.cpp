#include "media/rgba_to_yuv420.hpp"

#include <cstddef>
#include <vector>

#define TOPTRACE_RESTRICT __restrict__  // rows never overlap: lets the loops vectorise

namespace toptrace::media {
namespace {

// All arithmetic is in 16-bit lanes (products' high halves), which the compiler turns into
// 8-pixel vector instructions on any x86-64 (SSE2 has no 32-bit multiply): ~4x libswscale.
// BT.709 luma weights; limited range scales Y' by 219/255, Cb and Cr by 224/255.
constexpr double kR = 0.2126, kB = 0.0722, kG = 1.0 - kR - kB;
constexpr double kCb = 224.0 / 255.0 / (2.0 * (1.0 - kB)), kCr = 224.0 / 255.0 / (2.0 * (1.0 - kR));

constexpr std::uint16_t unsigned16(double c) {  // c · 2^16, c in [0, 1)
  return static_cast<std::uint16_t>(c * 65536.0 + 0.5);
}
constexpr std::int16_t signed15(double c) {  // c · 2^15, c in (−1, 1)
  return static_cast<std::int16_t>(c * 32768.0 + (c < 0 ? -0.5 : 0.5));
}
constexpr std::uint16_t kYr = unsigned16(219.0 / 255.0 * kR), kYg = unsigned16(219.0 / 255.0 * kG),
                        kYb = unsigned16(219.0 / 255.0 * kB);
// Cb = (B' − Y') / (2 (1 − kB)), Cr = (R' − Y') / (2 (1 − kR)).
constexpr std::int16_t kUr = signed15(-kR * kCb), kUg = signed15(-kG * kCb),
                       kUb = signed15((1.0 - kB) * kCb);
constexpr std::int16_t kVr = signed15((1.0 - kR) * kCr), kVg = signed15(-kG * kCr),
                       kVb = signed15(-kB * kCr);

// (a · b) >> 16: one vector instruction (pmulhuw, pmulhw) per 8 pixels.
inline std::uint16_t high_u(std::uint16_t a, std::uint16_t b) {
  return static_cast<std::uint16_t>((static_cast<std::uint32_t>(a) * b) >> 16);
}
inline std::int16_t high_s(std::int16_t a, std::int16_t b) {
  return static_cast<std::int16_t>((static_cast<std::int32_t>(a) * b) >> 16);
}

// One row's channels split out of RGBA (alpha dropped), so that the loops below vectorise.
struct Channels {
  std::vector<std::uint16_t> r, g, b;
  explicit Channels(int width) : r(width), g(width), b(width) {}
};

void split(const std::uint8_t* TOPTRACE_RESTRICT src, int width, Channels& c) {
  std::uint16_t* TOPTRACE_RESTRICT r = c.r.data();
  std::uint16_t* TOPTRACE_RESTRICT g = c.g.data();
  std::uint16_t* TOPTRACE_RESTRICT b = c.b.data();
  for (int x = 0; x < width; ++x) {
    r[x] = src[4 * x];
    g[x] = src[4 * x + 1];
    b[x] = src[4 * x + 2];
  }
}

// Y = 16 + Σ c·x in 1/256 steps: each channel · 256 times its weight · 2^16, high half.
void luma_row(const Channels& c, int width, std::uint8_t* TOPTRACE_RESTRICT dst) {
  const std::uint16_t* TOPTRACE_RESTRICT r = c.r.data();
  const std::uint16_t* TOPTRACE_RESTRICT g = c.g.data();
  const std::uint16_t* TOPTRACE_RESTRICT b = c.b.data();
  for (int x = 0; x < width; ++x) {
    const std::uint16_t sum = static_cast<std::uint16_t>(
        high_u(static_cast<std::uint16_t>(r[x] << 8), kYr) +
        high_u(static_cast<std::uint16_t>(g[x] << 8), kYg) +
        high_u(static_cast<std::uint16_t>(b[x] << 8), kYb) + (16 << 8) + 128);
    dst[x] = static_cast<std::uint8_t>(sum >> 8);
  }
}

// Each channel of the two rows summed (≤ 510) into `a`.
void add_row(std::uint16_t* TOPTRACE_RESTRICT a, const std::uint16_t* TOPTRACE_RESTRICT b,
             int width) {
  for (int x = 0; x < width; ++x) a[x] = static_cast<std::uint16_t>(a[x] + b[x]);
}
void add_rows(Channels& a, const Channels& b, int width) {
  add_row(a.r.data(), b.r.data(), width);
  add_row(a.g.data(), b.g.data(), width);
  add_row(a.b.data(), b.b.data(), width);
}

// The 2 × 2 block sums of the row pair from its column sums s: 2 (s[2i] + s[2i + 1]), each
// 8 pixels' worth (≤ 2040) so that the chroma below scales by a power of two.
void taps(const std::uint16_t* TOPTRACE_RESTRICT s, int width,
          std::int16_t* TOPTRACE_RESTRICT out) {
  for (int i = 0; i < width / 2; ++i)
    out[i] = static_cast<std::int16_t>(2 * (s[2 * i] + s[2 * i + 1]));
}

// 64 (C − 128) = Σ (16 s) · c·2^15 >> 16 over the channels (s holds 8 pixels: 8 · 8 = 64).
void chroma_row(const std::int16_t* TOPTRACE_RESTRICT r, const std::int16_t* TOPTRACE_RESTRICT g,
                const std::int16_t* TOPTRACE_RESTRICT b, int n, std::int16_t cr, std::int16_t cg,
                std::int16_t cb, std::uint8_t* TOPTRACE_RESTRICT dst) {
  for (int i = 0; i < n; ++i) {
    const int sum = high_s(static_cast<std::int16_t>(r[i] << 4), cr) +
                    high_s(static_cast<std::int16_t>(g[i] << 4), cg) +
                    high_s(static_cast<std::int16_t>(b[i] << 4), cb);
    dst[i] = static_cast<std::uint8_t>((sum + (128 << 6) + 32) >> 6);
  }
}

}  // namespace

void rgba_to_yuv420_bt709(const std::uint8_t* rgba, int width, int height, int stride,
                          const Yuv420Planes& out) {
  Channels top(width), bottom(width);
  const int half = width / 2;
  std::vector<std::int16_t> tr(half), tg(half), tb(half);
  for (int y = 0; y < height; y += 2) {
    const std::uint8_t* row = rgba + static_cast<std::ptrdiff_t>(y) * stride;
    split(row, width, top);
    split(row + stride, width, bottom);
    luma_row(top, width, out.y + static_cast<std::ptrdiff_t>(y) * out.y_stride);
    luma_row(bottom, width, out.y + static_cast<std::ptrdiff_t>(y + 1) * out.y_stride);
    add_rows(top, bottom, width);
    taps(top.r.data(), width, tr.data());
    taps(top.g.data(), width, tg.data());
    taps(top.b.data(), width, tb.data());
    const std::ptrdiff_t c = static_cast<std::ptrdiff_t>(y / 2);
    chroma_row(tr.data(), tg.data(), tb.data(), half, kUr, kUg, kUb, out.u + c * out.u_stride);
    chroma_row(tr.data(), tg.data(), tb.data(), half, kVr, kVg, kVb, out.v + c * out.v_stride);
  }
}

}  // namespace toptrace::media
