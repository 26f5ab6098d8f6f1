#include "local_slurm.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <pwd.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <random>
#include <thread>

namespace toptrace::app::testing {
namespace {

namespace fs = std::filesystem;
using toptrace::testing::shell_quoted;

// The daemons live in /usr/sbin, which a test's PATH may lack.
std::string find_program(const std::string& name) {
  for (const char* dir :
       {"/usr/sbin", "/usr/bin", "/sbin", "/bin", "/usr/local/sbin", "/usr/local/bin"})
    if (::access((fs::path(dir) / name).c_str(), X_OK) == 0) return (fs::path(dir) / name).string();
  return "";
}

// A TCP port on 127.0.0.1 free at this moment (the kernel's pick).
int free_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  int port = 0;
  if (fd >= 0 && ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) == 0)
    port = ntohs(a.sin_port);
  if (fd >= 0) ::close(fd);
  return port;
}

std::string short_hostname() {
  char name[256] = {};
  ::gethostname(name, sizeof name - 1);
  const std::string s = name;
  return s.substr(0, s.find('.'));
}

std::string user_name() {
  const passwd* pw = ::getpwuid(::getuid());
  return pw ? pw->pw_name : "root";
}

// True while `pid` is a live process (a zombie left to an init that does not reap counts as gone).
bool alive(pid_t pid) {
  if (::kill(pid, 0) != 0) return false;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string pid_field, comm, state;
  stat >> pid_field >> comm >> state;
  return state != "Z";
}

}  // namespace

LocalSlurm::LocalSlurm() {
  if (!start() && why_.empty()) why_ = "Slurm did not start";
}

