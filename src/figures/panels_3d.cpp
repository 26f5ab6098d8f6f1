#include "figures/panels_3d.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "figures/image_sheet.hpp"
#include "figures/run_record.hpp"
#include "figures/title_band.hpp"
#include "media/png.hpp"
#include "physics/closed_forms.hpp"
#include "physics/nutation_bounds.hpp"
#include "physics/sampling.hpp"
#include "render/renderer.hpp"
#include "render/vector_page.hpp"
#include "scene/scene_motion.hpp"
#include "util/angles.hpp"
#include "util/atomic_file.hpp"
#include "util/interrupt.hpp"
#include "util/markup_html.hpp"
#include "viz/animation_frames.hpp"
#include "viz/traced_axis.hpp"
#include "viz/trajectory_trace.hpp"

namespace toptrace::figures {
namespace {

const physics::AwakenedTop* awakened(const scene::Scene& s) {
  return std::get_if<physics::AwakenedTop>(&s.closed_form);
}

// "n = 10 rev/s, θmax = 132.77°" for an awakened top; the variant's keys otherwise.
std::string default_title(const FigureInput& in, std::size_t i) {
  const scene::Scene& v = in.variants[i];
  if (const physics::AwakenedTop* top = awakened(v))
    return fmt::format("n = {:g} rev/s,  θₘₐₓ = {:.2f}°", top->psi_dot0 * kRevPerRad,
                       top->theta_max() * kDegPerRad);
  if (in.variants.size() == 1) return "";
  return in.def().variants[i].describe();
}

// The band above a panel, `height` px: its title centred, its tag (a), (b), … at the left, in
// the scene's label style (placed by layout_title_band so that neither overlaps), drawn by the
// renderer like any screen text so the 3D picture stays whole.
viz::FrameScene title_band_scene(const TitleBandLayout& layout,
                                 const options::StyleOptions& style) {
  viz::FrameScene band;
  band.background = style.background;
  auto text = [&](const std::string& s, viz::ScreenText::Anchor anchor, double x, double y,
                  double size) {
    viz::ScreenText t;
    t.anchor = anchor;
    t.position_px = {x, y};
    t.text = s;
    t.color = style.label;
    t.box = Color(0.0f);
    t.size_px = static_cast<float>(size);
    t.padding_px = 0;
    t.font_family = style.font_family;
    t.markup = true;
    band.screen_texts.push_back(std::move(t));
  };
  for (std::size_t k = 0; k < layout.lines.size(); ++k)
    text(layout.lines[k], viz::ScreenText::Anchor::TopCenter, 0, layout.line_boxes[k].y0,
         layout.title_size_px);
  if (!layout.tag_box.empty())
    text(layout.tag, viz::ScreenText::Anchor::TopLeft, layout.tag_box.x0, layout.tag_box.y0,
         layout.tag_size_px);
  return band;
}

Image title_band(const viz::FrameScene& band, int height, const options::RenderOptions& ro) {
  options::RenderOptions o = ro;
  o.height = height;
  o.msaa = 1;
  render::Renderer renderer(o);
  return renderer.render(band);
}

struct Panel {
  Image image;
  RunRecord run;
  viz::TracePoints trace;
  glm::dvec3 k{0.0};
  // The least and largest angle of the traced axis to k over the trace's span: at its ends and
  // at every turning point, located on the dense output (physics::axis_angle_range), never the
  // extremes of the trace's samples. rad.
  physics::AngleRange trace_range;
  // The panel for the PDF and SVG (when asked for): its title band and its frame, placed from
  // the panel's top-left corner.
  std::vector<render::VectorPicture> vectors;
};

// The surfaces' raster of a vector page: kSurfaceRasterScale × the PNG's pixels (384 dpi on the
// page), less for a picture so large that a side would pass 8192 pixels or the raster 36
// megapixels (~430 MB in the renderer): 4× up to 1920 × 1080, i.e. >= 300 dpi there.
int surface_scale(const options::RenderOptions& ro) {
  constexpr double kMostPixels = 36e6;
  int scale = render::kSurfaceRasterScale;
  while (scale > 1 && (std::max(ro.width, ro.height) * scale > 8192 ||
                       static_cast<double>(ro.width) * ro.height * scale * scale > kMostPixels))
    --scale;
  return scale;
}

std::string panel_tag(const FigureInput& in, std::size_t i) {
  return in.variants.size() > 1 ? fmt::format("({})", static_cast<char>('a' + i)) : "";
}

Panel draw_panel(const FigureInput& in, std::size_t i, int width, int height,
                 const TitleBandLayout& band, int band_height, bool vectors) {
  const scene::Scene& v = in.variants[i];
  const double t = still_time(in.def(), v);
  const physics::Trajectory trajectory = scene::trajectory_for_pictures(v, t);
  Panel p;
  p.run = make_run_record(in.title(i, default_title(in, i)), v, trajectory, t);
  p.run.title_is_markup = i < in.def().titles.size();
  // The trace the picture draws: of the traced axis (R3, or z(t) for a body whose centre of
  // mass is off R3, or [view.trace].axis), not always R3.
  const viz::TracedAxis axis = viz::traced_axis(trajectory.model(), v.rendering.view.trace.axis);
  p.trace = viz::trace_points(trajectory, 0, t, 0.5, axis.body);
  p.trace_range =
      physics::axis_angle_range(trajectory, Eigen::Vector3d(axis.body.x, axis.body.y, axis.body.z));
  p.k = {v.gravity.k.x(), v.gravity.k.y(), v.gravity.k.z()};

  options::RenderOptions ro = v.rendering.render;
  if (width > 0) ro.width = width;
  if (height > 0) ro.height = height;
  render::Renderer renderer(ro);
  const viz::FrameScene frame = viz::still_frame(trajectory, v.rendering.view, t, ro.height);
  const Image picture = renderer.render(frame);
  const bool banded = !(p.run.title.empty() && band.tag.empty());
  const viz::FrameScene band_scene =
      banded ? title_band_scene(band, v.rendering.view.style) : viz::FrameScene{};
  p.image = banded ? stack(title_band(band_scene, band_height, ro), picture) : picture;
  if (vectors) {
    const int top = banded ? band_height : 0;
    if (banded) p.vectors.push_back({band_scene, ro.width, band_height, 0, 0, {}, {}, ro.labels});
    render::VectorPicture pic{
        frame, ro.width, ro.height, 0, static_cast<double>(top), renderer.last_depth(),
        {},    ro.labels};
    options::RenderOptions fine = ro;
    const int scale = surface_scale(ro);
    fine.width *= scale;
    fine.height *= scale;
    pic.surfaces = render::Renderer(fine).render(render::surfaces_only(frame));
    p.vectors.push_back(std::move(pic));
  }
  return p;
}

std::vector<Panel> draw_panels(const FigureInput& in, int width, int height, bool vectors) {
  // The titles first, all at the size of the smallest, every band as high as the highest.
  auto layout_bands = [&](double most_size) {
    std::vector<TitleBandLayout> bands;
    for (std::size_t i = 0; i < in.variants.size(); ++i) {
      const scene::Scene& v = in.variants[i];
      bands.push_back(layout_title_band(in.title(i, escape_markup(default_title(in, i))),
                                        escape_markup(panel_tag(in, i)),
                                        width > 0 ? width : v.rendering.render.width,
                                        v.rendering.view.style.label_size_px, most_size));
    }
    return bands;
  };
  std::vector<TitleBandLayout> bands = layout_bands(0);
  double smallest = 0;
  for (const TitleBandLayout& b : bands)
    if (!b.lines.empty())
      smallest = smallest > 0 ? std::min(smallest, b.title_size_px) : b.title_size_px;
  if (smallest > 0) bands = layout_bands(smallest);
  int band_height = 0;
  for (const TitleBandLayout& b : bands) band_height = std::max(band_height, b.height_px);
  std::vector<Panel> panels;
  for (std::size_t i = 0; i < in.variants.size(); ++i)
    panels.push_back(draw_panel(in, i, width, height, bands[i], band_height, vectors));
  return panels;
}

Image sheet_of(const FigureInput& in, const std::vector<Panel>& panels) {
  std::vector<Image> images;
  for (const Panel& p : panels) images.push_back(p.image);
  const options::StyleOptions& style = in.variants.front().rendering.view.style;
  return tile_images(images, in.def().columns,
                     static_cast<int>(std::lround(0.5 * style.label_size_px)), style.background);
}

// The sheet as a vector page: each panel's pictures at its cell, as tile_images places them.
render::VectorPage vector_sheet(const FigureInput& in, std::vector<Panel>& panels) {
  int w = 0, h = 0;
  for (const Panel& p : panels) {
    w = std::max(w, p.image.width);
    h = std::max(h, p.image.height);
  }
  const options::StyleOptions& style = in.variants.front().rendering.view.style;
  const int gap = static_cast<int>(std::lround(0.5 * style.label_size_px));
  const int n = static_cast<int>(panels.size());
  const int cols = in.def().columns > 0 ? std::min(in.def().columns, n) : n;
  const int rows = (n + cols - 1) / cols;
  render::VectorPage page;
  page.width_px = cols * w + (cols - 1) * gap;
  page.height_px = rows * h + (rows - 1) * gap;
  page.background = style.background;
  page.transparent = in.variants.front().rendering.render.transparent;
  for (int i = 0; i < n; ++i) {
    const double x0 = (i % cols) * (w + gap), y0 = (i / cols) * (h + gap);
    for (render::VectorPicture& pic : panels[static_cast<std::size_t>(i)].vectors) {
      pic.x_px += x0;
      pic.y_px += y0;
      page.pictures.push_back(std::move(pic));
    }
  }
  return page;
}

double angle_deg(const glm::dvec3& a, const glm::dvec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)) * kDegPerRad;
}

}  // namespace

