#include "viz/build_frame.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include "viz/shape_transforms.hpp"
#include "viz/sphere_grid.hpp"
#include "viz/text_box.hpp"

namespace toptrace::viz {

namespace {

constexpr int kCircleSegments = 120;  // 3° per segment: smooth at any size we render
constexpr double kLabelGap = 0.1;     // world units beyond an arrow tip

void add_arrow(FrameScene& f, const options::ViewOptions& o, const glm::dvec3& origin,
               const glm::dvec3& vector, const Color& color, const char* label,
               glm::dvec2 label_offset_px = glm::dvec2(0.0)) {
  const auto& g = o.geometry;
  f.arrows.push_back({origin, vector, color, g.shaft_radius, g.head_length, g.head_radius,
                      o.style.arrow_width_px});
  if (o.show.labels && label && glm::length(vector) > 0.0) {
    const glm::dvec3 tip = origin + vector;
    f.labels.push_back({tip + kLabelGap * glm::normalize(vector), label_offset_px, label,
                        o.style.label, o.style.label_size_px});
  }
}

// A lab axis that k runs along (the usual k = e3) gets its label moved left of the k shaft.
glm::dvec2 axis_label_offset(const glm::dvec3& axis, const glm::dvec3& k,
                             const options::ViewOptions& o) {
  const bool along_k = o.show.k_vector && glm::dot(axis, k) > 0.996;  // within 5°
  return along_k ? glm::dvec2(-0.9 * o.style.label_size_px, 0.0) : glm::dvec2(0.0);
}

// Along R3 (B = 1) or along another body axis (B = frame_along(a)): local x, y, z → (RB)1·r,
// (RB)2·r, (RB)3·h, so the sectors turn with the body about the drawn axis.
void add_cone(FrameScene& f, const glm::dmat3& RB, const options::ViewOptions& o,
              double sweep_rad) {
  const auto& g = o.geometry;
  MeshInstance cone;
  cone.shape = Shape::Cone;
  cone.transform =
      glm::dmat4(RB) * glm::dmat4(glm::dvec4(g.cone_radius, 0, 0, 0),
                                  glm::dvec4(0, g.cone_radius, 0, 0),
                                  glm::dvec4(0, 0, g.cone_height, 0), glm::dvec4(0, 0, 0, 1));
  cone.color = o.style.cone_colors.empty() ? rgb(0xe07b39) : o.style.cone_colors.front();
  cone.sectors = o.style.cone_colors.size() > 1 ? o.style.cone_sectors : 0;
  cone.sector_colors = o.style.cone_colors;
  cone.sector_sweep_rad = cone.sectors > 0 ? sweep_rad : 0.0;
  f.meshes.push_back(std::move(cone));
}

// Any body as an ellipsoid about its centre of mass, turning with it (axes along R1, R2, R3).
void add_ellipsoid(FrameScene& f, const glm::dmat3& R, const options::ViewOptions& o) {
  const auto& g = o.geometry;
  MeshInstance body;
  body.shape = Shape::Sphere;
  const glm::dvec3 centre = R * g.center_of_mass;
  glm::dmat4 m(R);
  m[3] = glm::dvec4(centre, 1.0);
  body.transform = m * glm::dmat4(glm::dvec4(g.ellipsoid_radii.x, 0, 0, 0),
                                  glm::dvec4(0, g.ellipsoid_radii.y, 0, 0),
                                  glm::dvec4(0, 0, g.ellipsoid_radii.z, 0), glm::dvec4(0, 0, 0, 1));
  body.color = o.style.body;
  f.meshes.push_back(std::move(body));
}

void add_center_of_mass(FrameScene& f, const glm::dmat3& R, const options::ViewOptions& o) {
  const glm::dvec3 c = R * o.geometry.center_of_mass;
  MeshInstance ball;
  ball.shape = Shape::Sphere;
  ball.color = o.style.center_of_mass;
  ball.transform = placed_ball(c, 1.6 * o.geometry.tip_radius);
  f.meshes.push_back(ball);
  if (!o.show.labels) return;
  const glm::dvec2 o_offset(-1.0 * o.style.label_size_px, 0.4 * o.style.label_size_px);
  if (glm::length(c) < 1e-12) {  // com = [0, 0, 0]: one point, named once, clear of its ball
    f.labels.push_back({glm::dvec3(0.0),
                        glm::dvec2(-2.5 * o.style.label_size_px, 0.4 * o.style.label_size_px),
                        "O = C", o.style.label, o.style.label_size_px});
    return;
  }
  // C, and O at the fixed point: the body diagram's two points.
  f.labels.push_back({c, glm::dvec2(-1.1 * o.style.label_size_px, 0.0), "C", o.style.label,
                      o.style.label_size_px});
  f.labels.push_back({glm::dvec3(0.0), o_offset, "O", o.style.label, o.style.label_size_px});
}

void add_r3_axis(FrameScene& f, const glm::dvec3& r3, const options::ViewOptions& o) {
  const auto& g = o.geometry;
  MeshInstance rod;
  rod.shape = Shape::Cylinder;
  rod.color = o.style.trace;
  rod.transform = placed_along(glm::dvec3(0.0), r3, 0.7 * g.shaft_radius);
  f.meshes.push_back(rod);
  MeshInstance tip;
  tip.shape = Shape::Sphere;
  tip.color = o.style.trace;
  tip.transform = placed_ball(r3, g.tip_radius);
  f.meshes.push_back(tip);
}

void add_ground(FrameScene& f, const glm::dvec3& axis, const glm::dvec3& k,
                const options::ViewOptions& o) {
  const auto& g = o.geometry;
  MeshInstance disk;
  disk.shape = Shape::Disk;
  disk.color = o.style.ground;
  disk.receives_shadow = true;
  disk.lit = false;  // a pale, even floor; the shadow gives the depth cue
  // Slightly below the fixed point so the equator circle about k does not fight it for depth.
  disk.transform = placed_along(-0.003 * k, k, g.ground_radius);
  f.meshes.push_back(disk);
  if (o.show.cone && g.body == options::BodyShape::Cone) {
    const glm::dvec3 base = g.cone_height * axis;
    f.shadow = {true, glm::dvec3(0.0), base - glm::dot(base, k) * k, g.cone_radius, 0.3};
  }
}

// The circle about k at the angle `theta` from it, dashed so it reads apart from the grid:
// kDashes dashes of kDashFraction of their period each, one polyline per dash.
void add_bound_circle(FrameScene& f, const glm::dvec3& k, double theta,
                      const options::ViewOptions& o) {
  constexpr int kDashes = 48, kPointsPerDash = 4;
  constexpr double kDashFraction = 0.6;
  if (std::sin(theta) < 1e-6) return;  // a point at the pole: nothing to draw
  glm::dvec3 u, v;
  complete_basis(k, u, v);
  for (int d = 0; d < kDashes; ++d) {
    Polyline dash;
    dash.width_px = o.style.bounds_width_px;
    dash.dim_back = o.trace.dim_back;
    dash.colors = {o.style.bounds};
    dash.bound = true;
    for (int p = 0; p < kPointsPerDash; ++p) {
      const double phi =
          2 * std::numbers::pi / kDashes * (d + kDashFraction * p / (kPointsPerDash - 1));
      dash.points.emplace_back(std::cos(theta) * k +
                               std::sin(theta) * (std::cos(phi) * u + std::sin(phi) * v));
    }
    f.lines.push_back(std::move(dash));
  }
}

// Right of the unit sphere on screen, its middle level with the fixed point.
glm::dvec3 default_gravity_anchor(const Camera& camera, const glm::dvec3& k) {
  const glm::dvec3 forward = glm::normalize(camera.target - camera.eye);
  glm::dvec3 right = glm::cross(forward, camera.up);
  right = glm::length(right) > 1e-9 ? glm::normalize(right) : glm::dvec3(1, 0, 0);
  return 1.35 * right + 0.8 * k;
}

// The text naming the traced axis of an unusual body, in the bottom-left corner.
void add_caption(FrameScene& f, const std::string& text, const options::ViewOptions& o) {
  const auto& s = o.style;
  f.screen_texts.push_back(text_box(s, ScreenText::Anchor::BottomLeft, text,
                                    0.75f * s.label_size_px, 0.35f * s.label_size_px));
}

}  // namespace

glm::dmat3 frame_along(const glm::dvec3& a) {
  if (a == glm::dvec3(0.0, 0.0, 1.0)) return glm::dmat3(1.0);
  const glm::dvec3 z = glm::normalize(a);
  const glm::dvec3 seed = std::abs(z.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  const glm::dvec3 x = glm::normalize(seed - glm::dot(seed, z) * z);
  return glm::dmat3(x, glm::cross(z, x), z);
}

FrameScene build_frame(const glm::dmat3& R, const glm::dvec3& k_in,
                       std::span<const glm::dvec3> trace, const options::ViewOptions& o,
                       std::span<const double> trace_times, const AxisView& axis) {
  const glm::dvec3 k = glm::normalize(k_in);
  const auto& g = o.geometry;
  const auto& s = o.style;
  FrameScene f;
  f.camera = Camera::from_options(o.camera);
  f.light = {o.light.direction, o.light.ambient, o.light.diffuse, o.light.specular,
             o.light.shininess};
  f.background = s.background;
  f.back_alpha = o.trace.dim_back ? o.trace.back_alpha : 1.0f;
  f.font_family = s.font_family;

  const glm::dmat3 RB = R * frame_along(axis.body);  // RB[2]: the drawn axis, R3 or z(t)
  if (o.show.ground) add_ground(f, RB[2], k, o);
  if (o.show.cone && g.body == options::BodyShape::Cone) add_cone(f, RB, o, axis.spin_sweep_rad);
  if (o.show.cone && g.body == options::BodyShape::Ellipsoid) add_ellipsoid(f, R, o);
  if (o.show.center_of_mass) add_center_of_mass(f, R, o);
  if (o.show.r3_axis) {
    const glm::dvec3 tip = axis.traced ? R * *axis.traced : RB[2];
    add_r3_axis(f, tip, o);
    if (o.show.labels && !axis.tip_label.empty())
      f.labels.push_back({tip * (1.0 + kLabelGap), glm::dvec2(0.0), axis.tip_label, o.style.label,
                          o.style.label_size_px});
  }
  if (o.show.fixed_point) {
    MeshInstance ball;
    ball.shape = Shape::Sphere;
    ball.color = s.fixed_point;
    ball.transform = placed_ball(glm::dvec3(0.0), 1.3 * g.tip_radius);
    f.meshes.push_back(ball);
  }
  if (o.show.sphere == options::SphereStyle::Shell) {
    MeshInstance shell;
    shell.shape = Shape::Sphere;
    shell.color = s.sphere_shell;
    shell.rim = true;
    shell.transform = placed_ball(glm::dvec3(0.0), 1.0);
    f.meshes.push_back(shell);
  }

  if (o.show.lab_axes) {
    const char* names[3] = {"e₁", "e₂", "e₃"};
    for (int i = 0; i < 3; ++i) {
      glm::dvec3 e(0.0);
      e[i] = 1.0;
      add_arrow(f, o, glm::dvec3(0.0), g.lab_axis_length * e, s.lab_axes, names[i],
                axis_label_offset(e, k, o));
    }
  }
  if (o.show.k_vector) add_arrow(f, o, glm::dvec3(0.0), g.k_length * k, s.k_vector, "k");
  if (o.show.gravity_vector) {
    // Drawn at the centre of mass it would hide inside the cone: it stands beside the sphere,
    // to the right as seen from the camera, unless the options place it.
    const glm::dvec3 anchor = g.gravity_anchor.value_or(default_gravity_anchor(f.camera, k));
    add_arrow(f, o, anchor, -g.gravity_length * k, s.gravity, "−k");
  }
  if (o.show.body_axes)
    for (int i = 0; i < 3; ++i) {
      const std::size_t n = static_cast<std::size_t>(i);
      const char* name = n < s.body_axis_labels.size() ? s.body_axis_labels[n].c_str() : "";
      add_arrow(f, o, glm::dvec3(0.0), g.body_axis_length * R[i], s.body_axes, name);
    }

  if (o.show.sphere == options::SphereStyle::Grid) {
    auto circles = sphere_grid(k, g.grid_step_deg, kCircleSegments, s.sphere_grid, s.sphere_equator,
                               s.grid_width_px);
    for (auto& c : circles) c.dim_back = o.trace.dim_back;
    std::move(circles.begin(), circles.end(), std::back_inserter(f.lines));
  }
  for (const double theta : axis.bound_angles) add_bound_circle(f, k, theta, o);
  if (o.show.trace) {
    Polyline line = trace_polyline(trace, trace_times, s, o.trace);
    if (!line.points.empty()) f.lines.push_back(std::move(line));
  }
  if (!axis.caption.empty() && (o.show.trace || o.show.r3_axis) && o.show.labels)
    add_caption(f, axis.caption, o);
  return f;
}

}  // namespace toptrace::viz
