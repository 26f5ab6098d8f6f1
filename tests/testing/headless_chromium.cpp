#include "headless_chromium.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <vector>

#include "util/confined_dir.hpp"

extern char** environ;

namespace toptrace::testing {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using Clock = std::chrono::steady_clock;

// A pipe whose ends sit at fd 10 or above, close-on-exec, so that spawning can dup2 them onto
// 3 and 4 (the descriptors --remote-debugging-pipe reads and writes) without a collision.
std::pair<UniqueFd, UniqueFd> high_pipe() {
  int ends[2];
  if (pipe2(ends, O_CLOEXEC) != 0) throw std::runtime_error("pipe2 failed");
  const UniqueFd low_read(ends[0]), low_write(ends[1]);
  UniqueFd read_end(fcntl(low_read.get(), F_DUPFD_CLOEXEC, 10));
  UniqueFd write_end(fcntl(low_write.get(), F_DUPFD_CLOEXEC, 10));
  if (read_end.get() < 0 || write_end.get() < 0)
    throw std::runtime_error("fcntl(F_DUPFD_CLOEXEC) failed for the browser's pipe");
  return {std::move(read_end), std::move(write_end)};
}

// The browser, in a process group of its own: killed with all its helpers unless it closed.
class Browser {
 public:
  Browser(const std::string& binary, const fs::path& profile,
          const std::vector<std::string>& extra_args) {
    auto [command_read, command_write] = high_pipe();
    auto [reply_read, reply_write] = high_pipe();
    std::vector<std::string> args = {binary,
                                     "--headless",
                                     "--no-sandbox",
                                     "--disable-gpu",
                                     "--disable-quic",
                                     "--no-first-run",
                                     "--disable-background-networking",
                                     "--disable-component-update",
                                     "--disable-sync",
                                     "--autoplay-policy=no-user-gesture-required",
                                     "--allow-file-access-from-files",
                                     "--remote-debugging-pipe",
                                     "--user-data-dir=" + profile.string()};
    args.insert(args.end(), extra_args.begin(), extra_args.end());
    args.push_back("about:blank");
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, command_read.get(), 3);
    posix_spawn_file_actions_adddup2(&actions, reply_write.get(), 4);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attributes, 0);
    const int spawned =
        posix_spawn(&pid_, binary.c_str(), &actions, &attributes, argv.data(), environ);
    posix_spawnattr_destroy(&attributes);
    posix_spawn_file_actions_destroy(&actions);
    if (spawned != 0) throw std::runtime_error("could not start " + binary);
    to_browser_ = std::move(command_write);
    from_browser_ = std::move(reply_read);
  }
  Browser(const Browser&) = delete;
  Browser& operator=(const Browser&) = delete;
  ~Browser() {
    if (!closed_) send({{"id", 0}, {"method", "Browser.close"}});
    for (int waited = 0; waited < 50; ++waited) {  // 5 s for a clean exit
      if (waitpid(pid_, nullptr, WNOHANG) == pid_) {
        kill(-pid_, SIGKILL);  // helpers it left, if any
        return;
      }
      usleep(100'000);
    }
    kill(-pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }

  // Sends a command; SIGPIPE is blocked by the caller, so a dead browser is an error here.
  bool send(const json& message) {
    const std::string text = message.dump() + '\0';
    for (std::size_t done = 0; done < text.size();) {
      const ssize_t n = write(to_browser_.get(), text.data() + done, text.size() - done);
      if (n <= 0) return false;
      done += static_cast<std::size_t>(n);
    }
    return true;
  }

  // The next message (NUL-terminated JSON), or none once `deadline` passed or the browser quit.
  std::optional<json> receive(Clock::time_point deadline) {
    for (;;) {
      if (const auto end = buffer_.find('\0'); end != std::string::npos) {
        json message = json::parse(buffer_.substr(0, end), nullptr, false);
        buffer_.erase(0, end + 1);
        return message;
      }
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
      if (left <= 0) return std::nullopt;
      pollfd readable{from_browser_.get(), POLLIN, 0};
      if (poll(&readable, 1, static_cast<int>(left)) <= 0) continue;
      char chunk[65536];
      const ssize_t n = read(from_browser_.get(), chunk, sizeof chunk);
      if (n <= 0) return std::nullopt;
      buffer_.append(chunk, static_cast<std::size_t>(n));
    }
  }

  // Sends command `id` and waits for its reply; the page's error reports on the way are kept.
  std::optional<json> call(json command, int id, Clock::time_point deadline) {
    command["id"] = id;
    if (!send(command)) return std::nullopt;
    while (auto message = receive(deadline)) {
      if (message->value("id", -1) == id) return message;
      note(*message);
    }
    return std::nullopt;
  }

  // Keeps what an event says went wrong in the page (console.error, an uncaught exception, an
  // error in the browser's log).
  void note(const json& event) {
    const std::string method = event.value("method", "");
    const json params = event.value("params", json::object());
    if (method == "Runtime.consoleAPICalled" && params.value("type", "") == "error") {
      std::string text = "console.error:";
      for (const json& a : params.value("args", json::array()))
        text += " " + (a.contains("value") ? a["value"].dump() : a.value("description", "?"));
      errors_.push_back(text);
    } else if (method == "Runtime.exceptionThrown") {
      const json d = params.value("exceptionDetails", json::object());
      errors_.push_back("exception: " +
                        d.value("exception", json::object())
                            .value("description", d.value("text", std::string("?"))));
    } else if (method == "Log.entryAdded") {
      const json entry = params.value("entry", json::object());
      if (entry.value("level", "") == "error")
        errors_.push_back("log: " + entry.value("text", std::string("?")) + " " +
                          entry.value("url", std::string("")));
    }
  }
  std::vector<std::string> take_errors() { return std::move(errors_); }

  void mark_closed() { closed_ = true; }

 private:
  pid_t pid_ = -1;
  UniqueFd to_browser_, from_browser_;
  std::string buffer_;
  std::vector<std::string> errors_;
  bool closed_ = false;
};

// Blocks SIGPIPE on this thread while the browser is talked to, and drops one left pending.
class SigpipeBlocked {
 public:
  SigpipeBlocked() {
    sigemptyset(&pipe_);
    sigaddset(&pipe_, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &pipe_, &previous_);
  }
  SigpipeBlocked(const SigpipeBlocked&) = delete;
  SigpipeBlocked& operator=(const SigpipeBlocked&) = delete;
  ~SigpipeBlocked() {
    const timespec now{0, 0};
    while (sigtimedwait(&pipe_, nullptr, &now) == SIGPIPE) {
    }
    pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
  }

 private:
  sigset_t pipe_, previous_;
};

std::string describe_failure(const json& reply) {
  if (reply.contains("error")) return reply["error"].dump();
  const json result = reply.value("result", json::object());
  if (result.contains("exceptionDetails")) {
    const json details = result["exceptionDetails"];
    return "the page threw: " + details.value("exception", json::object())
                                    .value("description", details.value("text", std::string("?")));
  }
  return "the probe gave no string: " + reply.dump();
}

}  // namespace

