// Faults through the real `toptrace` binary: a disk that fills or a file-size limit hit mid-video
// and mid-PNG-sequence, an integration that blows up or whose step collapses, a GL context that
// cannot be created, corrupt and truncated PNGs given to `hash`. Each must end with a clear
// message, the documented exit code, and nothing half-written at a final path. A crash (a signal)
// shows as an exit code other than 1 or 2.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "media/frame_sink.hpp"
#include "media/png.hpp"
#include "subprocess.hpp"
#include "temp_dir.hpp"
#include "util/error.hpp"

namespace toptrace::app {
namespace {

namespace fs = std::filesystem;

// Runs `toptrace ARGS` after a shell prefix (environment variables, `ulimit -f`); SIGXFSZ is
// ignored so a file-size limit makes writes fail with EFBIG, as a full disk makes them fail.
RunResult run_under(const std::string& prefix, const std::string& args) {
  const TempDir dir("faults_run");
  const fs::path out = dir.path() / "stdout", err = dir.path() / "stderr";
  std::string command = "trap '' XFSZ; " + prefix + " '";
  command += TOPTRACE_BIN;
  command += "' " + args + " >'" + out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(("sh -c \"" + command + "\"").c_str());
  RunResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(out);
  r.err = read_file(err);
  return r;
}

using toptrace::testing::contains;

// An awakened cone, animated at 10 fps for `seconds` of simulated time at half speed.
std::string animated_scene(const std::string& size, double seconds, const std::string& extra) {
  return "title = \"fault test\"\n"
         "[body]\ncone = { mass = 0.1, height = 0.12, radius = 0.06 }\n"
         "[initial]\nmotion = \"awakened\"\npsi_dot = \"10 rev/s\"\ntheta_dot = \"0.2 rad/s\"\n"
         "[simulation]\nduration = " +
         std::to_string(seconds) + "\n[render]\nsize = \"" + size +
         "\"\nmsaa = 1\n[animation]\nfps = 10\nspeed = 0.5\n" + extra;
}

std::vector<char> bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// ---------------------------------------------------------------- write errors mid-output

TEST(Faults, FileSizeLimitMidVideoStopsThereAndLeavesNoFile) {
  TempDir dir("faults_mp4");
  // Lossless 320x240: ~400 kB for 81 frames, so a 64 kB limit (128 blocks of 512 bytes) is hit
  // while frames are written.
  const fs::path scene = dir.write("s.toml", animated_scene("320x240", 4.0, "crf = 0\n"));
  const fs::path mp4 = dir.path() / "out.mp4";
  const RunResult r = run_under("ulimit -f 128;",
                                "render " + scene.string() + " --mp4 " + mp4.string() + " --quiet");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(contains(r.err, mp4.string())) << r.err;
  EXPECT_TRUE(contains(r.err, "writing video data")) << r.err;  // mid-video, not at the trailer
  EXPECT_TRUE(contains(r.err, "File too large")) << r.err;
  EXPECT_FALSE(fs::exists(mp4));
  EXPECT_FALSE(has_temp_files(dir.path()));
}

TEST(Faults, FileSizeLimitMidPngSequenceKeepsTheCompleteFramesOnly) {
  TempDir dir("faults_frames");
  const fs::path scene = dir.write("s.toml", animated_scene("160x120", 1.0, ""));
  // The frames without a limit (the same bytes every run: rendering is deterministic).
  const fs::path reference = dir.path() / "reference";
  ASSERT_EQ(
      run_under("", "render " + scene.string() + " --frames " + reference.string() + " --quiet")
          .exit_code,
      0);
  std::vector<std::uintmax_t> sizes;
  for (int k = 0; fs::exists(reference / media::PngSequenceSink::frame_name(k)); ++k)
    sizes.push_back(fs::file_size(reference / media::PngSequenceSink::frame_name(k)));
  ASSERT_EQ(sizes.size(), 21u);
  // A limit (sh's `ulimit -f` counts 512-byte blocks) that frame 0 fits under; the first frame
  // over it is where the write fails.
  const std::uintmax_t limit_blocks = (sizes[0] + 511) / 512;
  std::size_t failing = 0;
  while (failing < sizes.size() && sizes[failing] <= limit_blocks * 512) ++failing;
  ASSERT_GT(failing, 0u);
  ASSERT_LT(failing, sizes.size()) << "every frame fits under " << limit_blocks << " blocks";

  const fs::path frames = dir.path() / "frames";
  const RunResult r =
      run_under("ulimit -f " + std::to_string(limit_blocks) + ";",
                "render " + scene.string() + " --frames " + frames.string() + " --quiet");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const std::string failed_name =
      media::PngSequenceSink::frame_name(static_cast<std::int64_t>(failing));
  EXPECT_TRUE(contains(r.err, (frames / failed_name).string())) << r.err;
  EXPECT_TRUE(contains(r.err, "File too large")) << r.err;
  EXPECT_TRUE(contains(r.err, "kept the " + std::to_string(failing) + " complete frames")) << r.err;
  // The frames before the failure are kept whole (the same bytes as without a limit); the one
  // that failed and every later one are absent; no temporary file is left.
  for (std::size_t k = 0; k < failing; ++k) {
    const std::string name = media::PngSequenceSink::frame_name(static_cast<std::int64_t>(k));
    EXPECT_EQ(bytes_of(frames / name), bytes_of(reference / name)) << name;
  }
  EXPECT_FALSE(fs::exists(frames / failed_name));
  EXPECT_FALSE(has_temp_files(dir.path()));
}

// A real full disk: a tmpfs of a few pages, mounted in a private mount namespace (`unshare`,
// as root or through a user namespace). Skipped where neither is allowed.
TEST(Faults, FullDiskMidVideoAndMidPngSequence) {
  TempDir dir("faults_full");
  const fs::path scene = dir.write("s.toml", animated_scene("320x240", 4.0, "crf = 0\n"));
  const fs::path disk = dir.path() / "disk";
  fs::create_directory(disk);
  const std::string probe =
      "unshare --map-root-user --mount sh -c 'mount -t tmpfs -o size=64k "
      "tmpfs " +
      disk.string() + "' 2>/dev/null";
  if (std::system(probe.c_str()) != 0) GTEST_SKIP() << "cannot mount a tmpfs (no unshare -rm)";
  const auto run_on_full_disk = [&](const std::string& what, const std::string& size) {
    const std::string script = "mount -t tmpfs -o size=" + size + " tmpfs " + disk.string() +
                               " && '" + TOPTRACE_BIN + "' render " + scene.string() + " " + what +
                               " --quiet; echo \\$? >" + (dir.path() / "code").string() +
                               "; ls -A " + disk.string() + " >" +
                               (dir.path() / "listing").string();
    const std::string command = "unshare --map-root-user --mount sh -c \"" + script + "\" 2>" +
                                (dir.path() / "err").string();
    std::system(command.c_str());
    return std::pair{read_file(dir.path() / "code"), read_file(dir.path() / "listing")};
  };
  {
    const auto [code, listing] = run_on_full_disk("--mp4 " + (disk / "out.mp4").string(), "128k");
    const std::string err = read_file(dir.path() / "err");
    EXPECT_EQ(code, "1\n") << err;
    EXPECT_TRUE(contains(err, "No space left on device")) << err;
    EXPECT_EQ(listing, "") << "left on the full disk:\n" << listing;
  }
  {
    const auto [code, listing] = run_on_full_disk("--frames " + (disk / "f").string(), "256k");
    const std::string err = read_file(dir.path() / "err");
    EXPECT_EQ(code, "1\n") << err;
    EXPECT_TRUE(contains(err, "No space left on device")) << err;
    EXPECT_TRUE(contains(err, "complete frames")) << err;
    EXPECT_EQ(listing, "f\n") << listing;  // the frames folder, holding only complete frames
  }
}

// ---------------------------------------------------------------- integration failures

TEST(Faults, IntegrationThatBlowsUpOrCrawlsIsAnErrorNamingTheTimeReached) {
  TempDir dir("faults_integration");
  const std::string cone = "[body]\ncone = { mass = 0.1, height = 0.12, radius = 0.06 }\n";
  struct Case {
    std::string name, initial, simulation, at, says;
  };
  for (const Case& c : {
           // RK4 at h |Ω| = 1000 grows ~(h |Ω|)^4 / 24 a step. (|Ω| = 1e160 over a second, as
           // this case was, is refused before any work now: too fast for its duration, exit 2,
           // bounded_work_test.cpp.)
           Case{"blows_up", "omega = [300, -200, 1e3]",
                "duration = 100\ndt = 1\nintegrator = \"rk4\"\nstep = 1.0", "2 s",
                "the state is not finite any more"},
           Case{"crawls", "omega = [1e9, 3e8, -7e8]",
                "duration = 1e-4\ndt = 1e-4\ntolerance = 1e-12\nstep = 1e-7", "0 s",
                "the step size collapsed"},
       }) {
    const fs::path scene =
        dir.write(c.name + ".toml",
                  cone + "[initial]\n" + c.initial + "\n[simulation]\n" + c.simulation + "\n");
    const fs::path csv = dir.path() / (c.name + ".csv"), png = dir.path() / (c.name + ".png");
    for (const std::string& args : {"simulate " + scene.string() + " -o " + csv.string(),
                                    "render " + scene.string() + " --png " + png.string()}) {
      const RunResult r = run_under("", args);
      EXPECT_EQ(r.exit_code, 1) << args << "\n" << r.err;
      EXPECT_TRUE(contains(r.err, scene.string() + ": integration stopped at t = " + c.at))
          << r.err;
      EXPECT_TRUE(contains(r.err, c.says)) << r.err;
    }
    EXPECT_FALSE(fs::exists(csv));
    EXPECT_FALSE(fs::exists(png));
  }
  EXPECT_FALSE(has_temp_files(dir.path()));
}

// ---------------------------------------------------------------- GL contexts

TEST(Faults, GlContextThatCannotBeCreatedNamesTheBackendAndWhatToInstall) {
  TempDir dir("faults_gl");
  const fs::path scene =
      dir.write("s.toml",
                "[body]\ncone = { mass = 0.1, height = 0.12, radius = 0.06 }\n"
                "[initial]\nmotion = \"sleeping\"\nomega3 = 30\n[simulation]\nduration = 1.0\n");
  const fs::path png = dir.path() / "x.png";
  struct Case {
    std::string environment, backend;
    std::vector<std::string> says;
  };
  for (const Case& c : {
           // Mesa caps the GL version below the 3.3 core the renderer needs.
           Case{"MESA_GL_VERSION_OVERRIDE=3.0",
                "osmesa",
                {"OSMesa: cannot create an OpenGL 3.3 core context",
                 "MESA_GL_VERSION_OVERRIDE=3.0 is set", "libosmesa6"}},
           Case{"MESA_GL_VERSION_OVERRIDE=3.0",
                "egl",
                {"EGL: no display-less OpenGL 3.3 core context", "libegl-mesa0"}},
           // A driver OSMesa cannot start: Mesa 22.3 crashes on it unless refused first.
           Case{"GALLIUM_DRIVER=nonexistent",
                "osmesa",
                {"OSMesa: GALLIUM_DRIVER=nonexistent is set", "unset GALLIUM_DRIVER"}},
           // No EGL vendor library (libglvnd finds no Mesa), or no DRI driver for it.
           Case{"__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json",
                "egl",
                {"EGL: no display-less OpenGL 3.3 core context", "libegl1 and libegl-mesa0"}},
           Case{"LIBGL_DRIVERS_PATH=/nonexistent",
                "egl",
                {"EGL: no display-less OpenGL 3.3 core context", "libgl1-mesa-dri"}},
       }) {
    const RunResult r = run_under(c.environment, "render " + scene.string() + " --png " +
                                                     png.string() + " --backend " + c.backend);
    EXPECT_EQ(r.exit_code, 1) << c.environment << " " << c.backend << "\n" << r.err;
    for (const std::string& piece : c.says)
      EXPECT_TRUE(contains(r.err, piece)) << c.environment << ": '" << piece << "' in\n" << r.err;
    EXPECT_FALSE(fs::exists(png));
  }
}

// ---------------------------------------------------------------- bad PNGs given to `hash`

std::string be32(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
          static_cast<char>(v)};
}

// The PNG chunk CRC (ISO 3309 CRC-32, reflected polynomial 0xEDB88320).
std::uint32_t crc32_of(const std::string& bytes) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (const char c : bytes) {
    crc ^= static_cast<std::uint8_t>(c);
    for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return crc ^ 0xFFFFFFFFu;
}

// A chunk with its CRC, so only what the test means to break is broken.
std::string chunk(const std::string& type, const std::string& data) {
  return be32(static_cast<std::uint32_t>(data.size())) + type + data + be32(crc32_of(type + data));
}

TEST(Faults, CorruptOrTruncatedPngGivenToHashIsRefusedByName) {
  TempDir dir("faults_hash");
  Image image(64, 48);
  for (std::size_t i = 0; i < image.rgba.size(); ++i)
    image.rgba[i] = static_cast<std::uint8_t>(i * 7 + i / 251);
  const fs::path good = dir.path() / "good.png";
  media::write_png(good, image);
  const std::vector<char> raw = bytes_of(good);
  const std::string png(raw.begin(), raw.end());
  ASSERT_EQ(png.substr(12, 4), "IHDR");
  const std::string signature = png.substr(0, 8), ihdr = png.substr(16, 13);
  const std::string after_ihdr = png.substr(33);  // IDAT ... IEND
  const auto with_ihdr = [&](std::uint32_t w, std::uint32_t h, char depth, char colour) {
    std::string fields = be32(w) + be32(h) + depth + colour + ihdr.substr(10);
    return signature + chunk("IHDR", fields) + after_ihdr;
  };
  struct Case {
    std::string name, bytes, says;
  };
  std::string bad_zlib = png;
  bad_zlib[41] = bad_zlib[42] = 0;  // the IDAT's zlib header
  std::string garbage_idat = png;
  for (std::size_t i = 43; i < 143; ++i) garbage_idat[i] = 0;
  const std::vector<Case> cases = {
      {"empty.png", "", "not a PNG file"},
      {"text.png", "this is not an image\n", "not a PNG file"},
      {"signature_only.png", signature, "header (IHDR)"},
      {"header_only.png", png.substr(0, 33), "cannot read PNG"},
      {"half.png", png.substr(0, png.size() / 2), "cannot read PNG"},
      {"no_iend.png", png.substr(0, png.size() - 12), "cannot read PNG"},
      {"bad_zlib_header.png", bad_zlib, "cannot read PNG"},
      {"garbage_idat.png", garbage_idat, "cannot read PNG"},
      {"bit_depth_3.png", with_ihdr(64, 48, 3, 6), "header (IHDR)"},
      {"zero_width.png", with_ihdr(0, 48, 8, 6), "header (IHDR)"},
      {"huge_rgba.png", with_ihdr(100000, 100000, 8, 6), "header (IHDR)"},
      // Grey 9000 x 9000 passes stb's own header check (2^30 bytes) but would decode to 324 MB
      // of RGBA from a few hundred bytes: over toptrace's limit.
      {"bomb_grey.png", with_ihdr(9000, 9000, 8, 0), "expected at most 67108864 pixels"},
      // 1 kB claiming a 1 GiB IDAT: stb would allocate the claim before reading (fuzz-found).
      {"idat_claims_1GiB.png",
       signature + chunk("IHDR", ihdr) + be32(1u << 30) + "IDAT" + after_ihdr.substr(8, 200),
       "chunk 1 (IDAT, at byte 33) claims 1073741824 bytes"},
  };
  // Every case through the reader `hash` uses (in this process: fast, also under ASan) ...
  for (const Case& c : cases) {
    const fs::path path = dir.write(c.name, c.bytes);
    try {
      media::read_png(path);
      ADD_FAILURE() << c.name << " was decoded";
    } catch (const InputError& e) {
      EXPECT_TRUE(contains(e.what(), path.string() + ": cannot read PNG")) << e.what();
      EXPECT_TRUE(contains(e.what(), c.says)) << c.name << ": " << e.what();
    }
  }
  // ... and some through the binary: exit 2, the file named, nothing on stdout, also with
  // --compare and after a good image.
  for (const char* name : {"half.png", "garbage_idat.png", "text.png", "idat_claims_1GiB.png"}) {
    const fs::path path = dir.path() / name;
    const RunResult r = run_under("", "hash " + good.string() + " " + path.string());
    EXPECT_EQ(r.exit_code, 2) << name << "\n" << r.err;
    EXPECT_TRUE(contains(r.err, path.string() + ": cannot read PNG")) << name << ": " << r.err;
    EXPECT_FALSE(contains(r.out, path.string())) << r.out;
    const RunResult compare =
        run_under("", "hash --compare " + good.string() + " " + path.string());
    EXPECT_EQ(compare.exit_code, 2) << name << "\n" << compare.err;
  }
  // The good one still hashes, and so does it with an empty IDAT first (legal PNG; stb would
  // memcpy into a null buffer for it, fuzz-found): to the same pixels.
  const RunResult good_hash = run_under("", "hash " + good.string());
  EXPECT_EQ(good_hash.exit_code, 0) << good_hash.err;
  const fs::path empty_idat =
      dir.write("empty_idat.png", signature + chunk("IHDR", ihdr) + chunk("IDAT", "") + after_ihdr);
  const RunResult empty_hash = run_under("", "hash " + empty_idat.string());
  EXPECT_EQ(empty_hash.exit_code, 0) << empty_hash.err;
  EXPECT_EQ(empty_hash.out.substr(0, 80), good_hash.out.substr(0, 80));  // sha256 of the pixels
}

}  // namespace
}  // namespace toptrace::app
