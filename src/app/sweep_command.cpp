// The work of `toptrace sweep` (in the drawing module).
#include "app/sweep_command.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <iostream>
#include <set>

#include "app/exit_codes.hpp"
#include "scene/sweep_file.hpp"
#include "sweep/shard.hpp"
#include "sweep/sweep_merge.hpp"
#include "sweep/sweep_run.hpp"
#include "util/error.hpp"
#include "util/interrupt.hpp"

namespace toptrace::app {
namespace {

void list_jobs(const scene::Sweep& sweep) {
  for (const scene::SweepJob& job : sweep.jobs)
    std::cout << job.index << " " << job.folder << " " << job.variant.describe() << "\n";
}

int merge(const scene::Sweep& sweep, const std::filesystem::path& dir) {
  require_input(std::filesystem::is_directory(dir),
                "-o: found \"" + dir.string() + "\", which is not a folder: nothing to merge");
  const sweep::MergeResult m = sweep::merge_sweep(sweep, dir);
  for (const std::size_t j : m.missing)
    std::cerr << fmt::format("missing: job {} ({})\n", j, sweep.jobs[j].folder);
  for (const auto& [j, error] : m.failed)
    std::cerr << fmt::format("failed:  job {} ({}): {}\n", j, sweep.jobs[j].folder, error);
  for (const auto& [j, why] : m.unreadable)
    std::cerr << fmt::format("unreadable: job {} ({}): {}\n", j, sweep.jobs[j].folder, why);
  std::cerr << fmt::format("sweep: {} of {} jobs complete; wrote {}/summary.csv and index.html\n",
                           m.complete, sweep.jobs.size(), dir.string());
  if (m.missing.empty() && m.failed.empty() && m.unreadable.empty()) return kExitSuccess;
  std::set<std::size_t> redo(m.missing.begin(), m.missing.end());
  for (const auto& [j, e] : m.failed) redo.insert(j);
  for (const auto& [j, e] : m.unreadable) redo.insert(j);
  std::string rerun;
  // Appended in two steps: `"," + std::to_string(j)` draws GCC 12's false -Wrestrict (PR 105329)
  // once CLI11 no longer comes with this file's headers and changes what is inlined.
  for (const std::size_t j : redo) {
    if (!rerun.empty()) rerun += ',';
    rerun += std::to_string(j);
  }
  std::cerr << fmt::format("sweep: to complete it: toptrace sweep {} -o {} --jobs {}\n",
                           sweep.file.string(), dir.string(), rerun);
  // A result.json that is not a job result is bad input, as a scene file would be.
  return m.unreadable.empty() ? kExitFailure : kExitBadInput;
}

}  // namespace

int SweepCommand::run(const SweepFlags& f) {
  const scene::Sweep sweep = scene::load_sweep(f.file);  // every job validated first
  if (f.list) {
    list_jobs(sweep);
    return kExitSuccess;
  }
  require_input(!f.output_dir.empty(), "-o: expected the sweep's output folder");
  const std::filesystem::path dir = f.output_dir;
  if (f.merge) {
    require_input(f.shard.empty() && !f.jobs, "--merge: gathers every job; no --shard or --jobs");
    return merge(sweep, dir);
  }
  // Which jobs: --jobs, else --shard, else the Slurm array task, else all.
  std::vector<std::size_t> jobs;
  if (f.jobs) {  // given, even empty: `--jobs ""` is refused, not taken for every job
    require_input(f.shard.empty(), "--jobs: runs exactly those jobs; no --shard with it");
    jobs = sweep::parse_job_list(*f.jobs, sweep.jobs.size());
  } else {
    std::optional<sweep::Shard> shard;
    if (!f.shard.empty())
      shard = sweep::parse_shard(f.shard);
    else
      shard = sweep::shard_from_slurm([](const char* name) { return std::getenv(name); });
    jobs = sweep::jobs_of(sweep.jobs.size(), shard.value_or(sweep::Shard{}));
  }
  std::filesystem::create_directories(dir);
  const auto say = [&](const std::string& line) {
    if (!f.quiet) std::cerr << line << "\n";
  };
  const std::vector<sweep::JobOutcome> outcomes =
      sweep::run_jobs(sweep, dir, jobs, f.quiet, say, f.still);
  int failed = 0, interrupted = 0;
  for (const sweep::JobOutcome& o : outcomes) {
    failed += o.status == sweep::JobOutcome::Status::Failed;
    interrupted += o.status == sweep::JobOutcome::Status::Interrupted;
    // Each failure's reason, also with --quiet: it may be the only record of it (a failed.json
    // that could not be written).
    if (o.status == sweep::JobOutcome::Status::Failed)
      std::cerr << fmt::format("failed: job {} ({}): {}\n", o.job, sweep.jobs[o.job].folder,
                               o.message);
  }
  std::cerr << fmt::format(
      "sweep: {} of {} jobs run here, {} failed{}\n", jobs.size(), sweep.jobs.size(), failed,
      interrupted ? fmt::format(", interrupted by {} ({} not complete: run it again to resume)",
                                interrupt_signal_name(), interrupted)
                  : "");
  if (interrupted) return kExitInterrupted;
  return failed ? kExitFailure : kExitSuccess;
}

}  // namespace toptrace::app
