// The render job writes what viz composes: the PNG frames of an animation are, pixel for pixel,
// viz::AnimationFrames' frames drawn by the renderer (HUD and orbit included).
#include "pipeline/render_job.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "media/frame_sink.hpp"
#include "media/png.hpp"
#include "render/renderer.hpp"
#include "scene/scene_motion.hpp"
#include "temp_dir.hpp"
#include "viz/animation_frames.hpp"

namespace toptrace::pipeline {
namespace {

scene::Scene small_scene(bool hud) {
  return scene::parse_scene(
      std::string("[body]\ncone = { mass = 0.1, height = 0.12, radius = 0.06 }\n"
                  "[initial]\nmotion = \"awakened\"\npsi_dot = \"10 rev/s\"\n"
                  "theta_dot = \"0.2 rad/s\"\n[simulation]\nduration = 1.0\n"
                  "[render]\nsize = \"160x120\"\n"
                  "[animation]\nfps = 12\nspeed = 0.5\nduration = 0.5\n"
                  "orbit = \"40 deg/s\"\nhud = ") +
          (hud ? "true" : "false") + "\n",
      "job.toml");
}

TEST(RenderJob, WrittenFramesAreTheComposedFrames) {
  const toptrace::testing::TempDir dir("render_job_frames");
  const scene::Scene s = small_scene(true);
  const SceneRenderer r(s, 1.0);
  AnimationJob job;
  job.frames_dir = dir.path() / "frames";
  job.quiet = true;
  const AnimationResult result = r.animate(job);
  ASSERT_EQ(result.frames, 13);
  render::Renderer renderer(r.render_options(0, 0));
  viz::AnimationFrames frames(r.trajectory(), s.rendering.view, s.rendering.animation,
                              scene::animation_span(s), r.render_options(0, 0).width, 120);
  for (std::int64_t k : {0, 6, 12}) {
    const Image expected = renderer.render(frames.frame(k));
    const Image written =
        media::read_png(dir.path() / "frames" / media::PngSequenceSink::frame_name(k));
    EXPECT_EQ(written.rgba, expected.rgba) << "frame " << k;
  }
  // The HUD is there: a HUD frame differs from the same frame without it.
  const scene::Scene plain = small_scene(false);
  viz::AnimationFrames no_hud(r.trajectory(), plain.rendering.view, plain.rendering.animation,
                              scene::animation_span(plain), r.render_options(0, 0).width, 120);
  EXPECT_NE(renderer.render(no_hud.frame(6)).rgba, renderer.render(frames.frame(6)).rgba);
}

}  // namespace
}  // namespace toptrace::pipeline
