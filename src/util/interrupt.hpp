#pragma once
// SIGINT/SIGTERM: a signal only raises a flag. Every long loop polls it often enough that any
// command stops within about a second (the integrators every kInterruptPollSteps steps, the
// frame loops each frame, the figure set between figures and inside each one's integration and
// drawing, the sweep between jobs): a plain animation finishes its MP4 with the frames so far,
// everything else throws Interrupted (exit code 130) and unwinds, and unwinding removes every
// temporary file (AtomicFile's destructor), so nothing half-written is ever left.
//
// A second (third, ...) signal does the same as the first: nothing more. It used to restore the
// default action and re-raise, which killed the process at once and left `out.csv.tmp-PID-0`
// behind: a handler cannot remove the temporary files itself, since it may only call
// async-signal-safe functions (unlink(2) is one, but the list of temporary paths lives in
// AtomicFile objects that the handler could only read through shared mutable state, racing the
// thread that creates and renames them). Since every loop now stops within a second, a second
// signal has nothing left to hurry; a process that is really stuck (blocked in the kernel on a
// FIFO or a dead NFS server) still stops with SIGKILL or SIGQUIT, whose default actions remain.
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

// How many steps an integrator takes between two looks at the flag (physics/integrator.cpp):
// one step costs microseconds (a Bulirsch–Stoer step of (hb8, hb9) at most ~100 right-hand
// sides), so 64 steps are well below a millisecond, and the load of a lock-free atomic is free
// beside them.
inline constexpr int kInterruptPollSteps = 64;
// "SIGINT", "SIGTERM" or "" for messages.
const char* interrupt_signal_name() noexcept;

// SIGINT and SIGTERM ignored from now on: for a process that was interrupted and is on its way
// out (exit 130), so that a signal sent after the guard is gone, while the process exits, does
// not turn the exit 130 into a death by that signal.
void ignore_interrupts_until_exit() noexcept;

// Throws Interrupted("interrupted by SIGTERM; " + what) once a signal arrived: for the loops of
// commands whose result is whole or absent (a library, a report, a segment, a joined video).
// `what` says what was kept, e.g. "nothing was written to lib.json".
void throw_if_interrupted(const std::string& what);

}  // namespace toptrace
