// libFuzzer target: a hash library's JSON (`hash --check LIB`, the golden library) as anyone
// may hand one over. The one expected failure is InputError naming the input; a library that is
// read must keep the reader's promises, which the check and the report rely on: every baseline
// has a positive size within the pixel limit, a sha256 of 64 lowercase hex digits, a thumbnail
// that is a .png path inside the library's folder, and an environment that exists.
// Build and run: scripts/fuzz.sh library SECONDS (docs/robustness.md).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "media/png.hpp"
#include "regression/hash_library.hpp"
#include "util/error.hpp"
#include "util/relative_path.hpp"

namespace {

void check_read(const toptrace::regression::HashLibrary& library) {
  for (const auto& [id, entry] : library.entries) {
    if (id.empty() || entry.baselines.empty()) __builtin_trap();
    for (const toptrace::regression::Baseline& b : entry.baselines) {
      const bool ok =
          b.width > 0 && b.height > 0 &&
          static_cast<std::int64_t>(b.width) * b.height <= toptrace::media::kMaxPngPixels &&
          b.sha256.size() == 64 &&
          b.sha256.find_first_not_of("0123456789abcdef") == std::string::npos &&
          !toptrace::relative_path_problem(b.thumbnail) && b.environment >= 0 &&
          b.environment < static_cast<int>(library.environments.size());
      if (!ok) __builtin_trap();  // read, but not what the check may take
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    check_read(toptrace::regression::parse_hash_library(text, "fuzz.json"));
  } catch (const toptrace::InputError&) {
    // refused: the expected outcome for almost every input
  }
  return 0;
}
