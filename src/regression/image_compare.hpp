#pragma once
// Pixel-by-pixel and perceptual comparison of two images, for regression tests and
// `toptrace hash --compare`.
#include <cstdint>
#include <string>

#include "media/thumbnail.hpp"  // thumbnail(), the baselines' small copies
#include "regression/image_hash.hpp"
#include "util/image.hpp"

namespace toptrace::regression {

struct PixelDiff {
  int max_abs_diff = 0;          // largest |a - b| over every pixel and all four channels
  double rms = 0;                // sqrt(mean (a - b)^2) over every pixel and all four channels
  std::int64_t pixels_over = 0;  // pixels whose largest channel difference exceeds `threshold`
  std::int64_t pixels = 0;       // width * height
  int threshold = 0;
  // For failure reports: `a` in grey, faded to half contrast over white, with every pixel
  // over the threshold painted opaque red (255, 0, 0).
  Image diff;
};

// Throws InputError when the sizes differ. `threshold` is in levels, 0..255.
PixelDiff compare(const Image& a, const Image& b, int threshold);

// Both perceptual hash distances (see image_hash.hpp): the bits that differ where either image
// is sure of them.
struct HashDistance {
  int phash = 0;
  int dhash = 0;
};
HashDistance hash_distance(const Image& a, const Image& b);

// What golden tests should ask. 64-bit hashes alone are too coarse for some changes a reader
// notices. Measured on a synthetic 640x480 figure with a thin trace (golden_check_test.cpp):
// the trace recoloured or a 1-2 degree camera turn move pHash/dHash by only 2/0, the top's
// sectors gone by 4/0, while ±1 level noise moves them by up to 2. Thumbnails (160 px) compared
// pixel by pixel separate all of these: ±1 noise and ±3 (even ±8) levels of jitter on every
// edge pixel (llvmpipe builds differ by 1-3) leave 0 of 19200 thumbnail pixels over 8 levels;
// the changes above, a missing trace or a 1 pixel shift put 371-838 (1.9-4.4 %) over.
// Real renders at the golden size (320x240, tests/golden/golden_sensitivity_test.cpp) agree:
// ±1 noise and ±1-3 edge jitter leave 0 of 19200 over; recoloured trace 197, 2 degree turn
// ~1400, no trace 191, plain sectors 302, label e1 -> x1 59 (limit 19), hashes moving 0-4.
// The recommended hash bound: noise moves the hashes by <= 2, so 4 leaves a margin of 2.
inline constexpr int kGoldenMaxHamming = 4;

struct GoldenTolerance {
  int max_hamming = kGoldenMaxHamming;  // pHash and dHash distance each
  int thumbnail_threshold = 8;  // levels; a thumbnail pixel differs when any channel exceeds it
  double max_fraction_over = 0.001;  // of thumbnail pixels
  int thumbnail_side = 160;          // see thumbnail()
};

struct GoldenVerdict {
  bool pass = false;
  HashDistance hashes;
  std::int64_t thumbnail_pixels_over = 0;
  std::int64_t thumbnail_pixels = 0;
  std::string reason;  // empty on pass, else e.g. "pHash distance 9 > 4"
};

// Compares `result` with a baseline known by its hashes and its thumbnail (see thumbnail()).
// Thumbnails with transparency are compared premultiplied (colour × alpha): only what shows.
GoldenVerdict check_golden(const Image& result, std::uint64_t baseline_phash,
                           std::uint64_t baseline_dhash, const Image& baseline_thumbnail,
                           const GoldenTolerance& tolerance = {});

// The same for a result whose hashes and thumbnail (at tolerance.thumbnail_side) are already
// known: hashed once, it can be checked against several baselines.
GoldenVerdict check_golden(const ImageHashes& result_hashes, const Image& result_thumbnail,
                           std::uint64_t baseline_phash, std::uint64_t baseline_dhash,
                           const Image& baseline_thumbnail, const GoldenTolerance& tolerance = {});

// check_golden with `baseline` at hand: the two look the same.
bool looks_same(const Image& result, const Image& baseline, const GoldenTolerance& tolerance = {});

}  // namespace toptrace::regression
