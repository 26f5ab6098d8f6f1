#include "render/text_panel.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "render/cairo_text.hpp"

namespace toptrace::render {
namespace {

// The code point starting at `s[i]` (U+FFFD for a malformed sequence).
char32_t decode_at(const std::string& s, std::size_t i) {
  const auto b = static_cast<unsigned char>(s[i]);
  const int extra = b < 0x80 ? 0 : b >= 0xf0 ? 3 : b >= 0xe0 ? 2 : b >= 0xc0 ? 1 : -1;
  if (extra < 0 || i + extra >= s.size()) return 0xfffd;
  char32_t c = extra == 0 ? b : b & (0x3f >> extra);
  for (int k = 1; k <= extra; ++k) c = (c << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3f);
  return c;
}

bool is_combining_mark(char32_t c) {
  return (c >= 0x0300 && c <= 0x036f) || (c >= 0x20d0 && c <= 0x20ff);
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  if (lines.size() > 1 && lines.back().empty()) lines.pop_back();  // a trailing '\n'
  return lines;
}

struct LaidOutLine {
  std::vector<cairo_glyph_t> glyphs;  // from x = 0 on the baseline y = 0 (marks: y < 0)
  double advance = 0;
};

LaidOutLine lay_out(cairo_scaled_font_t* font, float size_px, const std::string& line) {
  LaidOutLine out;
  if (line.empty()) return out;
  cairo_glyph_t* glyphs = nullptr;
  int num_glyphs = 0;
  cairo_text_cluster_t* clusters = nullptr;
  int num_clusters = 0;
  cairo_text_cluster_flags_t flags{};
  const cairo_status_t status =
      cairo_scaled_font_text_to_glyphs(font, 0, 0, line.c_str(), static_cast<int>(line.size()),
                                       &glyphs, &num_glyphs, &clusters, &num_clusters, &flags);
  if (status != CAIRO_STATUS_SUCCESS) return out;  // nothing drawn rather than garbage
  std::size_t byte = 0;
  std::size_t base = SIZE_MAX;  // index in out.glyphs of the last glyph that took a cell
  for (int c = 0, g = 0; c < num_clusters; ++c) {
    const char32_t code = decode_at(line, byte);
    for (int k = 0; k < clusters[c].num_glyphs; ++k, ++g) {
      cairo_glyph_t glyph = glyphs[g];
      cairo_text_extents_t ext;
      glyph.x = glyph.y = 0;
      cairo_scaled_font_glyph_extents(font, &glyph, 1, &ext);
      if (is_combining_mark(code) && base != SIZE_MAX) {
        const cairo_glyph_t& b = out.glyphs[base];
        cairo_text_extents_t base_ext;
        cairo_glyph_t at_zero = b;
        at_zero.x = at_zero.y = 0;
        cairo_scaled_font_glyph_extents(font, &at_zero, 1, &base_ext);
        // Ink centre over ink centre; raised clear of a base taller than the x-height the
        // font's marks are drawn for (φ, ψ have ascenders in DejaVu).
        glyph.x =
            b.x + (base_ext.x_bearing + 0.5 * base_ext.width) - (ext.x_bearing + 0.5 * ext.width);
        const double gap = 0.08 * size_px;
        glyph.y = std::min(0.0, base_ext.y_bearing - gap - (ext.y_bearing + ext.height));
      } else {
        glyph.x = out.advance;
        out.advance += ext.x_advance;
        base = out.glyphs.size();
      }
      out.glyphs.push_back(glyph);
    }
    byte += static_cast<std::size_t>(clusters[c].num_bytes);
  }
  cairo_glyph_free(glyphs);
  cairo_text_cluster_free(clusters);
  return out;
}

}  // namespace

TextPanel rasterise_text_panel(const std::string& text, float size_px, float padding_px,
                               const std::string& family) {
  TextPanel panel;
  if (text.empty() || !(size_px > 0)) return panel;
  CairoCanvas measure = make_a8_canvas(1, 1, "screen text");
  set_font(measure.cr.get(), family, size_px);
  cairo_scaled_font_t* font = cairo_get_scaled_font(measure.cr.get());
  cairo_font_extents_t fe;
  cairo_scaled_font_extents(font, &fe);
  const double line_height = fe.ascent + fe.descent;

  const std::vector<std::string> lines = split_lines(text);
  std::vector<LaidOutLine> laid_out;
  double width = 0;
  for (const auto& line : lines) {
    laid_out.push_back(lay_out(font, size_px, line));
    width = std::max(width, laid_out.back().advance);
  }
  const double pad = std::max(0.0f, padding_px);
  panel.width = static_cast<int>(std::ceil(width + 2 * pad));
  panel.height =
      static_cast<int>(std::ceil(line_height * static_cast<double>(lines.size()) + 2 * pad));

  CairoCanvas canvas = make_a8_canvas(panel.width, panel.height, "screen text");
  cairo_t* cr = canvas.cr.get();
  set_font(cr, family, size_px);
  std::vector<cairo_glyph_t> all;
  for (std::size_t i = 0; i < laid_out.size(); ++i) {
    const double baseline = pad + fe.ascent + line_height * static_cast<double>(i);
    for (cairo_glyph_t g : laid_out[i].glyphs) {
      g.x += pad;
      g.y += baseline;
      all.push_back(g);
    }
  }
  cairo_show_glyphs(cr, all.data(), static_cast<int>(all.size()));
  panel.text = coverage_of(canvas.surface.get(), panel.width, panel.height);

  // The panel: a rectangle with rounded corners, drawn on a cleared canvas.
  cairo_set_operator(cr, CAIRO_OPERATOR_CLEAR);
  cairo_paint(cr);
  cairo_set_operator(cr, CAIRO_OPERATOR_OVER);
  const double r = std::min({0.6 * pad, 0.5 * panel.width, 0.5 * panel.height});
  const double w = panel.width, h = panel.height, half_pi = 0.5 * std::numbers::pi;
  cairo_new_path(cr);
  cairo_arc(cr, w - r, r, r, -half_pi, 0);
  cairo_arc(cr, w - r, h - r, r, 0, half_pi);
  cairo_arc(cr, r, h - r, r, half_pi, 2 * half_pi);
  cairo_arc(cr, r, r, r, 2 * half_pi, 3 * half_pi);
  cairo_close_path(cr);
  cairo_fill(cr);
  panel.box = coverage_of(canvas.surface.get(), panel.width, panel.height);
  return panel;
}

glm::ivec2 panel_origin(viz::ScreenText::Anchor anchor, const glm::dvec2& position_px,
                        int panel_width, int panel_height, int image_width, int image_height) {
  using Anchor = viz::ScreenText::Anchor;
  const bool right = anchor == Anchor::TopRight || anchor == Anchor::BottomRight;
  const bool bottom = anchor == Anchor::BottomLeft || anchor == Anchor::BottomRight;
  const int dx = static_cast<int>(std::lround(position_px.x));
  const int dy = static_cast<int>(std::lround(position_px.y));
  if (anchor == Anchor::TopCenter) return {(image_width - panel_width) / 2 + dx, dy};
  if (anchor == Anchor::BottomCenter)
    return {(image_width - panel_width) / 2 + dx, image_height - dy - panel_height};
  return {right ? image_width - dx - panel_width : dx,
          bottom ? image_height - dy - panel_height : dy};
}

}  // namespace toptrace::render
