// libFuzzer target: a sweep file, read as `toptrace sweep` reads one, with its scene the small
// test top of tests/sweep/data/ (every job's scene is built and validated, as before a run).
// The one expected failure is InputError; a sweep that is read has 1 ... max jobs, each with a
// folder "job-NNNN" and one value per key. The target caps the jobs at 64 (the limit check is
// the same code as the real 100000) so that inputs run fast.
// Build and run: scripts/fuzz.sh sweep SECONDS (docs/robustness.md).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "scene/sweep_file.hpp"
#include "util/error.hpp"

#ifndef TOPTRACE_FUZZ_SWEEP_DIR
#error "TOPTRACE_FUZZ_SWEEP_DIR: the folder of the sweep's scene (tests/sweep/data)"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  constexpr std::size_t kJobs = 64;
  try {
    const toptrace::scene::Sweep s = toptrace::scene::parse_sweep(
        text, std::string(TOPTRACE_FUZZ_SWEEP_DIR) + "/fuzz_sweep.toml", kJobs);
    bool ok = !s.jobs.empty() && s.jobs.size() <= kJobs && !s.keys.empty();
    for (std::size_t j = 0; j < s.jobs.size(); ++j)
      ok = ok && s.jobs[j].index == j && s.jobs[j].folder.rfind("job-", 0) == 0 &&
           s.jobs[j].values.size() == s.keys.size();
    if (!ok) __builtin_trap();
  } catch (const toptrace::InputError&) {
    // refused: the expected outcome for almost every input
  }
  return 0;
}
