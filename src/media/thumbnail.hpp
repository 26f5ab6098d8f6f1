#pragma once
// Small copies of pictures: a sweep's index, the baselines of a hash library and the per-pixel
// checks of the regression layer (regression/image_compare.hpp) across machines.
#include "util/image.hpp"

namespace toptrace::media {

// A small copy: area averaged (box filter, each RGBA channel) so the longer side is `max_side`
// (never enlarged). Images with any alpha < 255 are averaged premultiplied and un-premultiplied
// after (colour 0 where alpha is 0), so the colour a renderer leaves under alpha 0 does not matter.
Image thumbnail(const Image& image, int max_side = 160);

// Any pixel with alpha < 255.
bool has_transparency(const Image& image);

// Colour times alpha: what a pixel adds over any background. The colour under alpha 0 (which
// renderers leave as they like) becomes 0, so it cannot count as a difference.
Image premultiplied(const Image& image);

}  // namespace toptrace::media
