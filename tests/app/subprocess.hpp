#pragma once
// Runs `toptrace` with arguments, capturing exit code, stdout and stderr (test helper).
#include <filesystem>
#include <string>

#include "temp_dir.hpp"

namespace toptrace::app::testing {

using toptrace::testing::read_file;
using toptrace::testing::TempDir;

struct RunResult {
  int exit_code = -1;
  std::string out;
  std::string err;
  long peak_kib = 0;  // the most resident memory of the run (its processes), KiB
};

// `args` is appended to the binary's path as shell words; quote them yourself.
// stdout goes to `stdout_to` when given (e.g. /dev/full), and is then not captured.
RunResult run_toptrace(const std::string& args, const std::string& stdout_to = "");

// True when a temporary file of an atomic write ("<name>.tmp-<pid>-<n>") is left under `dir`.
inline bool has_temp_files(const std::filesystem::path& dir) {
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) return true;
  return false;
}

}  // namespace toptrace::app::testing

// The app tests use these unqualified.
namespace toptrace::app {
using testing::has_temp_files;
using testing::read_file;
using testing::run_toptrace;
using testing::RunResult;
using testing::TempDir;
}  // namespace toptrace::app
