// The memory a render needs, estimated before it starts: above the peak a real render reaches
// and not far above it, and a render estimated to need more than it may use refused before
// anything is simulated or written (exit 2, the message naming the scene, the parts and the
// limit).
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>

#include "subprocess.hpp"

namespace toptrace::app {
namespace {

namespace fs = std::filesystem;
const fs::path kScenes = fs::path(TOPTRACE_SOURCE_DIR) / "scenes";

// The estimate `render ARGS --estimate-memory` prints, in bytes.
double estimate(const std::string& args) {
  const RunResult r = run_toptrace("render " + args + " --estimate-memory");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::smatch m;
  EXPECT_TRUE(std::regex_search(r.out, m, std::regex(R"(= (\d+) bytes; )"))) << r.out;
  return m.empty() ? 0 : std::stod(m[1]);
}

TEST(MemoryLimit, TheEstimateBoundsTheMeasuredPeakOfRealRenders) {
#ifdef TOPTRACE_SANITIZED
  GTEST_SKIP() << "a sanitizer build's memory is not the program's (shadow memory, quarantine)";
#endif
  const TempDir dir("memory-estimate");
  const std::string fast = (kScenes / "fast_top.toml").string() + " -o " + dir.path().string();
  // Each kind of job and each thing that dominates: a large still, MP4 below and above the
  // 720p tuning boundary, a PNG sequence, and a trajectory of 9.4e5 samples (120 MB).
  std::string text = read_file(kScenes / "fast_top.toml");
  text.replace(text.find("duration = 5.0"), 14, "duration = 60.0");
  const fs::path long_scene = dir.write("long.toml", text);
  const std::string jobs[] = {
      fast + " --png a.png --size 3000x2000",
      fast + " --mp4 a.mp4 --size 1280x720 --duration 2",
      fast + " --mp4 b.mp4 --size 2560x1440 --duration 2",
      fast + " --frames f --size 1920x1080 --duration 1",
      long_scene.string() + " -o " + dir.path().string() + " --png l.png --size 320x240",
  };
  for (const std::string& job : jobs) {
    const double bytes = estimate(job);
    const RunResult r = run_toptrace("render " + job + " -q");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const double peak = 1024.0 * static_cast<double>(r.peak_kib);
    EXPECT_GE(bytes, peak) << job;        // an upper bound,
    EXPECT_LE(bytes, 1.6 * peak) << job;  // and not a useless one
  }
}

TEST(MemoryLimit, ARenderNeedingMoreThanAllowedIsRefusedBeforeItStarts) {
  const TempDir dir("memory-refused");
  const std::string scene = (kScenes / "fast_top.toml").string();
  RunResult r = run_toptrace("render " + scene + " -o " + dir.path().string() +
                             " --mp4 big.mp4 --size 3840x2160 --max-memory 300M");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(std::regex_search(
      r.err,
      std::regex(scene + R"(: this render needs about \d+ MiB \(program \d+ MiB, trajectory )"
                         R"(\(.* samples\) [\d.]+ MiB, 3840x2160 animation, MP4 preset veryfast )"
                         R"(\d+ MiB\) of memory, more than the 300 MiB available )"
                         R"(\(--max-memory 300M\); make \[render\]\.size or the duration )"
                         R"(smaller, the top slower, or the x264 preset faster)")))
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "big.mp4"));
  EXPECT_FALSE(has_temp_files(dir.path()));

  // The scene's own [[output]] list, and side by side, are held to it too.
  r = run_toptrace("render " + scene + " -o " + dir.path().string() + " --max-memory 64M");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("more than the 64 MiB available (--max-memory 64M)"), std::string::npos)
      << r.err;
  EXPECT_TRUE(fs::is_empty(dir.path()));
  r = run_toptrace("render " + (kScenes / "awakened_n10.toml").string() + " " +
                   (kScenes / "awakened_n20.toml").string() + " -o " + dir.path().string() +
                   " --side-by-side s.mp4 --max-memory 64M");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("more than the 64 MiB available"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_empty(dir.path()));

  r = run_toptrace("render " + scene + " --png x.png --max-memory 12Q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--max-memory: found \"12Q\", expected a size such as 512M or 4G"),
            std::string::npos)
      << r.err;
}

TEST(MemoryLimit, TheEstimateIsPrintedWithWhatIsAvailableAndNothingIsWritten) {
  const TempDir dir("memory-print");
  const RunResult r = run_toptrace("render " + (kScenes / "fast_top.toml").string() + " -o " +
                                   dir.path().string() + " --mp4 a.mp4 --estimate-memory");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::regex_search(
      r.out, std::regex(R"(fast_top\.toml: needs about \d+ MiB \(program .*\) = \d+ bytes; )"
                        R"([\d.]+ [MGT]iB available \((MemAvailable in /proc/meminfo|the memory )"
                        R"(limit of cgroup .*)\)\n)")))
      << r.out;
  EXPECT_FALSE(fs::exists(dir / "a.mp4"));
}

}  // namespace
}  // namespace toptrace::app
