// Golden renders must be the pictures `toptrace render` writes: the still and the animation
// frames of a scene, written to files by SceneRenderer and rendered in memory by the golden
// code (which links no app), have the same pixels (same SHA-256), HUD and orbit included.
#include <gtest/gtest.h>

#include <cstdio>

#include "golden_entries.hpp"
#include "golden_render.hpp"
#include "media/png.hpp"
#include "pipeline/render_job.hpp"
#include "regression/image_hash.hpp"
#include "scene/scene.hpp"
#include "temp_dir.hpp"

namespace toptrace::pipeline {
namespace {

// Small and short so the app's animation renders quickly: 2 s at 4 fps, 9 frames, orbiting.
constexpr const char* kScene = R"(
[body]
cone = { mass = 0.1, height = 0.12, radius = 0.06 }
[gravity]
g = 9.8
k = [0.0, 0.5, 0.8660254037844386]
[initial]
omega = [1.0, 0.0, "25 rev/s"]
[simulation]
duration = 2.0
[animation]
fps = 4
orbit = "30 deg/s"
[[output]]
kind = "png"
path = "still.png"
at = 1.3
[[output]]
kind = "frames"
path = "frames"
)";

TEST(GoldenMatchesApp, StillAndAnimationFramesHaveTheAppsPixels) {
  const scene::Scene s = scene::parse_scene(kScene, "matches_app.toml");
  ASSERT_EQ(s.rendering.render.msaa, golden::kGoldenMsaa);  // the defaults the golden size keeps
  const std::vector<golden::EntrySpec> entries = golden::entries_of(s, "scenes/matches_app.toml");
  ASSERT_EQ(entries.size(), 4u);

  const toptrace::testing::TempDir dir;
  const SceneRenderer writer(s, golden::simulated_until(s));
  writer.still(
      {entries[0].t, dir / "still.png", golden::kGoldenWidth, golden::kGoldenHeight, 0, {}});
  AnimationJob job;
  job.frames_dir = dir / "frames";
  job.width = golden::kGoldenWidth;
  job.height = golden::kGoldenHeight;
  job.quiet = true;
  ASSERT_EQ(writer.animate(job).frames, 9);

  const golden::SceneFrames frames(s);
  golden::GoldenRenderer renderer(s);
  for (const golden::EntrySpec& e : entries) {
    SCOPED_TRACE(e.id);
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05lld.png", static_cast<long long>(e.frame));
    const std::filesystem::path file =
        e.kind == "still" ? dir / "still.png" : dir / "frames" / name;
    const Image written = media::read_png(file);
    const Image drawn = renderer.render(frames.frame_of(e));
    EXPECT_EQ(regression::pixel_sha256(drawn), regression::pixel_sha256(written)) << file;
  }
  // The frames differ from each other (trace grows, camera turns, HUD time changes).
  EXPECT_NE(regression::pixel_sha256(renderer.render(frames.frame_of(entries[1]))),
            regression::pixel_sha256(renderer.render(frames.frame_of(entries[3]))));
}

}  // namespace
}  // namespace toptrace::pipeline
