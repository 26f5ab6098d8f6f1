#include "util/confined_dir.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "util/error.hpp"

namespace toptrace {
namespace {

std::string link_target(int dir, const std::string& name) {
  char buffer[4096];
  const ssize_t n = ::readlinkat(dir, name.c_str(), buffer, sizeof buffer - 1);
  return n < 0 ? std::string("?") : std::string(buffer, static_cast<std::size_t>(n));
}

bool is_link(int dir, const std::string& name) {
  struct stat st {};
  return ::fstatat(dir, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0 && S_ISLNK(st.st_mode);
}

[[noreturn]] void refuse(const std::filesystem::path& shown, const std::filesystem::path& link,
                         const std::string& target, const std::filesystem::path& root) {
  throw InputError(shown.string() + ": refusing to write through the symbolic link " +
                   link.string() + " (-> " + target + ") inside the output folder " +
                   root.string() + ": outputs stay inside the output folder");
}

}  // namespace

UniqueFd::~UniqueFd() {
  if (fd_ >= 0) ::close(fd_);
}

UniqueFd& UniqueFd::operator=(UniqueFd&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.release();
  }
  return *this;
}

ConfinedDir::ConfinedDir(const std::filesystem::path& root, const std::filesystem::path& relative,
                         const std::filesystem::path& shown)
    : root_(root), relative_(relative) {
  const std::string top = root.empty() ? "." : root.string();
  fd_ = UniqueFd(::open(top.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (fd_.get() < 0)
    throw InputError(shown.string() + ": cannot open the output folder " + top + ": " +
                     std::strerror(errno));
  std::filesystem::path walked = root;
  for (const auto& part : relative) {
    const std::string name = part.string();
    if (name.empty() || name == ".") continue;
    require_input(name != ".." && !part.has_root_path(),
                  shown.string() + ": the output path leaves the output folder " + root.string());
    walked /= part;
    int next = ::openat(fd_.get(), name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (next < 0 && errno == ENOENT) {
      if (::mkdirat(fd_.get(), name.c_str(), 0777) != 0 && errno != EEXIST)
        throw RuntimeError(shown.string() + ": cannot create the folder " + walked.string() + ": " +
                           std::strerror(errno));
      next = ::openat(fd_.get(), name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    }
    if (next < 0) {
      const int error = errno;
      if (is_link(fd_.get(), name)) refuse(shown, walked, link_target(fd_.get(), name), root);
      if (error == ENOTDIR)
        throw InputError(shown.string() + ": " + walked.string() + " is a file, not a folder");
      throw RuntimeError(shown.string() + ": cannot open the folder " + walked.string() + ": " +
                         std::strerror(error));
    }
    fd_ = UniqueFd(next);
  }
}

void ConfinedDir::refuse_link(const std::string& name, const std::filesystem::path& shown) const {
  if (is_link(fd_.get(), name))
    refuse(shown, root_ / relative_ / name, link_target(fd_.get(), name), root_);
}

}  // namespace toptrace
