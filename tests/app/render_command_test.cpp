// `toptrace render`: stills and animations end to end, through the binary.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "media/mp4_reader.hpp"
#include "media/png.hpp"
#include "mp4_probe.hpp"
#include "subprocess.hpp"

namespace toptrace::app {
namespace {

namespace fs = std::filesystem;

// A small, fast scene: awakened cone, 2 s, with a still and an animation listed.
std::string render_scene_text(const std::string& outputs, const std::string& animation = "") {
  return "title = \"render test\"\n"
         "[body]\ncone = { mass = 0.1, height = 0.12, radius = 0.06 }\n"
         "[initial]\nmotion = \"awakened\"\npsi_dot = \"10 rev/s\"\ntheta_dot = \"0.2 rad/s\"\n"
         "[simulation]\nduration = 2.0\n"
         "[render]\nsize = \"160x120\"\nmsaa = 4\n"
         "[animation]\nfps = 10\nspeed = 0.5\nduration = 1.0\n" +
         animation + outputs;
}

// The least a scene needs: a cone spinning upright for 1 s.
const std::string kMinimalScene =
    "[body]\ncone = { mass = 0.1, height = 0.12, radius = 0.06 }\n"
    "[initial]\nomega = [0, 0, 10]\n[simulation]\nduration = 1.0\n";

}  // namespace

TEST(RenderCommand, StillFromFlagsHasTheSizeAndTheWhiteBackground) {
  TempDir dir("render_still");
  const fs::path scene = dir.write("s.toml", render_scene_text(""));
  const fs::path png = dir.path() / "still.png";
  const RunResult r = run_toptrace("render " + scene.string() + " --png " + png.string() +
                                   " --at 0.6 --size 200x100");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("wrote " + png.string()), std::string::npos) << r.err;
  const Image image = media::read_png(png);
  EXPECT_EQ(image.width, 200);
  EXPECT_EQ(image.height, 100);
  for (const auto& [x, y] : {std::pair{0, 0}, {199, 0}, {0, 99}, {199, 99}}) {
    const std::uint8_t* p = image.pixel(x, y);
    EXPECT_EQ(p[0], 255);
    EXPECT_EQ(p[1], 255);
    EXPECT_EQ(p[2], 255);
    EXPECT_EQ(p[3], 255);
  }
  // Another time shows another picture (the top has moved).
  const fs::path png2 = dir.path() / "still2.png";
  ASSERT_EQ(run_toptrace("render " + scene.string() + " --png " + png2.string() +
                         " --at 0.1 --size 200x100")
                .exit_code,
            0);
  EXPECT_NE(media::read_png(png2).rgba, image.rgba);
  EXPECT_FALSE(has_temp_files(dir.path()));
}

