#pragma once
// Runs `toptrace` with arguments, capturing exit code, stdout and stderr (test helper).
#include <filesystem>
#include <string>

namespace toptrace::test {

struct RunResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// `args` is appended to the binary's path as shell words; quote them yourself.
// stdout goes to `stdout_to` when given (e.g. /dev/full), and is then not captured.
RunResult run_toptrace(const std::string& args, const std::string& stdout_to = "");

// A fresh empty folder under the system temp folder, removed by the destructor.
class TempDir {
 public:
  explicit TempDir(const std::string& name);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  // Writes `text` to path()/name and returns the full path.
  std::filesystem::path write(const std::string& name, const std::string& text) const;

 private:
  std::filesystem::path path_;
};

std::string read_file(const std::filesystem::path& p);

}  // namespace toptrace::test
