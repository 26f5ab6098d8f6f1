#include "sweep/shard.hpp"

#include <fmt/format.h>

#include <set>

#include "options/part.hpp"
#include "util/error.hpp"

namespace toptrace::sweep {

Shard parse_shard(const std::string& text) {
  return options::parse_part(text, "--shard");
}

std::optional<Shard> shard_from_slurm(const Environment& env) {
  const char* id = env("SLURM_ARRAY_TASK_ID");
  if (!id) return std::nullopt;
  auto number = [&](const char* name) -> std::optional<std::size_t> {
    const char* v = env(name);
    if (!v) return std::nullopt;
    const auto x = options::parse_whole(v);
    require_input(x.has_value(), fmt::format("{}: found \"{}\", expected a whole number", name, v));
    return x;
  };
  const std::size_t task = *number("SLURM_ARRAY_TASK_ID");
  const auto lo = number("SLURM_ARRAY_TASK_MIN"), hi = number("SLURM_ARRAY_TASK_MAX");
  const auto count = number("SLURM_ARRAY_TASK_COUNT");
  const std::size_t step = number("SLURM_ARRAY_TASK_STEP").value_or(1);  // --array=0-12:4
  // The variables must agree: a task list that contradicts itself would deal jobs to no task
  // or to two (MIN > MAX, a COUNT other than the tasks MIN ... MAX make, one of MIN and MAX
  // alone, a task between the steps).
  require_input(lo.has_value() == hi.has_value(),
                fmt::format("{} is set without {}: expected both or neither",
                            lo ? "SLURM_ARRAY_TASK_MIN" : "SLURM_ARRAY_TASK_MAX",
                            lo ? "SLURM_ARRAY_TASK_MAX" : "SLURM_ARRAY_TASK_MIN"));
  require_input(step >= 1, "SLURM_ARRAY_TASK_STEP: found 0, expected at least 1");
  require_input(!lo || *lo <= *hi,
                fmt::format("SLURM_ARRAY_TASK_MIN: found {}, above SLURM_ARRAY_TASK_MAX ({})",
                            lo.value_or(0), hi.value_or(0)));
  const std::size_t span = lo ? (*hi - *lo) / step + 1 : 0;  // tasks MIN, MIN + STEP, ... MAX
  require_input(!lo || (*hi - *lo) % step == 0,
                fmt::format("SLURM_ARRAY_TASK_MAX: found {}, not a step of {} from "
                            "SLURM_ARRAY_TASK_MIN ({})",
                            hi.value_or(0), step, lo.value_or(0)));
  require_input(!count || *count >= 1, "SLURM_ARRAY_TASK_COUNT: found 0, expected at least 1");
  require_input(!count || !lo || *count == span,
                fmt::format("SLURM_ARRAY_TASK_COUNT: found {}, but SLURM_ARRAY_TASK_MIN ... _MAX "
                            "({} ... {} in steps of {}) make {} tasks (a task list that is not "
                            "one range: submit --array=0-(N-1))",
                            count.value_or(0), lo.value_or(0), hi.value_or(0), step, span));
  const std::size_t first = lo.value_or(0);
  const std::size_t n = count ? *count : span;
  require_input(n >= 1,
                "SLURM_ARRAY_TASK_ID is set without SLURM_ARRAY_TASK_COUNT or "
                "SLURM_ARRAY_TASK_MIN and SLURM_ARRAY_TASK_MAX: expected a Slurm job array");
  require_input(task >= first && (task - first) % step == 0 && (task - first) / step < n,
                fmt::format("SLURM_ARRAY_TASK_ID: found {}, expected {} ... {}{} (the array's "
                            "tasks)",
                            task, first, first + (n - 1) * step,
                            step > 1 ? fmt::format(" in steps of {}", step) : ""));
  return Shard{(task - first) / step + 1, n};
}

std::vector<std::size_t> jobs_of(std::size_t jobs, const Shard& s) {
  std::vector<std::size_t> out;
  for (std::size_t j = s.index - 1; j < jobs; j += s.count) out.push_back(j);
  return out;
}

std::vector<std::size_t> parse_job_list(const std::string& text, std::size_t jobs) {
  std::set<std::size_t> picked;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    const auto j = options::parse_whole(item);
    require_input(j && *j < jobs,
                  fmt::format("--jobs: found \"{}\" in \"{}\", expected job numbers "
                              "0 ... {} separated by commas",
                              item, text, jobs - 1));
    picked.insert(*j);
    start = comma + 1;
  }
  return {picked.begin(), picked.end()};
}

}  // namespace toptrace::sweep
