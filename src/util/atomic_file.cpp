#include "util/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <ostream>
#include <streambuf>
#include <string>
#include <vector>

#include "util/error.hpp"
#include "util/relative_path.hpp"

namespace toptrace {
namespace {

// What a temporary name appends: ".tmp-<pid>-<n>" (pid and counter each at most 10 digits).
constexpr std::size_t kTempSuffixBytes = 26;

std::string temp_name_for(const std::string& name) {
  // A per-process counter keeps names unique across threads; the pid across processes. The
  // name is shortened (at a byte that starts a UTF-8 character) so the temporary name fits
  // where the final one does.
  static std::atomic<unsigned> counter{0};
  std::size_t keep = std::min(name.size(), kMaxNameBytes - kTempSuffixBytes);
  while (keep > 0 && keep < name.size() && (static_cast<unsigned char>(name[keep]) & 0xC0) == 0x80)
    --keep;
  return name.substr(0, keep) + ".tmp-" + std::to_string(::getpid()) + "-" +
         std::to_string(counter++);
}

bool is_folder(int dir, const std::string& name) {
  struct stat st {};
  return ::fstatat(dir, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0 && S_ISDIR(st.st_mode);
}

bool exists(int dir, const std::string& name) {
  struct stat st {};
  return ::fstatat(dir, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0;
}

}  // namespace

AtomicFile::AtomicFile(std::filesystem::path final_path) : final_(std::move(final_path)) {
  name_ = final_.filename().string();
  require_input(!name_.empty() && name_ != "." && name_ != "..",
                final_.string() + ": expected a file name, found a folder");
  // Refused before any work, not at the rename after it (the temporary name is shortened).
  require_input(name_.size() <= kMaxNameBytes,
                final_.string() + ": a file name of " + std::to_string(name_.size()) +
                    " bytes, expected at most " + std::to_string(kMaxNameBytes));
  const std::filesystem::path parent = final_.parent_path();
  const std::string folder = parent.empty() ? "." : parent.string();
  temp_dir_ = UniqueFd(::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (temp_dir_.get() < 0)
    throw InputError("cannot create " + final_.string() + ": its folder " + folder + ": " +
                     std::strerror(errno));
  create_temp();
}

AtomicFile::AtomicFile(std::filesystem::path final_path, const std::filesystem::path& root)
    : final_(std::move(final_path)) {
  const std::filesystem::path relative = final_.lexically_relative(root);
  require_input(!relative.empty() && *relative.begin() != "..",
                final_.string() + ": not inside the output folder " + root.string());
  if (const auto problem = relative_path_problem(relative.string()))
    throw InputError(final_.string() + ": " + *problem);
  name_ = relative.filename().string();
  require_input(!name_.empty() && name_ != ".",
                final_.string() + ": expected a file name, found a folder");
  // The root is the user's: made (links followed) when missing, when writing begins.
  std::error_code ec;
  if (!root.empty() && !std::filesystem::is_directory(root, ec)) {
    std::filesystem::create_directories(root, ec);
    if (ec || !std::filesystem::is_directory(root))
      throw InputError(final_.string() + ": cannot create the output folder " + root.string() +
                       (ec ? ": " + ec.message() : std::string(" (a file of that name exists)")));
  }
  dir_.emplace(root, relative.parent_path(), final_, ConfinedDir::Missing::Stop);
  temp_dir_ = UniqueFd(::dup(dir_->fd()));
  if (temp_dir_.get() < 0)
    throw RuntimeError(final_.string() + ": cannot hold its folder open: " + std::strerror(errno));
  if (dir_->reached()) dir_->refuse_link(name_, final_);
  create_temp();
}

void AtomicFile::create_temp() {
  const bool final_folder_held = !dir_ || dir_->reached();
  if (final_folder_held && is_folder(temp_dir_.get(), name_))
    throw InputError("cannot write " + final_.string() + ": it is a folder");
  temp_name_ = temp_name_for(name_);
  temp_fd_ = UniqueFd(::openat(temp_dir_.get(), temp_name_.c_str(),
                               O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666));
  if (temp_fd_.get() < 0)
    throw InputError("cannot create " + final_.string() + ": " + std::strerror(errno));
  temp_ = "/proc/self/fd/" + std::to_string(temp_fd_.get());
}

AtomicFile::~AtomicFile() {
  if (!done_) discard();
}

void AtomicFile::write(const void* data, std::size_t size) {
  if (done_) throw RuntimeError("cannot write " + final_.string() + ": already committed");
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(temp_fd_.get(), p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = n < 0 ? std::strerror(errno) : "nothing was written";
      discard();
      throw RuntimeError("cannot write " + final_.string() + ": " + why);
    }
    p += n;
    size -= static_cast<std::size_t>(n);
  }
}

void AtomicFile::commit() {
  if (done_) throw RuntimeError("cannot move " + final_.string() + " into place: already done");
  int final_dir = temp_dir_.get();
  try {
    if (dir_) {
      dir_->create_rest();  // each made without following a link: one made since is refused
      final_dir = dir_->fd();
    }
    // rename(2) replaces a link made at the final name since the check, never its target.
    if (is_folder(final_dir, name_))
      throw InputError("cannot write " + final_.string() + ": it is a folder");
  } catch (...) {
    discard();
    throw;
  }
  replaced_ = exists(final_dir, name_);
  if (::renameat(temp_dir_.get(), temp_name_.c_str(), final_dir, name_.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    discard();
    throw RuntimeError("cannot move " + temp_name_ + " to " + final_.string() + ": " + why);
  }
  temp_fd_ = UniqueFd();
  done_ = true;
}

void AtomicFile::discard() noexcept {
  if (!done_ && temp_dir_.get() >= 0 && !temp_name_.empty())
    ::unlinkat(temp_dir_.get(), temp_name_.c_str(), 0);
  temp_fd_ = UniqueFd();
  done_ = true;
}

AtomicFile make_atomic_file(const std::filesystem::path& path, const OutputRoot& root) {
  if (root.empty()) return AtomicFile(path);
  return AtomicFile(path, root);
}

namespace {

// A stream into an AtomicFile, 64 KiB at a time: a large file (10^7 samples) never sits in
// memory whole, and a failed write keeps its reason for the message.
class AtomicFileBuffer : public std::streambuf {
 public:
  explicit AtomicFileBuffer(AtomicFile& file) : file_(file), buffer_(std::size_t{1} << 16) {
    setp(buffer_.data(), buffer_.data() + buffer_.size());
  }
  // The write error, if one happened.
  const std::string& error() const { return error_; }

 protected:
  int_type overflow(int_type c) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  bool drain() {
    if (!error_.empty()) return false;
    try {
      file_.write(pbase(), static_cast<std::size_t>(pptr() - pbase()));
    } catch (const RuntimeError& e) {
      error_ = e.what();
      return false;
    }
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    return true;
  }

  AtomicFile& file_;
  std::vector<char> buffer_;
  std::string error_;
};

void write_through(AtomicFile& file, const std::function<void(std::ostream&)>& write,
                   const std::string& prefix) {
  AtomicFileBuffer buffer(file);
  std::ostream out(&buffer);
  write(out);
  out.flush();
  if (!buffer.error().empty()) throw RuntimeError(prefix + buffer.error());
  if (!out) throw RuntimeError(prefix + "cannot write " + file.final_path().string());
  try {
    file.commit();
  } catch (const RuntimeError& e) {
    throw RuntimeError(prefix + e.what());
  }
}

}  // namespace

void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write,
                           const std::string& where) {
  const std::string prefix = where.empty() ? "" : where + ": ";
  std::optional<AtomicFile> file;
  try {
    file.emplace(path);
  } catch (const InputError& e) {
    throw InputError(prefix + e.what() + " (does its folder exist and is it writable?)");
  }
  write_through(*file, write, prefix);
}

void write_file_atomically(const std::filesystem::path& path, const std::filesystem::path& root,
                           const std::function<void(std::ostream&)>& write) {
  AtomicFile file(path, root);
  write_through(file, write, "");
}

void write_bytes_atomically(const std::filesystem::path& path, std::string_view bytes,
                            const OutputRoot& root) {
  AtomicFile file = make_atomic_file(path, root);
  file.write(bytes);  // the reason of a failure (a full disk) in its message
  file.commit();
}

}  // namespace toptrace
