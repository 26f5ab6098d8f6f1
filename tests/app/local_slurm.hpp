#pragma once
// A single-node Slurm on localhost for the cluster tests (issue 14): munged, slurmctld and slurmd
// from Debian's packages, configured and run in a temporary folder with their own socket, ports,
// pid, spool and log files, stopped by their pids when the object goes. Nothing outside the
// folder is touched, so it runs beside a real Slurm or munge and in parallel test runs.
#include <filesystem>
#include <string>
#include <vector>

#include "temp_dir.hpp"

namespace toptrace::app::testing {

class LocalSlurm {
 public:
  // Starts the daemons and waits for the node to be idle. When it cannot, ready() is false and
  // why() says what was missing or which daemon failed, with the end of its log.
  LocalSlurm();
  ~LocalSlurm();
  LocalSlurm(const LocalSlurm&) = delete;
  LocalSlurm& operator=(const LocalSlurm&) = delete;

  bool ready() const { return why_.empty(); }
  const std::string& why() const { return why_; }
  const std::filesystem::path& folder() const { return dir_.path(); }

  // Runs a Slurm client command line (sbatch, squeue, ...) against this cluster, through the
  // shell; returns its exit status and fills `output` with stdout and stderr.
  int client(const std::string& command_line, std::string& output) const;

 private:
  bool start();
  bool wait_until_idle(double seconds);
  std::string log_tail(const std::string& name) const;

  toptrace::testing::TempDir dir_{"slurm"};
  std::filesystem::path conf_;
  std::vector<std::filesystem::path> pid_files_;
  std::string why_;
};

}  // namespace toptrace::app::testing
