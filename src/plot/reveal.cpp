#include "plot/reveal.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "plot/raster.hpp"
#include "util/error.hpp"

namespace toptrace::plot {
namespace {

PanelMapping mapping_of(const PanelLayout& pl, double sx, double sy) {
  PanelMapping m;
  m.left_px = pl.map.plot.x0 * sx;
  m.right_px = pl.map.plot.x1 * sx;
  m.top_px = pl.map.plot.y0 * sy;
  m.bottom_px = pl.map.plot.y1 * sy;
  m.x_log = pl.x.log;
  m.y_log = pl.y.log;
  m.x_min = pl.x.log ? std::pow(10.0, pl.map.x.min) : pl.map.x.min;
  m.x_max = pl.x.log ? std::pow(10.0, pl.map.x.max) : pl.map.x.max;
  m.y_min = pl.y.log ? std::pow(10.0, pl.map.y.min) : pl.map.y.min;
  m.y_max = pl.y.log ? std::pow(10.0, pl.map.y.max) : pl.map.y.max;
  return m;
}

std::vector<PanelMapping> mappings_of(const Layout& layout, int width_px, int height_px) {
  const double sx = static_cast<double>(width_px) / layout.width_pt;
  const double sy = static_cast<double>(height_px) / layout.height_pt;
  std::vector<PanelMapping> maps;
  for (const PanelLayout& pl : layout.panels) maps.push_back(mapping_of(pl, sx, sy));
  return maps;
}

// Straight-alpha "over".
void blend(std::uint8_t* d, const Color& c) {
  const double sa = c.a, da = d[3] / 255.0, oa = sa + da * (1.0 - sa);
  if (oa <= 0) return;
  const double src[3] = {c.r, c.g, c.b};
  for (int k = 0; k < 3; ++k) {
    const double v = (src[k] * sa + d[k] / 255.0 * da * (1.0 - sa)) / oa;
    d[k] = static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
  }
  d[3] = static_cast<std::uint8_t>(std::lround(oa * 255.0));
}

}  // namespace

std::vector<PanelMapping> pixel_mappings(const Figure& figure, int width_px, int height_px) {
  const Figure fitted = fitted_figure(figure, width_px, height_px, figure.background);
  return mappings_of(fitted_layout(fitted, width_px, height_px), width_px, height_px);
}

RevealChart::RevealChart(const Figure& figure, int width_px, int height_px, const Color& background,
                         Cursor cursor)
    : cursor_(cursor) {
  require_input(
      cursor.width_px >= 1 && cursor.width_px <= 64,
      "plot: cursor width " + std::to_string(cursor.width_px) + " px is out of range [1, 64]");
  const Figure fitted = fitted_figure(figure, width_px, height_px, background);
  const Layout layout = fitted_layout(fitted, width_px, height_px);
  full_ = to_image(
      draw_to_image_surface(fitted, layout, width_px, height_px, Content::Everything).get());
  base_ =
      to_image(draw_to_image_surface(fitted, layout, width_px, height_px, Content::Static).get());
  maps_ = mappings_of(layout, width_px, height_px);
  const double sx = static_cast<double>(width_px) / layout.width_pt;
  const double sy = static_cast<double>(height_px) / layout.height_pt;
  for (std::size_t i = 0; i < layout.panels.size(); ++i) {
    // Curves are clipped to the plot area, markers are not: the region takes in the largest
    // marker, and stays inside the panel's cell (so no neighbour is revealed).
    double marker = 0;
    for (const Marker& m : fitted.panels[i].markers) marker = std::max(marker, m.size_pt);
    const double pad = 0.5 * marker + 2.0;
    const Rect& p = layout.panels[i].map.plot;
    const Rect& c = layout.panels[i].cell;
    auto px = [](double v, double s, int limit) {
      return std::clamp(static_cast<int>(std::floor(v * s)), 0, limit);
    };
    regions_.push_back({px(std::max(p.x0 - pad, c.x0), sx, width_px),
                        px(std::max(p.y0 - pad, c.y0), sy, height_px),
                        px(std::min(p.x1 + pad, c.x1), sx, width_px) + 1,
                        px(std::min(p.y1 + pad, c.y1), sy, height_px) + 1});
    Region& r = regions_.back();
    r.x1 = std::min(r.x1, width_px);
    r.y1 = std::min(r.y1, height_px);
  }
}

void RevealChart::frame(double t, Image& out) const {
  if (out.width != base_.width || out.height != base_.height ||
      out.rgba.size() != base_.rgba.size())
    out = base_;
  else
    std::memcpy(out.rgba.data(), base_.rgba.data(), base_.rgba.size());
  for (std::size_t i = 0; i < maps_.size(); ++i) {
    const PanelMapping& m = maps_[i];
    const Region& r = regions_[i];
    const double xp = m.x_to_px(t);
    if (!std::isfinite(xp)) continue;
    const int column = static_cast<int>(std::floor(xp));
    const int end = std::clamp(column, r.x0, r.x1);  // reveal the columns left of the cursor
    if (end > r.x0)
      for (int y = r.y0; y < r.y1; ++y)
        std::memcpy(out.pixel(r.x0, y), full_.pixel(r.x0, y),
                    static_cast<std::size_t>(end - r.x0) * 4);
    if (xp < m.left_px || xp > m.right_px) continue;
    const int c0 = std::max(column, 0), c1 = std::min(column + cursor_.width_px, out.width);
    const int y0 = std::max(static_cast<int>(std::floor(m.top_px)), 0);
    const int y1 = std::min(static_cast<int>(std::ceil(m.bottom_px)), out.height);
    for (int y = y0; y < y1; ++y)
      for (int x = c0; x < c1; ++x) blend(out.pixel(x, y), cursor_.color);
  }
}

Image RevealChart::frame(double t) const {
  Image out;
  frame(t, out);
  return out;
}

}  // namespace toptrace::plot
