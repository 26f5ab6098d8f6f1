#include "render/label_overlay.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include "render/cairo_text.hpp"
#include "util/error.hpp"

namespace toptrace::render {

namespace {

constexpr double kHaloPx = 2.5;      // halo line width each side of the glyph outlines
constexpr std::size_t kAnchors = 6;  // viz::ScreenText::Anchor's values

// Straight-alpha "over" of colour `c` with coverage `a` onto pixel `p`.
void blend(std::uint8_t* p, const Color& c, float a) {
  if (a <= 0.0f) return;
  const float da = p[3] / 255.0f;
  const float out_a = a + da * (1.0f - a);
  if (out_a <= 0.0f) return;
  for (int i = 0; i < 3; ++i) {
    const float v = (c[i] * a + p[i] / 255.0f * da * (1.0f - a)) / out_a;
    p[i] = static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
  }
  p[3] = static_cast<std::uint8_t>(std::lround(out_a * 255.0f));
}

// "Over" onto an opaque pixel in 8-bit fixed point (the result stays opaque): with coverage
// 0…255 and alpha 0…255 the weight is their product over 255².
class OpaqueOver {
 public:
  explicit OpaqueOver(const Color& c) : alpha_(to_byte(c.a)) {
    for (int i = 0; i < 3; ++i) rgb_[i] = to_byte(c[i]);
  }
  void over_opaque(std::uint8_t* p, std::uint8_t coverage) const {
    if (coverage == 0 || alpha_ == 0) return;
    constexpr std::uint32_t kOne = 255u * 255u;
    const std::uint32_t w = alpha_ * coverage;
    for (int i = 0; i < 3; ++i)
      p[i] = static_cast<std::uint8_t>((rgb_[i] * w + p[i] * (kOne - w) + kOne / 2) / kOne);
  }

 private:
  static std::uint32_t to_byte(float v) {
    return static_cast<std::uint32_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
  }
  std::uint32_t rgb_[3] = {};
  std::uint32_t alpha_ = 0;
};

}  // namespace

const LabelOverlay::Mask& LabelOverlay::mask(const std::string& text, float size_px,
                                             const std::string& family) {
  const auto key = std::make_tuple(text, size_px, family);
  if (auto it = cache_.find(key); it != cache_.end()) return it->second;

  // Measure on a scratch surface, then draw into one just big enough.
  CairoSurfacePtr scratch(cairo_image_surface_create(CAIRO_FORMAT_A8, 1, 1));
  CairoPtr measure(cairo_create(scratch.get()));
  set_font(measure.get(), family, size_px);
  cairo_text_extents_t extents;
  cairo_text_extents(measure.get(), text.c_str(), &extents);
  const int pad = static_cast<int>(std::ceil(kHaloPx)) + 2;
  Mask m;
  m.width = static_cast<int>(std::ceil(extents.width)) + 2 * pad;
  m.height = static_cast<int>(std::ceil(extents.height)) + 2 * pad;
  const double origin_x = pad - extents.x_bearing;
  const double origin_y = pad - extents.y_bearing;
  m.centre_x = pad + 0.5 * extents.width;
  m.centre_y = pad + 0.5 * extents.height;

  const auto render = [&](bool halo) {
    CairoSurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_A8, m.width, m.height));
    CairoPtr cr(cairo_create(surface.get()));
    if (cairo_status(cr.get()) != CAIRO_STATUS_SUCCESS)
      throw RuntimeError("Cairo: cannot draw label '" + text + "'");
    set_font(cr.get(), family, size_px);
    cairo_move_to(cr.get(), origin_x, origin_y);
    if (halo) {
      cairo_text_path(cr.get(), text.c_str());
      cairo_set_line_width(cr.get(), 2.0 * kHaloPx);
      cairo_set_line_join(cr.get(), CAIRO_LINE_JOIN_ROUND);
      cairo_stroke_preserve(cr.get());
      cairo_fill(cr.get());
    } else {
      cairo_show_text(cr.get(), text.c_str());
    }
    return coverage_of(surface.get(), m.width, m.height);
  };
  m.text = render(false);
  m.halo = render(true);
  return cache_.emplace(key, std::move(m)).first->second;
}

void LabelOverlay::draw_screen_texts(Image& image, const viz::FrameScene& scene) {
  panels_.resize(scene.screen_texts.size());
  // How far from the image's edge the last panel at each anchor reaches, px (-1: none yet).
  std::array<int, kAnchors> reach;
  reach.fill(-1);
  for (std::size_t i = 0; i < scene.screen_texts.size(); ++i) {
    const viz::ScreenText& t = scene.screen_texts[i];
    auto key = std::make_tuple(t.text, t.size_px, t.padding_px, t.font_family, t.markup);
    CachedPanel& cached = panels_[i];
    if (cached.key != key || cached.panel.width == 0) {
      cached.panel = rasterise_text_panel(t.text, t.size_px, t.padding_px, t.font_family, t.markup);
      cached.key = std::move(key);
    }
    const TextPanel& p = cached.panel;
    if (p.width == 0) continue;
    glm::dvec2 position = t.position_px;
    int& edge = reach[static_cast<std::size_t>(t.anchor)];
    if (t.stack_gap_px && edge >= 0) position.y = edge + static_cast<double>(*t.stack_gap_px);
    edge = static_cast<int>(std::lround(position.y)) + p.height;
    const glm::ivec2 o =
        panel_origin(t.anchor, position, p.width, p.height, image.width, image.height);
    const OpaqueOver box(t.box), text(t.color);
    for (int y = std::max(0, -o.y); y < p.height && o.y + y < image.height; ++y) {
      for (int x = std::max(0, -o.x); x < p.width && o.x + x < image.width; ++x) {
        const std::size_t k = static_cast<std::size_t>(y) * p.width + x;
        std::uint8_t* pixel = image.pixel(o.x + x, o.y + y);
        if (pixel[3] == 255) {  // opaque: the panel is most pixels, so 8-bit fixed point
          box.over_opaque(pixel, p.box[k]);
          text.over_opaque(pixel, p.text[k]);
          continue;
        }
        if (p.box[k]) blend(pixel, t.box, t.box.a * p.box[k] / 255.0f);
        if (p.text[k]) blend(pixel, t.color, t.color.a * p.text[k] / 255.0f);
      }
    }
  }
}

void LabelOverlay::draw_labels(Image& image, const viz::FrameScene& scene, bool halo) {
  for (const auto& label : scene.labels) {
    if (label.text.empty()) continue;
    double depth = 0.0;
    const glm::dvec2 at =
        scene.camera.project(label.anchor, image.width, image.height, &depth) + label.offset_px;
    if (depth < 0.0 || depth > 1.0) continue;
    const Mask& m = mask(label.text, label.size_px, scene.font_family);
    const int x0 = static_cast<int>(std::lround(at.x - m.centre_x));
    const int y0 = static_cast<int>(std::lround(at.y - m.centre_y));
    for (int pass = halo ? 0 : 1; pass < 2; ++pass) {
      const auto& coverage = pass == 0 ? m.halo : m.text;
      const Color colour = pass == 0 ? scene.background : label.color;
      const float alpha_scale = colour.a;
      for (int y = std::max(0, -y0); y < m.height && y0 + y < image.height; ++y) {
        for (int x = std::max(0, -x0); x < m.width && x0 + x < image.width; ++x) {
          const std::uint8_t c = coverage[static_cast<std::size_t>(y) * m.width + x];
          if (c) blend(image.pixel(x0 + x, y0 + y), colour, alpha_scale * c / 255.0f);
        }
      }
    }
  }
}

}  // namespace toptrace::render
