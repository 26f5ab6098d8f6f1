#include "render/text_panel.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "plot/markup.hpp"
#include "plot/text_measure.hpp"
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

// One run of `line`'s markup (or the whole line) laid out from x = `x0` on the baseline y = 0.
GlyphRun lay_out_run(cairo_t* measure, const std::string& family, float size_px, const TextRun& run,
                     double& x) {
  GlyphRun out;
  out.size_px = static_cast<float>(size_px * plot::script_scale(run.level));
  out.bold = run.bold;
  out.italic = run.italic;
  select_run_font(measure, family, out);
  LaidOutLine laid = lay_out(cairo_get_scaled_font(measure), out.size_px, run.text);
  const double rise = plot::script_rise_pt(run.level, size_px);
  for (cairo_glyph_t g : laid.glyphs) {
    g.x += x;
    g.y -= rise;
    out.glyphs.push_back(g);
  }
  x += laid.advance;
  return out;
}

}  // namespace

void select_run_font(cairo_t* cr, const std::string& family, const GlyphRun& run) {
  if (!run.bold && !run.italic) return set_font(cr, family, run.size_px);
  cairo_select_font_face(cr, family.c_str(),
                         run.italic ? CAIRO_FONT_SLANT_ITALIC : CAIRO_FONT_SLANT_NORMAL,
                         run.bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, run.size_px);
  plot::set_unhinted_font_options(cr, CAIRO_ANTIALIAS_GRAY);
}

TextPanelGlyphs lay_out_text_panel(const std::string& text, float size_px, float padding_px,
                                   const std::string& family, bool markup) {
  TextPanelGlyphs out;
  if (text.empty() || !(size_px > 0)) return out;
  CairoCanvas measure = make_a8_canvas(1, 1, "screen text");
  set_font(measure.cr.get(), family, size_px);
  cairo_scaled_font_t* font = cairo_get_scaled_font(measure.cr.get());
  cairo_font_extents_t fe;
  cairo_scaled_font_extents(font, &fe);
  const double line_height = fe.ascent + fe.descent;
  const double pad = std::max(0.0f, padding_px);

  const std::vector<std::string> lines = split_lines(text);
  // Markup: room for a raised or lowered run's ink beyond the font's line (a subscript's
  // descender below the descent), above the first line and below the last.
  double above = 0, below = 0;
  std::vector<std::vector<TextRun>> parsed;
  if (markup)
    for (const std::string& line : lines) {
      parsed.push_back(parse_markup(line, "text"));
      for (const TextRun& run : parsed.back()) {
        const double rise = plot::script_rise_pt(run.level, size_px);
        const double scale = plot::script_scale(run.level);
        above = std::max(above, rise + fe.ascent * scale - fe.ascent);
        below = std::max(below, -rise + fe.descent * scale - fe.descent);
      }
    }
  double width = 0;
  GlyphRun plain{size_px, false, false, {}};
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const double baseline = pad + above + fe.ascent + line_height * static_cast<double>(i);
    std::vector<GlyphRun> runs;
    double advance = 0;
    if (markup) {
      for (const TextRun& run : parsed[i])
        runs.push_back(lay_out_run(measure.cr.get(), family, size_px, run, advance));
      set_font(measure.cr.get(), family, size_px);
    } else {
      const LaidOutLine laid = lay_out(font, size_px, lines[i]);
      runs.push_back({size_px, false, false, laid.glyphs});
      advance = laid.advance;
    }
    width = std::max(width, advance);
    for (GlyphRun& run : runs) {
      for (cairo_glyph_t& g : run.glyphs) {
        g.x += pad;
        g.y += baseline;
      }
      if (!markup) {  // the plain text's glyphs as one run: one draw call, as before
        plain.glyphs.insert(plain.glyphs.end(), run.glyphs.begin(), run.glyphs.end());
        continue;
      }
      if (!run.glyphs.empty()) out.runs.push_back(std::move(run));
    }
  }
  if (!markup) out.runs.push_back(std::move(plain));
  out.width = static_cast<int>(std::ceil(width + 2 * pad));
  out.height = static_cast<int>(
      std::ceil(line_height * static_cast<double>(lines.size()) + 2 * pad + above + below));
  out.radius = std::min({0.6 * pad, 0.5 * out.width, 0.5 * out.height});
  return out;
}

void show_glyph_runs(cairo_t* cr, const std::string& family, const TextPanelGlyphs& laid) {
  for (const GlyphRun& run : laid.runs) {
    select_run_font(cr, family, run);
    cairo_show_glyphs(cr, run.glyphs.data(), static_cast<int>(run.glyphs.size()));
  }
}

void rounded_panel_path(cairo_t* cr, double w, double h, double r) {
  const double half_pi = 0.5 * std::numbers::pi;
  cairo_new_path(cr);
  cairo_arc(cr, w - r, r, r, -half_pi, 0);
  cairo_arc(cr, w - r, h - r, r, 0, half_pi);
  cairo_arc(cr, r, h - r, r, half_pi, 2 * half_pi);
  cairo_arc(cr, r, r, r, 2 * half_pi, 3 * half_pi);
  cairo_close_path(cr);
}

TextPanel rasterise_text_panel(const std::string& text, float size_px, float padding_px,
                               const std::string& family, bool markup) {
  TextPanel panel;
  const TextPanelGlyphs laid = lay_out_text_panel(text, size_px, padding_px, family, markup);
  if (laid.width == 0) return panel;
  panel.width = laid.width;
  panel.height = laid.height;

  CairoCanvas canvas = make_a8_canvas(panel.width, panel.height, "screen text");
  cairo_t* cr = canvas.cr.get();
  show_glyph_runs(cr, family, laid);
  panel.text = coverage_of(canvas.surface.get(), panel.width, panel.height);

  // The panel: a rectangle with rounded corners, drawn on a cleared canvas.
  cairo_set_operator(cr, CAIRO_OPERATOR_CLEAR);
  cairo_paint(cr);
  cairo_set_operator(cr, CAIRO_OPERATOR_OVER);
  rounded_panel_path(cr, panel.width, panel.height, laid.radius);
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
