// The render job's pieces: frame times, the HUD's numbers, and that the frames it composes are
// the frames the animation writes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "app/render_job.hpp"
#include "media/frame_sink.hpp"
#include "media/png.hpp"
#include "render/renderer.hpp"
#include "subprocess.hpp"

namespace toptrace::test {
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

}  // namespace

TEST(RenderJob, FrameTimesCoverTheDurationAtTheGivenSpeed) {
  const scene::Scene s = small_scene(false);
  const app::SceneRenderer r(s, 1.0);
  // round(0.5 · 12 / 0.5) + 1 = 13 frames, t_k = k · 0.5 / 12, the last at 0.5 s.
  EXPECT_EQ(r.frame_count(), 13);
  EXPECT_DOUBLE_EQ(r.frame_time(1), 0.5 / 12);
  EXPECT_DOUBLE_EQ(r.frame_time(12), 0.5);
}

// At t = 0 the awakened top of (an10) has θ = 0, φ̇0 = n/16 rev/s and ψ̇0 = n rev/s.
TEST(RenderJob, HudShowsTheAwakenedTopsInitialRates) {
  const scene::Scene s = small_scene(true);
  const physics::Model m = physics::make_model(s.body, s.gravity);
  const std::string text = app::hud_text(m, s.initial, 0.0, 0.0);
  EXPECT_NE(text.find("t      =   0.000 s"), std::string::npos) << text;
  EXPECT_NE(text.find("=   0.00°"), std::string::npos) << text;
  EXPECT_NE(text.find("=   0.625 rev/s"), std::string::npos) << text;
  EXPECT_NE(text.find("=  10.000 rev/s"), std::string::npos) << text;
  EXPECT_NE(text.find("|ΔE|/E = 0.0e+00"), std::string::npos) << text;
}

// animation_frame(k) is what animate() writes: render it and compare with the PNG of frame k.
TEST(RenderJob, ComposedFramesAreTheWrittenFrames) {
  TempDir dir("render_job_frames");
  const scene::Scene s = small_scene(true);
  const app::SceneRenderer r(s, 1.0);
  const app::AnimationResult result = r.animate({{}, dir.path() / "frames", 0, 0, true});
  ASSERT_EQ(result.frames, 13);
  render::Renderer renderer(r.render_options(0, 0));
  for (std::int64_t k : {0, 6, 12}) {
    const Image expected = renderer.render(r.animation_frame(k));
    const Image written =
        media::read_png(dir.path() / "frames" / media::PngSequenceSink::frame_name(k));
    EXPECT_EQ(written.rgba, expected.rgba) << "frame " << k;
  }
  // The HUD is there: the top-left corner of a HUD frame differs from the same frame without it.
  const scene::Scene plain = small_scene(false);
  const app::SceneRenderer r2(plain, 1.0);
  EXPECT_NE(renderer.render(r2.animation_frame(6)).rgba,
            renderer.render(r.animation_frame(6)).rgba);
}

// [animation].orbit turns an explicit camera position about the camera's up axis too, keeping
// its distance to the target: after 0.25 video seconds at 40 deg/s it has turned 10 deg.
TEST(RenderJob, OrbitTurnsAnExplicitCameraPositionAboutUp) {
  scene::Scene s = small_scene(false);
  s.rendering.view.camera.position = glm::dvec3(4.0, 1.0, 2.0);
  s.rendering.view.camera.target = glm::dvec3(0.0, 0.0, 0.2);
  const app::SceneRenderer r(s, 1.0);
  const glm::dvec3 target = s.rendering.view.camera.target;
  const glm::dvec3 e0 = r.animation_frame(0).camera.eye - target;
  const glm::dvec3 e3 = r.animation_frame(3).camera.eye - target;  // k = 3 at 12 fps: 0.25 s
  EXPECT_NEAR(glm::length(e3), glm::length(e0), 1e-12);
  EXPECT_NEAR(e3.z, e0.z, 1e-12);  // up = e3: the height above the target is kept
  const double turned =
      std::atan2(e0.x * e3.y - e0.y * e3.x, e0.x * e3.x + e0.y * e3.y) * 180 / std::numbers::pi;
  EXPECT_NEAR(turned, 10.0, 1e-9);
}

// The HUD is sized for 720 px and follows the image height (never below 9 px).
TEST(RenderJob, HudSizeFollowsTheImageHeight) {
  const scene::Scene s = small_scene(true);
  const app::SceneRenderer r(s, 1.0);
  const float base = s.rendering.view.style.hud_size_px;
  ASSERT_EQ(r.animation_frame(0, 1440).screen_texts.size(), 1u);
  EXPECT_FLOAT_EQ(r.animation_frame(0, 1440).screen_texts[0].size_px, 2 * base);
  EXPECT_FLOAT_EQ(r.animation_frame(0, 720).screen_texts[0].size_px, base);
  EXPECT_FLOAT_EQ(r.animation_frame(0, 120).screen_texts[0].size_px, 9.0f);
}

}  // namespace toptrace::test
