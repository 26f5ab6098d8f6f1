// The command line: --version, --help with examples, exit codes 0 / 1 / 2, `check`.
#include <gtest/gtest.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavutil/avutil.h>
}

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "render/gl_info.hpp"
#include "subprocess.hpp"
#include "toptrace/version.hpp"

namespace toptrace::app {
namespace {

const std::string kGood =
    "[body]\ncone = { mass = 0.1, height = 0.12, radius = 0.06 }\n"
    "[initial]\nomega = [0.2, 0.0, 66.76]\n[simulation]\nduration = 1.0\n";

int count_of(const std::string& text, const std::string& piece) {
  int n = 0;
  for (std::size_t p = text.find(piece); p != std::string::npos; p = text.find(piece, p + 1)) ++n;
  return n;
}

// The rest of the first line of `text` that starts with `key`; "" when none does.
std::string line_after(const std::string& text, const std::string& key) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(key, 0) == 0) return line.substr(key.size());
  return "";
}

// The standard output of a shell command (empty when it prints nothing); nullopt when it cannot
// be started.
std::optional<std::string> output_of(const std::string& command) {
  const std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return std::nullopt;
  std::string out;
  std::array<char, 256> buffer{};
  while (const std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe.get()))
    out.append(buffer.data(), n);
  return out;
}

// What this process runs with, found here independently of toptrace's code: libavcodec by its
// API, x264 by the file name the loader mapped (/proc/self/maps), Mesa by a renderer's
// GL_VERSION, PLplot by pkg-config.
std::string mapped_x264_core() {
  std::ifstream maps("/proc/self/maps");
  const std::regex x264(R"(/libx264\.so\.(\d+))");
  std::smatch m;
  for (std::string line; std::getline(maps, line);)
    if (std::regex_search(line, m, x264)) return m[1];
  return "";
}

TEST(Cli, VersionNamesTheCommitAndTheLibrariesItRunsWith) {
  const RunResult r = run_toptrace("--version");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind(std::string("toptrace ") + kVersion + "\n", 0), 0u) << r.out;
  // The commit: 12 hex digits of a commit the source repository has (or unknown, without git).
  const std::string commit = line_after(r.out, "commit ");
  const std::string hash = commit.substr(0, commit.find(' '));
  if (hash != "unknown") {
    EXPECT_TRUE(std::regex_match(hash, std::regex("[0-9a-f]{12}"))) << commit;
    const std::string probe = "git -C '" + std::string(TOPTRACE_SOURCE_DIR) + "' cat-file -e " +
                              hash + "^{commit} 2>/dev/null";
    if (std::system("git --version >/dev/null 2>&1") == 0) {
      EXPECT_EQ(std::system(probe.c_str()), 0) << "no commit " << hash << " in the repository";
    }
  }
  EXPECT_EQ(line_after(r.out, "drawing module "),
            (std::filesystem::path(TOPTRACE_BIN).parent_path() / "toptrace-draw.so").string());

  const unsigned v = avcodec_version();
  EXPECT_EQ(line_after(r.out, "libavcodec "),
            std::to_string(AV_VERSION_MAJOR(v)) + "." + std::to_string(AV_VERSION_MINOR(v)) + "." +
                std::to_string(AV_VERSION_MICRO(v)) + " (FFmpeg " + av_version_info() + ")");
  const std::string core = mapped_x264_core();
  ASSERT_FALSE(core.empty()) << "this test process has no libx264 mapped";
  EXPECT_EQ(line_after(r.out, "x264 core ").rfind(core + " (", 0), 0u) << r.out;
  const std::optional<render::GlInfo> gl = render::probe_gl(options::Backend::OSMesa);
  ASSERT_TRUE(gl.has_value());
  const std::string mesa = gl->version.substr(gl->version.find("Mesa ") + 5);
  EXPECT_EQ(line_after(r.out, "Mesa ").rfind(mesa + " (osmesa: " + gl->renderer + ", OpenGL ", 0),
            0u)
      << r.out;
  const std::optional<std::string> plplot = output_of("pkg-config --modversion plplot 2>/dev/null");
  ASSERT_TRUE(plplot && !plplot->empty()) << "pkg-config knows no plplot (libplplot-dev)";
  EXPECT_EQ(line_after(r.out, "PLplot ") + "\n", *plplot) << r.out;
}

