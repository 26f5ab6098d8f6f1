// Golden renders must be the pictures `toptrace render` writes: the still and the animation
// frames of a scene, written to files by app::SceneRenderer and rendered in memory by the golden
// code, have the same pixels (same SHA-256), HUD and orbit included, at the same times.
#include <gtest/gtest.h>

#include <cstdio>

#include "app/render_job.hpp"
#include "golden_entries.hpp"
#include "golden_render.hpp"
#include "media/image_hash.hpp"
#include "media/png.hpp"
#include "scene/scene.hpp"
#include "temp_dir.hpp"

namespace toptrace::golden {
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
  ASSERT_EQ(s.rendering.render.msaa, kGoldenMsaa);  // the defaults the golden size keeps
  const std::vector<EntrySpec> entries = entries_of(s, "scenes/matches_app.toml");
  ASSERT_EQ(entries.size(), 4u);

  const media::testing::TempDir dir;
  const app::SceneRenderer app(s, simulated_until(s));
  app.still({entries[0].t, dir / "still.png", kGoldenWidth, kGoldenHeight});
  app::AnimationJob job;
  job.frames_dir = dir / "frames";
  job.width = kGoldenWidth;
  job.height = kGoldenHeight;
  job.quiet = true;
  ASSERT_EQ(app.animate(job).frames, 9);

  // The entry list's frame count and times are the app's.
  ASSERT_EQ(app.frame_count(), animation_frame_count(s));
  for (std::int64_t k = 0; k < app.frame_count(); ++k)
    EXPECT_EQ(app.frame_time(k), animation_frame_time(s, k)) << k;

  const SceneFrames frames(s);
  GoldenRenderer renderer(s);
  for (const EntrySpec& e : entries) {
    SCOPED_TRACE(e.id);
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05lld.png", static_cast<long long>(e.frame));
    const std::filesystem::path file =
        e.kind == "still" ? dir / "still.png" : dir / "frames" / name;
    const Image written = media::read_png(file);
    const Image golden = renderer.render(frames.frame_of(e));
    EXPECT_EQ(media::pixel_sha256(golden), media::pixel_sha256(written)) << file;
  }
  // The frames differ from each other (trace grows, camera turns, HUD time changes).
  EXPECT_NE(media::pixel_sha256(renderer.render(frames.frame_of(entries[1]))),
            media::pixel_sha256(renderer.render(frames.frame_of(entries[3]))));
}

}  // namespace
}  // namespace toptrace::golden
