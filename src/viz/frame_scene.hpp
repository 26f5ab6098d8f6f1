#pragma once
// The abstract content of one frame: a decoration list that a renderer walks (MuJoCo's mjvScene
// split). No GL and no pixels here (a chart is its data, a text its string), so what a frame
// contains is testable without a context and drawn by the drawing layer alone.
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "util/color.hpp"
#include "viz/camera.hpp"

namespace toptrace::viz {

// Unit shapes in their local coordinates; a MeshInstance's transform places them.
enum class Shape {
  Cone,      // vertex at the origin, axis +z, base disk at z = 1 of radius 1 (closed)
  Cylinder,  // axis +z from z = 0 to z = 1, radius 1 (closed)
  Sphere,    // radius 1 about the origin
  Disk,      // z = 0, radius 1, facing +z
};

struct MeshInstance {
  Shape shape = Shape::Sphere;
  glm::dmat4 transform{1.0};         // local → world
  Color color{1.0f};                 // base colour (alpha < 1: translucent, drawn after opaque)
  int sectors = 0;                   // > 0: colour by sector of the local angle atan2(y, x)
  std::vector<Color> sector_colors;  // cycled over the sectors (at most 8 used)
  // The angle the body turns about local z during the frame's exposure (the shutter), rad,
  // centred on this pose: the sectors are drawn as their average over it (0: an instant).
  double sector_sweep_rad = 0;
  bool lit = true;               // Blinn–Phong; false: flat base colour
  bool receives_shadow = false;  // darkened by FrameScene::shadow (the ground)
  bool rim = false;  // translucent: alpha rising toward the silhouette (a glass shell), else even
};

// An arrow from `origin` to `origin + vector`: a lit head cone and a shaft that is either a
// screen-space line (shaft_width_px > 0: crisp at any size, no multisampling needed) or a lit
// cylinder of shaft_radius.
struct Arrow {
  glm::dvec3 origin{0.0};
  glm::dvec3 vector{0.0, 0.0, 1.0};
  Color color{0.0f, 0.0f, 0.0f, 1.0f};
  double shaft_radius = 0.01;   // world units (cylinder shaft)
  double head_length = 0.08;    // world units (shortened for arrows shorter than twice this)
  double head_radius = 0.03;    // world units
  float shaft_width_px = 0.0f;  // > 0: shaft drawn as a line this wide
};

// A screen-space polyline: constant width in pixels, anti-aliased, mitred joins.
struct Polyline {
  std::vector<glm::vec3> points;  // world
  std::vector<Color> colors;      // one per point, or a single colour for all
  float width_px = 1.0f;
  bool closed = false;
  bool dim_back = false;  // fainter where the point is on the far side of the unit sphere
  bool bound = false;     // a dash of a circle θ1 or θ2 ([view.trace].bounds), for exporters
};

// Text centred on the projection of `anchor`, moved by `offset_px` (x right, y down).
struct Label {
  glm::dvec3 anchor{0.0};
  glm::dvec2 offset_px{0.0};
  std::string text;  // UTF-8
  Color color{0.0f, 0.0f, 0.0f, 1.0f};
  float size_px = 20.0f;
};

// Text fixed to the image rather than to the world (a HUD, a panel's title): lines in a font on
// a translucent panel. The panel's corner named by `anchor` sits `position_px` inward from the
// image's corner of the same name (x and y both measured away from that corner); TopCenter
// centres the panel across the image, `position_px.y` below the top (BottomCenter: above the
// bottom).
struct ScreenText {
  enum class Anchor { TopLeft, TopRight, BottomLeft, BottomRight, TopCenter, BottomCenter };
  glm::dvec2 position_px{0.0};
  Anchor anchor = Anchor::TopLeft;
  std::string text;  // UTF-8, lines separated by '\n'; combining marks (φ̇) sit on their base
  Color color{0.0f, 0.0f, 0.0f, 1.0f};
  Color box{1.0f, 1.0f, 1.0f, 0.8f};  // panel behind the text (alpha 0: none)
  float size_px = 15.0f;
  float padding_px = 7.0f;                       // panel edge to the text's line boxes
  std::string font_family = "DejaVu Sans Mono";  // fixed advances: tabular numbers
  // Set: the panel stands this many px beyond the panel of the last screen text before it at the
  // same anchor (above it at a bottom anchor, below it at a top one) instead of at position_px.y
  // (x still applies); with no such panel, at position_px. The renderer, which knows how high
  // that panel came out, places it.
  std::optional<float> stack_gap_px;
  bool markup = false;  // each line is markup (util/markup.hpp: x_{sub}, x^{sup}, …), not text
};

// One strip of a StripChart: a curve over the chart's time samples on fixed y limits.
struct ChartStrip {
  std::string label;      // y axis label, in the markup of plot/figure.hpp ("\\dot{φ} (rev/s)")
  std::vector<double> y;  // at StripChartData::times; NaN breaks the curve
  double y_min = 0;       // the axis limits, fixed for the whole video so the axes stay put
  double y_max = 1;
  bool log = false;                     // log10 axis (limits whole decades)
  Color color{0.0f, 0.0f, 0.0f, 1.0f};  // the curve
};

// What a strip chart shows (the inset of [animation].plot): strips stacked top to bottom on one
// shared time axis, as data, limits, colours and labels (MuJoCo's abstract geoms: no pixels).
// The drawing layer lays it out on a page of width_pt × height_pt points drawn into
// width_px × height_px pixels; text and line sizes are points of that page.
struct StripChartData {
  std::vector<double> times;  // s, shared by every strip, from 0 to duration
  double duration = 0;        // the time axis spans 0 … duration, s
  std::string time_label;     // under the bottom strip, which alone has tick labels
  std::vector<ChartStrip> strips;
  int width_px = 0;  // the chart's pixels
  int height_px = 0;
  double width_pt = 0;  // its page, points (width_px / width_pt px a point)
  double height_pt = 0;
  double font_pt = 10;                       // axis labels (tick labels 0.9 of it), points
  double axis_width_pt = 1;                  // axes and ticks, points
  double line_width_pt = 1;                  // curves, points
  Color foreground{0.0f, 0.0f, 0.0f, 1.0f};  // axes, ticks and labels
  Color background{1.0f, 1.0f, 1.0f, 0.8f};  // the panel behind the chart
  Color cursor = rgb(0xD00000);              // the line at the frame's time
  int cursor_width_px = 1;                   // px
};

// A strip chart over the finished frame, drawn up to `cursor_s` with the cursor there. Its
// corner named by `anchor` sits `position_px` inward from the image's corner, as for ScreenText.
// The data is shared: every frame of a video points at the same, so copying a frame copies none.
struct StripChart {
  std::shared_ptr<const StripChartData> data;
  double cursor_s = 0;
  ScreenText::Anchor anchor = ScreenText::Anchor::BottomRight;
  glm::dvec2 position_px{0.0};
};

struct Lighting {
  glm::dvec3 direction{0.0, 0.0, 1.0};  // toward the light, camera axes
  double ambient = 0.35;
  double diffuse = 0.65;
  double specular = 0.2;
  double shininess = 32.0;
};

// A soft shadow of the cone cast along −k onto the ground: the segment apex → base centre with
// the cone's radius growing linearly along it, all already projected onto the ground plane.
struct ConeShadow {
  bool enabled = false;
  glm::dvec3 apex{0.0};
  glm::dvec3 base{0.0};
  double base_radius = 0.0;
  double strength = 0.3;  // darkening at the centre of the shadow
};

struct FrameScene {
  Camera camera;
  Lighting light;
  Color background{1.0f};
  std::vector<MeshInstance> meshes;  // opaque ones are drawn first, then translucent ones
  std::vector<Arrow> arrows;
  std::vector<Polyline> lines;           // drawn after meshes, in order, depth-tested, blended
  std::vector<Label> labels;             // drawn over the finished image
  std::vector<StripChart> charts;        // drawn over the labels, in order
  std::vector<ScreenText> screen_texts;  // drawn over the labels and charts, in order
  ConeShadow shadow;
  float back_alpha = 0.35f;  // alpha factor for Polyline::dim_back on the far side
  std::string font_family = "DejaVu Sans";
};

}  // namespace toptrace::viz