TEST(RenderCommand, SceneOutputsGoIntoTheOutputFolder) {
  TempDir dir("render_outputs");
  const fs::path scene = dir.write(
      "s.toml", render_scene_text("[[output]]\nkind = \"png\"\npath = \"a.png\"\nat = 0.5\n"
                                  "[[output]]\nkind = \"mp4\"\npath = \"a.mp4\"\n"
                                  "[[output]]\nkind = \"frames\"\npath = \"frames\"\n"));
  const fs::path out = dir.path() / "out";
  const RunResult r = run_toptrace("render " + scene.string() + " -o " + out.string() + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "a.png"));
  // 1 s of simulated time at speed 0.5 and 10 fps: round(1 · 10 / 0.5) + 1 = 21 frames, 2.1 s.
  const media::testing::DecodedMp4 mp4 = media::testing::decode_mp4(out / "a.mp4");
  EXPECT_EQ(mp4.codec, "h264");
  EXPECT_EQ(mp4.pix_fmt, "yuv420p");
  EXPECT_EQ(mp4.width, 160);
  EXPECT_EQ(mp4.height, 120);
  EXPECT_EQ(mp4.stream_nb_frames, 21);
  EXPECT_EQ(static_cast<std::int64_t>(mp4.rgba.size()), 21);
  EXPECT_EQ(mp4.format_duration_us, 2'100'000);
  EXPECT_EQ(mp4.title, "render test");
  const auto atoms = media::testing::top_level_atoms(out / "a.mp4");
  const auto moov = std::find(atoms.begin(), atoms.end(), "moov"),
             mdat = std::find(atoms.begin(), atoms.end(), "mdat");
  ASSERT_NE(moov, atoms.end());
  EXPECT_LT(moov, mdat);
  // The PNG frames are the same pictures the MP4 encodes: frame 10 decoded is close to its PNG.
  EXPECT_TRUE(fs::exists(out / "frames" / "frame_00020.png"));
  EXPECT_FALSE(fs::exists(out / "frames" / "frame_00021.png"));
  const Image png10 = media::read_png(out / "frames" / "frame_00010.png");
  const Image& dec10 = mp4.rgba[10];
  double se = 0;
  for (std::size_t i = 0; i < png10.rgba.size(); ++i) {
    if (i % 4 == 3) continue;
    const double d = double(png10.rgba[i]) - double(dec10.rgba[i]);
    se += d * d;
  }
  const double mse = se / (png10.rgba.size() * 3.0 / 4.0);
  EXPECT_GT(10 * std::log10(255.0 * 255.0 / mse), 30.0);  // PSNR, dB (H.264 at crf 18, tiny frames)
  EXPECT_FALSE(has_temp_files(dir.path()));
}

// [animation] length and --length: a video of length L at F fps has exactly L · F frames, read
// back by the MP4 reader the hash libraries use; the container says L seconds.
TEST(RenderCommand, ALengthGivesExactlyFpsTimesLengthFrames) {
  TempDir dir("render_length");
  const std::string small = "[render]\nsize = \"64x48\"\nmsaa = 1\n";
  struct Case {
    std::string animation;  // [animation] keys
    std::string flags;
    std::int64_t frames;
  };
  for (const Case& c : {Case{"fps = 10\nlength = \"1.5 s\"\n", "", 15},
                        Case{"fps = 10\nlength = \"1.5 s\"\n", " --length 2 --fps 12", 24},
                        Case{"", " --length 2 --fps 10 --speed 0.25", 20},
                        Case{"fps = 30\nspeed = 0.5\n", " --length 1", 30}}) {
    const fs::path scene =
        dir.write("s.toml", kMinimalScene + small + "[animation]\n" + c.animation);
    const fs::path mp4 = dir.path() / "v.mp4";
    const RunResult r =
        run_toptrace("render " + scene.string() + " --mp4 " + mp4.string() + c.flags + " -q");
    ASSERT_EQ(r.exit_code, 0) << c.animation << c.flags << ": " << r.err;
    const std::vector<media::VideoFrame> frames = media::first_middle_last_frames(mp4);
    ASSERT_FALSE(frames.empty());
    EXPECT_EQ(frames.back().index + 1, c.frames) << c.animation << c.flags;
    const media::testing::DecodedMp4 decoded = media::testing::decode_mp4(mp4);
    EXPECT_EQ(decoded.stream_nb_frames, c.frames) << c.animation << c.flags;
  }
}

