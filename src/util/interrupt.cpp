#include "util/interrupt.hpp"

#include <signal.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <string>

#include "util/error.hpp"

namespace toptrace {
namespace {

// The process-wide flag (see the header): the signal number, or 0.
std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free,
              "the handler may only touch lock-free atomics");

constexpr int kSignals[2] = {SIGINT, SIGTERM};

// Only an atomic store: the one thing a handler may safely do here. A second signal changes
// nothing (the flag keeps the first): every long loop polls the flag within a second, and the
// command then unwinds normally, which removes its temporary files (see the header for why the
// handler does not terminate the process on a second signal any more).
extern "C" void on_interrupt(int signal_number) {
  int expected = 0;
  g_signal.compare_exchange_strong(expected, signal_number);
}

}  // namespace

struct InterruptGuard::Saved {
  struct sigaction previous[2];
};

InterruptGuard::InterruptGuard() : saved_(std::make_unique<Saved>()) {
  struct sigaction current {};
  ::sigaction(SIGINT, nullptr, &current);
  // An outer guard's signal stays seen (a figure set's video must not forget it); the outermost
  // guard starts clean.
  if (current.sa_handler != on_interrupt) g_signal.store(0);
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // a write() in progress continues instead of failing with EINTR
  for (int i = 0; i < 2; ++i) {
    if (::sigaction(kSignals[i], &action, &saved_->previous[i]) != 0) {
      const std::string why = std::strerror(errno);
      for (int j = 0; j < i; ++j) ::sigaction(kSignals[j], &saved_->previous[j], nullptr);
      throw RuntimeError("cannot install the interrupt handler: " + why);
    }
  }
}

InterruptGuard::~InterruptGuard() {
  for (int i = 0; i < 2; ++i) ::sigaction(kSignals[i], &saved_->previous[i], nullptr);
  // The outermost guard's signal ends with it: code that runs later without a guard (the next
  // command in a test process) must not find a stale flag.
  if (saved_->previous[0].sa_handler != on_interrupt) g_signal.store(0);
}

void ignore_interrupts_until_exit() noexcept {
  struct sigaction action {};
  action.sa_handler = SIG_IGN;
  sigemptyset(&action.sa_mask);
  for (const int signal_number : kSignals) ::sigaction(signal_number, &action, nullptr);
}

bool interrupted() noexcept {
  return g_signal.load() != 0;
}

int interrupt_signal() noexcept {
  return g_signal.load();
}

const char* interrupt_signal_name() noexcept {
  switch (g_signal.load()) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    default:
      return "";
  }
}

void throw_if_interrupted(const std::string& what) {
  if (interrupted())
    throw Interrupted(std::string("interrupted by ") + interrupt_signal_name() + "; " + what);
}

}  // namespace toptrace
