// libFuzzer target: a sweep job's result.json (`sweep --merge` and every resumed run read one per
// job, from a folder anyone may have written to). The one expected failure is InputError naming
// the input; a result that is read must keep the reader's promises: every output is a path
// inside the job's folder (the merge reads the job's pictures by them), the fingerprint is 16
// hex digits, and the numbers are finite where they must be.
// Build and run: scripts/fuzz.sh result SECONDS (docs/robustness.md).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "sweep/job_result.hpp"
#include "util/error.hpp"
#include "util/relative_path.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const toptrace::sweep::JobResult r = toptrace::sweep::parse_result(text, "result.json");
    bool ok = r.fingerprint.size() == 16 && std::isfinite(r.duration) && r.duration >= 0 &&
              std::isfinite(r.dt) && r.dt >= 0;
    for (const std::string& out : r.outputs) ok = ok && !toptrace::relative_path_problem(out);
    if (r.report.first_maximum)
      ok = ok && std::isfinite(r.report.first_maximum->t) &&
           std::isfinite(r.report.first_maximum->theta);
    if (!ok) __builtin_trap();  // read, but not what the merge may take
  } catch (const toptrace::InputError&) {
    // refused: the expected outcome for almost every input
  }
  return 0;
}
