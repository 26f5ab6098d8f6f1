#include "plot/text_measure.hpp"

#include <algorithm>
#include <cmath>

#include "plot/cairo_raii.hpp"
#include "plot/geometry.hpp"
#include "util/error.hpp"

namespace toptrace::plot {

struct TextMeasurer::Impl {
  CairoSurfacePtr surface;
  CairoPtr cr;
};

TextMeasurer::TextMeasurer() : impl_(std::make_unique<Impl>()) {
  impl_->surface.reset(cairo_image_surface_create(CAIRO_FORMAT_A8, 1, 1));
  impl_->cr.reset(cairo_create(impl_->surface.get()));
  if (cairo_status(impl_->cr.get()) != CAIRO_STATUS_SUCCESS)
    throw RuntimeError("cairo: cannot create a context to measure text");
  set_unhinted_font_options(impl_->cr.get());
}

TextMeasurer::~TextMeasurer() = default;

double script_rise_pt(int level, double font_pt) {
  if (level == 0) return 0.0;
  // PLplot (plP_script_scale): each level shrinks by 0.75 and moves the centre line by the
  // previous level's size; the cairo driver turns that into a Pango rise in units of its
  // (0.75 × font) character height.
  double offset = 0.0, scale = 1.0;
  for (int i = 0; i < std::abs(level); ++i) {
    offset += scale;
    scale *= 0.75;
  }
  const double fs = char_height_pt(font_pt);
  const double centring = 0.5 * fs * (1.0 - scale);
  return level > 0 ? 0.8 * fs * offset + centring : -(0.8 * fs * offset - centring);
}

TextBox TextMeasurer::measure(const std::vector<TextRun>& runs, double font_pt) const {
  cairo_t* cr = impl_->cr.get();
  TextBox box;
  double top = 0.0, bottom = 0.0;  // ink relative to the baseline, y downwards
  bool any_ink = false;
  for (const TextRun& run : runs) {
    cairo_select_font_face(cr, "DejaVu Sans",
                           run.italic ? CAIRO_FONT_SLANT_ITALIC : CAIRO_FONT_SLANT_NORMAL,
                           run.bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, font_pt * script_scale(run.level));
    cairo_text_extents_t e;
    cairo_text_extents(cr, run.text.c_str(), &e);
    if (e.width > 0 && e.height > 0) {
      const double rise = script_rise_pt(run.level, font_pt);
      const double t = e.y_bearing - rise, b = e.y_bearing + e.height - rise;
      top = any_ink ? std::min(top, t) : t;
      bottom = any_ink ? std::max(bottom, b) : b;
      any_ink = true;
    }
    box.width += e.x_advance;
  }
  if (any_ink) {
    const double baseline = baseline_below_reference_pt(font_pt);
    box.above = std::max(0.0, -(top + baseline));
    box.below = std::max(0.0, bottom + baseline);
  }
  return box;
}

}  // namespace toptrace::plot
