// `render --mp4 --segment I/N` and `merge` through the binary: the segments joined decode to the
// frames of the animation rendered whole, the joined file plays in a real browser, and bad input
// is refused (exit 2, nothing written).
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>

#include "headless_chromium.hpp"
#include "mp4_probe.hpp"
#include "subprocess.hpp"

namespace toptrace::app {
namespace {

namespace fs = std::filesystem;
const fs::path kSegmentedScene =
    fs::path(TOPTRACE_SOURCE_DIR) / "tests" / "sweep" / "data" / "small_scene.toml";
// 30 fps for 3.4 s: 103 frames, GOPs of 60, so two segments of 60 and 43 frames.
const std::string kFlags = " --duration 3.4 --fps 30 -q";

std::string render(const fs::path& mp4, const std::string& extra = "") {
  return "render " + kSegmentedScene.string() + " --mp4 " + mp4.string() + kFlags + extra;
}

TEST(SegmentCommand, MergedSegmentsDecodeToTheFramesOfOneRender) {
  const TempDir dir("segments-app");
  RunResult r = run_toptrace(render(dir / "whole.mp4"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (int i = 1; i <= 2; ++i) {
    r = run_toptrace(render(dir / ("part" + std::to_string(i) + ".mp4"),
                            " --segment " + std::to_string(i) + "/2"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  r = run_toptrace("merge " + (dir / "joined.mp4").string() + " " + (dir / "part2.mp4").string() +
                   " " + (dir / "part1.mp4").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("(2 segments, 103 frames, 3.433 s)"), std::string::npos) << r.err;

  const auto whole = media::testing::decode_mp4(dir / "whole.mp4");
  const auto part1 = media::testing::decode_mp4(dir / "part1.mp4", false);
  const auto joined = media::testing::decode_mp4(dir / "joined.mp4");
  EXPECT_EQ(part1.pts.size(), 60u);  // a segment is whole GOPs
  ASSERT_EQ(whole.rgba.size(), 103u);
  ASSERT_EQ(joined.rgba.size(), whole.rgba.size());
  for (std::size_t k = 0; k < whole.rgba.size(); ++k)
    EXPECT_EQ(joined.rgba[k].rgba, whole.rgba[k].rgba) << "frame " << k;
  EXPECT_EQ(joined.title, "Sweep test top");
  EXPECT_EQ(media::testing::movie_header(dir / "joined.mp4").duration,
            media::testing::movie_header(dir / "whole.mp4").duration);
}

TEST(SegmentCommand, JoinedVideoPlaysAndSeeksToItsEndInChromium) {
  const std::string browser = toptrace::testing::chromium_binary();
  if (browser.empty())
    GTEST_SKIP() << "Chromium is not installed (Debian package chromium, which "
                    "scripts/install-deps.sh test installs); the joined video was not played";
  const TempDir dir("segments-browser");
  for (int i = 1; i <= 2; ++i)
    ASSERT_EQ(run_toptrace(render(dir / ("part" + std::to_string(i) + ".mp4"),
                                  " --segment " + std::to_string(i) + "/2"))
                  .exit_code,
              0);
  ASSERT_EQ(run_toptrace("merge -q " + (dir / "joined.mp4").string() + " " +
                         (dir / "part1.mp4").string() + " " + (dir / "part2.mp4").string())
                .exit_code,
            0);
  // Plays (decoding from the start), then seeks to the last frame and back into segment 2:
  // seeks land on the key frames of both segments, whatever the machine's load.
  const fs::path page = dir.write("play.html", R"(<!doctype html><html><body>
<video id="v" src="joined.mp4" muted playsinline></video><script>
window.probe = new Promise((resolve) => {
  const v = document.getElementById('v');
  let end = -1, seeks = 0;
  const report = (what) => resolve('RESULT ' + what + ' ' + v.duration + ' ' + end + ' ' +
                                   v.readyState + ' ' + (v.error ? v.error.code : 0) + ' END');
  v.addEventListener('error', () => report('error'));
  v.addEventListener('playing', () => { v.pause(); v.currentTime = v.duration - 0.01; },
                     {once: true});
  v.addEventListener('seeked', () => {
    if (++seeks === 1) { end = v.currentTime; v.currentTime = 2.5; } else report('seeked');
  });
  v.play().catch((e) => resolve('RESULT refused:' + e.name + ' 0 0 0 9 END'));
});
</script></body></html>)");
  const auto probe = toptrace::testing::probe_page(browser, page, dir / "profile", "window.probe");
  ASSERT_TRUE(probe.ok) << probe.error;
  const std::string& dom = probe.value;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(dom, m, std::regex(R"(RESULT (\S+) (\S+) (\S+) (\d+) (\d+) END)")))
      << dom;
  EXPECT_EQ(m[1], "seeked") << dom;
  EXPECT_NEAR(std::stod(m[2]), 103 / 30.0, 0.02);  // duration, s
  EXPECT_NEAR(std::stod(m[3]), 103 / 30.0, 0.02);  // the first seek: the end
  EXPECT_GE(std::stoi(m[4]), 2);                   // a frame at 2.5 s decoded after the seek
  EXPECT_EQ(m[5], "0");                            // no media error
}

TEST(SegmentCommand, BadSegmentsAreRefusedWritingNothing) {
  const TempDir dir("segments-refused");
  const fs::path mp4 = dir / "s.mp4";
  RunResult r = run_toptrace(render(mp4, " --segment 3/2"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--segment: found \"3/2\", expected I/N with 1 <= I <= N"),
            std::string::npos)
      << r.err;
  r = run_toptrace(render(mp4, " --segment 1/3"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--segment: found 3 segments, but the animation's 103 frames make only 2 "
                       "GOPs of 60 frames"),
            std::string::npos)
      << r.err;
  r = run_toptrace("render " + kSegmentedScene.string() + " --frames " + (dir / "f").string() +
                   " --segment 1/2" + kFlags);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--segment: only with --mp4"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(mp4));
  EXPECT_FALSE(fs::exists(dir / "f"));

  ASSERT_EQ(run_toptrace(render(dir / "p1.mp4", " --segment 1/2")).exit_code, 0);
  ASSERT_EQ(run_toptrace(render(dir / "other2.mp4", " --segment 2/2 --speed 0.9")).exit_code, 0);
  r = run_toptrace("merge " + (dir / "j.mp4").string() + " " + (dir / "p1.mp4").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing segment 2/2"), std::string::npos) << r.err;
  r = run_toptrace("merge " + (dir / "j.mp4").string() + " " + (dir / "p1.mp4").string() + " " +
                   (dir / "other2.mp4").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("segments of different renders cannot be joined"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "j.mp4"));
}

}  // namespace
}  // namespace toptrace::app
