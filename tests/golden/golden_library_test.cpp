// The golden machinery itself: the JSON library round trip and its refusals, which entries a
// scene gets, the bookkeeping messages that ask for an update, the environment string, and the
// failure folder's files and HTML summary.
#include "golden_library.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "failure_report.hpp"
#include "golden_entries.hpp"
#include "golden_reconcile.hpp"
#include "golden_render.hpp"
#include "media/png.hpp"
#include "scene/scene.hpp"
#include "temp_dir.hpp"
#include "util/error.hpp"

namespace toptrace::golden {
namespace {

using toptrace::testing::TempDir;

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const std::filesystem::path& p, const std::string& text) {
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

Library sample_library() {
  Library l;
  l.environment = {"22.3.6", "llvmpipe (LLVM 15.0.6, 256 bits)", "4.5 (Core Profile) Mesa 22.3.6",
                   "GenuineIntel", "osmesa"};
  l.images["a.still"] = {"scenes/a.toml",
                         "still",
                         0.6095,
                         -1,
                         320,
                         240,
                         std::string(64, 'a'),
                         0x0123456789abcdefULL,
                         0xfedcba9876543210ULL,
                         "thumbs/a.still.png"};
  l.images["a.frame00010"] = {"scenes/a.toml",
                              "frame",
                              1.0 / 3,
                              10,
                              320,
                              240,
                              std::string(64, 'b'),
                              1,
                              0xffffffffffffffffULL,
                              "thumbs/a.frame00010.png"};
  return l;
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

TEST(GoldenLibraryFile, RoundTripsExactly) {
  const TempDir dir;
  const Library l = sample_library();
  write_library(dir / "golden.json", l);
  const Library back = read_library(dir / "golden.json");
  EXPECT_EQ(back.version, kLibraryVersion);
  EXPECT_EQ(back.environment, l.environment);
  EXPECT_EQ(back.images, l.images);  // t = 1/3 too: shortest round-trip digits
  EXPECT_NE(read_text(dir / "golden.json").find("\"phash\": \"0123456789abcdef\""),
            std::string::npos);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 1)
      << "no temporary file left";
}

TEST(GoldenLibraryFile, RefusesAnotherVersionAndMissingKeys) {
  const TempDir dir;
  std::string json = to_json(sample_library());
  std::string v2 = json;
  v2.replace(v2.find("\"version\": 1"), 12, "\"version\": 2");
  write_text(dir / "v2.json", v2);
  try {
    read_library(dir / "v2.json");
    ADD_FAILURE() << "version 2 accepted";
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("version 2, this test reads version 1"), std::string::npos)
        << e.what();
  }
  std::string no_sha = json;
  const auto at = no_sha.find("\"sha256\"");
  no_sha.replace(at, 8, "\"sha_256\"");
  write_text(dir / "nosha.json", no_sha);
  try {
    read_library(dir / "nosha.json");
    ADD_FAILURE() << "missing sha256 accepted";
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("images.a.frame00010: missing key 'sha256'"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(read_library(dir / "absent.json"), RuntimeError);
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

TEST(GoldenReconcile, AsksForAnUpdateForStaleMissingOrMovedEntries) {
  const TempDir dir;
  write_text(dir / "scenes/kept.toml", scene_text(false));
  write_text(dir / "tests/golden/thumbs/kept.still.png", "");
  Library l;
  const Entry kept{"scenes/kept.toml",     "still", 2.0, -1, 320, 240, "", 0, 0,
                   "thumbs/kept.still.png"};
  l.images["kept.still"] = kept;
  l.images["gone.still"] = {"scenes/gone.toml", "still", 1, -1, 320, 240, "", 0, 0, "thumbs/x.png"};
  l.images["kept.frame00003"] = {"scenes/kept.toml", "frame", 0.1, 3, 320, 240, "", 0, 0,
                                 "thumbs/y.png"};
  const std::vector<EntrySpec> specs = {
      {"kept.still", "scenes/kept.toml", "still", 2.0, -1, {}},
      {"new.still", "scenes/new.toml", "still", 1.5, -1, {}},
  };
  const std::vector<Case> cases = reconcile(l, specs);
  ASSERT_EQ(cases.size(), 4u);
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
  no_thumb.baseline->thumbnail = "thumbs/none.png";
  EXPECT_EQ(bookkeeping_problem(no_thumb, dir.path(), dir / "tests/golden"),
            std::string("thumbnail thumbs/none.png is missing: ") + kUpdateHint);
}

TEST(GoldenEnvironment, ReadsRendererVersionAndMesaFromTheDescription) {
  const Environment e = environment_of(
      "OSMesa 22.3.6: llvmpipe (LLVM 15.0.6, 256 bits), OpenGL 4.5 (Core Profile) Mesa 22.3.6",
      options::Backend::OSMesa);
  EXPECT_EQ(e.gl_renderer, "llvmpipe (LLVM 15.0.6, 256 bits)");
  EXPECT_EQ(e.gl_version, "4.5 (Core Profile) Mesa 22.3.6");
  EXPECT_EQ(e.mesa, "22.3.6");
  EXPECT_EQ(e.backend, "osmesa");
  EXPECT_FALSE(e.cpu_vendor.empty());
  // Unknown layouts are kept whole, so they still have to match exactly.
  EXPECT_EQ(environment_of("something else", options::Backend::EGL).gl_renderer, "something else");
}

TEST(GoldenFailureReport, WritesPicturesAndOneSummaryForEveryFailure) {
  const TempDir dir;
  const FailureReport report(dir / "golden-failures");
  Image result(320, 240), thumb(160, 120);
  std::fill(result.rgba.begin(), result.rgba.end(), 200);
  std::fill(thumb.rgba.begin(), thumb.rgba.end(), 100);
  const auto index =
      report.add({"one.still", "scenes/one.toml", "pHash distance 9 > 4", result, thumb, 8});
  report.add({"two.still", "scenes/two.toml", "no golden <entry>", result, std::nullopt, 8});
  for (const char* f : {"one.still.result.png", "one.still.baseline.png", "one.still.diff.png",
                        "one.still.result-thumb.png", "two.still.result.png"})
    EXPECT_TRUE(std::filesystem::exists(dir / "golden-failures" / f)) << f;
  EXPECT_EQ(media::read_png(dir / "golden-failures/one.still.diff.png").width, 160);
  std::string html = read_text(index);
  EXPECT_NE(html.find("Golden image failures: 2"), std::string::npos);
  EXPECT_NE(html.find("pHash distance 9 &gt; 4"), std::string::npos);
  EXPECT_NE(html.find("no golden &lt;entry&gt;"), std::string::npos);
  EXPECT_NE(html.find("<img src=\"one.still.diff.png\""), std::string::npos);

  report.keep_only({"one.still"});  // two.still's test is gone
  EXPECT_FALSE(std::filesystem::exists(dir / "golden-failures/two.still.result.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "golden-failures/one.still.result.png"));
  EXPECT_NE(read_text(index).find("Golden image failures: 1"), std::string::npos);
  report.add({"two.still", "scenes/two.toml", "again", result, std::nullopt, 8});

  report.clear("one.still");  // it passes now
  EXPECT_FALSE(std::filesystem::exists(dir / "golden-failures/one.still.result.png"));
  html = read_text(index);
  EXPECT_NE(html.find("Golden image failures: 1"), std::string::npos);
  EXPECT_EQ(html.find("one.still"), std::string::npos);
}

}  // namespace
}  // namespace toptrace::golden
