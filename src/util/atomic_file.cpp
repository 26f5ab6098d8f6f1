#include "util/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>

#include "util/error.hpp"

namespace toptrace {
namespace {
std::filesystem::path temp_name_for(const std::filesystem::path& final_path) {
  // A per-process counter keeps names unique across threads; the pid across processes.
  static std::atomic<unsigned> counter{0};
  std::string name = final_path.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                     std::to_string(counter++);
  return final_path.parent_path() / name;
}
}  // namespace

AtomicFile::AtomicFile(std::filesystem::path final_path)
    : final_(std::move(final_path)), temp_(temp_name_for(final_)) {}

AtomicFile::AtomicFile(std::filesystem::path final_path, const std::filesystem::path& root)
    : final_(std::move(final_path)) {
  const std::filesystem::path relative = final_.lexically_relative(root);
  require_input(!relative.empty() && *relative.begin() != "..",
                final_.string() + ": not inside the output folder " + root.string());
  dir_.emplace(root, relative.parent_path(), final_);
  name_ = relative.filename().string();
  temp_name_ = temp_name_for(name_).string();
  dir_->refuse_link(name_, final_);
  temp_fd_ = UniqueFd(::openat(dir_->fd(), temp_name_.c_str(),
                               O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666));
  if (temp_fd_.get() < 0)
    throw InputError("cannot create " + final_.string() + ": " + std::strerror(errno));
  temp_ = "/proc/self/fd/" + std::to_string(temp_fd_.get());
}

AtomicFile::~AtomicFile() {
  if (!done_) discard();
}

void AtomicFile::commit() {
  std::error_code ec;
  if (dir_) {
    // rename(2) replaces a link made at the final name since the check, never its target.
    if (::renameat(dir_->fd(), temp_name_.c_str(), dir_->fd(), name_.c_str()) != 0)
      ec.assign(errno, std::generic_category());
  } else {
    std::filesystem::rename(temp_, final_, ec);
  }
  if (ec) {
    discard();
    throw RuntimeError("cannot move " + temp_.string() + " to " + final_.string() + ": " +
                       ec.message());
  }
  temp_fd_ = UniqueFd();
  done_ = true;
}

void AtomicFile::discard() noexcept {
  if (dir_) {
    if (!done_) ::unlinkat(dir_->fd(), temp_name_.c_str(), 0);
    temp_fd_ = UniqueFd();
  } else {
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
  }
  done_ = true;
}

AtomicFile make_atomic_file(const std::filesystem::path& path, const OutputRoot& root) {
  if (root.empty()) return AtomicFile(path);
  return AtomicFile(path, root);
}

void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write,
                           const std::string& where) {
  const std::string prefix = where.empty() ? "" : where + ": ";
  AtomicFile file(path);
  std::ofstream out(file.temp_path(), std::ios::binary);
  if (!out)
    throw InputError(prefix + "cannot create " + path.string() +
                     " (does its folder exist and is it writable?)");
  write(out);
  out.close();
  if (!out) throw RuntimeError(prefix + "cannot write " + path.string());
  file.commit();
}

void write_bytes_atomically(const std::filesystem::path& path, std::string_view bytes,
                            const OutputRoot& root) {
  AtomicFile file = make_atomic_file(path, root);
  std::ofstream out(file.temp_path(), std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();  // a full disk shows here at the latest
  if (!out) throw RuntimeError("cannot write " + path.string() + ": " + std::strerror(errno));
  file.commit();
}

}  // namespace toptrace
