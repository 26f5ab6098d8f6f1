// A sweep on a real Slurm (issue 14): a single-node cluster on localhost (local_slurm.hpp) runs
// the shipped sweeps/sweep.sbatch, as docs/cluster.md submits it, as a 4-task array of a small
// sweep; every task runs its own shard, the merge finds every job complete. Skips, saying why,
// only where Slurm is not installed or does not start.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>

#include "local_slurm.hpp"
#include "mp4_probe.hpp"
#include "subprocess.hpp"

namespace toptrace::app {
namespace {

namespace fs = std::filesystem;
using toptrace::testing::shell_quoted;
const fs::path kRoot = TOPTRACE_SOURCE_DIR;
const fs::path kSlurmSweepInputs = kRoot / "tests" / "sweep" / "data";

class OnSlurm : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { slurm_ = std::make_unique<testing::LocalSlurm>(); }
  static void TearDownTestSuite() { slurm_.reset(); }
  void SetUp() override {
    if (!slurm_->ready()) GTEST_SKIP() << "no local Slurm: " << slurm_->why();
  }
  // sbatch --wait of `script` with `args`, from the repository root, the binary under test as
  // $TOPTRACE; a hung cluster fails the test after 5 minutes instead of hanging it.
  int submit(const std::string& options, const fs::path& script, const std::string& args,
             std::string& out) const {
    return slurm_->client("TOPTRACE=" + shell_quoted(TOPTRACE_BIN) +
                              " timeout 300 sbatch --wait --chdir=" + shell_quoted(kRoot) +
                              " --cpus-per-task=1 " + options + " " + shell_quoted(script) + " " +
                              args,
                          out);
  }
  static std::unique_ptr<testing::LocalSlurm> slurm_;
};
std::unique_ptr<testing::LocalSlurm> OnSlurm::slurm_;

TEST_F(OnSlurm, AFourTaskArrayRunsOneShardEachAndTheMergeIsComplete) {
  const TempDir dir("slurm-sweep");
  fs::copy_file(kSlurmSweepInputs / "small_scene.toml", dir / "small_scene.toml");
  fs::copy_file(kSlurmSweepInputs / "small_sweep.toml", dir / "small_sweep.toml");
  const fs::path out = dir / "out";
  std::string log;
  const int status = submit("--array=0-3 --output=" + shell_quoted(dir / "slurm-%A_%a.out"),
                            kRoot / "sweeps" / "sweep.sbatch",
                            shell_quoted(dir / "small_sweep.toml") + " " + shell_quoted(out), log);
  ASSERT_EQ(status, 0) << log;
  // Four task logs, each one job: its shard of four.
  int tasks = 0;
  for (const auto& e : fs::directory_iterator(dir.path()))
    if (e.path().filename().string().rfind("slurm-", 0) == 0) {
      ++tasks;
      EXPECT_NE(read_file(e.path()).find("sweep: 1 of 4 jobs run here, 0 failed"),
                std::string::npos)
          << e.path() << ": " << read_file(e.path());
    }
  EXPECT_EQ(tasks, 4);
  const RunResult merged = run_toptrace("sweep " + (dir / "small_sweep.toml").string() + " -o " +
                                        out.string() + " --merge");
  EXPECT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_NE(merged.err.find("4 of 4 jobs complete"), std::string::npos) << merged.err;
  std::ifstream csv(out / "summary.csv");
  std::vector<std::string> rows;
  for (std::string line; std::getline(csv, line);) rows.push_back(line);
  ASSERT_EQ(rows.size(), 5u);
  for (std::size_t j = 0; j < 4; ++j)
    EXPECT_EQ(rows[j + 1].rfind(std::to_string(j) + ",", 0), 0u) << rows[j + 1];
  EXPECT_NE(rows[4].find(",26 rev/s,job-0003,"), std::string::npos) << rows[4];
}

TEST_F(OnSlurm, SegmentsOfOneAnimationAreRenderedByAnArrayAndJoinedByADependentMerge) {
  const TempDir dir("slurm-segments");
  const fs::path out = dir / "joined.mp4", whole = dir / "whole.mp4";
  const std::string flags = " --duration 3.4 --fps 30";  // 103 frames: two GOPs of 60
  std::string log;
  // As docs/cluster.md submits it; then wait until the array and the merge have left the queue.
  const int status = slurm_->client(
      "cd " + shell_quoted(kRoot) + " && TOPTRACE=" + shell_quoted(TOPTRACE_BIN) +
          " sweeps/submit_segments.sh " + shell_quoted(kSlurmSweepInputs / "small_scene.toml") +
          " " + shell_quoted(out) + " 2" + flags +
          " && for i in $(seq 300); do [ -z \"$(squeue -h)\" ] && exit 0; sleep 1; done; exit 1",
      log);
  ASSERT_EQ(status, 0) << log;
  ASSERT_TRUE(fs::exists(out)) << log << read_file(dir / "joined.parts" / "seg-1.mp4");
  EXPECT_TRUE(fs::exists(dir / "joined.parts" / "seg-1.mp4"));
  EXPECT_TRUE(fs::exists(dir / "joined.parts" / "seg-2.mp4"));
  const RunResult r = run_toptrace("render " + (kSlurmSweepInputs / "small_scene.toml").string() +
                                   " --mp4 " + whole.string() + flags + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto a = media::testing::decode_mp4(whole), b = media::testing::decode_mp4(out);
  ASSERT_EQ(a.rgba.size(), 103u);
  ASSERT_EQ(b.rgba.size(), a.rgba.size());
  for (std::size_t k = 0; k < a.rgba.size(); ++k)
    EXPECT_EQ(b.rgba[k].rgba, a.rgba[k].rgba) << "frame " << k;
}

}  // namespace
}  // namespace toptrace::app