TEST(RenderCommand, BadArgumentsExitWith2AndSayWhatIsExpected) {
  TempDir dir("render_bad");
  const fs::path scene = dir.write("s.toml", render_scene_text(""));
  const std::string base = "render " + scene.string() + " --png " + (dir.path() / "x.png").string();
  struct Case {
    std::string args;
    std::string message;
  };
  for (const Case& c :
       {Case{" --size 201x100", "--size: found 201x100, expected even width and height"},
        Case{" --size 20000x100", "--size: found 20000x100, expected width and height in 2..8192"},
        Case{" --size big",
             "--size: found \"big\", expected an image size WIDTHxHEIGHT such as 1280x720"},
        Case{" --at 5", "expected 0 <= t <= the scene's duration"},
        Case{" --backend vulkan",
             "--backend: found \"vulkan\", expected one of: \"osmesa\", \"egl\""},
        Case{" --msaa 3", "--msaa: found 3, expected 1 (off), 2, 4 or 8"},
        Case{" --msaa 0", "--msaa: found 0, expected 1 (off), 2, 4 or 8"},
        Case{" --fps 0", "--fps: found 0, expected 0 < fps <= 240"},
        Case{" --fps 300", "--fps: found 300, expected 0 < fps <= 240"},
        Case{" --speed 0", "--speed: found 0, expected 0 < speed <= 1000"},
        Case{" --duration 7200", "--duration: found 7200 s, expected 0 < duration <= 3600 s"},
        Case{" --fps 240 --speed 0.001 --duration 3600",
             "--speed: found fps * duration / speed + 1 = 864000001 frames, expected at most "
             "1000000"},
        Case{" --length 6.01",
             "--length: found length = 6.01 s at 10 fps = 60.1 frames, expected a whole number "
             "of frames: 6 s (60 frames) or 6.1 s (61 frames)"},
        Case{" --length 3",
             "--length: found length = 3 s at 10 fps = 30 frames with speed = 0.5 and duration "
             "= 1 s, which give 21 frames (2.1 s)"},
        Case{" --length 2furlongs", "--length: found \"2furlongs\", expected a time"},
        Case{" --at 0.5furlongs", "--at"}}) {
    const RunResult r = run_toptrace(base + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": " << r.err;
  }
  EXPECT_FALSE(fs::exists(dir.path() / "x.png"));
}

// A flag and the scene key it overrides are refused in the same words: one validation path.
TEST(RenderCommand, FlagsAreRefusedInTheWordsOfTheirSceneKeys) {
  TempDir dir("render_same_words");
  struct Case {
    std::string flag;       // on the command line
    std::string scene_key;  // the same value in the scene
  };
  for (const Case& c : {Case{"--fps 300", "[animation]\nfps = 300\n"},
                        Case{"--speed 0", "[animation]\nspeed = 0\n"},
                        Case{"--length 0", "[animation]\nlength = 0\n"},
                        Case{"--length 6.01", "[animation]\nlength = \"6.01 s\"\n"},
                        Case{"--length 3 --speed 1", "[animation]\nlength = 3\nspeed = 1\n"},
                        Case{"--msaa 3", "[render]\nmsaa = 3\n"},
                        Case{"--size 201x100", "[render]\nsize = \"201x100\"\n"},
                        Case{"--backend vulkan", "[render]\nbackend = \"vulkan\"\n"}}) {
    const fs::path good = dir.write("good.toml", kMinimalScene);
    const fs::path bad = dir.write("bad.toml", kMinimalScene + c.scene_key);
    const RunResult by_flag = run_toptrace("render " + good.string() + " --png " +
                                           (dir.path() / "x.png").string() + " " + c.flag);
    const RunResult by_scene = run_toptrace("check " + bad.string());
    ASSERT_EQ(by_flag.exit_code, 2) << c.flag;
    ASSERT_EQ(by_scene.exit_code, 2) << c.scene_key;
    // "--fps: found 300, ..." and "bad.toml:9:7: animation.fps: found 300, ...": the same tail.
    const std::string flag_words = by_flag.err.substr(by_flag.err.find(": found") + 2);
    const std::string scene_words = by_scene.err.substr(by_scene.err.find(": found") + 2);
    EXPECT_EQ(flag_words.substr(0, flag_words.find('\n')),
              scene_words.substr(0, scene_words.find('\n')))
        << by_flag.err << by_scene.err;
  }
}

// A size is read by one rule (options::parse_image_size) on the command line and in a scene file:
// each text is accepted by both or refused by both, in the same words.
TEST(RenderCommand, SizeIsReadByOneRuleOnTheCommandLineAndInAScene) {
  TempDir dir("render_size_rule");
  const fs::path good = dir.write("good.toml", kMinimalScene);
  struct Case {
    std::string text;
    bool accepted;
  };
  int refused = 0;
  for (const Case& c :
       {Case{"1280x720", true}, Case{"1280X720", true}, Case{"2x2", true}, Case{"0640x0360", true},
        Case{"1280*720", false}, Case{" 1280x720", false}, Case{"1280x720 ", false},
        Case{"+1280x720", false}, Case{"-2x4", false}, Case{"1280x", false},
        Case{"1280xx720", false}, Case{"1280x720x3", false}, Case{"1280×720", false},
        Case{"big", false}, Case{"1281x720", false}, Case{"1280X721", false}, Case{"0x0", false},
        Case{"99999999999999999999x2", false}}) {
    const fs::path scene =
        dir.write("s.toml", kMinimalScene + "[render]\nsize = \"" + c.text + "\"\n");
    // --estimate-memory: the flags are applied and the plan made, nothing is drawn.
    const RunResult by_flag =
        run_toptrace("render " + good.string() + " --png " + (dir.path() / "x.png").string() +
                     " '--size=" + c.text + "' --estimate-memory");
    const RunResult by_scene = run_toptrace("check " + scene.string());
    EXPECT_EQ(by_flag.exit_code, c.accepted ? 0 : 2) << "--size=" << c.text << ": " << by_flag.err;
    EXPECT_EQ(by_scene.exit_code, c.accepted ? 0 : 2)
        << "size = " << c.text << ": " << by_scene.err;
    if (c.accepted) continue;
    ++refused;
    // "--size: found ..." and "s.toml:5:8: render.size: found ...": the same words after "found".
    const std::size_t f = by_flag.err.find("--size: found "),
                      s = by_scene.err.find("render.size: found ");
    ASSERT_NE(f, std::string::npos) << by_flag.err;
    ASSERT_NE(s, std::string::npos) << by_scene.err;
    const std::string flag_words = by_flag.err.substr(f + 8),
                      scene_words = by_scene.err.substr(s + 13);
    EXPECT_EQ(flag_words.substr(0, flag_words.find('\n')),
              scene_words.substr(0, scene_words.find('\n')));
    EXPECT_NE(flag_words.find(c.text), std::string::npos) << "the size as written: " << flag_words;
  }
  EXPECT_EQ(refused, 14);
  EXPECT_FALSE(fs::exists(dir.path() / "x.png"));
}

// SIGINT or SIGTERM mid-animation: exit 130, a complete playable MP4 with the frames so far at
// the final path, no temporary file.
TEST(RenderCommand, InterruptKeepsACompleteMp4OfTheFramesSoFar) {
  for (const char* signal : {"INT", "TERM"}) {
    TempDir dir(std::string("render_interrupt_") + signal);
    // 60 s of simulated time at 30 fps: 1801 frames, far more than renders before the signal.
    const fs::path scene = dir.write("s.toml",
                                     "[body]\ncone = { mass = 0.1, height = 0.12, radius = 0.06 }\n"
                                     "[initial]\nmotion = \"sleeping\"\nomega3 = \"5 rev/s\"\n"
                                     "[simulation]\nduration = 60.0\n[render]\nsize = \"320x240\"\n"
                                     "[animation]\nfps = 30\n");
    const fs::path mp4 = dir.path() / "long.mp4";
    const fs::path code = dir.path() / "code";
    // Built by appending: GCC 12 warns falsely (-Wrestrict, bug 105329) on "literal" + string&&.
    std::string cmd = "(";
    cmd += TOPTRACE_BIN;
    cmd += " render " + scene.string() + " --mp4 " + mp4.string() + " --quiet 2>";
    cmd += (dir.path() / "err").string();
    // Signal once encoded data reaches the temporary file (the frame loop is running), at most
    // after 60 s, so a slow or loaded machine does not signal before the handlers are in place.
    cmd += " & pid=$!; for i in $(seq 600); do [ -n \"$(find ";
    cmd += dir.path().string();
    cmd += " -name 'long.mp4.tmp-*' -size +0c)\" ] && break; sleep 0.1; done; kill -";
    cmd += signal;
    cmd += " $pid; wait $pid; echo $? > " + code.string() + ")";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    EXPECT_EQ(read_file(code), "130\n") << signal;
    const std::string err = read_file(dir.path() / "err");
    EXPECT_NE(err.find(std::string("interrupted by SIG") + signal), std::string::npos) << err;
    EXPECT_NE(err.find("kept " + mp4.string()), std::string::npos) << err;
    const media::testing::DecodedMp4 d = media::testing::decode_mp4(mp4);
    EXPECT_GT(d.stream_nb_frames, 0);
    EXPECT_LT(d.stream_nb_frames, 1801);
    EXPECT_EQ(static_cast<std::int64_t>(d.rgba.size()), d.stream_nb_frames);
    EXPECT_FALSE(has_temp_files(dir.path()));
  }
}

}  // namespace toptrace::app

