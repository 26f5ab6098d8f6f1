#pragma once
// SIGINT/SIGTERM during long renders: the first signal only raises a flag, which the frame
// loop polls so it can finish the MP4 with the frames so far; a second signal restores the
// default action and re-raises it (terminates at once, possibly leaving a temporary file).
//
// The flag is the one piece of process-wide mutable state in toptrace: a signal handler
// cannot reach anything else. It is a lock-free std::atomic<int>, set only by the handler
// and cleared when the outermost guard is installed.
#include <memory>
#include <string>

namespace toptrace {

// Installs the handlers for its lifetime and restores the previous ones when destroyed.
// Guards nest (the inner one restores the outer one's handlers, and keeps a signal the outer one
// saw). Not for use from several
// threads at once: create it on the main thread around the frame loop.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  struct Saved;  // the previous struct sigaction for each signal
  std::unique_ptr<Saved> saved_;
};

// True once SIGINT or SIGTERM arrived while a guard is installed (cleared when the outermost
// guard goes).
bool interrupted() noexcept;
// The signal that set the flag (SIGINT = 2, SIGTERM = 15), 0 if none.
int interrupt_signal() noexcept;
// "SIGINT", "SIGTERM" or "" for messages.
const char* interrupt_signal_name() noexcept;

// Throws Interrupted("interrupted by SIGTERM; " + what) once a signal arrived: for the loops of
// commands whose result is whole or absent (a library, a report, a segment, a joined video).
// `what` says what was kept, e.g. "nothing was written to lib.json".
void throw_if_interrupted(const std::string& what);

}  // namespace toptrace