std::string chromium_binary() {
  for (const char* path : {"/usr/bin/chromium", "/usr/bin/chromium-browser"})
    if (fs::exists(path)) return path;
  return "";
}

ProbeResult probe_page(const std::string& browser, const fs::path& page, const fs::path& profile,
                       const std::string& expression, int timeout_s,
                       const std::vector<std::string>& extra_args) {
  const SigpipeBlocked no_sigpipe;
  const auto deadline = Clock::now() + std::chrono::seconds(timeout_s);
  ProbeResult out;
  Browser chromium(browser, profile, extra_args);
  const auto created = chromium.call(
      {{"method", "Target.createTarget"}, {"params", {{"url", "about:blank"}}}}, 1, deadline);
  if (!created || !created->contains("result")) {
    out.error = "the browser did not open a page" + (created ? ": " + created->dump() : "");
    return out;
  }
  const auto attached = chromium.call(
      {{"method", "Target.attachToTarget"},
       {"params", {{"targetId", (*created)["result"]["targetId"]}, {"flatten", true}}}},
      2, deadline);
  if (!attached || !attached->contains("result")) {
    out.error = "could not attach to the page";
    return out;
  }
  const json session = (*attached)["result"]["sessionId"];
  chromium.call({{"method", "Page.enable"}, {"sessionId", session}}, 3, deadline);
  chromium.call({{"method", "Runtime.enable"}, {"sessionId", session}}, 7, deadline);
  chromium.call({{"method", "Log.enable"}, {"sessionId", session}}, 8, deadline);
  if (!chromium.send({{"id", 4},
                      {"method", "Page.navigate"},
                      {"sessionId", session},
                      {"params", {{"url", "file://" + fs::absolute(page).string()}}}})) {
    out.error = "the browser quit";
    return out;
  }
  bool loaded = false;
  while (!loaded) {
    const auto message = chromium.receive(deadline);
    if (!message) {
      out.error = "the page did not load within " + std::to_string(timeout_s) + " s";
      return out;
    }
    loaded = message->value("method", "") == "Page.loadEventFired";
    chromium.note(*message);
  }
  const auto reply = chromium.call(
      {{"method", "Runtime.evaluate"},
       {"sessionId", session},
       {"params", {{"expression", expression}, {"awaitPromise", true}, {"returnByValue", true}}}},
      5, deadline);
  if (!reply) {
    out.error = "the probe did not finish within " + std::to_string(timeout_s) + " s";
    return out;
  }
  const json& value = (*reply)["result"]["result"];
  if (!reply->contains("error") && !(*reply)["result"].contains("exceptionDetails") &&
      value.value("type", "") == "string") {
    out.ok = true;
    out.value = value["value"];
  } else {
    out.error = describe_failure(*reply);
  }
  out.console_errors = chromium.take_errors();
  if (chromium.send({{"id", 6}, {"method", "Browser.close"}})) chromium.mark_closed();
  return out;
}

}  // namespace toptrace::testing
