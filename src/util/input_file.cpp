#include "util/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>

#include "util/confined_dir.hpp"
#include "util/error.hpp"

namespace toptrace {
namespace {

std::string input_file_kind_name(mode_t mode) {
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a file";
}

std::string not_regular_text(mode_t mode) {
  return " (not a regular file: " + input_file_kind_name(mode) + ")";
}

}  // namespace

std::optional<std::string> non_regular_file_kind(const std::filesystem::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 || S_ISREG(st.st_mode)) return std::nullopt;
  return input_file_kind_name(st.st_mode);
}

void require_regular_input_file(const std::filesystem::path& path, std::string_view what) {
  if (const auto kind = non_regular_file_kind(path))
    throw InputError(path.string() + ": cannot read the " + std::string(what) +
                     " (not a regular file: " + *kind + ")");
}

std::string read_input_fd(int fd, std::size_t max_bytes, const std::string& head) {
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw InputError(head + " (" + std::strerror(errno) + ")");
  if (!S_ISREG(st.st_mode)) throw InputError(head + not_regular_text(st.st_mode));
  if (static_cast<std::uint64_t>(st.st_size) > max_bytes)
    throw InputError(head + ": it holds " + std::to_string(st.st_size) +
                     " bytes, expected at most " + std::to_string(max_bytes));
  // st_size is a hint (a file in /proc says 0, a growing file more later): read to the end, or
  // to one byte past the limit.
  std::string bytes(static_cast<std::size_t>(st.st_size) + 1, '\0');
  std::size_t got = 0;
  for (;;) {
    if (got == bytes.size()) {
      if (bytes.size() > max_bytes) break;
      bytes.resize(std::min(max_bytes + 1, std::max<std::size_t>(bytes.size() * 2, 4096)));
    }
    const ssize_t n = ::read(fd, bytes.data() + got, bytes.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(head + ": " + std::strerror(errno));
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  if (got > max_bytes)
    throw InputError(head + ": it holds more than " + std::to_string(max_bytes) +
                     " bytes, expected at most " + std::to_string(max_bytes));
  bytes.resize(got);
  return bytes;
}

std::string read_input_file(const std::filesystem::path& path, std::size_t max_bytes,
                            std::string_view what) {
  const std::string head = path.string() + ": cannot read the " + std::string(what);
  const UniqueFd fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY));
  if (fd.get() < 0) {
    const int error = errno;
    struct stat st {};  // a socket (ENXIO) or the like: say what it is
    if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
      throw InputError(head + not_regular_text(st.st_mode));
    throw InputError(head + " (" + std::strerror(error) + ")");
  }
  return read_input_fd(fd.get(), max_bytes, head);
}

}  // namespace toptrace
