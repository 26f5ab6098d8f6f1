#pragma once
// A job's result.json: its parameters, the run's numbers (physics::RunReport) and the files it
// wrote. Written last and atomically, so its presence — with the job's fingerprint — means the
// job is complete, and a resubmitted array skips it. A job that fails writes failed.json instead.
// Both are read back as input: validated (types, ranges, lengths, paths inside the job's folder)
// with file:key in the message, and read inside the sweep's folder without following a link.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "physics/run_report.hpp"
#include "scene/sweep_file.hpp"

namespace toptrace::sweep {

// What identifies a job's work: its scene file's text and its values. A changed scene or sweep
// value gives another fingerprint, so an old result is not taken for the new job.
std::string fingerprint(const scene::Sweep& sweep, const scene::SweepJob& job);

struct JobResult {
  std::size_t job = 0;
  std::string folder;
  std::string fingerprint;
  std::vector<std::pair<std::string, std::string>> parameters;  // key, value as JSON text
  std::string integrator;
  double duration = 0, dt = 0;
  physics::RunReport report;
  std::string theta_axis = "R3";     // the body axis report's θ describes: "R1", "R2", "R3", "com"
  std::vector<std::string> outputs;  // files written, relative to the job's folder
};

// The result file of job `folder` is dir/folder/result.json, its failure dir/folder/failed.json.
inline constexpr const char* kResultFile = "result.json";
inline constexpr const char* kFailureFile = "failed.json";

// Writes dir/r.folder/result.json, confined to `dir` (no link inside it followed).
void write_result(const std::filesystem::path& dir, const JobResult& result);
// A result's text, validated; `name` stands for the file in messages. InputError naming it and
// the key: a wrong type, a number out of range or not finite where it must be, a string too
// long, a fingerprint that is not 16 hex digits, an output that is not a path inside the job's
// folder.
JobResult parse_result(std::string_view text, const std::string& name);
// dir/folder/result.json, or nothing when there is none. InputError (naming the file) when it is
// not a job result, is reached through a link, or is another job's (its job or folder differ).
std::optional<JobResult> read_result(const std::filesystem::path& dir, const scene::SweepJob& job);

void write_failure(const std::filesystem::path& dir, const scene::SweepJob& job,
                   const std::string& error);
// The error a failed job left, or nothing. A failure file that is not one (or another job's) is
// reported as such, with the reason.
std::optional<std::string> read_failure(const std::filesystem::path& dir,
                                        const scene::SweepJob& job);
// Removes the job's failure file when it is one this job left (a valid record of this job).
void remove_failure(const std::filesystem::path& dir, const scene::SweepJob& job);

}  // namespace toptrace::sweep
