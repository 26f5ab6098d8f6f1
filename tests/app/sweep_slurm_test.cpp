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
#include "subprocess.hpp"

namespace toptrace::app {
namespace {

namespace fs = std::filesystem;
const fs::path kRoot = TOPTRACE_SOURCE_DIR;
const fs::path kData = kRoot / "tests" / "sweep" / "data";

std::string shell_quoted(const fs::path& p) {
  std::string s = "'";
  s += p.string();
  s += "'";
  return s;
}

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
  fs::copy_file(kData / "small_scene.toml", dir / "small_scene.toml");
  fs::copy_file(kData / "small_sweep.toml", dir / "small_sweep.toml");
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

}  // namespace
}  // namespace toptrace::app
