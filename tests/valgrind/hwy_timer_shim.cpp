// Preloaded into `toptrace` only by the valgrind test. libhwy 1.0.3 (which libavcodec loads
// through libjxl) runs RDTSCP in a load-time initialiser without asking CPUID; on a CPU or VM
// whose CPUID does not list RDTSCP, valgrind's virtual CPU has no RDTSCP either and stops the
// program with SIGILL before main. This definition takes the initialiser's call (through the PLT)
// instead. The value is Highway's timer resolution in ticks, used only by its benchmark helpers,
// which nothing in toptrace calls.
#include <cstdint>

namespace hwy::platform {
std::uint64_t TimerResolution() {
  return 1;
}
}  // namespace hwy::platform
