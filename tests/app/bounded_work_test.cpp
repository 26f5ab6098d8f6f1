// Bounded work through the real binary: a top too fast for its duration is bad input (exit 2,
// the same words) from every command that integrates or draws, refused before any work; and
// SIGTERM stops a long integration inside one sample interval, also when a second signal
// follows, leaving no temporary file (util/interrupt.hpp, scene/work_estimate.hpp).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "subprocess.hpp"
#include "temp_dir.hpp"

namespace toptrace::app {
namespace {

namespace fs = std::filesystem;
using toptrace::testing::contains;
using toptrace::testing::shell_quoted;

// A cone spinning at `omega` rad/s about its axis, tilted 20°, over `duration` s, with
// `simulation` lines added and a series [figure] with its caption line (ignored by simulate and
// render).
std::string spinning_cone(const std::string& omega, const std::string& duration,
                          const std::string& simulation) {
  return "# Fig. \"spin\": \"A spinning cone.\"\n"
         "# Shows: its nutation angle, integrated from (hb8, hb9).\n"
         "title = \"spinning cone\"\n"
         "[body]\ncone = { mass = 0.1, height = 0.12, radius = 0.06 }\n"
         "[gravity]\ng = 9.8\nk = [0.0, 0.3420201433256687, 0.9396926207859084]\n"
         "[initial]\nomega = [0.0, 0.0, " +
         omega + "]\n[simulation]\nduration = " + duration + "\ndt = 1.0\n" + simulation +
         "[render]\nsize = \"64x48\"\nmsaa = 1\n[animation]\nfps = 2\n"
         "[figure]\nname = \"spin\"\nkind = \"series\"\ny = [\"theta\"]\n";
}

// The line of `err` from "the top is too fast" on.
std::string too_fast_words(const std::string& err) {
  const std::size_t at = err.find("the top is too fast for its duration: ");
  if (at == std::string::npos) return "";
  return err.substr(at, err.find('\n', at) - at);
}

// 1e7 rad/s for an hour: ~1e11 integrator steps, ~2e12 trajectory samples. Every command
// refuses it at once with the same sentence, exit 2, and writes nothing.
TEST(BoundedWork, ATopTooFastForItsDurationIsBadInputFromEveryCommand) {
  const TempDir dir("bounded_too_fast");
  fs::create_directories(dir / "scenes");
  const fs::path scene = dir.write("scenes/spin.toml", spinning_cone("1e7", "3600", ""));
  const std::string s = shell_quoted(scene), d = dir.path().string();
  struct Row {
    std::string name, args;
  };
  const std::vector<Row> rows = {
      {"render --png", "render " + s + " --png " + d + "/out.png"},
      {"render --mp4", "render " + s + " --mp4 " + d + "/out.mp4"},
      {"render --gltf", "render " + s + " --gltf " + d + "/out.glb"},
      {"simulate", "simulate " + s + " -o " + d + "/out.csv"},
      {"figures", "figures --scenes " + shell_quoted(dir / "scenes") + " -o " + d + "/set -q"},
      {"check", "check " + s},
  };
  std::string first;
  for (const Row& row : rows) {
    const RunResult r = run_toptrace(row.args);
    EXPECT_EQ(r.exit_code, 2) << row.name << "\n" << r.err;
    EXPECT_TRUE(contains(r.err, "toptrace: error: " + scene.string() +
                                    ": the top is too fast for its duration: integrating 3600 s "
                                    "needs at least "))
        << row.name << "\n"
        << r.err;
    EXPECT_TRUE(contains(r.err,
                         "more than its budget of 1e+08 steps; shorten "
                         "[simulation].duration or slow the top ([initial])"))
        << row.name << "\n"
        << r.err;
    if (first.empty()) first = too_fast_words(r.err);
    EXPECT_EQ(too_fast_words(r.err), first) << row.name;  // the same words everywhere
  }
  for (const char* out : {"out.png", "out.mp4", "out.glb", "out.csv", "set"})
    EXPECT_FALSE(fs::exists(dir / out)) << out;
  EXPECT_FALSE(has_temp_files(dir.path()));
}

// Integrable, but too fast to draw (1e5 rad/s for an hour: 1.8e10 trajectory samples): the
// drawing commands and check refuse it before any work, simulate runs it (not run here: it
// takes a minute).
TEST(BoundedWork, ATopTooFastToDrawIsRefusedByTheDrawingCommandsAndCheck) {
  const TempDir dir("bounded_too_fast_to_draw");
  fs::create_directories(dir / "scenes");
  const fs::path scene = dir.write("scenes/spin.toml", spinning_cone("1e5", "3600", ""));
  const std::string s = shell_quoted(scene), d = dir.path().string();
  for (const std::string& args :
       {"render " + s + " --png " + d + "/out.png", "render " + s + " --gltf " + d + "/out.glb",
        "figures --scenes " + shell_quoted(dir / "scenes") + " -o " + d + "/set -q",
        "check " + s}) {
    const RunResult r = run_toptrace(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_TRUE(contains(r.err, scene.string() +
                                    ": the top is too fast for its duration: the pictures would "
                                    "need about 1.8e+10 trajectory samples (one per 0.02 rad of "
                                    "rotation over 3600 s), more than 1e+07; shorten"))
        << args << "\n"
        << r.err;
  }
  EXPECT_FALSE(fs::exists(dir / "set"));
}

// A series of 1e6 + 1 samples (10 s every 10 µs) would plot more than scene::kMaxFigurePoints:
// check and figures refuse it before any work (it used to need tens of GB and write a CSV of
// gigabytes); one sample fewer is accepted by check.
TEST(BoundedWork, ASeriesOfTooManyPointsIsRefusedByCheckAndFigures) {
  const TempDir dir("bounded_series_points");
  fs::create_directories(dir / "scenes");
  std::string text = spinning_cone("10", "10", "");
  text.replace(text.find("dt = 1.0"), 8, "dt = 1e-5");
  const fs::path scene = dir.write("scenes/spin.toml", text);
  const std::string words = scene.string() +
                            ": figure 'spin': series would plot 1e+06 points (1 variants of "
                            "duration / dt + 1 samples, 1 panels), more than 1e+06; make "
                            "[simulation].dt larger or [simulation].duration shorter";
  for (const std::string& args :
       {"check " + shell_quoted(scene), "figures --scenes " + shell_quoted(dir / "scenes") +
                                            " -o " + shell_quoted(dir / "set") + " -q"}) {
    const RunResult r = run_toptrace(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_TRUE(contains(r.err, words)) << args << "\n" << r.err;
  }
  EXPECT_FALSE(fs::exists(dir / "set"));
  text.replace(text.find("duration = 10"), 13, "duration = 9.99999");
  dir.write("scenes/spin.toml", text);
  const RunResult r = run_toptrace("check " + shell_quoted(scene));
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

struct Stopped {
  std::string code;  // the exit code, "130\n"
  long ms = -1;      // from the first signal to the exit
  std::string err;
};

// Runs `toptrace ARGS`, sends `signals` SIGTERMs 0.5 s after it started (50 ms apart), and
// waits for it.
Stopped terminate_after_half_a_second(const TempDir& dir, const std::string& args, int signals) {
  std::string kill = "kill -TERM $pid";
  for (int i = 1; i < signals; ++i) kill += "; sleep 0.05; kill -TERM $pid";
  const std::string cmd = "('" + std::string(TOPTRACE_BIN) + "' " + args + " 2>" +
                          shell_quoted(dir / "err") + " & pid=$!; sleep 0.5; t0=$(date +%s%N); " +
                          kill + "; wait $pid; echo $? >" + shell_quoted(dir / "code") +
                          "; echo $(( ($(date +%s%N) - t0) / 1000000 )) >" +
                          shell_quoted(dir / "ms") + ")";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
  Stopped s{read_file(dir / "code"), std::stol("0" + read_file(dir / "ms")),
            read_file(dir / "err")};
  return s;
}

// The promise is 1 s; the bound asserted is 5 s, so that a loaded machine does not fail the
// test (each run below takes 10 s to minutes to its end when not stopped: measured 17 s and
// more on the build machine for the shortest).
constexpr long kStopBoundMs = 5000;

// A top at 1e4 rad/s for an hour, sampled every second: all 3601 samples are one chunk of the
// sample writer, and ~3e7 integrator steps lie between the first two samples' chunk starts.
TEST(BoundedWork, SigtermStopsSimulateInsideItsIntegrationOnceOrTwice) {
  for (int signals : {1, 2}) {
    const TempDir dir("bounded_sigterm_simulate");
    const fs::path scene = dir.write("spin.toml", spinning_cone("1e4", "3600", ""));
    const Stopped s = terminate_after_half_a_second(
        dir, "simulate " + shell_quoted(scene) + " -o " + shell_quoted(dir / "out.csv"), signals);
    EXPECT_EQ(s.code, "130\n") << signals << " signals\n" << s.err;
    EXPECT_LT(s.ms, kStopBoundMs) << signals << " signals";
    EXPECT_TRUE(contains(s.err, "interrupted by SIGTERM; nothing was written to ")) << s.err;
    EXPECT_FALSE(fs::exists(dir / "out.csv"));
    EXPECT_FALSE(has_temp_files(dir.path())) << signals << " signals";
  }
}

// The drawing commands: the fastest top they may draw over 19 s (9.5e6 trajectory samples, at
// the pictures' limit) at the tightest tolerance, ~7 s of integration for the pictures alone.
std::string slow_to_draw() {
  return spinning_cone("1e4", "19", "integrator = \"dopri5\"\ntolerance = 1e-14\n");
}

TEST(BoundedWork, SigtermStopsRenderInsideItsIntegrationOnceOrTwice) {
  for (int signals : {1, 2}) {
    const TempDir dir("bounded_sigterm_render");
    const fs::path scene = dir.write("spin.toml", slow_to_draw());
    const Stopped s = terminate_after_half_a_second(
        dir, "render " + shell_quoted(scene) + " --png " + shell_quoted(dir / "out.png"), signals);
    EXPECT_EQ(s.code, "130\n") << signals << " signals\n" << s.err;
    EXPECT_LT(s.ms, kStopBoundMs) << signals << " signals";
    EXPECT_TRUE(contains(s.err, "interrupted by SIGTERM")) << s.err;
    EXPECT_FALSE(fs::exists(dir / "out.png"));
    EXPECT_FALSE(has_temp_files(dir.path())) << signals << " signals";
  }
}

TEST(BoundedWork, SigtermStopsAFiguresSeriesInsideItsIntegrationOnceOrTwice) {
  for (int signals : {1, 2}) {
    const TempDir dir("bounded_sigterm_figures");
    fs::create_directories(dir / "scenes");
    dir.write("scenes/spin.toml", slow_to_draw());
    const Stopped s =
        terminate_after_half_a_second(dir,
                                      "figures --scenes " + shell_quoted(dir / "scenes") + " -o " +
                                          shell_quoted(dir / "set") + " -q",
                                      signals);
    EXPECT_EQ(s.code, "130\n") << signals << " signals\n" << s.err;
    EXPECT_LT(s.ms, kStopBoundMs) << signals << " signals";
    EXPECT_TRUE(contains(s.err, "figures: interrupted by SIGTERM")) << s.err;
    EXPECT_FALSE(fs::exists(dir / "set" / "index.html"));
    EXPECT_FALSE(fs::exists(dir / "set" / "spin.png"));
    EXPECT_FALSE(has_temp_files(dir.path())) << signals << " signals";
  }
}

}  // namespace
}  // namespace toptrace::app
