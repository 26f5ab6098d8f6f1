#include "synthetic_frames.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace toptrace::media::testing {

Image moving_disc_frame(int w, int h, int k) {
  Image image(w, h);
  const double cx = w / 5.0 + k * w / 40.0, cy = h / 2.0, r = h / 6.0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      const double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
      // Anti-aliased edge over ~1 pixel, like a renderer's MSAA.
      const double inside = std::clamp(r - std::sqrt(dx * dx + dy * dy) + 0.5, 0.0, 1.0);
      const double bg[3] = {255.0 * x / w, 255.0 * y / h, 128.0 + 64.0 * std::sin(0.02 * (x + y))};
      const double disc[3] = {230.0, 40.0 + (k * 37) % 180, 30.0};
      for (int c = 0; c < 3; ++c) {
        p[c] = static_cast<std::uint8_t>(std::lround(bg[c] * (1 - inside) + disc[c] * inside));
      }
      p[3] = 255;
    }
  }
  return image;
}

Image trace_figure(int w, int h, const FigureOptions& o) {
  Image image(w, h);
  std::fill(image.rgba.begin(), image.rgba.end(), std::uint8_t{255});
  const double turn = o.camera_turn_deg * std::numbers::pi / 180;
  // A disc of radius r at (x, y) before the camera turn, blended with coverage.
  auto disc = [&](double x, double y, const std::uint8_t* rgb, double r) {
    const double u = x - w / 2.0, v = y - h / 2.0;
    const double cx = u * std::cos(turn) - v * std::sin(turn) + w / 2.0;
    const double cy = u * std::sin(turn) + v * std::cos(turn) + h / 2.0;
    for (int py = static_cast<int>(cy - r - 1); py <= static_cast<int>(cy + r + 1); ++py) {
      for (int px = static_cast<int>(cx - r - 1); px <= static_cast<int>(cx + r + 1); ++px) {
        if (px < 0 || py < 0 || px >= w || py >= h) continue;
        const double a = std::clamp(r - std::hypot(px + 0.5 - cx, py + 0.5 - cy) + 0.5, 0.0, 1.0);
        std::uint8_t* p = image.pixel(px, py);
        for (int c = 0; c < 3; ++c)
          p[c] = static_cast<std::uint8_t>(std::lround(p[c] * (1 - a) + rgb[c] * a));
      }
    }
  };
  if (o.draw_trace) {
    for (int i = 0; i < 4000; ++i) {
      const double t = i * 0.005, wobble = 1 + 0.1 * std::cos(7 * t);
      disc(w / 2.0 + 0.3 * w * std::cos(t) * wobble, h / 2.0 + 0.3 * h * std::sin(t) * wobble,
           o.trace_rgb, 1.5);
    }
  }
  const std::uint8_t red[3] = {200, 40, 40}, yellow[3] = {240, 240, 60};
  for (int s = 0; s < 6; ++s) {
    const std::uint8_t* colour = (o.sectors && s % 2) ? yellow : red;
    disc(w / 2.0 + 0.05 * w * std::cos(s), h / 2.0 + 0.05 * w * std::sin(s), colour, 0.04 * w);
  }
  return image;
}

Image with_edge_jitter(const Image& image, int levels, std::uint32_t seed) {
  Image out = image;
  std::mt19937 random(seed);
  for (int y = 0; y + 1 < image.height; ++y) {
    for (int x = 0; x + 1 < image.width; ++x) {
      const std::uint8_t *p = image.pixel(x, y), *right = image.pixel(x + 1, y),
                         *down = image.pixel(x, y + 1);
      if (std::equal(p, p + 3, right) && std::equal(p, p + 3, down)) continue;
      for (int c = 0; c < 3; ++c) {
        const int v = p[c] + static_cast<int>(random() % (2 * levels + 1)) - levels;
        out.pixel(x, y)[c] = static_cast<std::uint8_t>(std::clamp(v, 0, 255));
      }
    }
  }
  return out;
}

Image with_unit_noise(const Image& image, std::uint32_t seed) {
  Image out = image;
  std::mt19937 random(seed);
  for (std::size_t i = 0; i < out.rgba.size(); ++i) {
    if (i % 4 == 3) continue;  // keep alpha
    int step = (random() & 1) ? 1 : -1;
    if (out.rgba[i] + step < 0 || out.rgba[i] + step > 255) step = -step;  // still exactly 1 level
    out.rgba[i] = static_cast<std::uint8_t>(out.rgba[i] + step);
  }
  return out;
}

Image with_noise(const Image& image, int levels, std::uint32_t seed) {
  Image out = image;
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> step(-levels, levels);
  for (std::size_t i = 0; i < out.rgba.size(); ++i) {
    if (i % 4 == 3) continue;  // keep alpha
    out.rgba[i] = static_cast<std::uint8_t>(std::clamp(out.rgba[i] + step(random), 0, 255));
  }
  return out;
}

Image shifted(const Image& image, int dx) {
  Image out(image.width, image.height);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      std::copy_n(image.pixel(std::max(0, x - dx), y), 4, out.pixel(x, y));
  return out;
}

Image mirrored(const Image& image) {
  Image out(image.width, image.height);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      std::copy_n(image.pixel(image.width - 1 - x, y), 4, out.pixel(x, y));
  return out;
}

Image recoloured(const Image& image) {
  Image out = image;
  for (std::size_t i = 0; i < out.rgba.size(); i += 4) std::swap(out.rgba[i], out.rgba[i + 2]);
  return out;
}

double psnr(const std::uint8_t* a, const std::uint8_t* b, std::size_t n, std::size_t stride) {
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = static_cast<double>(a[i * stride]) - b[i * stride];
    sum += d * d;
  }
  if (sum == 0) return std::numeric_limits<double>::infinity();
  return 10.0 * std::log10(255.0 * 255.0 / (sum / static_cast<double>(n)));
}

}  // namespace toptrace::media::testing
