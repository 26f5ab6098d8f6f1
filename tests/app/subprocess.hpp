#pragma once
// Runs `toptrace` with arguments, capturing exit code, stdout and stderr (test helper).
#include <string>

#include "temp_dir.hpp"

namespace toptrace::app::testing {

using toptrace::testing::read_file;
using toptrace::testing::TempDir;

struct RunResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// `args` is appended to the binary's path as shell words; quote them yourself.
// stdout goes to `stdout_to` when given (e.g. /dev/full), and is then not captured.
RunResult run_toptrace(const std::string& args, const std::string& stdout_to = "");

}  // namespace toptrace::app::testing

// The app tests use these unqualified.
namespace toptrace::app {
using testing::read_file;
using testing::run_toptrace;
using testing::RunResult;
using testing::TempDir;
}  // namespace toptrace::app