bool LocalSlurm::start() {
  const std::string munged = find_program("munged"), slurmctld = find_program("slurmctld"),
                    slurmd = find_program("slurmd");
  for (const auto& [program, path] : {std::pair{"munged", munged},
                                      {"slurmctld", slurmctld},
                                      {"slurmd", slurmd},
                                      {"sbatch", find_program("sbatch")}})
    if (path.empty()) {
      why_ = std::string(program) +
             " is not installed (Debian: slurmctld slurmd slurm-client munge; "
             "scripts/install-deps.sh cluster-test installs them)";
      return false;
    }
  const fs::path d = dir_.path();
  for (const char* sub : {"munge", "spool/ctld", "spool/d", "log"}) fs::create_directories(d / sub);

  // munged: a fresh key, its socket in the folder.
  {
    std::random_device rd;
    std::string key(1024, '\0');
    for (char& c : key) c = static_cast<char>(rd());
    std::ofstream(d / "munge" / "munge.key", std::ios::binary) << key;
    fs::permissions(d / "munge" / "munge.key", fs::perms::owner_read | fs::perms::owner_write);
  }
  const fs::path socket = d / "munge" / "munge.sock";
  pid_files_.push_back(d / "munged.pid");
  const std::string munge_cmd = shell_quoted(munged) + " --force --socket=" + shell_quoted(socket) +
                                " --key-file=" + shell_quoted(d / "munge" / "munge.key") +
                                " --log-file=" + shell_quoted(d / "log" / "munged.log") +
                                " --pid-file=" + shell_quoted(pid_files_.back()) +
                                " --seed-file=" + shell_quoted(d / "munge" / "seed") + " >" +
                                shell_quoted(d / "log" / "munged.out") + " 2>&1";
  if (std::system(munge_cmd.c_str()) != 0) {
    why_ = "munged did not start: " + log_tail("munged.out") + log_tail("munged.log");
    return false;
  }

  // slurm.conf: one node, this machine's CPUs, ports of its own.
  const std::string host = short_hostname(), user = user_name();
  const int ctld_port = free_port(), slurmd_port = free_port();
  conf_ = d / "slurm.conf";
  std::ofstream conf(conf_);
  conf << "ClusterName=toptrace-test\n"
       << "SlurmctldHost=" << host << "(127.0.0.1)\n"
       << "SlurmctldPort=" << ctld_port << "\nSlurmdPort=" << slurmd_port << "\n"
       << "AuthType=auth/munge\nAuthInfo=socket=" << socket.string() << "\n"
       << "CredType=cred/munge\n"
       << "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\n"
       << "SchedulerType=sched/builtin\nSelectType=select/cons_tres\n"
       << "SelectTypeParameters=CR_Core\n"
       << "SlurmUser=" << user << "\nSlurmdUser=" << user << "\n"
       << "StateSaveLocation=" << (d / "spool" / "ctld").string() << "\n"
       << "SlurmdSpoolDir=" << (d / "spool" / "d").string() << "\n"
       << "SlurmctldPidFile=" << (d / "slurmctld.pid").string() << "\n"
       << "SlurmdPidFile=" << (d / "slurmd.pid").string() << "\n"
       << "SlurmctldLogFile=" << (d / "log" / "slurmctld.log").string() << "\n"
       << "SlurmdLogFile=" << (d / "log" / "slurmd.log").string() << "\n"
       << "ReturnToService=2\nMpiDefault=none\nJobCompType=jobcomp/none\n"
       << "AccountingStorageType=accounting_storage/none\n"
       << "NodeName=" << host << " NodeAddr=127.0.0.1 CPUs=" << std::thread::hardware_concurrency()
       << " State=UNKNOWN\n"
       << "PartitionName=debug Nodes=" << host << " Default=YES MaxTime=INFINITE State=UP\n";
  conf.close();

  for (const auto& [program, name] : {std::pair{slurmctld, "slurmctld"}, {slurmd, "slurmd"}}) {
    pid_files_.push_back(d / (std::string(name) + ".pid"));
    const std::string cmd = "SLURM_CONF=" + shell_quoted(conf_) + " " + shell_quoted(program) +
                            " -f " + shell_quoted(conf_) + " >" +
                            shell_quoted(d / "log" / (std::string(name) + ".out")) + " 2>&1";
    if (std::system(cmd.c_str()) != 0) {
      why_ = std::string(name) + " did not start: " + log_tail(std::string(name) + ".out") +
             log_tail(std::string(name) + ".log");
      return false;
    }
  }
  if (!wait_until_idle(60)) {
    why_ = "the node did not come up idle within 60 s: " + log_tail("slurmctld.log") +
           log_tail("slurmd.log");
    return false;
  }
  return true;
}

bool LocalSlurm::wait_until_idle(double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  std::string out;
  while (std::chrono::steady_clock::now() < end) {
    if (client("sinfo -h -o %t", out) == 0 && out.find("idle") != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  return false;
}

int LocalSlurm::client(const std::string& command_line, std::string& output) const {
  // Exported, so every command of a list sees this cluster; the output of all of them.
  const std::string cmd =
      "export SLURM_CONF=" + shell_quoted(conf_) + "; { " + command_line + "\n} 2>&1";
  output.clear();
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) return -1;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;)
    output.append(buffer, n);
  const int status = ::pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string LocalSlurm::log_tail(const std::string& name) const {
  const std::string text = toptrace::testing::read_file(dir_.path() / "log" / name);
  if (text.empty()) return "";
  return "\n--- " + name + " ---\n" + text.substr(text.size() > 1500 ? text.size() - 1500 : 0);
}

LocalSlurm::~LocalSlurm() {
  // Newest first: slurmd, slurmctld, munged. SIGTERM, then SIGKILL after 10 s.
  for (auto it = pid_files_.rbegin(); it != pid_files_.rend(); ++it) {
    std::ifstream in(*it);
    pid_t pid = 0;
    if (!(in >> pid) || pid <= 1) continue;
    ::kill(pid, SIGTERM);
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (alive(pid) && std::chrono::steady_clock::now() < end)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (alive(pid)) ::kill(pid, SIGKILL);
  }
}

}  // namespace toptrace::app::testing
