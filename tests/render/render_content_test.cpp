// What the renderer draws, checked at projected points: the cone's sectors, the tip of R3, the
// trace, the background; that the trace owns exactly its pixels; that options are validated.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include "pixel_checks.hpp"
#include "render/renderer.hpp"
#include "synthetic_motion.hpp"
#include "util/error.hpp"
#include "viz/build_frame.hpp"

namespace toptrace::render {
namespace {

using testing::color_error;
using testing::distance_to_polyline;
using testing::pixel_text;
using toptrace::testing::SyntheticTop;

constexpr int kContentW = 640, kContentH = 360;
constexpr double kT = 4.2;  // the top leans sideways as seen from the default camera

// Unlit colours (ambient 1): what a pixel shows is exactly the base colour.
options::ViewOptions flat_view() {
  options::ViewOptions o;
  o.light.ambient = 1.0;
  o.light.diffuse = 0.0;
  o.light.specular = 0.0;
  o.trace.coloring = options::TraceColoring::Solid;
  o.show.labels = false;
  return o;
}

struct Scene {
  SyntheticTop top;
  std::vector<double> times;
  std::vector<glm::dvec3> trace = top.trace(kT, 2000, &times);
  viz::FrameScene build(const options::ViewOptions& o) const {
    return viz::build_frame(top.rotation(kT), {0, 0, 1}, trace, o, times);
  }
};

Renderer make_renderer(int msaa = 4, options::Backend backend = options::Backend::OSMesa) {
  options::RenderOptions ro;
  ro.width = kContentW;
  ro.height = kContentH;
  ro.msaa = msaa;
  ro.backend = backend;
  return Renderer(ro);
}

TEST(RenderContent, BackgroundCornersAndImageSize) {
  Scene s;
  auto r = make_renderer();
  const Image image = r.render(s.build(options::ViewOptions{}));
  ASSERT_EQ(image.width, kContentW);
  ASSERT_EQ(image.height, kContentH);
  const Color white(1.0f);
  for (const glm::dvec2 c :
       {glm::dvec2(0.5, 0.5), glm::dvec2(kContentW - 0.5, 0.5), glm::dvec2(0.5, kContentH - 0.5),
        glm::dvec2(kContentW - 0.5, kContentH - 0.5)})
    EXPECT_EQ(color_error(image, c, white), 0) << pixel_text(image, c);
}

TEST(RenderContent, TransparentBackgroundHasZeroAlphaAndOpaqueCone) {
  Scene s;
  options::RenderOptions ro;
  ro.width = kContentW;
  ro.height = kContentH;
  ro.transparent = true;
  Renderer r(ro);
  const options::ViewOptions o = flat_view();
  const viz::FrameScene f = s.build(o);
  const Image image = r.render(f);
  EXPECT_EQ(image.pixel(0, 0)[3], 0);
  EXPECT_EQ(image.pixel(kContentW - 1, kContentH - 1)[3], 0);
  const glm::dvec3 mid_cone = 0.6 * o.geometry.cone_height * s.top.axis(kT);
  EXPECT_EQ(image.pixel(static_cast<int>(f.camera.project(mid_cone, kContentW, kContentH).x),
                        static_cast<int>(f.camera.project(mid_cone, kContentW, kContentH).y))[3],
            255);
}

TEST(RenderContent, TransparentImageOverTheBackgroundIsTheOpaqueImage) {
  // Composited over white (the background), a see-through render must give the opaque render:
  // straight (un-premultiplied) colour and coverage alpha on every pixel, lines included.
  Scene s;
  options::ViewOptions o;
  o.show.labels = false;  // labels lose their halo over a see-through background
  const viz::FrameScene f = s.build(o);
  options::RenderOptions ro;
  ro.width = kContentW;
  ro.height = kContentH;
  Renderer opaque_renderer(ro);
  ro.transparent = true;
  Renderer clear_renderer(ro);
  const Image opaque = opaque_renderer.render(f);
  const Image clear = clear_renderer.render(f);
  int worst = 0, partial = 0;
  for (std::size_t i = 0; i < opaque.rgba.size(); i += 4) {
    const int a = clear.rgba[i + 3];
    if (a > 0 && a < 255) ++partial;
    for (int c = 0; c < 3; ++c) {
      const int over_white = (clear.rgba[i + c] * a + 255 * (255 - a) + 127) / 255;
      worst = std::max(worst, std::abs(over_white - opaque.rgba[i + c]));
    }
  }
  EXPECT_LE(worst, 4);
  EXPECT_GT(partial, 1000) << "anti-aliased and translucent pixels keep partial alpha";
}

// Sector i (of n) covers local angles [2πi/n, 2π(i+1)/n) about R3, starting at R1.
glm::dvec3 cone_point(const glm::dmat3& R, const options::ViewOptions& o, double angle, double z) {
  const auto& g = o.geometry;
  return R * glm::dvec3(g.cone_radius * z * std::cos(angle), g.cone_radius * z * std::sin(angle),
                        g.cone_height * z);
}

TEST(RenderContent, ConeSectorsHaveTheirColoursAndTurnWithTheBody) {
  Scene s;
  options::ViewOptions o = flat_view();
  o.show.sphere = options::SphereStyle::None;
  o.show.trace = o.show.lab_axes = o.show.k_vector = o.show.gravity_vector = false;
  o.show.r3_axis = false;
  const int n = o.style.cone_sectors;
  const glm::dmat3 R = s.top.rotation(kT);
  auto r = make_renderer();
  const viz::FrameScene f = viz::build_frame(R, {0, 0, 1}, {}, o);
  const Image image = r.render(f);

  // The same body turned by one sector about R3.
  const double step = 2.0 * std::numbers::pi / n;
  const glm::dmat3 spin(std::cos(step), std::sin(step), 0, -std::sin(step), std::cos(step), 0, 0, 0,
                        1);
  const Image turned = r.render(viz::build_frame(R * spin, {0, 0, 1}, {}, o));

  int checked = 0;
  for (int i = 0; i < n; ++i) {
    const double angle = (i + 0.5) * step;
    const glm::dvec3 p = cone_point(R, o, angle, 0.65);
    const glm::dvec3 normal = glm::normalize(R * glm::dvec3(std::cos(angle), std::sin(angle), -1));
    if (glm::dot(normal, f.camera.toward_viewer(p)) < 0.35) continue;  // far side or grazing
    const glm::dvec2 px = f.camera.project(p, kContentW, kContentH);
    const Color expected = o.style.cone_colors[static_cast<std::size_t>(i) % 2];
    EXPECT_LE(color_error(image, px, expected), 3)
        << "sector " << i << " " << pixel_text(image, px);
    // Turned by one sector, the sector before this one now sits here.
    const Color before = o.style.cone_colors[static_cast<std::size_t>(i + n - 1) % 2];
    EXPECT_LE(color_error(turned, px, before), 3)
        << "turned " << i << " " << pixel_text(turned, px);
    ++checked;
  }
  EXPECT_GE(checked, 2);
}

TEST(RenderContent, LitConeIsShadedNotFlat) {
  Scene s;
  options::ViewOptions o;                 // default light
  o.style.cone_colors = {rgb(0xe07b39)};  // one colour: brightness differences are shading
  o.show.labels = false;
  auto r = make_renderer();
  const glm::dmat3 R = s.top.rotation(kT);
  const viz::FrameScene f = viz::build_frame(R, {0, 0, 1}, {}, o);
  const Image image = r.render(f);
  int lo = 255 * 3, hi = 0;
  for (int i = 0; i < 16; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / 16;
    const glm::dvec3 p = cone_point(R, o, angle, 0.6);
    const glm::dvec3 normal = glm::normalize(R * glm::dvec3(std::cos(angle), std::sin(angle), -1));
    if (glm::dot(normal, f.camera.toward_viewer(p)) < 0.3) continue;
    const glm::dvec2 px = f.camera.project(p, kContentW, kContentH);
    const std::uint8_t* c = image.pixel(static_cast<int>(px.x), static_cast<int>(px.y));
    EXPECT_GT(c[0], c[2]) << "orange stays orange";
    lo = std::min(lo, c[0] + c[1] + c[2]);
    hi = std::max(hi, c[0] + c[1] + c[2]);
  }
  EXPECT_GT(hi - lo, 60) << "lit shading varies across the visible side";
}

TEST(RenderContent, TipOfR3AndTracePointsHaveTheTraceColour) {
  Scene s;
  for (int msaa : {1, 4}) {
    options::ViewOptions o = flat_view();
    auto r = make_renderer(msaa);
    const viz::FrameScene f = s.build(o);
    const Image image = r.render(f);
    const glm::dvec2 tip = f.camera.project(s.top.axis(kT), kContentW, kContentH);
    EXPECT_LE(color_error(image, tip, o.style.trace), 3) << pixel_text(image, tip);

    // Only the trace and its head: nothing can hide a trace point, so each front point shows the
    // trace colour (back points are dimmed by design and skipped).
    o.show = {};
    o.show.cone = o.show.fixed_point = o.show.lab_axes = o.show.k_vector = false;
    o.show.gravity_vector = o.show.r3_axis = o.show.labels = false;
    o.show.sphere = options::SphereStyle::None;
    const viz::FrameScene g = s.build(o);
    const Image trace_only = r.render(g);
    int front = 0;
    for (std::size_t i = 0; i < s.trace.size(); i += 50) {
      const glm::dvec3 p = s.trace[i];
      if (glm::dot(p, g.camera.toward_viewer(p)) < 0.2) continue;
      const glm::dvec2 px = g.camera.project(p, kContentW, kContentH);
      EXPECT_LE(color_error(trace_only, px, o.style.trace), 3)
          << "msaa " << msaa << " point " << i << " " << pixel_text(trace_only, px);
      ++front;
    }
    EXPECT_GE(front, 10);
  }
}

std::vector<glm::dvec2> projected(const viz::FrameScene& f, std::span<const glm::dvec3> points) {
  std::vector<glm::dvec2> out;
  for (const auto& p : points) out.push_back(f.camera.project(p, kContentW, kContentH));
  return out;
}

// Pixels that differ between two images.
std::vector<glm::ivec2> changed_pixels(const Image& a, const Image& b) {
  std::vector<glm::ivec2> out;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      if (!std::equal(a.pixel(x, y), a.pixel(x, y) + 4, b.pixel(x, y))) out.push_back({x, y});
  return out;
}

void expect_trace_owns_its_pixels(const options::ViewOptions& with, bool nothing_hides_trace) {
  Scene s;
  options::ViewOptions without = with;
  without.show.trace = false;
  auto r = make_renderer();
  const viz::FrameScene f = s.build(with);
  const Image a = r.render(f);
  const Image b = r.render(s.build(without));
  const auto poly = projected(f, s.trace);
  const double reach = 0.5 * with.style.trace_width_px + 2.0;  // half width + AA ramp + MSAA
  const auto changed = changed_pixels(a, b);
  ASSERT_FALSE(changed.empty());
  for (const auto& px : changed) {
    const double d = distance_to_polyline(glm::dvec2(px) + 0.5, poly);
    ASSERT_LE(d, reach) << "pixel (" << px.x << "," << px.y << ") changed " << d
                        << " px away from the trace";
  }
  if (!nothing_hides_trace) return;
  // Every trace point on screen changed its pixel.
  int checked = 0;
  for (std::size_t i = 0; i < s.trace.size(); i += 25) {
    const glm::dvec2 px = poly[i];
    const int x = static_cast<int>(px.x), y = static_cast<int>(px.y);
    EXPECT_FALSE(std::equal(a.pixel(x, y), a.pixel(x, y) + 4, b.pixel(x, y)))
        << "trace point " << i << " at (" << x << "," << y << ") did not change";
    ++checked;
  }
  EXPECT_GT(checked, 50);
}

TEST(RenderContent, SwitchingTheTraceOffChangesExactlyItsPixels) {
  // Lines only (the grid and the trace): nothing opaque can hide the trace.
  options::ViewOptions lines_only;
  lines_only.show.cone = lines_only.show.fixed_point = lines_only.show.lab_axes = false;
  lines_only.show.k_vector = lines_only.show.gravity_vector = lines_only.show.r3_axis = false;
  lines_only.show.labels = false;
  expect_trace_owns_its_pixels(lines_only, true);
  // The full default figure, labels included: still only pixels near the trace change.
  expect_trace_owns_its_pixels(options::ViewOptions{}, false);
}

TEST(RenderContent, LabelsAreDrawnAtTheirAnchors) {
  Scene s;
  options::ViewOptions o;
  options::ViewOptions no_labels = o;
  no_labels.show.labels = false;
  auto r = make_renderer();
  const viz::FrameScene f = s.build(o);
  const Image a = r.render(f);
  const Image b = r.render(s.build(no_labels));
  const auto changed = changed_pixels(a, b);
  ASSERT_FALSE(changed.empty());
  // Every changed pixel lies inside the box of some label (font size × a few characters).
  for (const auto& px : changed) {
    bool near_label = false;
    for (const auto& l : f.labels) {
      const glm::dvec2 at = f.camera.project(l.anchor, kContentW, kContentH) + l.offset_px;
      near_label |= std::abs(px.x + 0.5 - at.x) < 1.5 * l.size_px &&
                    std::abs(px.y + 0.5 - at.y) < 0.9 * l.size_px;
    }
    ASSERT_TRUE(near_label) << "pixel (" << px.x << "," << px.y << ") changed far from labels";
  }
  // And each label produced dark ink near its anchor.
  for (const auto& l : f.labels) {
    const glm::dvec2 at = f.camera.project(l.anchor, kContentW, kContentH) + l.offset_px;
    int dark = 0;
    for (int dy = -8; dy <= 8; ++dy)
      for (int dx = -12; dx <= 12; ++dx) {
        const int x = static_cast<int>(at.x) + dx, y = static_cast<int>(at.y) + dy;
        if (x >= 0 && y >= 0 && x < kContentW && y < kContentH && a.pixel(x, y)[0] < 80) ++dark;
      }
    EXPECT_GT(dark, 5) << "label " << l.text;
  }
}

TEST(RenderContent, SameRendererSameSceneSamePixelsAndLongTracesGrowTheBuffer) {
  Scene s;
  auto r = make_renderer();
  const viz::FrameScene f = s.build(options::ViewOptions{});
  const Image a = r.render(f);
  SyntheticTop top;
  const auto long_trace = top.trace(30.0, 40000);
  const Image big = r.render(viz::build_frame(top.rotation(30.0), {0, 0, 1}, long_trace, {}));
  EXPECT_NE(a.rgba, big.rgba);
  const Image again = r.render(f);
  EXPECT_EQ(a.rgba, again.rgba);
}

TEST(RenderOptionsCheck, BadSizesAndSampleCountsAreInputErrors) {
  options::RenderOptions ro;
  ro.width = 641;
  try {
    Renderer r(ro);
    FAIL() << "odd width accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("641x720"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("even"), std::string::npos) << e.what();
  }
  ro.width = 640;
  ro.msaa = 3;
  EXPECT_THROW(Renderer{ro}, InputError);
}

}  // namespace
}  // namespace toptrace::render
