// The golden machinery itself: which entries a scene gets, how a render becomes an entry, the
// bookkeeping messages that ask for an update, the committed library read by regression, and the
// environment a golden renderer reports. (The library format, the check and the failure report
// are the regression layer's: tests/regression/hash_library_test.cpp, baseline_check_test.cpp,
// report_rows_test.cpp.)
#include "golden_library.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "golden_entries.hpp"
#include "golden_reconcile.hpp"
#include "golden_render.hpp"
#include "regression/image_hash.hpp"
#include "scene/scene.hpp"
#include "temp_dir.hpp"
#include "util/error.hpp"

namespace toptrace::golden {
namespace {

using toptrace::testing::TempDir;

void write_text(const std::filesystem::path& p, const std::string& text) {
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

// A valid scene: an mp4 and a still at 0.5 s when `outputs`.
std::string scene_text(bool outputs) {
  std::string text = R"(
[body]
cone = { mass = 0.1, height = 0.12, radius = 0.06 }
[gravity]
g = 9.8
[initial]
motion = "sleeping"
omega3 = "30 rev/s"
[simulation]
duration = 2.0
)";
  if (outputs)
    text += R"(
[animation]
fps = 10
[[output]]
kind = "png"
path = "a.png"
at = 0.5
[[output]]
kind = "mp4"
path = "a.mp4"
)";
  return text;
}

TEST(GoldenEntries, StillAtTheFirstPngOutputAndThreeAnimationFrames) {
  const scene::Scene s = scene::parse_scene(scene_text(true), "scenes/a.toml");
  const std::vector<EntrySpec> e = entries_of(s, "scenes/a.toml");
  ASSERT_EQ(e.size(), 4u);
  EXPECT_EQ(e[0].id, "a.still");
  EXPECT_EQ(e[0].t, 0.5);
  // 2 s at 10 fps, speed 1: N = 21 frames, t_k = k / 10.
  EXPECT_EQ(animation_frame_count(s), 21);
  const std::pair<const char*, double> frames[] = {
      {"a.frame00000", 0.0}, {"a.frame00010", 1.0}, {"a.frame00020", 2.0}};
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(e[i + 1].id, frames[i].first);
    EXPECT_EQ(e[i + 1].kind, "frame");
    EXPECT_DOUBLE_EQ(e[i + 1].t, frames[i].second);
  }
}

TEST(GoldenEntries, StillAtTheDurationWithoutOutputsAndTestScenesArePrefixed) {
  const scene::Scene s = scene::parse_scene(scene_text(false), "b.toml");
  const std::vector<EntrySpec> e = entries_of(s, "tests/golden/scenes/b.toml");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].id, "golden-b.still");
  EXPECT_EQ(e[0].t, 2.0);
}

TEST(GoldenEntries, ASceneThatDoesNotLoadGivesAnEntryWithItsError) {
  const TempDir dir;
  write_text(dir / "scenes/good.toml", scene_text(false));
  write_text(dir / "scenes/bad.toml", "[body]\ncone = 3\n");
  const std::vector<EntrySpec> e = all_entries(dir.path());
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].scene, "scenes/bad.toml");
  EXPECT_NE(e[0].error.find("bad.toml"), std::string::npos) << e[0].error;
  EXPECT_EQ(e[1].id, "good.still");
  EXPECT_TRUE(e[1].error.empty());
}

regression::LibraryEntry entry(const std::string& scene, const std::string& kind, double t,
                               std::int64_t frame, const std::string& thumbnail) {
  return {scene,       kind, frame, t, {{320, 240, std::string(64, 'a'), 0, 0, thumbnail, 0}},
          std::nullopt};
}

