#include "regression/image_compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "media/thumbnail.hpp"
#include "regression/image_hash.hpp"
#include "util/error.hpp"

namespace toptrace::regression {

PixelDiff compare(const Image& a, const Image& b, int threshold) {
  require_input(a.width == b.width && a.height == b.height,
                "cannot compare images of different sizes: " + std::to_string(a.width) + "x" +
                    std::to_string(a.height) + " and " + std::to_string(b.width) + "x" +
                    std::to_string(b.height));
  require_input(threshold >= 0 && threshold <= 255,
                "difference threshold must be in 0..255, got " + std::to_string(threshold));
  PixelDiff out;
  out.threshold = threshold;
  out.pixels = static_cast<std::int64_t>(a.width) * a.height;
  out.diff = Image(a.width, a.height);
  double sum_sq = 0;
  for (std::int64_t i = 0; i < out.pixels; ++i) {
    const std::uint8_t* pa = a.rgba.data() + 4 * i;
    const std::uint8_t* pb = b.rgba.data() + 4 * i;
    int pixel_max = 0;
    for (int c = 0; c < 4; ++c) {
      const int d = std::abs(static_cast<int>(pa[c]) - static_cast<int>(pb[c]));
      pixel_max = std::max(pixel_max, d);
      sum_sq += static_cast<double>(d) * d;
    }
    out.max_abs_diff = std::max(out.max_abs_diff, pixel_max);
    std::uint8_t* pd = out.diff.rgba.data() + 4 * i;
    if (pixel_max > threshold) {
      ++out.pixels_over;
      pd[0] = 255, pd[1] = 0, pd[2] = 0;
    } else {
      const double alpha = pa[3] / 255.0;
      const double grey =
          (0.299 * pa[0] + 0.587 * pa[1] + 0.114 * pa[2]) * alpha + 255 * (1 - alpha);
      const auto faded = static_cast<std::uint8_t>(std::lround(127.5 + grey / 2));
      pd[0] = pd[1] = pd[2] = faded;
    }
    pd[3] = 255;
  }
  out.rms = out.pixels > 0 ? std::sqrt(sum_sq / (4.0 * static_cast<double>(out.pixels))) : 0.0;
  return out;
}

HashDistance hash_distance(const Image& a, const Image& b) {
  const ImageHashes ha = hash_image(a), hb = hash_image(b);
  // A bit counts where either picture is sure of it (image_hash.hpp).
  return HashDistance{perceptual_distance(ha.phash, ha.phash_sure | hb.phash_sure, hb.phash),
                      perceptual_distance(ha.dhash, ha.dhash_sure | hb.dhash_sure, hb.dhash)};
}

GoldenVerdict check_golden(const Image& result, std::uint64_t baseline_phash,
                           std::uint64_t baseline_dhash, const Image& baseline_thumbnail,
                           const GoldenTolerance& tolerance) {
  return check_golden(hash_image(result), media::thumbnail(result, tolerance.thumbnail_side),
                      baseline_phash, baseline_dhash, baseline_thumbnail, tolerance);
}

GoldenVerdict check_golden(const ImageHashes& hashes, const Image& small,
                           std::uint64_t baseline_phash, std::uint64_t baseline_dhash,
                           const Image& baseline_thumbnail, const GoldenTolerance& tolerance) {
  GoldenVerdict verdict;
  // Only bits the result is sure of count: noise decides the others (image_hash.hpp).
  verdict.hashes = {perceptual_distance(hashes.phash, hashes.phash_sure, baseline_phash),
                    perceptual_distance(hashes.dhash, hashes.dhash_sure, baseline_dhash)};
  if (small.width != baseline_thumbnail.width || small.height != baseline_thumbnail.height) {
    verdict.reason = "thumbnail is " + std::to_string(small.width) + "x" +
                     std::to_string(small.height) + ", baseline thumbnail " +
                     std::to_string(baseline_thumbnail.width) + "x" +
                     std::to_string(baseline_thumbnail.height);
    return verdict;
  }
  // Premultiplied, so only what shows counts (for opaque images this changes nothing).
  const bool see_through =
      media::has_transparency(small) || media::has_transparency(baseline_thumbnail);
  const PixelDiff diff =
      see_through ? compare(media::premultiplied(small), media::premultiplied(baseline_thumbnail),
                            tolerance.thumbnail_threshold)
                  : compare(small, baseline_thumbnail, tolerance.thumbnail_threshold);
  verdict.thumbnail_pixels_over = diff.pixels_over;
  verdict.thumbnail_pixels = diff.pixels;
  auto fail = [&](const std::string& why) {
    verdict.reason += (verdict.reason.empty() ? "" : "; ") + why;
  };
  if (verdict.hashes.phash > tolerance.max_hamming)
    fail("pHash distance " + std::to_string(verdict.hashes.phash) + " > " +
         std::to_string(tolerance.max_hamming));
  if (verdict.hashes.dhash > tolerance.max_hamming)
    fail("dHash distance " + std::to_string(verdict.hashes.dhash) + " > " +
         std::to_string(tolerance.max_hamming));
  if (static_cast<double>(diff.pixels_over) > tolerance.max_fraction_over * diff.pixels)
    fail(std::to_string(diff.pixels_over) + " of " + std::to_string(diff.pixels) +
         " thumbnail pixels differ by more than " + std::to_string(tolerance.thumbnail_threshold) +
         " levels");
  verdict.pass = verdict.reason.empty();
  return verdict;
}

bool looks_same(const Image& result, const Image& baseline, const GoldenTolerance& tolerance) {
  const ImageHashes base = hash_image(baseline);
  return check_golden(result, base.phash, base.dhash,
                      media::thumbnail(baseline, tolerance.thumbnail_side), tolerance)
      .pass;
}

}  // namespace toptrace::regression