namespace toptrace::app {
namespace {

// The mean |a − b| over the RGB channels of two images of one size.
double mean_levels(const Image& a, const Image& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i)
    if (i % 4 != 3) sum += std::abs(double(a.rgba[i]) - double(b.rgba[i]));
  return sum / (a.rgba.size() * 0.75);
}

// Columns [x0, x1) of an image.
Image columns(const Image& image, int x0, int x1) {
  Image out(x1 - x0, image.height);
  for (int y = 0; y < image.height; ++y)
    std::copy_n(image.pixel(x0, y), 4 * (x1 - x0), out.pixel(0, y));
  return out;
}

}  // namespace

// Two scenes on one clock: one MP4 twice as wide as the halves, the left half the left scene's
// frame as it renders alone at the half width, the right half the right one's; each half has
// its own title and HUD (different pixels from a frame without them).
TEST(RenderCommand, SideBySideVideoHasBothScenesOnOneClock) {
  TempDir dir("render_side_by_side");
  const fs::path a = dir.write("a.toml", render_scene_text("", "hud = true\n"));
  std::string right = render_scene_text("", "hud = true\nplot = [\"theta\"]\n");
  right.replace(right.find("10 rev/s"), 8, "20 rev/s");
  right.replace(right.find("render test"), 11, "right side");
  const fs::path b = dir.write("b.toml", right);
  const RunResult r = run_toptrace("render " + a.string() + " " + b.string() + " --side-by-side " +
                                   (dir.path() / "ab.mp4").string() + " --size 320x120 --frames " +
                                   (dir.path() / "ab").string() + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const media::testing::DecodedMp4 mp4 = media::testing::decode_mp4(dir.path() / "ab.mp4");
  EXPECT_EQ(mp4.width, 320);
  EXPECT_EQ(mp4.height, 120);
  EXPECT_EQ(mp4.stream_nb_frames, 21);  // round(1 · 10 / 0.5) + 1, one clock
  EXPECT_EQ(mp4.title, "render test | right side");
  // The left half is the left scene alone at 160x120 (the same frames toptrace renders for it).
  ASSERT_EQ(run_toptrace("render " + a.string() + " --frames " + (dir.path() / "a").string() +
                         " --size 160x120 --quiet")
                .exit_code,
            0);
  const Image both = media::read_png(dir.path() / "ab" / "frame_00010.png");
  const Image left = media::read_png(dir.path() / "a" / "frame_00010.png");
  ASSERT_EQ(both.width, 320);
  const Image left_half = columns(both, 0, 160);
  // Alone the scene has no title panel: equal above the bottom strip where the title sits.
  EXPECT_EQ(columns(left_half, 0, 160).rgba.size(), left.rgba.size());
  Image top_both(160, 80), top_left(160, 80);
  for (int y = 0; y < 80; ++y) {
    std::copy_n(left_half.pixel(0, y), 640, top_both.pixel(0, y));
    std::copy_n(left.pixel(0, y), 640, top_left.pixel(0, y));
  }
  EXPECT_EQ(top_both.rgba, top_left.rgba);
  EXPECT_GT(mean_levels(columns(both, 160, 320), left), 1.0);  // the right half is another top
}

TEST(RenderCommand, SideBySideRefusesTwoClocksAndBadUse) {
  TempDir dir("render_side_by_side_bad");
  const fs::path a = dir.write("a.toml", render_scene_text(""));
  std::string other = render_scene_text("");
  other.replace(other.find("fps = 10"), 8, "fps = 12");
  const fs::path b = dir.write("b.toml", other);
  const fs::path out = dir.path() / "ab.mp4";
  RunResult r =
      run_toptrace("render " + a.string() + " " + b.string() + " --side-by-side " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("side by side: found fps = 10, speed = 0.5 in " + a.string() +
                       " but fps = 12, speed = 0.5 in " + b.string() +
                       ", expected the same fps and speed"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out));
  r = run_toptrace("render " + a.string() + " --side-by-side " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--side-by-side: found 1 scene, expected two scenes"), std::string::npos)
      << r.err;
  r = run_toptrace("render " + a.string() + " " + a.string() + " --side-by-side x.avi");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("expected a file name ending in .mp4"), std::string::npos) << r.err;
  // The scene key: beside = a scene with another clock is refused the same way.
  const fs::path c = dir.write(
      "c.toml",
      render_scene_text("[[output]]\nkind = \"mp4\"\npath = \"c.mp4\"\n", "beside = \"b.toml\"\n"));
  r = run_toptrace("render " + c.string() + " -o " + (dir.path() / "out").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("expected the same fps and speed"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.path() / "out" / "c.mp4"));
}

TEST(RenderCommand, ShutterAndPlotFlagsAreCheckedLikeTheirKeys) {
  TempDir dir("render_shutter_plot");
  const fs::path s = dir.write("s.toml", render_scene_text(""));
  const std::string base = "render " + s.string() + " --mp4 " + (dir.path() / "x.mp4").string();
  struct Case {
    std::string args, message;
  };
  for (const Case& c :
       {Case{" --shutter 400", "--shutter: found 400 deg, expected 0 <= shutter <= 360 deg"},
        Case{" --shutter wide", "--shutter: found \"wide\", expected an angle"},
        Case{" --plot thetta",
             "--plot: found \"thetta\", expected one of: \"theta\", \"phi_dot\", \"psi_dot\", "
             "\"energy_error\""},
        Case{" --plot theta,theta", "--plot: found \"theta\" twice"}}) {
    const RunResult r = run_toptrace(base + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": " << r.err;
  }
  EXPECT_FALSE(fs::exists(dir.path() / "x.mp4"));
  // A still with --shutter 0 is the plain still; with the default exposure it is blurred.
  const fs::path p0 = dir.path() / "p0.png", p1 = dir.path() / "p1.png", p2 = dir.path() / "p2.png";
  ASSERT_EQ(run_toptrace("render " + s.string() + " --png " + p0.string() + " --at 0.5").exit_code,
            0);
  ASSERT_EQ(run_toptrace("render " + s.string() + " --png " + p1.string() + " --at 0.5 --shutter 0")
                .exit_code,
            0);
  ASSERT_EQ(
      run_toptrace("render " + s.string() + " --png " + p2.string() + " --at 0.5 --shutter 180")
          .exit_code,
      0);
  EXPECT_EQ(media::read_png(p0).rgba, media::read_png(p1).rgba);  // stills: an instant
  EXPECT_GT(mean_levels(media::read_png(p0), media::read_png(p2)), 0.2);
}

}  // namespace toptrace::app
