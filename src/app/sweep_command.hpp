#pragma once
// `toptrace sweep`: the jobs of a sweep file, listed, run (a shard of them, e.g. one Slurm array
// task) or merged into summary.csv and index.html. Its work (sweep_command.cpp) runs in the
// drawing module.
#include <optional>
#include <string>

#include "app/command_spec.hpp"

namespace toptrace::app {

struct SweepFlags {
  std::string file;
  std::string output_dir;
  bool list = false;
  bool merge = false;
  std::string shard;
  std::optional<std::string> jobs;  // given (even empty) or not
  bool still = false;
  bool quiet = false;
};

struct SweepCommand : Command<SweepFlags, RunsIn::DrawModule> {
  static CommandSpec<Flags> spec() {
    CommandSpec<Flags> c("sweep",
                         "Run the jobs of a sweep file (one scene, some of its "
                         "keys varied), or merge them");
    c.add("sweep", &Flags::file, "Sweep file (TOML, see docs/cluster.md)")
        .required()
        .existing_file();
    c.add("-o,--output-dir", &Flags::output_dir, "Folder of the job folders");
    c.add("--list", &Flags::list, "Print the jobs: index, folder, parameters");
    c.add("--shard", &Flags::shard,
          "Run shard I/N of the jobs (round-robin); default: the Slurm array task "
          "(SLURM_ARRAY_TASK_ID, _COUNT or _MIN/_MAX), else all");
    c.add("--jobs", &Flags::jobs, "Run only these jobs, e.g. 3,7");
    c.add("--merge", &Flags::merge,
          "Gather the job folders into summary.csv and index.html; exit 1 if any job is missing "
          "or failed");
    c.add("--still", &Flags::still,
          "A scene without [[output]]: each job also writes the still `render` would (at the end, "
          "named after the scene); without it such a job writes only result.json");
    c.add("-q,--quiet", &Flags::quiet, "No progress output");
    c.footer =
        "Each job writes what the scene's [[output]] list names, and result.json.\n"
        "A job whose result.json is there (with its fingerprint) is skipped: resubmit to resume.\n"
        "Examples:\n"
        "  toptrace sweep sweeps/awakened_spins.toml --list\n"
        "  toptrace sweep sweeps/awakened_spins.toml -o out/sweep --shard 1/4\n"
        "  sbatch --array=0-3 --wrap 'toptrace sweep sweeps/awakened_spins.toml -o out/sweep'\n"
        "  toptrace sweep sweeps/awakened_spins.toml -o out/sweep --merge\n";
    return c;
  }

  // Lists, runs or merges the sweep's jobs. Returns the exit code: 1 when a job failed or
  // (--merge) is missing, 130 when interrupted.
  static int run(const Flags& flags);
};

}  // namespace toptrace::app
