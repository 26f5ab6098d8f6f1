// Run-time defaults of the sanitizers, compiled into every program of a TOPTRACE_SANITIZE build
// (cmake/sanitizers.cmake), so ctest, gtest discovery and a manual run all behave the same. The
// runtimes call these weak hooks at start-up; ASAN_OPTIONS, LSAN_OPTIONS and UBSAN_OPTIONS in
// the environment override them.

// The hooks' names are fixed by the sanitizer runtimes.
// NOLINTBEGIN(readability-identifier-naming)
extern "C" {

// Leaks are errors; a use after return is caught too.
const char* __asan_default_options() {
  return "detect_leaks=1:detect_stack_use_after_return=1:strict_string_checks=1:"
         "check_initialization_order=1";
}

// Only leaks whose allocation stack is inside a third-party library are suppressed (the file
// says which and why); print_suppressions=0 keeps passing tests quiet.
const char* __lsan_default_options() {
  return "suppressions=" TOPTRACE_LSAN_SUPPRESSIONS ":print_suppressions=0";
}

// A stack trace for every report (the program stops at the first: -fno-sanitize-recover=all).
const char* __ubsan_default_options() {
  return "print_stacktrace=1:halt_on_error=1";
}
}
// NOLINTEND(readability-identifier-naming)
