#include "media/area_resize.hpp"

#include <cmath>

namespace toptrace::media {

std::vector<Span> area_spans(int in, int out) {
  std::vector<Span> spans(out);
  for (int j = 0; j < out; ++j) {
    const long long begin = static_cast<long long>(j) * in, end = begin + in;
    Span& s = spans[j];
    s.first = static_cast<int>(begin / out);
    s.last = static_cast<int>((end - 1) / out);
    if (s.first == s.last) continue;  // the cell lies inside one pixel: weight 1
    s.first_weight = static_cast<double>((static_cast<long long>(s.first + 1) * out - begin)) / in;
    s.last_weight = static_cast<double>((end - static_cast<long long>(s.last) * out)) / in;
    s.inner = static_cast<double>(out) / in;
  }
  return spans;
}

Image area_resize(const Image& image, int w, int h) {
  const auto xs = area_spans(image.width, w), ys = area_spans(image.height, h);
  // Horizontal pass into floats (image.height x w x 4), then vertical.
  std::vector<float> row(static_cast<std::size_t>(image.width) * 4);
  std::vector<float> rows(static_cast<std::size_t>(image.height) * w * 4);
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t* p = image.pixel(0, y);
    for (std::size_t i = 0; i < row.size(); ++i) row[i] = p[i];
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 4; ++c)
        rows[(static_cast<std::size_t>(y) * w + x) * 4 + c] = span_mean(xs[x], row.data() + c, 4);
  }
  Image out(w, h);
  const std::ptrdiff_t stride = static_cast<std::ptrdiff_t>(w) * 4;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 4; ++c) {
        const float v = span_mean(ys[y], rows.data() + x * 4 + c, stride);
        out.pixel(x, y)[c] =
            static_cast<std::uint8_t>(std::lround(std::fmin(255.0f, std::fmax(0.0f, v))));
      }
  return out;
}

}  // namespace toptrace::media
