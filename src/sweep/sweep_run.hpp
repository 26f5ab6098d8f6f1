#pragma once
// Running a sweep's jobs, each into its own folder: the scene's [[output]] list as `toptrace
// render` writes it (the same code), then result.json. A job whose result.json is there with its
// fingerprint is skipped, so a resubmitted array resumes; one that fails leaves failed.json and
// the others go on.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "scene/sweep_file.hpp"
#include "sweep/job_result.hpp"

namespace toptrace::sweep {

struct JobOutcome {
  std::size_t job = 0;
  enum class Status { Done, Skipped, Failed, Interrupted } status = Status::Done;
  std::string message;  // what was written, or why it failed
};

// Runs `jobs` (indices into sweep.jobs) into `dir`; `say` gets a line per job. Each job writes
// the scene's [[output]] list and result.json; a scene without [[output]] writes no picture
// unless `still` (sweep --still): then the still `render` writes for it (at the end, named after
// the scene).
std::vector<JobOutcome> run_jobs(const scene::Sweep& sweep, const std::filesystem::path& dir,
                                 const std::vector<std::size_t>& jobs, bool quiet,
                                 const std::function<void(const std::string&)>& say,
                                 bool still = false);

// The job's folder, result file and failure file in `dir`.
std::filesystem::path job_folder(const std::filesystem::path& dir, const scene::SweepJob& job);
std::filesystem::path result_file(const std::filesystem::path& dir, const scene::SweepJob& job);
std::filesystem::path failure_file(const std::filesystem::path& dir, const scene::SweepJob& job);

// What a job's folder holds: its result (Complete), none (Absent), a result of another scene or
// values (Stale: its fingerprint differs), or a result.json that is not a job result or is
// reached through a link (Unreadable); `why` says which, naming the file.
struct JobState {
  enum class Kind { Complete, Absent, Stale, Unreadable } kind = Kind::Absent;
  std::string why;
  std::optional<JobResult> result;  // Complete
};
JobState job_state(const scene::Sweep& sweep, const std::filesystem::path& dir,
                   const scene::SweepJob& job);

// True when the job's result is there and is this job's (fingerprint).
bool is_complete(const scene::Sweep& sweep, const std::filesystem::path& dir,
                 const scene::SweepJob& job);

}  // namespace toptrace::sweep
