#include "render/sector_blur.hpp"

#include <algorithm>
#include <cmath>

#include "util/angles.hpp"
#include "viz/shutter.hpp"

namespace toptrace::render {
namespace {

glm::dvec4 colour_of(const std::vector<Color>& palette, int used, int j) {
  const Color& c = palette[static_cast<std::size_t>(j % used)];
  return {c.r, c.g, c.b, c.a};
}

int used_colors(const std::vector<Color>& palette, int max_palette) {
  return std::max(1, std::min<int>(max_palette, static_cast<int>(palette.size())));
}

}  // namespace

SectorBlur sector_blur(const std::vector<Color>& palette, int max_palette, int sectors,
                       double sweep_rad) {
  SectorBlur b;
  const int used = used_colors(palette, max_palette);
  b.period = viz::sector_period(sectors, static_cast<std::size_t>(used));
  b.sweep_sectors = static_cast<float>(sweep_rad * sectors / kRadPerRev);
  glm::dvec4 c(0.0), cc(0.0);
  for (int r = 0; r <= b.period; ++r) {
    b.cum.emplace_back(c);
    b.cum2.emplace_back(cc);
    if (r == b.period) break;
    cc += c;
    c += colour_of(palette, used, r);
  }
  return b;
}

glm::vec4 blurred_sector_color(const SectorBlur& blur, const std::vector<Color>& palette,
                               int max_palette, double s, double w) {
  const int used = used_colors(palette, max_palette);
  const double M = blur.period, D = blur.sweep_sectors;
  const glm::dvec4 S(blur.cum[static_cast<std::size_t>(blur.period)]);
  const glm::dvec4 CC_M(blur.cum2[static_cast<std::size_t>(blur.period)]);
  const auto G = [&](double u) {  // as swept_integral in mesh.frag
    const double n = std::floor(u), f = u - n, q = std::floor((n + 0.5) / M);
    const int r = std::clamp(static_cast<int>(n - q * M + 0.5), 0, blur.period - 1);
    const glm::dvec4 C_r(blur.cum[static_cast<std::size_t>(r)]);
    const glm::dvec4 CC_r(blur.cum2[static_cast<std::size_t>(r)]);
    const glm::dvec4 Fn = q * S + C_r;
    const glm::dvec4 Gn = (0.5 * M * q * (q - 1) + (r + 0.5) * q) * S + q * CC_M + CC_r + 0.5 * C_r;
    return Gn + f * Fn + 0.5 * f * f * colour_of(palette, used, r);
  };
  s -= M * std::floor(s / M);
  const double h = 0.5 * (D + w), g = 0.5 * (D - w);
  const double u = s + M * std::ceil((h + 1) / M);
  return glm::vec4((G(u + h) - G(u + g) - G(u - g) + G(u - h)) / (w * D));
}

}  // namespace toptrace::render
