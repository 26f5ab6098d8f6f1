// The closed form behind mesh.frag's TOPTRACE_BLUR (render::blurred_sector_color, the same
// arithmetic on the CPU) against a direct numerical average of the sector pattern over the
// pixel's box and the exposure's box, and its limits.
#include "render/sector_blur.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace toptrace::render {
namespace {

const std::vector<Color> kTwo = {rgb(0xe07b39), rgb(0xf4e6cc)};
const std::vector<Color> kThree = {rgb(0xff0000), rgb(0x00ff00), rgb(0x0000ff)};

// The colour at s (sector units) of `sectors` sectors, palette cycled.
glm::dvec4 pattern(const std::vector<Color>& palette, int sectors, double s) {
  s -= sectors * std::floor(s / sectors);
  const int j = static_cast<int>(std::floor(s)) % sectors;
  const Color& c = palette[static_cast<std::size_t>(j) % palette.size()];
  return {c.r, c.g, c.b, c.a};
}

// Midpoint rule over both boxes: x over w, y over D, 2000 × 2000 points.
glm::dvec4 numeric(const std::vector<Color>& palette, int sectors, double s, double w, double D) {
  constexpr int n = 2000;
  glm::dvec4 sum(0.0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      sum += pattern(palette, sectors, s + ((i + 0.5) / n - 0.5) * w + ((j + 0.5) / n - 0.5) * D);
  return sum / double(n * n);
}

double distance(glm::vec4 a, glm::dvec4 b) {
  return std::max(
      {std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b), std::abs(a.a - b.a)});
}

TEST(SectorBlur, ClosedFormIsTheAverageOverPixelAndExposure) {
  struct Case {
    const std::vector<Color>* palette;
    int sectors;
    double s, w, sweep_sectors;
  };
  for (const Case& c : {Case{&kTwo, 8, 0.3, 0.05, 0.4}, Case{&kTwo, 8, 7.9, 0.2, 1.7},
                        Case{&kTwo, 8, 3.0, 0.01, 6.67}, Case{&kThree, 8, 5.5, 0.1, 2.3},
                        Case{&kThree, 6, 0.01, 0.3, 0.9}, Case{&kTwo, 8, 1.99, 0.02, 0.011}}) {
    const double sweep_rad = c.sweep_sectors * 2 * std::numbers::pi / c.sectors;
    const SectorBlur b = sector_blur(*c.palette, 8, c.sectors, sweep_rad);
    EXPECT_NEAR(b.sweep_sectors, c.sweep_sectors, 1e-5);
    const glm::vec4 closed = blurred_sector_color(b, *c.palette, 8, c.s, c.w);
    const glm::dvec4 direct = numeric(*c.palette, c.sectors, c.s, c.w, c.sweep_sectors);
    EXPECT_LT(distance(closed, direct), 2e-3) << c.s << " " << c.w << " " << c.sweep_sectors;
  }
}

TEST(SectorBlur, PeriodIsThePaletteWhenItDividesTheSectorsElseTheTurn) {
  EXPECT_EQ(sector_blur(kTwo, 8, 8, 0.1).period, 2);
  EXPECT_EQ(sector_blur(kThree, 8, 8, 0.1).period, 8);
  EXPECT_EQ(sector_blur(kThree, 8, 6, 0.1).period, 3);
}

TEST(SectorBlur, WholePeriodsGiveTheMeanColourEverywhere) {
  const SectorBlur b = sector_blur(kTwo, 8, 8, 2 * (2 * 2 * std::numbers::pi / 8));  // 2 periods
  const glm::dvec4 mean = 0.5 * (glm::dvec4(kTwo[0].r, kTwo[0].g, kTwo[0].b, 1) +
                                 glm::dvec4(kTwo[1].r, kTwo[1].g, kTwo[1].b, 1));
  for (double s : {0.0, 0.37, 1.5, 4.99, 7.2})
    EXPECT_LT(distance(blurred_sector_color(b, kTwo, 8, s, 0.05), mean), 1e-5) << s;
}

}  // namespace
}  // namespace toptrace::render
