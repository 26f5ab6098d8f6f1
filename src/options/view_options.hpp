#pragma once
// What a frame shows and how: camera, light, style, switches. Plain structs with defaults in the
// paper's figure style (white background, dark axes); the scene layer fills them from TOML and
// viz turns them into frames.
//
// World units: the trace sphere has radius 1 and is centred on the fixed point (the origin).
// The cone is drawn with its vertex at the fixed point and its axis along R3, height
// geometry.cone_height < 1, so the thin R3 rod continues from its base to the sphere, where a
// small ball marks the current tip of R3 — the head of the trace.
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <vector>

#include "util/color.hpp"

namespace toptrace::options {

struct CameraOptions {
  double azimuth_deg = 35.0;    // eye direction about e3, measured from e1 toward e2, deg
  double elevation_deg = 20.0;  // eye direction above the e1-e2 plane, deg
  // The frame the orbit angles are measured in (columns, lab axes): the lab frame, or with
  // [view.camera].about = "k" the lab frame turned so its third axis is k (azimuth about k from
  // its first axis, elevation above the plane ⟂ k).
  glm::dmat3 orbit_frame{1.0};
  double distance = 5.9;               // eye to target, world units (orbit mode)
  std::optional<glm::dvec3> position;  // explicit eye position; overrides the orbit angles
  glm::dvec3 target{0.0, 0.0, 0.22};   // point looked at
  glm::dvec3 up{0.0, 0.0, 1.0};        // world direction shown upward (e3)
  double fov_deg = 30.0;               // vertical field of view, deg (perspective)
  bool orthographic = false;           // parallel projection instead of perspective
  double ortho_half_height = 1.55;     // half the visible height, world units (orthographic)
};

struct LightOptions {
  glm::dvec3 direction{-0.45, 0.65, 0.6};  // toward the light in camera axes (x right, y up,
                                           // z toward the viewer): upper left, in front
  double ambient = 0.45;                   // fraction of the base colour always present
  double diffuse = 0.55;                   // Lambert weight
  double specular = 0.22;                  // Blinn–Phong highlight weight
  double shininess = 40.0;                 // Blinn–Phong exponent
};

struct StyleOptions {
  Color background = rgb(0xffffff);  // clear colour (alpha 0: see-through)
  std::vector<Color> cone_colors{rgb(0xe07b39), rgb(0xf4e6cc)};  // sector colours, cycled
  int cone_sectors = 8;                                          // sectors around R3 (0: plain)
  Color lab_axes = rgb(0x262626);                                // e1, e2, e3
  Color k_vector = rgb(0x2e7d32);                                // k, against gravity
  Color gravity = rgb(0xc62828);                                 // −k at the centre of mass
  Color body_axes = rgb(0x1565c0);                               // R1, R2, R3 arrows
  std::vector<std::string> body_axis_labels{"R₁", "R₂", "R₃"};   // their labels
  Color body = rgb(0xa07a48, 0.72f);           // an ellipsoid body (alpha < 1: see inside)
  Color center_of_mass = rgb(0x202020);        // ball at the centre of mass
  Color fixed_point = rgb(0x202020);           // ball at the vertex
  Color trace = rgb(0x1a3f8f);                 // trace at the current time
  Color trace_old = rgb(0x9fb8e8);             // trace at its oldest point (by time)
  Color sphere_grid = rgb(0x8c96a3, 0.55f);    // latitude/longitude circles
  Color sphere_equator = rgb(0x6b7684, 0.8f);  // the circle at latitude 0 about k
  Color sphere_shell = rgb(0xb0bccb, 0.3f);    // translucent shell
  Color ground = rgb(0xf0ede6);                // ground disk (unlit)
  Color label = rgb(0x111111);                 // label text
  float trace_width_px = 3.0f;                 // trace line width, px
  float grid_width_px = 1.2f;                  // sphere circles, px
  float arrow_width_px = 2.5f;  // arrow shafts as lines, px; 0: lit cylinders (geometry radius)
  float label_size_px = 22.0f;  // label font size, px
  std::string font_family = "DejaVu Sans";  // any fontconfig family
  float hud_size_px = 15.0f;                // HUD font size, px (~2/3 of the labels)
  float hud_margin_px = 12.0f;              // image edge to the HUD panel, px
  Color hud_text = rgb(0x111111);           // HUD text
  Color hud_box = rgb(0xf7f7f7, 0.82f);     // HUD panel (alpha < 1: the figure shows through)
  std::string hud_font_family = "DejaVu Sans Mono";  // monospaced: the digits stay put
  Color bounds = rgb(0xc2185b);                      // the circles θ1, θ2 (trace.bounds), dashed
  float bounds_width_px = 2.0f;                      // their width, px
};

enum class SphereStyle {
  None,   // no sphere
  Grid,   // latitude and longitude circles about k
  Shell,  // translucent surface
};

struct ShowOptions {
  bool cone = true;             // the body
  bool fixed_point = true;      // ball at the vertex
  bool ground = false;          // disk ⟂ k through the fixed point, with the cone's shadow
  bool lab_axes = true;         // arrows e1, e2, e3
  bool k_vector = true;         // arrow k from the fixed point
  bool gravity_vector = true;   // arrow −k from the centre of mass
  bool body_axes = false;       // arrows R1, R2, R3
  bool center_of_mass = false;  // ball and label C at the centre of mass, label O at the vertex
  bool r3_axis = true;          // rod from the vertex along R3 to the sphere, ball at the tip
  bool trace = true;            // trace of the tip of R3 on the unit sphere
  bool labels = true;           // text at arrow tips
  SphereStyle sphere = SphereStyle::Grid;
};

enum class TraceColoring {
  Solid,   // style.trace everywhere
  ByTime,  // style.trace_old → style.trace from the oldest point to the newest
  Fade,    // style.trace, alpha rising from fade_min_alpha to 1
};

// Which body axis the trace follows on the unit sphere (and the HUD's θ, φ̇, ψ̇ describe).
enum class TraceAxis {
  Automatic,     // R3 where the centre of mass lies on R3 (or at the fixed point), else com
  R1,            // the body axes R1 = R e1, R2, R3
  R2,            //
  R3,            //
  CenterOfMass,  // z(t) = R z(0), toward the centre of mass
};

struct TraceOptions {
  TraceAxis axis = TraceAxis::Automatic;
  bool bounds = false;  // draw the circles θ1, θ2 about k between which the traced axis moves
  TraceColoring coloring = TraceColoring::ByTime;
  double tail_seconds = 0.0;     // keep only the last this many seconds (needs times); 0 = whole
  float fade_min_alpha = 0.12f;  // oldest alpha for Fade
  bool dim_back = true;          // draw the far side of the sphere (trace and grid) fainter
  float back_alpha = 0.35f;      // alpha factor on the far side
};

enum class BodyShape {
  Cone,       // the cone of (an17), vertex at the fixed point, axis R3
  Ellipsoid,  // any body: an ellipsoid about its centre of mass, axes along R1, R2, R3
};

struct GeometryOptions {
  BodyShape body = BodyShape::Cone;              // how the body is drawn (show.cone: whether)
  glm::dvec3 ellipsoid_radii{0.32, 0.24, 0.16};  // Ellipsoid: semi-axes along R1, R2, R3
  glm::dvec3 center_of_mass{0.0, 0.0, 0.6};      // body axes, world units: the ellipsoid's
                                                 // centre and the marker's place
  double cone_height = 0.8;      // vertex to base along R3, world units (sphere radius 1)
  double cone_radius = 0.3;      // base radius, world units
  double lab_axis_length = 1.3;  // e1, e2, e3 arrows
  double k_length = 1.55;        // k arrow (longer than e3 so both read when k = e3)
  double gravity_length = 0.5;   // −k arrow beside the figure
  std::optional<glm::dvec3> gravity_anchor;  // its tail; default: right of the sphere as seen
  double body_axis_length = 0.6;             // R1, R2, R3 arrows
  double shaft_radius = 0.011;               // arrow shafts
  double head_length = 0.085;                // arrow heads
  double head_radius = 0.03;                 // arrow heads
  double tip_radius = 0.028;                 // ball at the tip of R3
  double grid_step_deg = 30.0;               // spacing of latitude and longitude circles
  double ground_radius = 1.3;                // ground disk
};

// [view.hud]: how the HUD and the inset chart write their numbers.
struct HudOptions {
  // The unit of rates (φ̇, ψ̇): a name of physics::unit_choices(Rate), "rad/s", "rev/s" or
  // "deg/s" (checked by the scene layer against the registry).
  std::string rate_unit = "rev/s";
};

struct ViewOptions {
  CameraOptions camera;
  LightOptions light;
  StyleOptions style;
  ShowOptions show;
  TraceOptions trace;
  GeometryOptions geometry;
  HudOptions hud;
};

}  // namespace toptrace::options
