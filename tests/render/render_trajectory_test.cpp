// From a physics::Trajectory to pixels: the ball at the tip of R3(t) and the newest trace points
// are drawn where the camera projects them, for a few frames of an animation.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "physics/body.hpp"
#include "physics/sampling.hpp"
#include "pixel_checks.hpp"
#include "render/renderer.hpp"
#include "viz/animation_frames.hpp"
#include "viz/trajectory_trace.hpp"

namespace toptrace::render {
namespace {

TEST(RenderTrajectory, TipOfR3IsDrawnAtItsProjectionInEveryFrame) {
  const physics::Model model = physics::make_model(physics::cone_body(1.0, 0.1, 0.03), {});
  physics::State s0;
  s0.R << 1, 0, 0, 0, std::cos(0.5), -std::sin(0.5), 0, std::sin(0.5), std::cos(0.5);
  s0.omega << 3.0, 0.0, 80.0;
  const double T = 1.0;
  const physics::Trajectory trajectory(model, s0, {}, T);

  options::ViewOptions view;  // flat colours: the tip ball shows exactly the trace colour
  view.light.ambient = 1.0;
  view.light.diffuse = view.light.specular = 0.0;
  view.trace.coloring = options::TraceColoring::Solid;
  view.show.labels = false;
  options::RenderOptions ro;
  ro.width = 480;
  ro.height = 270;
  Renderer renderer(ro);
  Image image;
  int visible = 0;
  for (double t : {0.25, 0.5, 0.75, 1.0}) {
    const physics::State s = trajectory.at(t);
    const viz::FrameScene f = viz::still_frame(trajectory, view, t, ro.height);
    renderer.render_into(f, image);
    const glm::dvec3 r3(s.R(0, 2), s.R(1, 2), s.R(2, 2));
    // The ball may hide behind the cone from this camera; when it faces us it must be there.
    if (glm::dot(r3, f.camera.toward_viewer(r3)) < 0.3) continue;
    const glm::dvec2 px = f.camera.project(r3, ro.width, ro.height);
    EXPECT_LE(testing::color_error(image, px, view.style.trace), 3)
        << "t = " << t << " " << testing::pixel_text(image, px);
    ++visible;
  }
  EXPECT_GE(visible, 1);
}

}  // namespace
}  // namespace toptrace::render
