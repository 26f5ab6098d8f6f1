// Shards: round-robin jobs, --shard and the Slurm array variables.
#include "sweep/shard.hpp"

#include <gtest/gtest.h>

#include <map>

#include "util/error.hpp"

namespace toptrace::sweep {
namespace {

TEST(Shard, DealsJobsRoundRobin) {
  EXPECT_EQ(jobs_of(10, {1, 3}), (std::vector<std::size_t>{0, 3, 6, 9}));
  EXPECT_EQ(jobs_of(10, {3, 3}), (std::vector<std::size_t>{2, 5, 8}));
  EXPECT_EQ(jobs_of(2, {4, 4}), std::vector<std::size_t>{});
  // Every job in exactly one shard.
  std::map<std::size_t, int> seen;
  for (std::size_t i = 1; i <= 7; ++i)
    for (std::size_t j : jobs_of(23, {i, 7})) ++seen[j];
  ASSERT_EQ(seen.size(), 23u);
  for (const auto& [j, n] : seen) EXPECT_EQ(n, 1) << j;
}

TEST(Shard, ParsesAndRefusesTheFlag) {
  EXPECT_EQ(parse_shard("2/8").index, 2u);
  EXPECT_EQ(parse_shard("2/8").count, 8u);
  for (const char* bad : {"0/4", "5/4", "1/0", "2", "a/b", "1/4x", "-1/4", ""}) {
    try {
      parse_shard(bad);
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--shard: found \"" + std::string(bad) +
                                           "\", expected I/N with 1 <= I <= N"),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(Shard, ComesFromTheSlurmArray) {
  std::map<std::string, std::string> vars;
  const Environment env = [&](const char* name) -> const char* {
    const auto it = vars.find(name);
    return it == vars.end() ? nullptr : it->second.c_str();
  };
  EXPECT_FALSE(shard_from_slurm(env));  // not in an array: all jobs
  vars = {{"SLURM_ARRAY_TASK_ID", "2"}, {"SLURM_ARRAY_TASK_COUNT", "4"}};
  EXPECT_EQ(shard_from_slurm(env)->index, 3u);  // task ids 0-based, shards 1-based
  EXPECT_EQ(shard_from_slurm(env)->count, 4u);
  vars = {{"SLURM_ARRAY_TASK_ID", "12"},
          {"SLURM_ARRAY_TASK_MIN", "10"},
          {"SLURM_ARRAY_TASK_MAX", "13"}};
  EXPECT_EQ(shard_from_slurm(env)->index, 3u);
  EXPECT_EQ(shard_from_slurm(env)->count, 4u);
  vars = {{"SLURM_ARRAY_TASK_ID", "x"}, {"SLURM_ARRAY_TASK_COUNT", "4"}};
  EXPECT_THROW(shard_from_slurm(env), InputError);
  vars = {{"SLURM_ARRAY_TASK_ID", "9"}, {"SLURM_ARRAY_TASK_COUNT", "4"}};
  EXPECT_THROW(shard_from_slurm(env), InputError);
  vars = {{"SLURM_ARRAY_TASK_ID", "1"}};
  EXPECT_THROW(shard_from_slurm(env), InputError);
}

TEST(JobList, ParsesAndRefuses) {
  EXPECT_EQ(parse_job_list("7,3,3", 8), (std::vector<std::size_t>{3, 7}));
  EXPECT_THROW(parse_job_list("8", 8), InputError);
  EXPECT_THROW(parse_job_list("1,,2", 8), InputError);
  EXPECT_THROW(parse_job_list("", 8), InputError);
}

}  // namespace
}  // namespace toptrace::sweep
