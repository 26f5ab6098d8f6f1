#include "app/sweep_command.hpp"

#include <CLI/CLI.hpp>
#include <memory>
#include <utility>

namespace toptrace::app {

void add_sweep_command(CLI::App& root, Runner<SweepFlags> run) {
  auto f = std::make_shared<SweepFlags>();
  CLI::App* cmd = root.add_subcommand(
      "sweep", "Run the jobs of a sweep file (one scene, some of its keys varied), or merge them");
  cmd->add_option("sweep", f->file, "Sweep file (TOML, see docs/cluster.md)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output-dir", f->output_dir, "Folder of the job folders");
  cmd->add_flag("--list", f->list, "Print the jobs: index, folder, parameters");
  cmd->add_option("--shard", f->shard,
                  "Run shard I/N of the jobs (round-robin); default: the Slurm array task "
                  "(SLURM_ARRAY_TASK_ID, _COUNT or _MIN/_MAX), else all");
  cmd->add_option("--jobs", f->jobs, "Run only these jobs, e.g. 3,7");
  cmd->add_flag("--merge", f->merge,
                "Gather the job folders into summary.csv and index.html; exit 1 if any job is "
                "missing or failed");
  cmd->add_flag("-q,--quiet", f->quiet, "No progress output");
  cmd->footer(
      "A job whose result.json is there (with its fingerprint) is skipped: resubmit to resume.\n"
      "Examples:\n"
      "  toptrace sweep sweeps/awakened_spins.toml --list\n"
      "  toptrace sweep sweeps/awakened_spins.toml -o out/sweep --shard 1/4\n"
      "  sbatch --array=0-3 --wrap 'toptrace sweep sweeps/awakened_spins.toml -o out/sweep'\n"
      "  toptrace sweep sweeps/awakened_spins.toml -o out/sweep --merge\n");
  run_on_parse<SweepFlags>(*cmd, f, std::move(run));
}

}  // namespace toptrace::app
