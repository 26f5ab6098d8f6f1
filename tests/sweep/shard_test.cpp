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
  // What Slurm sets for --array=0-12:4: four tasks, each its own shard.
  vars = {{"SLURM_ARRAY_TASK_ID", "8"},
          {"SLURM_ARRAY_TASK_MIN", "0"},
          {"SLURM_ARRAY_TASK_MAX", "12"},
          {"SLURM_ARRAY_TASK_STEP", "4"},
          {"SLURM_ARRAY_TASK_COUNT", "4"}};
  EXPECT_EQ(shard_from_slurm(env)->index, 3u);
  EXPECT_EQ(shard_from_slurm(env)->count, 4u);
}

// Issue 20: variables that contradict each other were taken as they came, dealing jobs to no
// task or to two. Each is refused, naming the variable.
TEST(Shard, SlurmVariablesThatDisagreeAreRefusedByName) {
  std::map<std::string, std::string> vars;
  const Environment env = [&](const char* name) -> const char* {
    const auto it = vars.find(name);
    return it == vars.end() ? nullptr : it->second.c_str();
  };
  const auto refusal = [&] {
    try {
      shard_from_slurm(env);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  using Vars = std::map<std::string, std::string>;
  const std::pair<Vars, std::string> cases[] = {
      {{{"SLURM_ARRAY_TASK_ID", "1"}, {"SLURM_ARRAY_TASK_MIN", "3"}, {"SLURM_ARRAY_TASK_MAX", "1"}},
       "SLURM_ARRAY_TASK_MIN: found 3, above SLURM_ARRAY_TASK_MAX (1)"},
      {{{"SLURM_ARRAY_TASK_ID", "1"}, {"SLURM_ARRAY_TASK_MIN", "0"}},
       "SLURM_ARRAY_TASK_MIN is set without SLURM_ARRAY_TASK_MAX"},
      {{{"SLURM_ARRAY_TASK_ID", "1"},
        {"SLURM_ARRAY_TASK_MAX", "3"},
        {"SLURM_ARRAY_TASK_COUNT", "4"}},
       "SLURM_ARRAY_TASK_MAX is set without SLURM_ARRAY_TASK_MIN"},
      {{{"SLURM_ARRAY_TASK_ID", "1"},
        {"SLURM_ARRAY_TASK_MIN", "0"},
        {"SLURM_ARRAY_TASK_MAX", "1"},
        {"SLURM_ARRAY_TASK_COUNT", "4"}},
       "SLURM_ARRAY_TASK_COUNT: found 4, but SLURM_ARRAY_TASK_MIN ... _MAX (0 ... 1 in steps of 1) "
       "make 2 tasks"},
      {{{"SLURM_ARRAY_TASK_ID", "0"}, {"SLURM_ARRAY_TASK_COUNT", "0"}},
       "SLURM_ARRAY_TASK_COUNT: found 0"},
      {{{"SLURM_ARRAY_TASK_ID", "2"},
        {"SLURM_ARRAY_TASK_MIN", "0"},
        {"SLURM_ARRAY_TASK_MAX", "8"},
        {"SLURM_ARRAY_TASK_STEP", "4"}},
       "SLURM_ARRAY_TASK_ID: found 2, expected 0 ... 8 in steps of 4"},
      {{{"SLURM_ARRAY_TASK_ID", "0"},
        {"SLURM_ARRAY_TASK_MIN", "0"},
        {"SLURM_ARRAY_TASK_MAX", "7"},
        {"SLURM_ARRAY_TASK_STEP", "4"}},
       "SLURM_ARRAY_TASK_MAX: found 7, not a step of 4"},
  };
  for (const auto& [v, message] : cases) {
    vars = v;
    EXPECT_NE(refusal().find(message), std::string::npos) << refusal();
  }
}

TEST(JobList, ParsesAndRefuses) {
  EXPECT_EQ(parse_job_list("7,3,3", 8), (std::vector<std::size_t>{3, 7}));
  EXPECT_THROW(parse_job_list("8", 8), InputError);
  EXPECT_THROW(parse_job_list("1,,2", 8), InputError);
  EXPECT_THROW(parse_job_list("", 8), InputError);
}

}  // namespace
}  // namespace toptrace::sweep
