#include "render/vector_page.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <glm/glm.hpp>
#include <map>
#include <tuple>

#include "plot/svg_ids.hpp"
#include "render/cairo_text.hpp"
#include "render/text_panel.hpp"
#include "util/error.hpp"
#include "viz/shape_transforms.hpp"

namespace toptrace::render {
namespace {

constexpr double kSampleStepPx = 0.5;  // the depth test's spacing along a segment
constexpr int kMostSamplesASegment = 8192;
constexpr double kDepthTolerance = 1e-6;  // a 24-bit depth buffer's step is 6e-8
constexpr double kLabelHaloPx = 2.5;      // LabelOverlay's halo, each side of the outlines

cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void set_vector_source(cairo_t* cr, const Color& c, float alpha_factor = 1.0f) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a * alpha_factor);
}

// Whether a line fragment at pixel `p` of window depth `d` passes the renderer's depth test
// (GL_LEQUAL against the meshes' depth).
bool passes_depth(const VectorPicture& pic, const glm::dvec2& p, double d) {
  if (!(d >= 0.0 && d <= 1.0)) return false;  // beyond the near or far plane: clipped
  if (pic.depth.empty()) return true;
  const int x = static_cast<int>(std::floor(p.x)), y = static_cast<int>(std::floor(p.y));
  if (x < 0 || y < 0 || x >= pic.width || y >= pic.height) return true;  // the page clips it
  return d <= pic.depth[static_cast<std::size_t>(y) * pic.width + x] + kDepthTolerance;
}

// A polyline's visible pieces, grouped by (colour, far side) in order of first appearance.
class StrokeCollector {
 public:
  StrokeCollector(const VectorPicture& pic, const viz::Polyline& line) : pic_(pic), line_(line) {}

  void collect(std::vector<VectorStroke>& out) {
    const std::size_t n = line_.points.size();
    if (n < 2) return;
    const std::size_t segments = line_.closed ? n : n - 1;
    for (std::size_t k = 0; k < segments; ++k) segment(k, (k + 1) % n);
    close_piece();
    for (auto& s : strokes_) out.push_back(std::move(s));
  }

 private:
  // 0: hidden; 1: visible, near side; 2: visible, far side (drawn fainter).
  int class_at(const glm::dvec2& p, double d, const glm::dvec3& world) const {
    if (!passes_depth(pic_, p, d)) return 0;
    if (!line_.dim_back) return 1;
    const glm::dvec3 to_eye = pic_.scene.camera.toward_viewer(world);
    return glm::dot(glm::normalize(world), to_eye) < 0.0 ? 2 : 1;
  }

  Color color_of(std::size_t k) const {
    if (line_.colors.empty()) return Color(0.0f, 0.0f, 0.0f, 1.0f);
    return line_.colors[std::min(k, line_.colors.size() - 1)];
  }

  void close_piece() {
    if (open_class_ != 0 && piece_.size() >= 2) {
      const Color c = open_color_;
      const float alpha = open_class_ == 2 ? pic_.scene.back_alpha : 1.0f;
      const auto key = std::make_tuple(c.r, c.g, c.b, c.a * alpha);
      auto it = index_.find(key);
      if (it == index_.end()) {
        it = index_.emplace(key, strokes_.size()).first;
        VectorStroke s;
        s.color = c;
        s.color.a *= alpha;
        s.width_px = line_.width_px;
        strokes_.push_back(std::move(s));
      }
      strokes_[it->second].pieces.push_back(std::move(piece_));
    }
    piece_.clear();
    open_class_ = 0;
  }

  void open_piece(int cls, const Color& c, const glm::dvec2& at) {
    close_piece();
    open_class_ = cls;
    open_color_ = c;
    if (cls != 0) piece_.push_back(at);
  }

  void segment(std::size_t a, std::size_t b) {
    const viz::Camera& cam = pic_.scene.camera;
    const glm::dvec3 wa(line_.points[a]), wb(line_.points[b]);
    double da = 0, db = 0;
    const glm::dvec2 pa = cam.project(wa, pic_.width, pic_.height, &da);
    const glm::dvec2 pb = cam.project(wb, pic_.width, pic_.height, &db);
    const Color c = color_of(a);
    const double length = glm::length(pb - pa);
    const int steps = std::isfinite(length)
                          ? std::clamp(static_cast<int>(std::ceil(length / kSampleStepPx)), 1,
                                       kMostSamplesASegment)
                          : 1;
    int previous = class_at(pa, da, wa);
    if (previous != open_class_ || !(c == open_color_) || piece_.empty())
      open_piece(previous, c, pa);
    glm::dvec2 last = pa;
    for (int j = 1; j <= steps; ++j) {
      const double t = static_cast<double>(j) / steps;
      const glm::dvec2 p = glm::mix(pa, pb, t);
      const int cls = class_at(p, da + (db - da) * t, glm::mix(wa, wb, t));
      if (cls != previous) {
        const glm::dvec2 middle = 0.5 * (last + p);
        if (previous != 0) piece_.push_back(middle);
        open_piece(cls, c, middle);
        previous = cls;
      }
      if (j == steps && cls != 0) piece_.push_back(p);
      last = p;
    }
  }

