#pragma once
// `toptrace sweep`: the jobs of a sweep file, listed, run (a shard of them, e.g. one Slurm array
// task) or merged into summary.csv and index.html. The options are defined in the executable
// (sweep_command.cpp), the work is done in the drawing module (run_sweep.cpp).
#include <optional>
#include <string>

#include "app/command_runner.hpp"

namespace toptrace::app {

struct SweepFlags {
  std::string file;
  std::string output_dir;
  bool list = false;
  bool merge = false;
  std::string shard;
  std::optional<std::string> jobs;  // given (even empty) or not
  bool quiet = false;
};

// Registers `sweep` on `root`; `run` does the work.
void add_sweep_command(CLI::App& root, Runner<SweepFlags> run);

// Lists, runs or merges the sweep's jobs (in toptrace-draw.so and the tests). Returns the exit
// code: 1 when a job failed or (--merge) is missing, 130 when interrupted.
int run_command(const SweepFlags& flags);

}  // namespace toptrace::app
