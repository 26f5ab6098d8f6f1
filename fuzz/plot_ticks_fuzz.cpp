// libFuzzer target: a plot's axis ranges and ticks (plot::axis_range, bounded_tick_step,
// PLplot's tick placement read back, the tick labels) on doubles from the fuzzer: constant,
// ulp-wide, huge, denormal, mixed-sign data, explicit limits and tick steps. It must end (a hang
// is the -timeout), and keep the promises plot_ticks_check.hpp checks; InputError is the expected
// refusal. Build and run: scripts/fuzz.sh plot_ticks SECONDS (docs/robustness.md).
#include <cstddef>
#include <cstdint>
#include <cstdio>

#include "plot_ticks_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string problem = toptrace::fuzz::plot_ticks_problem(data, size);
  if (!problem.empty()) {
    std::fprintf(stderr, "plot_ticks: %s\n", problem.c_str());
    __builtin_trap();
  }
  return 0;
}
