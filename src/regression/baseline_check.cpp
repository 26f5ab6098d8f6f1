#include "regression/baseline_check.hpp"

#include <fmt/format.h>

#include <tuple>

#include "media/thumbnail.hpp"
#include "util/error.hpp"

namespace toptrace::regression {
namespace {

// Smaller is closer: a baseline of another size is farthest, one that looks the same closest.
auto distance_key(const BaselineCheck& c) {
  return std::make_tuple(!c.same_size, !c.perceptual.pass, c.perceptual.thumbnail_pixels_over,
                         c.perceptual.hashes.phash + c.perceptual.hashes.dhash);
}

}  // namespace

const char* check_kind_name(CheckKind kind) {
  return kind == CheckKind::Exact ? "exact" : "perceptual";
}

PictureDigest digest(const Image& image, int thumbnail_side) {
  return {image.width, image.height, hash_image(image), media::thumbnail(image, thumbnail_side)};
}

BaselineCheck check_baseline(const Baseline& baseline, const Image& baseline_thumbnail,
                             const PictureDigest& result, ShaRule sha_rule,
                             const GoldenTolerance& tolerance) {
  const bool exact = sha_rule == ShaRule::Required;
  BaselineCheck c;
  c.kind = exact ? CheckKind::Exact : CheckKind::Perceptual;
  if (result.width != baseline.width || result.height != baseline.height) {
    c.message = fmt::format("size {}x{}, the baseline is {}x{}", result.width, result.height,
                            baseline.width, baseline.height);
    return c;
  }
  c.same_size = true;
  c.perceptual = check_golden(result.hashes, result.thumbnail, baseline.phash, baseline.dhash,
                              baseline_thumbnail, tolerance);
  c.sha_equal = result.hashes.sha256 == baseline.sha256;
  c.pass = c.perceptual.pass && (c.sha_equal || !exact);
  const GoldenVerdict& v = c.perceptual;
  const char* why_sha = exact ? " (required: same environment)"
                        : sha_rule == ShaRule::OtherEnvironment
                            ? " (not required: other environment)"
                            : " (not required: perceptual check)";
  c.message = fmt::format(
      "pHash distance {}, dHash distance {} (max {}); thumbnail pixels over {} levels: {} of {} "
      "(max {:.2f} %); sha256 {}{}",
      v.hashes.phash, v.hashes.dhash, tolerance.max_hamming, tolerance.thumbnail_threshold,
      v.thumbnail_pixels_over, v.thumbnail_pixels, 100 * tolerance.max_fraction_over,
      c.sha_equal ? "equal" : "differs", c.sha_equal ? "" : why_sha);
  if (!v.pass) c.message = "looks different: " + v.reason + ". " + c.message;
  return c;
}

EntryCheck check_entry(const LibraryEntry& entry, const std::vector<Image>& thumbnails,
                       const PictureDigest& result, CheckMode mode, const Environment& now,
                       const std::vector<Environment>& recorded, const GoldenTolerance& tolerance) {
  if (entry.baselines.empty() || thumbnails.size() != entry.baselines.size())
    throw RuntimeError(fmt::format("check_entry: {} baselines, {} thumbnails",
                                   entry.baselines.size(), thumbnails.size()));
  EntryCheck out;
  out.baselines = entry.baselines.size();
  for (std::size_t i = 0; i < entry.baselines.size(); ++i) {
    const Baseline& b = entry.baselines[i];
    const bool same_environment =
        b.environment >= 0 && b.environment < static_cast<int>(recorded.size()) &&
        exact_applies(recorded[static_cast<std::size_t>(b.environment)], now);
    const ShaRule rule = mode == CheckMode::Perceptual ? ShaRule::NotAsked
                         : same_environment            ? ShaRule::Required
                                                       : ShaRule::OtherEnvironment;
    BaselineCheck c = check_baseline(b, thumbnails[i], result, rule, tolerance);
    c.baseline = i;
    if (c.pass) {
      out.pass = true;
      out.best = std::move(c);
      break;
    }
    if (i == 0 || distance_key(c) < distance_key(out.best)) out.best = std::move(c);
  }
  out.message = out.best.message;
  if (out.baselines > 1)
    out.message = fmt::format("{} {} of {}: {}", out.pass ? "matches baseline" : "closest baseline",
                              out.best.baseline + 1, out.baselines, out.message);
  return out;
}

}  // namespace toptrace::regression
