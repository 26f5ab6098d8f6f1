#pragma once
// Exact area averaging (box filter): thumbnails (thumbnail.hpp) and the grey images of the
// perceptual hashes (regression/image_hash.hpp) are resized by it.
#include <cstddef>
#include <vector>

#include "util/image.hpp"

namespace toptrace::media {

// The input pixels [first, last] an output cell covers, with the weights of the two partial
// end pixels; interior pixels weigh `inner`. Weights of one cell sum to 1 (a mean).
struct Span {
  int first = 0;
  int last = 0;
  double first_weight = 1;
  double last_weight = 0;
  double inner = 0;
};

// Exact area averaging of `in` samples to `out` cells. In units of 1/out input pixels, cell
// j covers [j*in, (j+1)*in) and pixel i covers [i*out, (i+1)*out).
std::vector<Span> area_spans(int in, int out);

// The mean of the samples v[first*stride .. last*stride] with the span's weights.
template <typename T>
T span_mean(const Span& s, const T* v, std::ptrdiff_t stride) {
  if (s.first == s.last) return v[s.first * stride];
  T inner = 0;
  for (int i = s.first + 1; i < s.last; ++i) inner += v[i * stride];
  return static_cast<T>(s.first_weight * v[s.first * stride] + s.inner * inner +
                        s.last_weight * v[s.last * stride]);
}

// `image` resized to w x h by area averaging, each RGBA channel separately, rounded.
Image area_resize(const Image& image, int w, int h);

}  // namespace toptrace::media
