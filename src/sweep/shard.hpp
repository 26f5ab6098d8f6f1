#pragma once
// Which jobs of a sweep this process runs: shard I of N (1-based), jobs dealt round-robin, from
// --shard I/N or from a Slurm job array (SLURM_ARRAY_TASK_ID with SLURM_ARRAY_TASK_COUNT, or with
// SLURM_ARRAY_TASK_MIN and _MAX), else every job.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "options/part.hpp"

namespace toptrace::sweep {

using Shard = options::Part;

// "I/N" with 1 ≤ I ≤ N; InputError "--shard: found ..., expected ..." otherwise.
Shard parse_shard(const std::string& text);

// The shard a Slurm array task is, or nothing outside an array (SLURM_ARRAY_TASK_STEP honoured:
// --array=0-12:4 is 4 shards). `env` reads a variable (null when unset). InputError naming the
// variable when one is malformed or the variables disagree (MIN above MAX, a COUNT other than
// the tasks MIN ... MAX make, MIN without MAX, a task outside them).
using Environment = std::function<const char*(const char*)>;
std::optional<Shard> shard_from_slurm(const Environment& env);

// The jobs of shard `s` among `jobs`: j with j mod N = I − 1.
std::vector<std::size_t> jobs_of(std::size_t jobs, const Shard& s);

// "3,7,12" → {3, 7, 12}, each < jobs; InputError "--jobs: ..." otherwise.
std::vector<std::size_t> parse_job_list(const std::string& text, std::size_t jobs);

}  // namespace toptrace::sweep
