// InterruptGuard: SIGINT/SIGTERM raised in-process set the flag and nothing else; the previous
// handlers come back when the guard goes.
#include "util/interrupt.hpp"

#include <gtest/gtest.h>
#include <signal.h>

#include <atomic>

#include "util/error.hpp"

namespace toptrace {
namespace {

std::atomic<int> g_previous_handler_calls{0};
extern "C" void count_signal(int) {
  ++g_previous_handler_calls;
}

// Installs count_signal for `signal_number` for the scope of the test.
class CountingHandler {
 public:
  explicit CountingHandler(int signal_number) : signal_(signal_number) {
    struct sigaction action {};
    action.sa_handler = count_signal;
    sigemptyset(&action.sa_mask);
    sigaction(signal_, &action, &saved_);
    g_previous_handler_calls = 0;
  }
  ~CountingHandler() { sigaction(signal_, &saved_, nullptr); }

 private:
  int signal_;
  struct sigaction saved_ {};
};

TEST(InterruptGuard, SigintSetsTheFlagAndTheOldHandlerReturnsAfterwards) {
  CountingHandler previous(SIGINT);
  {
    InterruptGuard guard;
    EXPECT_FALSE(interrupted());
    ::raise(SIGINT);
    EXPECT_TRUE(interrupted());
    EXPECT_EQ(interrupt_signal(), SIGINT);
    EXPECT_STREQ(interrupt_signal_name(), "SIGINT");
    EXPECT_EQ(g_previous_handler_calls, 0);  // the guard's handler ran, not the old one
  }
  // The outermost guard's signal ends with it: what runs later without a guard (the next test,
  // the next command of a process) finds no stale flag. Commands read it while their guard
  // (run_cli's, around the whole command) lives.
  EXPECT_FALSE(interrupted());
  ::raise(SIGINT);
  EXPECT_EQ(g_previous_handler_calls, 1);  // restored
}

TEST(InterruptGuard, SigtermToo) {
  CountingHandler previous(SIGTERM);
  {
    InterruptGuard guard;
    ::raise(SIGTERM);
    EXPECT_TRUE(interrupted());
    EXPECT_STREQ(interrupt_signal_name(), "SIGTERM");
  }
  ::raise(SIGTERM);
  EXPECT_EQ(g_previous_handler_calls, 1);
}

TEST(InterruptGuard, AnInnerGuardKeepsTheSignalForTheOuterOne) {
  CountingHandler previous(SIGINT);
  InterruptGuard outer;
  {
    InterruptGuard inner;
    ::raise(SIGINT);
  }
  EXPECT_TRUE(interrupted());  // the frame loop's guard is gone, the command's is not
  EXPECT_STREQ(interrupt_signal_name(), "SIGINT");
  try {
    throw_if_interrupted("nothing was written to x");
    ADD_FAILURE() << "not thrown";
  } catch (const Interrupted& e) {
    EXPECT_STREQ(e.what(), "interrupted by SIGINT; nothing was written to x");
  }
}

TEST(InterruptGuard, ANewGuardStartsClear) {
  CountingHandler previous(SIGINT);
  {
    InterruptGuard guard;
    ::raise(SIGINT);
  }
  InterruptGuard next;
  EXPECT_FALSE(interrupted());
  EXPECT_EQ(interrupt_signal(), 0);
  EXPECT_STREQ(interrupt_signal_name(), "");
}

// A second signal (a third, ...) only keeps the flag raised: the process lives on to unwind and
// remove its temporary files (it used to re-raise with the default action and die at once,
// leaving out.csv.tmp-PID-0). The first signal is the one named.
TEST(InterruptGuardDeathTest, SecondAndThirdSignalsOnlyKeepTheFlag) {
  EXPECT_EXIT(
      {
        InterruptGuard guard;
        ::raise(SIGINT);
        ::raise(SIGTERM);
        ::raise(SIGINT);
        std::exit(interrupt_signal() == SIGINT ? 42 : 1);
      },
      ::testing::ExitedWithCode(42), "");
}

// A process interrupted and on its way out ignores a late signal: after its guard is gone, a
// SIGTERM would otherwise end it by that signal (exit 143 in a shell) instead of exit 130.
TEST(InterruptGuardDeathTest, ALateSignalAfterTheGuardIsIgnoredOnTheWayOut) {
  EXPECT_EXIT(
      {
        { InterruptGuard guard; }
        ignore_interrupts_until_exit();
        ::raise(SIGTERM);
        ::raise(SIGINT);
        std::exit(130);
      },
      ::testing::ExitedWithCode(130), "");
  // Without it the late signal kills (the test that the one above can fail).
  EXPECT_EXIT(
      {
        { InterruptGuard guard; }
        ::raise(SIGTERM);
        std::exit(130);
      },
      ::testing::KilledBySignal(SIGTERM), "");
}

}  // namespace
}  // namespace toptrace
