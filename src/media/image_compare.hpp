#pragma once
// Pixel-by-pixel and perceptual comparison of two images, for regression tests and
// `toptrace hash --compare`.
#include <cstdint>
#include <string>

#include "util/image.hpp"

namespace toptrace::media {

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

// Both perceptual hash distances (see image_hash.hpp).
struct HashDistance {
  int phash = 0;
  int dhash = 0;
};
HashDistance hash_distance(const Image& a, const Image& b);

// What golden tests ask: the pictures look the same.
// `max_hamming` bounds both the pHash and the dHash distance; see kGoldenMaxHamming.
bool perceptually_equal(const Image& a, const Image& b, int max_hamming);

// The recommended bound for perceptually_equal (evidence in tests/media/image_hash_test.cpp
// and the media README section): ±1 level noise on every pixel moves the hashes by 0-2
// bits, while a shift of 2 % of the width, a mirror image or a recolouring moves them by
// well over 8.
inline constexpr int kGoldenMaxHamming = 6;

}  // namespace toptrace::media