double still_time(const scene::FigureDef& def, const scene::Scene& variant) {
  if (def.at) return *def.at;
  if (const physics::AwakenedTop* top = awakened(variant))
    return std::min(top->time_to_theta_max(), variant.simulation.duration);
  return def.kind == scene::FigureDef::Kind::BodyDiagram ? 0.0 : variant.simulation.duration;
}

Image draw_3d_panels(const FigureInput& in, int panel_width, int panel_height) {
  return sheet_of(in, draw_panels(in, panel_width, panel_height, false));
}

FigureRecord make_3d_panels(const FigureInput& in, const std::filesystem::path& dir) {
  std::vector<Panel> panels = draw_panels(in, 0, 0, true);
  FigureRecord r;
  r.name = in.def().name;
  const std::string png = r.name + ".png", pdf = r.name + ".pdf", svg = r.name + ".svg",
                    csv = r.name + ".csv";
  media::write_png(dir / png, sheet_of(in, panels), dir);
  const render::VectorPage page = vector_sheet(in, panels);
  for (const auto& [file, format] :
       {std::pair{pdf, render::VectorFormat::Pdf}, std::pair{svg, render::VectorFormat::Svg}}) {
    throw_if_interrupted(file + " was not written");
    const std::string bytes = render::vector_page_bytes(page, format);
    write_file_atomically(dir / file, dir, [&](std::ostream& out) {
      out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    });
  }
  write_file_atomically(dir / csv, dir, [&](std::ostream& out) {
    out << "panel,t_s,x,y,z,angle_to_k_deg,axis\n";
    for (std::size_t i = 0; i < panels.size(); ++i) {
      const Panel& p = panels[i];
      for (std::size_t j = 0; j < p.trace.points.size(); ++j) {
        const glm::dvec3& x = p.trace.points[j];
        out << fmt::format("{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{}\n", i, p.trace.times[j],
                           x.x, x.y, x.z, angle_deg(x, p.k), p.run.traced_axis);
      }
    }
  });
  r.files = {png, pdf, svg, csv};
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const Panel& p = panels[i];
    if (p.run.duration > 0) r.runs.push_back(p.run);  // a still at t = 0 integrated nothing
    r.marks.push_back({p.run.title, "t_s", p.run.duration});
    if (!p.trace.points.empty()) {
      // One number per quantity: the turning points of the dense output, as θ1, θ2 of the run.
      r.marks.push_back({p.run.title, "trace_angle_to_k_min_deg", p.trace_range.min * kDegPerRad});
      r.marks.push_back({p.run.title, "trace_angle_to_k_max_deg", p.trace_range.max * kDegPerRad});
      r.marks.push_back(
          {p.run.title, "trace_end_angle_to_k_deg", angle_deg(p.trace.points.back(), p.k)});
    }
    if (const physics::AwakenedTop* top = awakened(in.variants[i])) {
      r.marks.push_back({p.run.title, "theta_max_deg (an19)", top->theta_max() * kDegPerRad});
      r.marks.push_back({p.run.title, "t_theta_max_s (an16)", top->time_to_theta_max()});
    }
  }
  return r;
}

}  // namespace toptrace::figures
