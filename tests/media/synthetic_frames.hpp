#pragma once
// Text-free synthetic pictures for media tests: a colour gradient with a moving disc.
#include <cstdint>

#include "util/image.hpp"

namespace toptrace::media::testing {

// Frame k of a w x h animation: a diagonal RGB gradient and a disc of radius h/6 that moves
// right by w/40 per frame and changes colour.
Image moving_disc_frame(int w, int h, int k);

// A figure like a rendered top: white background, a thin closed trace curve (3 px wide) and
// a small top of six discs in alternating colours, all anti-aliased; the camera may be
// turned about the image centre.
struct FigureOptions {
  double camera_turn_deg = 0;                 // rotation of the whole drawing
  std::uint8_t trace_rgb[3] = {30, 60, 200};  // the trace colour
  bool draw_trace = true;
  bool sectors = true;  // alternate the top's colours (else one colour)
};
Image trace_figure(int w, int h, const FigureOptions& options = {});

// Every edge pixel (one that differs from its right or lower neighbour) moved by a random
// -levels..+levels per colour channel: how llvmpipe builds differ across CPUs.
Image with_edge_jitter(const Image& image, int levels, std::uint32_t seed);

// Every colour channel of every pixel moved by exactly one level, up or down at random (seeded).
Image with_unit_noise(const Image& image, std::uint32_t seed);
// Every colour channel of every pixel plus a random -levels ... +levels (uniform, seeded), clamped
// to 0 ... 255: what another encoder, driver or colour conversion does, and no one sees at ±1 or
// ±2. On white, the clamp leaves a field of 253 ... 255: no flat area stays exactly flat.
Image with_noise(const Image& image, int levels, std::uint32_t seed);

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
