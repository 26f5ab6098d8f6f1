#include "subprocess.hpp"

#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstdlib>

extern char** environ;

namespace toptrace::app::testing {

RunResult run_toptrace(const std::string& args, const std::string& stdout_to) {
  const TempDir dir("run");
  const std::filesystem::path out =
      stdout_to.empty() ? dir.path() / "stdout" : std::filesystem::path(stdout_to);
  const std::filesystem::path err = dir.path() / "stderr";
  const std::string command = std::string("'") + TOPTRACE_BIN + "' " + args + " >'" + out.string() +
                              "' 2>'" + err.string() + "'";
  // sh -c, as std::system, but reaped by wait4 for the peak memory of the run.
  const char* argv[] = {"/bin/sh", "-c", command.c_str(), nullptr};
  pid_t pid = 0;
  RunResult r;
  if (posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ) != 0)
    return r;
  int status = 0;
  rusage usage{};
  while (wait4(pid, &status, 0, &usage) < 0)
    if (errno != EINTR) return r;
  r.peak_kib = usage.ru_maxrss;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (stdout_to.empty()) r.out = read_file(out);
  r.err = read_file(err);
  return r;
}

}  // namespace toptrace::app::testing
