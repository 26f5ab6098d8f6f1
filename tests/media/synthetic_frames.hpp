#pragma once
// Text-free synthetic pictures for media tests: a colour gradient with a moving disc.
#include <cstdint>

#include "util/image.hpp"

namespace toptrace::media::testing {

// Frame k of a w x h animation: a diagonal RGB gradient and a disc of radius h/6 that moves
// right by w/40 per frame and changes colour.
Image moving_disc_frame(int w, int h, int k);

// Every colour channel of every pixel moved by exactly one level, up or down at random (seeded).
Image with_unit_noise(const Image& image, std::uint32_t seed);

// The picture shifted right by `dx` pixels (the left edge column repeats).
Image shifted(const Image& image, int dx);

// Left-right mirror image.
Image mirrored(const Image& image);

// R and B swapped.
Image recoloured(const Image& image);

// Peak signal-to-noise ratio (dB) between two 8-bit planes of `n` samples with `stride`
// between samples; +inf when equal.
double psnr(const std::uint8_t* a, const std::uint8_t* b, std::size_t n, std::size_t stride);

}  // namespace toptrace::media::testing