TEST(GoldenReconcile, AsksForAnUpdateForStaleMissingOrMovedEntries) {
  const TempDir dir;
  write_text(dir / "scenes/kept.toml", scene_text(false));
  write_text(dir / "tests/golden/thumbs/kept.still.png", "");
  regression::HashLibrary l;
  const regression::LibraryEntry kept =
      entry("scenes/kept.toml", "still", 2.0, -1, "thumbs/kept.still.png");
  l.entries["kept.still"] = kept;
  l.entries["gone.still"] = entry("scenes/gone.toml", "still", 1, -1, "thumbs/x.png");
  l.entries["kept.frame00003"] = entry("scenes/kept.toml", "frame", 0.1, 3, "thumbs/y.png");
  const std::vector<EntrySpec> specs = {
      {"kept.still", "scenes/kept.toml", "still", 2.0, -1, {}},
      {"new.still", "scenes/new.toml", "still", 1.5, -1, {}},
  };
  const std::vector<Case> cases = reconcile(l, specs);
  ASSERT_EQ(cases.size(), 4u);
  EXPECT_EQ(cases[0].id, "gone.still");  // sorted by id
  EXPECT_EQ(cases[3].id, "new.still");
  std::map<std::string, std::string> problem;
  for (const Case& c : cases)
    problem[c.id] = bookkeeping_problem(c, dir.path(), dir / "tests/golden");
  EXPECT_EQ(problem["kept.still"], "");
  EXPECT_NE(problem["gone.still"].find("scene file scenes/gone.toml no longer exists"),
            std::string::npos);
  EXPECT_NE(problem["kept.frame00003"].find("scenes/kept.toml no longer asks for it"),
            std::string::npos);
  EXPECT_NE(problem["new.still"].find("no golden entry for this picture of scenes/new.toml"),
            std::string::npos);
  for (const auto& [id, text] : problem) {
    if (id != "kept.still") {
      EXPECT_NE(text.find("run scripts/update-golden.sh"), std::string::npos) << id;
    }
  }

  Case moved{"kept.still", EntrySpec{"kept.still", "scenes/kept.toml", "still", 1.0, -1, {}}, kept};
  EXPECT_NE(bookkeeping_problem(moved, dir.path(), dir / "tests/golden").find("now asks for"),
            std::string::npos);
  Case no_thumb = moved;
  no_thumb.spec->t = 2.0;
  no_thumb.baseline->baselines[0].thumbnail = "thumbs/none.png";
  EXPECT_EQ(bookkeeping_problem(no_thumb, dir.path(), dir / "tests/golden"),
            std::string("thumbnail thumbs/none.png is missing: ") + kUpdateHint);
}

// What golden_update writes for a render: the scene, kind, time and frame of the spec, and one
// baseline with the picture's hashes and the committed thumbnail's name.
TEST(GoldenEntry, HoldsTheSpecAndOneBaselineOfTheRender) {
  Image image(64, 48);
  for (std::size_t i = 0; i < image.rgba.size(); ++i) image.rgba[i] = static_cast<std::uint8_t>(i);
  const EntrySpec spec{"a.frame00010", "scenes/a.toml", "frame", 1.0, 10, {}};
  const regression::LibraryEntry e = golden_entry(spec, image);
  EXPECT_EQ(e.file, "scenes/a.toml");
  EXPECT_EQ(e.kind, "frame");
  EXPECT_EQ(e.t, 1.0);
  EXPECT_EQ(e.frame, 10);
  ASSERT_EQ(e.baselines.size(), 1u);
  const regression::ImageHashes h = regression::hash_image(image);
  EXPECT_EQ(e.baselines[0].sha256, h.sha256);
  EXPECT_EQ(e.baselines[0].phash, h.phash);
  EXPECT_EQ(e.baselines[0].dhash, h.dhash);
  EXPECT_EQ(e.baselines[0].width, 64);
  EXPECT_EQ(e.baselines[0].thumbnail, "thumbs/a.frame00010.png");
  EXPECT_EQ(e.baselines[0].environment, 0);
}

// The committed library reads through media's reader with the golden fields intact: every
// entry names its scene, has a time, frames have an index, and the id says the kind.
TEST(GoldenLibraryFile, TheCommittedLibraryReadsWithItsGoldenFields) {
  const regression::HashLibrary l =
      regression::read_hash_library(library_file(TOPTRACE_SOURCE_DIR));
  ASSERT_FALSE(l.entries.empty());
  for (const auto& [id, e] : l.entries) {
    EXPECT_EQ(e.file.rfind(".toml"), e.file.size() - 5) << id;
    EXPECT_TRUE(e.t.has_value()) << id;
    EXPECT_EQ(e.kind == "frame", e.frame >= 0) << id;
    EXPECT_TRUE(e.kind == "frame" || e.kind == "still" || e.kind == "figure") << id;
    EXPECT_NE(id.find("." + e.kind), std::string::npos) << id;  // ".frame", ".still", ".figure"
  }
}

TEST(GoldenEnvironment, IsTheRenderersGlWithoutAToptraceVersion) {
  const scene::Scene s = scene::parse_scene(scene_text(false), "b.toml");
  const GoldenRenderer renderer(s);
  const regression::Environment& e = renderer.environment();
  EXPECT_EQ(e.backend, "osmesa");
  EXPECT_EQ(e.toptrace, "");
  EXPECT_FALSE(e.gl_renderer.empty());
  EXPECT_FALSE(e.mesa.empty());  // OSMesa
  EXPECT_NE(e.gl_version.find("Mesa " + e.mesa), std::string::npos) << e.gl_version;
  EXPECT_EQ(e.cpu_vendor, regression::cpu_vendor());
}

}  // namespace
}  // namespace toptrace::golden
