#include "golden_check.hpp"

#include <fmt/format.h>

#include "media/image_hash.hpp"

namespace toptrace::golden {

media::GoldenTolerance golden_tolerance() {
  return media::GoldenTolerance{};
}

EntryCheck check_entry(const Entry& baseline, const Image& baseline_thumbnail, const Image& result,
                       bool environment_matches, const media::GoldenTolerance& tolerance) {
  EntryCheck c;
  if (result.width != baseline.width || result.height != baseline.height) {
    c.message = fmt::format("size {}x{}, the baseline is {}x{}", result.width, result.height,
                            baseline.width, baseline.height);
    return c;
  }
  c.perceptual =
      media::check_golden(result, baseline.phash, baseline.dhash, baseline_thumbnail, tolerance);
  c.sha_equal = media::pixel_sha256(result) == baseline.sha256;
  c.sha_required = environment_matches;
  c.pass = c.perceptual.pass && (c.sha_equal || !c.sha_required);
  const media::GoldenVerdict& v = c.perceptual;
  c.message = fmt::format(
      "pHash distance {}, dHash distance {} (max {}); thumbnail pixels over {} levels: {} of {} "
      "(max {:.2f} %); sha256 {}{}",
      v.hashes.phash, v.hashes.dhash, tolerance.max_hamming, tolerance.thumbnail_threshold,
      v.thumbnail_pixels_over, v.thumbnail_pixels, 100 * tolerance.max_fraction_over,
      c.sha_equal ? "equal" : "differs",
      c.sha_equal ? ""
                  : (c.sha_required ? " (required: same environment)"
                                    : " (not required: other environment)"));
  if (!v.pass) c.message = "looks different: " + v.reason + ". " + c.message;
  return c;
}

}  // namespace toptrace::golden
