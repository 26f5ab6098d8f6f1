#pragma once
// Output confinement: a folder inside an output folder, reached without following a symbolic
// link, so a scene's outputs cannot be redirected out of the output folder by a link inside it
// (`out/link -> /elsewhere`), also not by one made between a check and the write: the folder is
// held open (a directory file descriptor), and every file is created and renamed relative to it.
#include <filesystem>
#include <string>
#include <vector>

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
  // What to do with a component of `relative` that does not exist.
  enum class Missing {
    Create,  // make it (mkdir), as the walk goes
    Stop,    // stop there: reached() is false, create_rest() makes the rest later
  };

  // Opens `root` (trusted: the user named it, and it may itself be a link), then each component
  // of `relative` (no "..", not absolute) without following a symbolic link. InputError naming
  // `shown` (the file being written, for the message) when a component is a symbolic link or not
  // a folder, or when `root` does not exist; RuntimeError when the system refuses otherwise.
  ConfinedDir(const std::filesystem::path& root, const std::filesystem::path& relative,
              const std::filesystem::path& shown, Missing missing = Missing::Create);
  // The deepest folder reached: the folder itself once reached().
  int fd() const { return fd_.get(); }
  bool reached() const { return rest_.empty(); }
  // Makes the components not reached (Missing::Stop), each without following a link: a link
  // made there since is refused.
  void create_rest();
  // InputError naming `shown` when `name` exists in this folder as a symbolic link.
  void refuse_link(const std::string& name, const std::filesystem::path& shown) const;

 private:
  void enter(const std::filesystem::path& part, bool create);

  std::filesystem::path root_;
  std::filesystem::path relative_;
  std::filesystem::path shown_;
  std::filesystem::path walked_;             // root_ / the components entered
  std::vector<std::filesystem::path> rest_;  // components not reached yet
  UniqueFd fd_;
};

// Reading what a command wrote (or what a file it reads names) inside a folder: root/relative
// without following a symbolic link inside `root`. The bytes, at most `max_bytes`; InputError
// naming `shown` when it is missing, is a link or not a file, or is larger. `relative` is checked
// as relative_path_problem() checks it.
std::string read_confined_file(const std::filesystem::path& root,
                               const std::filesystem::path& relative,
                               const std::filesystem::path& shown, std::size_t max_bytes);

// Whether root/relative is a regular file reached without following a link inside `root`.
bool confined_file_exists(const std::filesystem::path& root, const std::filesystem::path& relative);

// Removes root/relative when it is a regular file reached without following a link inside root
// (a link, a folder or anything else is left alone). True when it removed a file. For the files
// a command may prove are its own (a manifest's, a failed job's record).
bool remove_confined_file(const std::filesystem::path& root, const std::filesystem::path& relative);

}  // namespace toptrace