TEST(Cli, HelpListsCommandsExamplesAndExitCodes) {
  const RunResult r = run_toptrace("--help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* piece : {"check", "simulate", "table1", "Examples:", "Exit codes: 0 success, 2"})
    EXPECT_NE(r.out.find(piece), std::string::npos) << piece << "\n" << r.out;
}

TEST(Cli, EveryCommandHelpHasExamples) {
  for (const char* command : {"check", "simulate", "table1"}) {
    const RunResult r = run_toptrace(std::string(command) + " --help");
    EXPECT_EQ(r.exit_code, 0) << command;
    EXPECT_NE(r.out.find("Example"), std::string::npos) << command << "\n" << r.out;
  }
}

TEST(Cli, ArgumentErrorsExitWith2) {
  EXPECT_EQ(run_toptrace("").exit_code, 2);
  EXPECT_EQ(run_toptrace("frobnicate").exit_code, 2);
  EXPECT_EQ(run_toptrace("check").exit_code, 2);
  EXPECT_EQ(run_toptrace("simulate --no-such-option x.toml").exit_code, 2);
  const TempDir dir("cli_args");
  const std::string scene = dir.write("good.toml", kGood).string();
  EXPECT_EQ(run_toptrace("simulate " + scene + " --format xml").exit_code, 2);
  EXPECT_EQ(run_toptrace("simulate " + scene + " --dt abc").exit_code, 2);
  const RunResult zero_dt = run_toptrace("simulate " + scene + " --dt 0");
  EXPECT_EQ(zero_dt.exit_code, 2);
  EXPECT_NE(zero_dt.err.find("--dt: found 0 s, expected 1e-06 s <= dt <= duration (1 s)"),
            std::string::npos)
      << zero_dt.err;
  const RunResult long_run = run_toptrace("simulate " + scene + " --duration 1e5");
  EXPECT_EQ(long_run.exit_code, 2);
  EXPECT_NE(long_run.err.find("--duration: found 100000"), std::string::npos) << long_run.err;
  const RunResult many = run_toptrace("simulate " + scene + " --duration 3600 --dt 1e-5");
  EXPECT_EQ(many.exit_code, 2);
  EXPECT_NE(many.err.find("samples, expected at most 10000000"), std::string::npos) << many.err;
  // --duration passes the fixed-step integrators' step limit as [simulation].duration does.
  const std::string rk4 =
      dir.write("rk4.toml", std::string(kGood) + "integrator = \"rk4\"\nstep = 1e-6\n").string();
  ASSERT_EQ(run_toptrace("check " + rk4).exit_code, 0);
  const RunResult steps = run_toptrace("simulate " + rk4 + " --duration 3000 --dt 1");
  EXPECT_EQ(steps.exit_code, 2);
  EXPECT_NE(steps.err.find("--duration: found duration / step = 3000000000 steps, expected at "
                           "most 1000000000 for a fixed-step integrator"),
            std::string::npos)
      << steps.err;
}

TEST(Cli, FailuresNotCausedByInputExitWith1) {
  const TempDir dir("cli_full");
  const std::string scene = dir.write("good.toml", kGood).string();
  const RunResult r = run_toptrace("simulate " + scene, "/dev/full");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("toptrace: error: cannot write"), std::string::npos) << r.err;
}

// Every scene in scenes/ and its figure sets (scenes/paper/, scenes/textbook/: each figure
// scene checked as `figures` reads it, and each folder's figures.toml).
TEST(Cli, CheckAcceptsEveryShippedScene) {
  const std::filesystem::path scenes = std::filesystem::path(TOPTRACE_SOURCE_DIR) / "scenes";
  std::string args = "check";
  int files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(scenes)) {
    if (entry.path().extension() != ".toml") continue;
    args += " '" + entry.path().string() + "'";
    ++files;
  }
  ASSERT_GT(files, 0);
  const RunResult r = run_toptrace(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count_of(r.out, "ok: "), files) << r.out;
  EXPECT_EQ(r.err, "");
}

TEST(Cli, CheckReportsEachBadFileWithLocationAndExits2) {
  const TempDir dir("cli_check");
  const std::string good = dir.write("good.toml", kGood).string();
  const std::string bad = dir.write("bad.toml",
                                    "[body]\ncone = { mass = 0.1, height = 0.12, radius = 0.06 }\n"
                                    "[initial]\nomega = [0.2, \"fast\", 66.76]\n"
                                    "[simulation]\nduration = 1.0\n")
                              .string();
  const RunResult r =
      run_toptrace("check " + good + " " + bad + " " + dir.path().string() + "/missing.toml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("ok: " + good), std::string::npos) << r.out;
  EXPECT_NE(r.err.find(bad + ":4:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("initial.omega[1]: found the string \"fast\""), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("missing.toml: cannot read the scene file (No such file or directory)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("2 of 3 scene files refused"), std::string::npos) << r.err;
}

TEST(Cli, SimulateBadSceneExits2WithTheSceneError) {
  const TempDir dir("cli_bad");
  const std::string bad = dir.write("bad.toml",
                                    "[body]\ncone = { mass = -1, height = 1, "
                                    "radius = 1 }\n[initial]\nomega = [0, 0, 1]\n"
                                    "[simulation]\nduration = 1\n")
                              .string();
  const RunResult r = run_toptrace("simulate " + bad);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find(bad + ":2:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("body.cone.mass: found -1, expected a positive mass"), std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace toptrace::app
