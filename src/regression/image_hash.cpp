#include "regression/image_hash.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <numbers>
#include <vector>

#include "media/area_resize.hpp"
#include "media/sha256.hpp"
#include "util/error.hpp"

namespace toptrace::regression {
namespace {

void require_valid(const Image& image) {
  require_input(image.width > 0 && image.height > 0, "cannot hash an empty image (" +
                                                         std::to_string(image.width) + "x" +
                                                         std::to_string(image.height) + ")");
  require_input(image.rgba.size() == static_cast<std::size_t>(image.width) * image.height * 4,
                "image buffer holds " + std::to_string(image.rgba.size()) + " bytes, expected " +
                    std::to_string(static_cast<std::size_t>(image.width) * image.height * 4));
}

// Values closer than this (in grey levels) count as equal, so uniform areas give 0 bits
// whatever the rounding of the weights (which is ~1e-10 levels in double precision).
constexpr double kTie = 1e-6;

// Grey (see the header) of one image row into `grey`. Integer weights first, so equal pixels
// give exactly equal values: ((299 R + 587 G + 114 B) a + 255000 (255 - a)) / 255000.
void grey_row(const Image& image, int y, std::vector<double>& grey) {
  const std::uint8_t* p = image.pixel(0, y);
  for (int x = 0; x < image.width; ++x, p += 4) {
    const int luma = 299 * p[0] + 587 * p[1] + 114 * p[2];
    grey[x] = (luma * p[3] + 255000 * (255 - p[3])) * (1.0 / 255000.0);
  }
}

// The grey image area-averaged to 32x32 (for pHash) and 9x8 (for dHash) in one pass.
struct SmallGreys {
  std::array<double, 32 * 32> p{};  // row-major, 32 wide
  std::array<double, 9 * 8> d{};    // row-major, 9 wide
};

SmallGreys small_greys(const Image& image) {
  const int w = image.width, h = image.height;
  const auto x32 = media::area_spans(w, 32), x9 = media::area_spans(w, 9);
  // Horizontally reduced rows: h x 32 and h x 9.
  std::vector<double> rows32(static_cast<std::size_t>(h) * 32),
      rows9(static_cast<std::size_t>(h) * 9);
  std::vector<double> grey(w);
  for (int y = 0; y < h; ++y) {
    grey_row(image, y, grey);
    for (int j = 0; j < 32; ++j) rows32[y * 32 + j] = media::span_mean(x32[j], grey.data(), 1);
    for (int j = 0; j < 9; ++j) rows9[y * 9 + j] = media::span_mean(x9[j], grey.data(), 1);
  }
  SmallGreys out;
  const auto y32 = media::area_spans(h, 32), y8 = media::area_spans(h, 8);
  for (int r = 0; r < 32; ++r)
    for (int c = 0; c < 32; ++c)
      out.p[r * 32 + c] = media::span_mean(y32[r], rows32.data() + c, 32);
  for (int r = 0; r < 8; ++r)
    for (int c = 0; c < 9; ++c) out.d[r * 9 + c] = media::span_mean(y8[r], rows9.data() + c, 9);
  return out;
}

// A hash and its sure bits (image_hash.hpp).
struct Bits {
  std::uint64_t hash = 0;
  std::uint64_t sure = 0;
  void push(double value, double reference, double dead_zone) {
    hash = (hash << 1) | (value > reference + kTie ? 1u : 0u);
    sure = (sure << 1) | (std::abs(value - reference) > dead_zone ? 1u : 0u);
  }
};

Bits phash_bits(const std::array<double, 32 * 32>& g) {
  // cos(pi u (2n+1) / 64) for the 8 lowest frequencies u.
  double basis[8][32];
  for (int u = 0; u < 8; ++u)
    for (int n = 0; n < 32; ++n) basis[u][n] = std::cos(std::numbers::pi * u * (2 * n + 1) / 64.0);
  double rows[32][8];  // DCT along each row (horizontal frequency u)
  for (int r = 0; r < 32; ++r)
    for (int u = 0; u < 8; ++u) {
      double sum = 0;
      for (int n = 0; n < 32; ++n) sum += basis[u][n] * g[r * 32 + n];
      rows[r][u] = sum;
    }
  std::array<double, 64> d{};  // D[v][u], v vertical frequency
  for (int v = 0; v < 8; ++v)
    for (int u = 0; u < 8; ++u) {
      double sum = 0;
      for (int r = 0; r < 32; ++r) sum += basis[v][r] * rows[r][u];
      d[v * 8 + u] = sum / 1024;  // scaled so D[0][0] is the mean grey
    }
  std::array<double, 64> sorted = d;
  std::sort(sorted.begin(), sorted.end());
  const double median = 0.5 * (sorted[31] + sorted[32]);
  Bits bits;
  for (double value : d) bits.push(value, median, kPhashDeadZone);
  return bits;
}

Bits dhash_bits(const std::array<double, 9 * 8>& g) {
  Bits bits;
  for (int r = 0; r < 8; ++r)
    for (int c = 0; c < 8; ++c) bits.push(g[r * 9 + c + 1], g[r * 9 + c], kDhashDeadZone);
  return bits;
}

}  // namespace

std::string pixel_sha256(const Image& image) {
  require_valid(image);
  return media::sha256_hex({reinterpret_cast<const char*>(image.rgba.data()), image.rgba.size()});
}

std::uint64_t phash(const Image& image) {
  require_valid(image);
  return phash_bits(small_greys(image).p).hash;
}

std::uint64_t dhash(const Image& image) {
  require_valid(image);
  return dhash_bits(small_greys(image).d).hash;
}

ImageHashes hash_image(const Image& image) {
  require_valid(image);
  const SmallGreys greys = small_greys(image);
  const Bits p = phash_bits(greys.p), d = dhash_bits(greys.d);
  return ImageHashes{pixel_sha256(image), p.hash, d.hash, p.sure, d.sure};
}

std::string hash_hex(std::uint64_t hash) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string text(16, '0');
  for (int i = 15; i >= 0; --i, hash >>= 4) text[i] = kHex[hash & 15];
  return text;
}

std::uint64_t parse_hash_hex(std::string_view text) {
  require_input(text.size() == 16, "perceptual hash '" + std::string(text) +
                                       "' must be 16 hex digits, found " +
                                       std::to_string(text.size()) + " characters");
  std::uint64_t hash = 0;
  for (char c : text) {
    int digit = -1;
    if (c >= '0' && c <= '9') digit = c - '0';
    if (c >= 'a' && c <= 'f') digit = c - 'a' + 10;
    if (c >= 'A' && c <= 'F') digit = c - 'A' + 10;
    require_input(digit >= 0, "perceptual hash '" + std::string(text) + "' has a non-hex digit '" +
                                  std::string(1, c) + "'");
    hash = (hash << 4) | static_cast<std::uint64_t>(digit);
  }
  return hash;
}

int hamming_distance(std::uint64_t a, std::uint64_t b) {
  return std::popcount(a ^ b);
}

int perceptual_distance(std::uint64_t result, std::uint64_t result_sure, std::uint64_t baseline) {
  return std::popcount((result ^ baseline) & result_sure);
}

}  // namespace toptrace::regression
