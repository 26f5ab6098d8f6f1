// LD_PRELOAD shim for the fault-injection tests (write_faults_test.cpp): the n-th write
// (TOPTRACE_FAULT_AT) to a file under TOPTRACE_FAULT_DIR fails with TOPTRACE_FAULT_ERRNO (ENOSPC,
// EIO), as a full or failing disk makes it fail; with TOPTRACE_FAULT_ONCE=1 only that one, else
// every later write there too (a full disk stays full). With TOPTRACE_FAULT_SIGNAL=TERM (or INT)
// the n-th write raises that signal instead and goes on: the command must stop there with every
// final path whole (interrupt_faults in write_faults_test.cpp).
// Writes elsewhere (stderr, Mesa's shader cache) pass. At exit the number of writes it saw under
// the folder goes to TOPTRACE_FAULT_COUNT_FILE, so a test learns how many writes a command makes.
//
// Covers what reaches the file system through the C library's write family: write(), writev(),
// pwrite() and pwritev() (libavformat's file protocol, libstdc++'s file streams and toptrace's
// own writer all use them); stdio's internal writes do not pass through the PLT, and toptrace
// writes no file through stdio.
#include <dlfcn.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/uio.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

std::atomic<long> g_writes{0};  // writes seen under the folder (a test shim: one process each)

long fail_at() {
  static const long n = [] {
    const char* v = std::getenv("TOPTRACE_FAULT_AT");
    return v ? std::atol(v) : 0;
  }();
  return n;
}

int fault_errno() {
  static const int e = [] {
    const char* v = std::getenv("TOPTRACE_FAULT_ERRNO");
    return v && std::strcmp(v, "EIO") == 0 ? EIO : ENOSPC;
  }();
  return e;
}

// Whether `fd` is a regular file under TOPTRACE_FAULT_DIR (its path as the kernel names it).
bool watched(int fd) {
  static const std::string dir = [] {
    const char* v = std::getenv("TOPTRACE_FAULT_DIR");
    return std::string(v ? v : "");
  }();
  if (dir.empty()) return false;
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) return false;
  char link[64];
  std::snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
  char path[4096];
  const ssize_t n = ::readlink(link, path, sizeof path - 1);
  if (n <= 0) return false;
  return std::string(path, static_cast<std::size_t>(n)).rfind(dir, 0) == 0;
}

int fault_signal() {
  static const int s = [] {
    const char* v = std::getenv("TOPTRACE_FAULT_SIGNAL");
    if (!v) return 0;
    return std::strcmp(v, "INT") == 0 ? SIGINT : SIGTERM;
  }();
  return s;
}

// True when this write must fail (and errno is set).
bool fails(int fd) {
  if (!watched(fd)) return false;
  static const bool once = std::getenv("TOPTRACE_FAULT_ONCE") != nullptr;
  const long k = ++g_writes;
  if (fault_signal() != 0) {
    if (k == fail_at()) ::raise(fault_signal());  // the handler sets toptrace's flag
    return false;
  }
  if (fail_at() > 0 && (once ? k == fail_at() : k >= fail_at())) {
    errno = fault_errno();
    return true;
  }
  return false;
}

template <typename F>
F real(const char* name) {
  return reinterpret_cast<F>(::dlsym(RTLD_NEXT, name));
}

struct CountAtExit {
  ~CountAtExit() {
    const char* file = std::getenv("TOPTRACE_FAULT_COUNT_FILE");
    if (!file) return;
    const int fd = static_cast<int>(
        ::syscall(SYS_openat, AT_FDCWD, file, O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644));
    if (fd < 0) return;
    const std::string line = std::to_string(g_writes.load()) + "\n";
    ::syscall(SYS_write, fd, line.data(), line.size());
    ::syscall(SYS_close, fd);
  }
} count_at_exit;

}  // namespace

extern "C" {

ssize_t write(int fd, const void* data, size_t size) {
  if (fails(fd)) return -1;
  static const auto next = real<ssize_t (*)(int, const void*, size_t)>("write");
  return next(fd, data, size);
}

ssize_t writev(int fd, const struct iovec* iov, int count) {
  if (fails(fd)) return -1;
  static const auto next = real<ssize_t (*)(int, const struct iovec*, int)>("writev");
  return next(fd, iov, count);
}

ssize_t pwrite(int fd, const void* data, size_t size, off_t offset) {
  if (fails(fd)) return -1;
  static const auto next = real<ssize_t (*)(int, const void*, size_t, off_t)>("pwrite");
  return next(fd, data, size, offset);
}

ssize_t pwrite64(int fd, const void* data, size_t size, off64_t offset) {
  if (fails(fd)) return -1;
  static const auto next = real<ssize_t (*)(int, const void*, size_t, off64_t)>("pwrite64");
  return next(fd, data, size, offset);
}

ssize_t pwritev(int fd, const struct iovec* iov, int count, off_t offset) {
  if (fails(fd)) return -1;
  static const auto next = real<ssize_t (*)(int, const struct iovec*, int, off_t)>("pwritev");
  return next(fd, iov, count, offset);
}

}  // extern "C"
