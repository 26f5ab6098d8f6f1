// Run-time defaults of the sanitizers, compiled into every program of a TOPTRACE_SANITIZE build
// (cmake/sanitizers.cmake), so ctest, gtest discovery and a manual run all behave the same. The
// runtimes call these weak hooks at start-up; ASAN_OPTIONS, LSAN_OPTIONS and UBSAN_OPTIONS in
// the environment override them.

// The hooks' names are fixed by the sanitizer runtimes.
// NOLINTBEGIN(readability-identifier-naming)
extern "C" {

// Leaks are errors; a use after return is caught too. intercept_tls_get_addr=0: GCC 12's
// runtime tracks the dynamic TLS of dlopen'ed libraries (the drawing module's thread_local, in
// media/png.cpp) through __tls_get_addr, and on Debian 12's glibc 2.36 it records a bogus range
// (seen: "DTLS 5 at 0x1a57-0x1000002b59"); LeakSanitizer's tracer then faults reading it at exit
// ("Tracer caught signal 11", exit 1) after a whole, correct run. Off, the tracer does not scan
// dynamic TLS, which holds no owning pointer of ours.
const char* __asan_default_options() {
  return "detect_leaks=1:detect_stack_use_after_return=1:strict_string_checks=1:"
         "check_initialization_order=1:intercept_tls_get_addr=0";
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
