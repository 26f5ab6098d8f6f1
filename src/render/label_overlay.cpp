#include "render/label_overlay.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "util/error.hpp"

namespace toptrace::render {

namespace {

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct CairoDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
struct FontOptionsDeleter {
  void operator()(cairo_font_options_t* o) const { cairo_font_options_destroy(o); }
};
using SurfacePtr = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using CairoPtr = std::unique_ptr<cairo_t, CairoDeleter>;
using FontOptionsPtr = std::unique_ptr<cairo_font_options_t, FontOptionsDeleter>;

constexpr double kHaloPx = 2.5;  // halo line width each side of the glyph outlines

// Unhinted, greyscale: the same pixels on every machine with the same font.
void set_font(cairo_t* cr, const std::string& family, float size_px) {
  cairo_select_font_face(cr, family.c_str(), CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size_px);
  FontOptionsPtr options(cairo_font_options_create());
  cairo_font_options_set_antialias(options.get(), CAIRO_ANTIALIAS_GRAY);
  cairo_font_options_set_hint_style(options.get(), CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(options.get(), CAIRO_HINT_METRICS_OFF);
  cairo_set_font_options(cr, options.get());
}

std::vector<std::uint8_t> coverage_of(cairo_surface_t* surface, int width, int height) {
  cairo_surface_flush(surface);
  const unsigned char* data = cairo_image_surface_get_data(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  std::vector<std::uint8_t> out(static_cast<std::size_t>(width) * height);
  for (int y = 0; y < height; ++y)
    std::copy_n(data + static_cast<std::ptrdiff_t>(y) * stride, width,
                out.begin() + static_cast<std::ptrdiff_t>(y) * width);
  return out;
}

// Straight-alpha "over" of colour `c` with coverage `a` onto pixel `p`.
void blend(std::uint8_t* p, const viz::Color& c, float a) {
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

}  // namespace

const LabelOverlay::Mask& LabelOverlay::mask(const std::string& text, float size_px,
                                             const std::string& family) {
  const auto key = std::make_tuple(text, size_px, family);
  if (auto it = cache_.find(key); it != cache_.end()) return it->second;

  // Measure on a scratch surface, then draw into one just big enough.
  SurfacePtr scratch(cairo_image_surface_create(CAIRO_FORMAT_A8, 1, 1));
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
    SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_A8, m.width, m.height));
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

void LabelOverlay::draw(Image& image, const viz::FrameScene& scene, bool halo) {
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
      const viz::Color colour = pass == 0 ? scene.background : label.color;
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
