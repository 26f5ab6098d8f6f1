#include "util/confined_dir.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <optional>

#include "util/error.hpp"
#include "util/input_file.hpp"
#include "util/relative_path.hpp"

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
                         const std::filesystem::path& shown, Missing missing)
    : root_(root), relative_(relative), shown_(shown), walked_(root) {
  const std::string top = root.empty() ? "." : root.string();
  fd_ = UniqueFd(::open(top.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (fd_.get() < 0)
    throw InputError(shown.string() + ": cannot open the output folder " + top + ": " +
                     std::strerror(errno));
  for (const auto& part : relative) {
    const std::string name = part.string();
    if (name.empty() || name == ".") continue;
    require_input(name != ".." && !part.has_root_path(),
                  shown.string() + ": the output path leaves the output folder " + root.string());
    if (!rest_.empty()) {
      rest_.push_back(part);
      continue;
    }
    const int next =
        ::openat(fd_.get(), name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (next < 0 && errno == ENOENT && missing == Missing::Stop) {
      rest_.push_back(part);
      continue;
    }
    if (next >= 0) {
      walked_ /= part;
      fd_ = UniqueFd(next);
      continue;
    }
    enter(part, errno == ENOENT);
  }
}

// Enters `part` from the current folder: made first when `create`, then opened without
// following a link; a link or a file there is refused by name.
void ConfinedDir::enter(const std::filesystem::path& part, bool create) {
  const std::string name = part.string();
  const std::filesystem::path here = walked_ / part;
  if (create && ::mkdirat(fd_.get(), name.c_str(), 0777) != 0 && errno != EEXIST)
    throw RuntimeError(shown_.string() + ": cannot create the folder " + here.string() + ": " +
                       std::strerror(errno));
  const int next =
      ::openat(fd_.get(), name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (next < 0) {
    const int error = errno;
    if (is_link(fd_.get(), name)) refuse(shown_, here, link_target(fd_.get(), name), root_);
    if (error == ENOTDIR)
      throw InputError(shown_.string() + ": " + here.string() + " is a file, not a folder");
    throw RuntimeError(shown_.string() + ": cannot open the folder " + here.string() + ": " +
                       std::strerror(error));
  }
  walked_ = here;
  fd_ = UniqueFd(next);
}

void ConfinedDir::create_rest() {
  std::vector<std::filesystem::path> rest;
  rest.swap(rest_);
  for (const auto& part : rest) enter(part, true);
}

void ConfinedDir::refuse_link(const std::string& name, const std::filesystem::path& shown) const {
  if (is_link(fd_.get(), name))
    refuse(shown, root_ / relative_ / name, link_target(fd_.get(), name), root_);
}

namespace {

// The folder of root/relative opened without following a link, and the file's name in it; no
// folder when one on the way is missing. InputError for a link, as for writing.
struct ConfinedName {
  std::optional<ConfinedDir> dir;
  std::string name;
};

ConfinedName locate(const std::filesystem::path& root, const std::filesystem::path& relative,
                    const std::filesystem::path& shown) {
  if (const auto problem = relative_path_problem(relative.string()))
    throw InputError(shown.string() + ": found \"" + relative.string() + "\", " + *problem);
  ConfinedName out;
  out.name = relative.filename().string();
  std::error_code ec;
  if (!std::filesystem::is_directory(root.empty() ? "." : root, ec)) return out;
  ConfinedDir dir(root, relative.parent_path(), shown, ConfinedDir::Missing::Stop);
  if (dir.reached()) out.dir.emplace(std::move(dir));
  return out;
}

}  // namespace

std::string read_confined_file(const std::filesystem::path& root,
                               const std::filesystem::path& relative,
                               const std::filesystem::path& shown, std::size_t max_bytes) {
  const ConfinedName at = locate(root, relative, shown);
  if (!at.dir) throw InputError(shown.string() + ": no such file");
  const UniqueFd fd(
      ::openat(at.dir->fd(), at.name.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK));
  if (fd.get() < 0) {
    const int error = errno;
    if (is_link(at.dir->fd(), at.name))
      throw InputError(shown.string() + ": refusing to read through the symbolic link (-> " +
                       link_target(at.dir->fd(), at.name) + ") inside " + root.string());
    throw InputError(shown.string() + ": cannot open: " + std::strerror(error));
  }
  return read_input_fd(fd.get(), max_bytes, shown.string() + ": cannot read the file");
}

bool confined_file_exists(const std::filesystem::path& root,
                          const std::filesystem::path& relative) {
  try {
    const ConfinedName at = locate(root, relative, relative);
    struct stat st {};
    return at.dir && ::fstatat(at.dir->fd(), at.name.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0 &&
           S_ISREG(st.st_mode);
  } catch (const std::exception&) {
    return false;
  }
}

bool remove_confined_file(const std::filesystem::path& root,
                          const std::filesystem::path& relative) {
  try {
    const ConfinedName at = locate(root, relative, relative);
    struct stat st {};
    if (!at.dir || ::fstatat(at.dir->fd(), at.name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0 ||
        !S_ISREG(st.st_mode))
      return false;
    return ::unlinkat(at.dir->fd(), at.name.c_str(), 0) == 0;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace toptrace
