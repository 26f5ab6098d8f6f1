#pragma once
// Output confinement: a folder inside an output folder, reached without following a symbolic
// link, so a scene's outputs cannot be redirected out of the output folder by a link inside it
// (`out/link -> /elsewhere`), also not by one made between a check and the write: the folder is
// held open (a directory file descriptor), and every file is created and renamed relative to it.
#include <filesystem>
#include <string>

namespace toptrace {

// An owned file descriptor (closed by the destructor); -1 when empty.
class UniqueFd {
 public:
  UniqueFd() = default;
  explicit UniqueFd(int fd) : fd_(fd) {}
  ~UniqueFd();
  UniqueFd(UniqueFd&& other) noexcept : fd_(other.release()) {}
  UniqueFd& operator=(UniqueFd&& other) noexcept;
  UniqueFd(const UniqueFd&) = delete;
  UniqueFd& operator=(const UniqueFd&) = delete;
  int get() const { return fd_; }
  int release() noexcept {
    const int fd = fd_;
    fd_ = -1;
    return fd;
  }

 private:
  int fd_ = -1;
};

class ConfinedDir {
 public:
  // Opens `root` (trusted: the user named it, and it may itself be a link), then each component
  // of `relative` (no "..", not absolute) without following a symbolic link, creating the missing
  // ones. InputError naming `shown` (the file being written, for the message) when a component is
  // a symbolic link or not a folder; RuntimeError when the system refuses otherwise.
  ConfinedDir(const std::filesystem::path& root, const std::filesystem::path& relative,
              const std::filesystem::path& shown);
  int fd() const { return fd_.get(); }
  // InputError naming `shown` when `name` exists in this folder as a symbolic link.
  void refuse_link(const std::string& name, const std::filesystem::path& shown) const;

 private:
  std::filesystem::path root_;
  std::filesystem::path relative_;
  UniqueFd fd_;
};

}  // namespace toptrace
