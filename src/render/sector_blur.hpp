#pragma once
// The uniforms of mesh.frag's TOPTRACE_BLUR: a cone's body-fixed sectors averaged over the angle
// the body turns during the exposure. The colour pattern around the cone, c(s) for s in sector
// units, is piecewise constant and periodic; its average over a box of D sectors (the sweep),
// after the pixel's own box of w sectors (the anti-aliasing), is a second difference of G, the
// second antiderivative of c, which the shader evaluates from these cumulative sums in O(1).
#include <glm/vec4.hpp>
#include <vector>

#include "util/color.hpp"

namespace toptrace::render {

// Below this sweep (sectors) a frame is drawn as an instant: the blur would move no pixel.
inline constexpr double kMinSweepSectors = 1e-3;

struct SectorBlur {
  float sweep_sectors = 0;      // D
  int period = 1;               // M: the colours repeat every M sectors
  std::vector<glm::vec4> cum;   // C_r = Σ c_j, j < r, r = 0..M
  std::vector<glm::vec4> cum2;  // CC_r = Σ C_j, j < r, r = 0..M
};

// For `sectors` sectors coloured palette[j mod palette.size()] (at most `max_palette` used) and
// a sweep of `sweep_rad`: the period is the palette's length when it divides the sector count,
// else the whole turn.
SectorBlur sector_blur(const std::vector<Color>& palette, int max_palette, int sectors,
                       double sweep_rad);

// What the shader computes, on the CPU: the colour at s (sector units) averaged over a box of
// w and one of D sectors centred on s (for tests of the closed form).
glm::vec4 blurred_sector_color(const SectorBlur& blur, const std::vector<Color>& palette,
                               int max_palette, double s, double w);

}  // namespace toptrace::render
