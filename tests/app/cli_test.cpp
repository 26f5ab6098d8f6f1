// The command line: --version, --help with examples, exit codes 0 / 1 / 2, `check`.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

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

TEST(Cli, VersionPrintsTheProjectVersion) {
  const RunResult r = run_toptrace("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, std::string("toptrace ") + kVersion + "\n");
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
  EXPECT_NE(r.err.find("missing.toml: cannot open the scene file"), std::string::npos) << r.err;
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