  const VectorPicture& pic_;
  const viz::Polyline& line_;
  std::vector<VectorStroke> strokes_;
  std::map<std::tuple<float, float, float, float>, std::size_t> index_;
  std::vector<glm::dvec2> piece_;
  int open_class_ = 0;
  Color open_color_{0.0f};
};

// `image` (straight-alpha RGBA) as a Cairo ARGB32 surface (premultiplied, native endian).
CairoSurfacePtr raster_surface_of(const Image& image) {
  CairoSurfacePtr s(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, image.width, image.height));
  if (cairo_surface_status(s.get()) != CAIRO_STATUS_SUCCESS)
    throw RuntimeError("Cairo: cannot hold the surfaces' raster");
  cairo_surface_flush(s.get());
  unsigned char* data = cairo_image_surface_get_data(s.get());
  const int stride = cairo_image_surface_get_stride(s.get());
  for (int y = 0; y < image.height; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      const std::uint32_t a = p[3];
      const auto pre = [&](std::uint8_t v) { return (v * a + 127) / 255; };
      row[x] = (a << 24) | (pre(p[0]) << 16) | (pre(p[1]) << 8) | pre(p[2]);
    }
  }
  cairo_surface_mark_dirty(s.get());
  return s;
}

void draw_vector_strokes(cairo_t* cr, const VectorPicture& pic) {
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  for (const VectorStroke& s : vector_strokes(pic)) {
    cairo_new_path(cr);
    for (const auto& piece : s.pieces) {
      cairo_move_to(cr, piece.front().x, piece.front().y);
      for (std::size_t i = 1; i < piece.size(); ++i) cairo_line_to(cr, piece[i].x, piece[i].y);
    }
    set_vector_source(cr, s.color);
    cairo_set_line_width(cr, s.width_px);
    cairo_stroke(cr);
  }
}

// FrameScene::labels as LabelOverlay draws them: ink centred on the anchor, a halo of the
// background colour behind.
void draw_vector_labels(cairo_t* cr, const VectorPicture& pic, bool halo) {
  for (const viz::Label& label : pic.scene.labels) {
    if (label.text.empty()) continue;
    double depth = 0.0;
    const glm::dvec2 at =
        pic.scene.camera.project(label.anchor, pic.width, pic.height, &depth) + label.offset_px;
    if (depth < 0.0 || depth > 1.0) continue;
    set_font(cr, pic.scene.font_family, label.size_px);
    cairo_text_extents_t e;
    cairo_text_extents(cr, label.text.c_str(), &e);
    const double x = at.x - (e.x_bearing + 0.5 * e.width);
    const double y = at.y - (e.y_bearing + 0.5 * e.height);
    if (halo) {
      cairo_new_path(cr);
      cairo_move_to(cr, x, y);
      cairo_text_path(cr, label.text.c_str());
      cairo_set_line_width(cr, 2.0 * kLabelHaloPx);
      cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
      set_vector_source(cr, pic.scene.background);
      cairo_stroke_preserve(cr);
      cairo_fill(cr);
    }
    cairo_move_to(cr, x, y);
    set_vector_source(cr, label.color);
    cairo_show_text(cr, label.text.c_str());
    cairo_new_path(cr);
  }
}

// FrameScene::screen_texts as LabelOverlay::draw_screen_texts places them.
void draw_vector_screen_texts(cairo_t* cr, const VectorPicture& pic) {
  std::array<int, 6> reach;
  reach.fill(-1);
  for (const viz::ScreenText& t : pic.scene.screen_texts) {
    const TextPanelGlyphs laid =
        lay_out_text_panel(t.text, t.size_px, t.padding_px, t.font_family, t.markup);
    if (laid.width == 0) continue;
    glm::dvec2 position = t.position_px;
    int& edge = reach[static_cast<std::size_t>(t.anchor)];
    if (t.stack_gap_px && edge >= 0) position.y = edge + static_cast<double>(*t.stack_gap_px);
    edge = static_cast<int>(std::lround(position.y)) + laid.height;
    const glm::ivec2 o =
        panel_origin(t.anchor, position, laid.width, laid.height, pic.width, pic.height);
    cairo_save(cr);
    cairo_translate(cr, o.x, o.y);
    if (t.box.a > 0) {
      rounded_panel_path(cr, laid.width, laid.height, laid.radius);
      set_vector_source(cr, t.box);
      cairo_fill(cr);
    }
    set_vector_source(cr, t.color);
    show_glyph_runs(cr, t.font_family, laid);
    cairo_restore(cr);
  }
}

