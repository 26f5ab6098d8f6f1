// `toptrace sweep` through the binary: --list, a shard, --merge naming what is missing with the
// command that completes it, --jobs completing it; bad input (exit 2, nothing written).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "subprocess.hpp"

namespace toptrace::app {
namespace {

namespace fs = std::filesystem;
const fs::path kSweepInputs = fs::path(TOPTRACE_SOURCE_DIR) / "tests" / "sweep" / "data";

struct SweepDir {
  TempDir dir{"sweep-command"};
  SweepDir() {
    fs::copy_file(kSweepInputs / "small_scene.toml", dir / "small_scene.toml");
    fs::copy_file(kSweepInputs / "small_sweep.toml", dir / "small_sweep.toml");
  }
  std::string sweep() const { return (dir / "small_sweep.toml").string(); }
  fs::path out() const { return dir / "out"; }
};

TEST(SweepCommand, ListsOneJobALine) {
  const SweepDir d;
  const RunResult r = run_toptrace("sweep " + d.sweep() + " --list");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out,
            "0 job-0000 initial.psi_dot = \"1 rev/s\"\n"
            "1 job-0001 initial.psi_dot = \"10 rev/s\"\n"
            "2 job-0002 initial.psi_dot = \"20 rev/s\"\n"
            "3 job-0003 initial.psi_dot = \"26 rev/s\"\n");
}

// A scene without [[output]]: each job writes result.json and nothing unasked (no 1280x720
// still); --still asks for the still `render` would write, named after the scene.
TEST(SweepCommand, AJobWritesOnlyWhatTheSceneNamesOrStill) {
  TempDir dir("sweep-no-outputs");
  std::ifstream in(kSweepInputs / "small_scene.toml");
  std::string scene{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  scene = scene.substr(0, scene.find("[[output]]"));
  dir.write("plain.toml", scene);
  const std::string sweep =
      dir.write(
             "sweep.toml",
             "scene = \"plain.toml\"\n[vary]\n\"initial.psi_dot\" = [\"10 rev/s\", \"20 rev/s\"]\n")
          .string();
  RunResult r = run_toptrace("sweep " + sweep + " -o " + (dir / "a").string() + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* job : {"job-0000", "job-0001"})
    EXPECT_EQ(TempDir::entries_of(dir / "a" / job), std::vector<std::string>{"result.json"}) << job;
  r = run_toptrace("sweep " + sweep + " -o " + (dir / "b").string() + " --still -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* job : {"job-0000", "job-0001"})
    EXPECT_EQ(TempDir::entries_of(dir / "b" / job),
              (std::vector<std::string>{"plain.png", "result.json"}))
        << job;
  r = run_toptrace("sweep --help");
  EXPECT_NE(r.out.find("--still"), std::string::npos) << r.out;
}

TEST(SweepCommand, AShardThenMergeNamesTheRestAndJobsCompletesIt) {
  const SweepDir d;
  const std::string o = " -o " + d.out().string();
  RunResult r = run_toptrace("sweep " + d.sweep() + o + " --shard 2/3 -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;  // shard 2 of 3: job 1 only
  EXPECT_TRUE(fs::exists(d.out() / "job-0001" / "result.json"));
  EXPECT_TRUE(fs::exists(d.out() / "job-0001" / "end.png"));
  EXPECT_FALSE(fs::exists(d.out() / "job-0000"));
  r = run_toptrace("sweep " + d.sweep() + o + " --merge");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("missing: job 0 (job-0000)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("missing: job 3 (job-0003)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("1 of 4 jobs complete"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--jobs 0,2,3"), std::string::npos) << r.err;
  r = run_toptrace("sweep " + d.sweep() + o + " --jobs 0,2,3 -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_toptrace("sweep " + d.sweep() + o + " --merge");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("4 of 4 jobs complete"), std::string::npos) << r.err;
  std::ifstream csv(d.out() / "summary.csv");
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, 5);  // header and four jobs
}

TEST(SweepCommand, BadInputIsNamedAndNothingIsWritten) {
  const SweepDir d;
  const std::string o = " -o " + d.out().string();
  struct Case {
    std::string args;
    std::string message;
  };
  const std::string bad_value = d.dir
                                    .write("bad_value.toml",
                                           "scene = \"small_scene.toml\"\n[vary]\n"
                                           "\"initial.psi_dot\" = [\"1 rev/s\", \"2 rev/min\"]\n")
                                    .string();
  const std::string no_key = d.dir
                                 .write("no_key.toml",
                                        "scene = \"small_scene.toml\"\n[vary]\n"
                                        "\"initial.psi_dott\" = [\"1 rev/s\"]\n")
                                 .string();
  const std::string empty =
      d.dir.write("empty.toml", "scene = \"small_scene.toml\"\n[vary]\n").string();
  const std::string zip = d.dir
                              .write("zip.toml",
                                     "scene = \"small_scene.toml\"\ncombine = \"zip\"\n[vary]\n"
                                     "\"initial.psi_dot\" = [\"1 rev/s\", \"2 rev/s\"]\n"
                                     "\"initial.theta_dot\" = [0.1]\n")
                              .string();
  for (const Case& c : std::vector<Case>{
           {"sweep " + d.sweep() + o + " --shard 5/4", "--shard: found \"5/4\""},
           {"sweep " + d.sweep() + o + " --jobs 4", "--jobs"},
           {"sweep " + bad_value + o,
            "bad_value.toml:3:33: initial.psi_dot: found the string \"2 rev/min\""},
           {"sweep " + bad_value + o, "(job 1 of 2"},
           {"sweep " + no_key + o,
            "no_key.toml:3:23: initial.psi_dott: unknown key 'psi_dott' (did you mean 'psi_dot'?)"},
           {"sweep " + empty + o, "empty.toml"},
           {"sweep " + zip + o, "zip.toml:5:23: vary.initial.theta_dot: found 1 value, expected 2"},
       }) {
    const RunResult r = run_toptrace(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(d.out())) << c.args;
  }
}

}  // namespace
}  // namespace toptrace::app
