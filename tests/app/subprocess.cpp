#include "subprocess.hpp"

#include <sys/wait.h>

#include <cstdlib>

namespace toptrace::app::testing {

RunResult run_toptrace(const std::string& args, const std::string& stdout_to) {
  const TempDir dir("run");
  const std::filesystem::path out =
      stdout_to.empty() ? dir.path() / "stdout" : std::filesystem::path(stdout_to);
  const std::filesystem::path err = dir.path() / "stderr";
  const std::string command = std::string("'") + TOPTRACE_BIN + "' " + args + " >'" + out.string() +
                              "' 2>'" + err.string() + "'";
  const int status = std::system(command.c_str());
  RunResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (stdout_to.empty()) r.out = read_file(out);
  r.err = read_file(err);
  return r;
}

}  // namespace toptrace::app::testing
