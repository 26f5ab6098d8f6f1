#pragma once
// Helpers every test layer shares (namespace toptrace::testing): a fresh folder per test, and
// reading a file whole, quoting a path for a shell.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace toptrace::testing {

// A fresh, empty folder under the system temp folder, removed by the destructor. The name holds
// the process id and a counter, so parallel tests and several folders per test never collide.
class TempDir {
 public:
  explicit TempDir(const std::string& name = "test") {
    static std::atomic<int> counter{0};
    path_ =
        std::filesystem::temp_directory_path() /
        ("toptrace-" + name + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  // Writes `text` to path()/name and returns the full path.
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const std::filesystem::path p = path_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  // Names of everything in the folder, sorted.
  std::vector<std::string> entries() const { return entries_of(path_); }
  // The names in any folder, sorted.
  static std::vector<std::string> entries_of(const std::filesystem::path& folder) {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(folder))
      names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }

 private:
  std::filesystem::path path_;
};

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Whether `piece` occurs in `text` (an expected message, a line of a page).
inline bool contains(const std::string& text, const std::string& piece) {
  return text.find(piece) != std::string::npos;
}

#ifdef TOPTRACE_SOURCE_DIR
// The repository's root, where tests find the shipped scenes and their data.
inline const std::filesystem::path kSourceDir = TOPTRACE_SOURCE_DIR;
#endif

// A path in single quotes for a shell command line (the tests' paths hold no quote).
inline std::string shell_quoted(const std::filesystem::path& p) {
  std::string q = "'";  // (not "'" + p.string() + "'": GCC 12's false -Wrestrict warning)
  q += p.string();
  q += '\'';
  return q;
}

}  // namespace toptrace::testing
