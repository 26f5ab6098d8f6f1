// What [view.trace] axis and bounds and [view.camera] about put into a frame: the trace, rod and
// tip of the chosen axis with its name, the HUD's θ of that axis, the dashed circles θ1, θ2
// about k at the cubic's roots (not in the grid's colour), and an orbit measured about k.
#include "viz/traced_axis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <numbers>

#include "physics/euler_angles.hpp"
#include "physics/nutation_bounds.hpp"
#include "physics/sampling.hpp"
#include "viz/animation_frames.hpp"
#include "viz/build_frame.hpp"
#include "viz/camera.hpp"
#include "viz/hud.hpp"

namespace toptrace::viz {
namespace {

// The cone let go at 30° with 12 rev/s (scenes/textbook_top.toml), k tilted so R(0) ≠ 1.
struct TextbookTop {
  Eigen::Vector3d k = Eigen::Vector3d(0.0, std::sin(0.4), std::cos(0.4));
  physics::Model model =
      physics::make_model(physics::cone_body(0.1, 0.12, 0.06), physics::Gravity{9.8, k});
  physics::State start = [this] {
    physics::State s;
    const physics::EulerAngles e{0.0, std::numbers::pi / 6, 0.0};
    s.R = physics::frame_along_k(k) * physics::rotation_from_euler(e);
    s.omega = physics::omega_from_euler_rates(e, {0.0, 0.0, 2 * std::numbers::pi * 12});
    return s;
  }();
  physics::Trajectory trajectory{model, start, physics::IntegratorOptions{}, 1.2};
};

glm::dvec3 glm_of(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

double angle_to(const glm::dvec3& a, const glm::dvec3& k) {
  return std::atan2(glm::length(glm::cross(a, k)), glm::dot(a, k));
}

TEST(TraceAxisChoice, R1IsTracedNamedAndLabelledWhileTheConeStaysOnR3) {
  const TextbookTop s;
  options::ViewOptions view;
  view.trace.axis = options::TraceAxis::R1;
  const TracedAxis axis = traced_axis(s.model, view.trace.axis);
  EXPECT_EQ(axis.key, "R1");
  EXPECT_EQ(axis.body, glm::dvec3(1, 0, 0));
  EXPECT_EQ(axis.drawn, glm::dvec3(0, 0, 1));  // a cone is drawn along its own axis
  EXPECT_EQ(axis_caption(axis), "traced: R₁(t)");
  const double t = 0.9;
  const FrameScene f = still_frame(s.trajectory, view, t, 720);
  const physics::State st = s.trajectory.at(t);
  const glm::dvec3 r1 = glm_of(st.R.col(0));
  bool trace_ends_at_r1 = false, tip_label = false, caption = false;
  for (const Polyline& line : f.lines)
    if (line.points.size() > 10 && glm::length(glm::dvec3(line.points.back()) - r1) < 1e-5)
      trace_ends_at_r1 = true;
  for (const Label& l : f.labels) tip_label = tip_label || l.text == "R₁";
  for (const ScreenText& x : f.screen_texts) caption = caption || x.text == "traced: R₁(t)";
  EXPECT_TRUE(trace_ends_at_r1);
  EXPECT_TRUE(tip_label);
  EXPECT_TRUE(caption);
  // The default for the same top traces R3 and says nothing.
  const TracedAxis r3 = traced_axis(s.model, options::TraceAxis::R3);
  EXPECT_EQ(r3.key, "R3");
  EXPECT_EQ(axis_caption(r3), "");
}

TEST(TraceAxisChoice, HudNamesTheAxisItsThetaIsOf) {
  const TextbookTop s;
  const physics::State st = s.trajectory.at(0.5);
  const std::string r3 = hud_text(s.model, st, 0.5, 1e-12);
  EXPECT_NE(r3.find("\nθ      = "), std::string::npos) << r3;
  const std::string z = hud_text(s.model, st, 0.5, 1e-12, {1, 0, 0}, "R₁");
  EXPECT_NE(z.find("\nθ(R₁)  = "), std::string::npos) << z;
  const double theta1 = angle_to(glm_of(st.R.col(0)), glm_of(s.k)) * 180 / std::numbers::pi;
  char expected[32];
  std::snprintf(expected, sizeof expected, "= %6.2f°", theta1);
  EXPECT_NE(z.find(expected), std::string::npos) << z << "\nexpected " << expected;
  EXPECT_NE(hud_text(s.model, st, 0.5, 1e-12, {0, 0, 1}, "z").find("\nθ(z)   = "),
            std::string::npos);
}

// bounds = true: two dashed circles about k at the cubic's roots, in their own colour; none
// without. θ1 = 30° (the start is a cusp), θ2 below it.
TEST(BoundCircles, AreDashedCirclesAboutKAtTheRootsOfTheCubic) {
  const TextbookTop s;
  options::ViewOptions view;
  const std::size_t plain = still_frame(s.trajectory, view, 1.0, 720).lines.size();
  view.trace.bounds = true;
  const FrameScene f = still_frame(s.trajectory, view, 1.0, 720);
  const physics::AngleRange roots = *physics::lagrange_nutation_bounds(s.model, s.start);
  EXPECT_NEAR(roots.min, std::numbers::pi / 6, 1e-9);
  EXPECT_GT(roots.max, roots.min + 0.1);
  std::vector<const Polyline*> dashes;
  for (const Polyline& line : f.lines)
    if (line.colors.size() == 1 && line.colors[0] == view.style.bounds) dashes.push_back(&line);
  EXPECT_EQ(f.lines.size(), plain + dashes.size());
  ASSERT_EQ(dashes.size(), 2u * 48);  // 48 dashes a circle
  EXPECT_NE(view.style.bounds, view.style.sphere_grid);
  int at_min = 0, at_max = 0;
  for (const Polyline* d : dashes) {
    EXPECT_FALSE(d->closed);
    EXPECT_FLOAT_EQ(d->width_px, view.style.bounds_width_px);
    const double a = angle_to(glm::dvec3(d->points.front()), glm_of(s.k));
    for (const glm::vec3& p : d->points)
      EXPECT_NEAR(angle_to(glm::dvec3(p), glm_of(s.k)), a, 1e-6);  // a circle about k
    if (std::abs(a - roots.min) < 1e-6) ++at_min;
    if (std::abs(a - roots.max) < 1e-6) ++at_max;
  }
  EXPECT_EQ(at_min, 48);
  EXPECT_EQ(at_max, 48);
  // The animation draws the same circles in every frame.
  options::AnimationOptions animation;
  animation.duration = 1.0;
  AnimationFrames frames(s.trajectory, view, animation, 1.0, 1280, 720);
  EXPECT_EQ(bound_angles(s.trajectory, frames.axis(), view.trace).size(), 2u);
  std::size_t in_frame = 0;
  for (const Polyline& line : frames.frame(3).lines)
    in_frame += line.colors.size() == 1 && line.colors[0] == view.style.bounds;
  EXPECT_EQ(in_frame, 96u);
}

// about = "k" (the scene layer fills orbit_frame with the lab frame along k): elevation 90° looks
// straight down k, elevation 0 from the plane ⟂ k.
TEST(CameraAboutK, ElevationIsMeasuredFromThePlaneOrthogonalToK) {
  const Eigen::Vector3d k = Eigen::Vector3d(0.2, -0.3, 0.93).normalized();
  const Eigen::Matrix3d q = physics::frame_along_k(k);
  options::CameraOptions o;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) o.orbit_frame[c][r] = q(r, c);
  o.up = glm_of(k);
  o.target = glm::dvec3(0.0);
  o.elevation_deg = 90;
  const Camera down = Camera::from_options(o);
  EXPECT_NEAR(glm::dot(glm::normalize(down.eye), glm_of(k)), 1.0, 1e-12);
  o.elevation_deg = 0;
  o.azimuth_deg = 73;
  const Camera level = Camera::from_options(o);
  EXPECT_NEAR(glm::dot(level.eye, glm_of(k)), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(level.eye), o.distance, 1e-12);
  // The identity frame keeps the old camera, bit for bit.
  options::CameraOptions plain;
  const Camera a = Camera::from_options(plain);
  const double az = glm::radians(35.0), el = glm::radians(20.0);
  EXPECT_EQ(a.eye,
            plain.target + plain.distance * glm::dvec3(std::cos(el) * std::cos(az),
                                                       std::cos(el) * std::sin(az), std::sin(el)));
}

}  // namespace
}  // namespace toptrace::viz
