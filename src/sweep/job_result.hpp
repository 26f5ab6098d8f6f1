#pragma once
// A job's result.json: its parameters, the run's numbers (physics::RunReport) and the files it
// wrote. Written last and atomically, so its presence — with the job's fingerprint — means the
// job is complete, and a resubmitted array skips it. A job that fails writes failed.json instead.
#include <filesystem>
#include <optional>
#include <string>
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

void write_result(const std::filesystem::path& file, const JobResult& result);
// Nothing when the file is missing; InputError naming the file when it is not a job result.
std::optional<JobResult> read_result(const std::filesystem::path& file);

void write_failure(const std::filesystem::path& file, std::size_t job, const std::string& error);
// The error a failed job left, or nothing.
std::optional<std::string> read_failure(const std::filesystem::path& file);

}  // namespace toptrace::sweep