void draw_vector_picture(cairo_t* cr, const VectorPicture& pic, bool transparent) {
  cairo_save(cr);
  cairo_translate(cr, pic.x_px, pic.y_px);
  cairo_rectangle(cr, 0, 0, pic.width, pic.height);
  cairo_clip(cr);
  if (pic.surfaces.width > 0) {
    const CairoSurfacePtr raster = raster_surface_of(pic.surfaces);
    cairo_save(cr);
    cairo_scale(cr, static_cast<double>(pic.width) / pic.surfaces.width,
                static_cast<double>(pic.height) / pic.surfaces.height);
    cairo_set_source_surface(cr, raster.get(), 0, 0);
    cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_GOOD);
    cairo_paint(cr);
    cairo_restore(cr);
  } else if (!transparent) {  // a title band: its own background
    set_vector_source(cr, pic.scene.background);
    cairo_paint(cr);
  }
  draw_vector_strokes(cr, pic);
  if (pic.labels) {
    draw_vector_labels(cr, pic, !transparent);
    draw_vector_screen_texts(cr, pic);
  }
  cairo_restore(cr);
}

void draw_vector_page(cairo_surface_t* surface, const VectorPage& page, const char* what) {
  if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS)
    throw RuntimeError(std::string("Cairo: cannot create the ") + what);
  {
    CairoPtr cr(cairo_create(surface));
    cairo_scale(cr.get(), kPointsPerPixel, kPointsPerPixel);
    if (!page.transparent) {
      set_vector_source(cr.get(), page.background, 1.0f);
      cairo_paint(cr.get());
    }
    for (const VectorPicture& pic : page.pictures)
      draw_vector_picture(cr.get(), pic, page.transparent);
    if (cairo_status(cr.get()) != CAIRO_STATUS_SUCCESS)
      throw RuntimeError(std::string("Cairo: cannot draw the ") + what + ": " +
                         cairo_status_to_string(cairo_status(cr.get())));
  }
  cairo_surface_finish(surface);
  if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS)
    throw RuntimeError(std::string("Cairo: cannot make the ") + what + ": " +
                       cairo_status_to_string(cairo_surface_status(surface)));
}

}  // namespace

viz::FrameScene surfaces_only(const viz::FrameScene& scene) {
  viz::FrameScene s = scene;
  s.lines.clear();
  s.labels.clear();
  s.charts.clear();
  s.screen_texts.clear();
  for (const viz::Arrow& a : scene.arrows)
    for (viz::MeshInstance& m : viz::arrow_meshes(a)) s.meshes.push_back(std::move(m));
  s.arrows.clear();
  return s;
}

std::vector<VectorStroke> vector_strokes(const VectorPicture& picture) {
  std::vector<VectorStroke> out;
  for (const viz::Arrow& a : picture.scene.arrows) {
    const viz::Polyline shaft = viz::arrow_shaft(a);
    StrokeCollector(picture, shaft).collect(out);
  }
  for (const viz::Polyline& line : picture.scene.lines) StrokeCollector(picture, line).collect(out);
  return out;
}

std::string vector_page_bytes(const VectorPage& page, VectorFormat format) {
  std::string bytes;
  const double w = page.width_px * kPointsPerPixel, h = page.height_px * kPointsPerPixel;
  if (format == VectorFormat::Pdf) {
    CairoSurfacePtr surface(cairo_pdf_surface_create_for_stream(append_bytes, &bytes, w, h));
    cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATE_DATE,
                                   "2000-01-01T00:00:00Z");
    cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATOR, "toptrace");
    draw_vector_page(surface.get(), page, "PDF");
    return bytes;
  }
  CairoSurfacePtr surface(cairo_svg_surface_create_for_stream(append_bytes, &bytes, w, h));
  draw_vector_page(surface.get(), page, "SVG");
  return plot::normalise_svg_ids(bytes);
}

}  // namespace toptrace::render
