// libFuzzer target: the PNG reader of `toptrace hash` (media::decode_png, stb_image inside) on
// arbitrary bytes. InputError is the expected refusal; anything else escaping, a crash, a leak, a
// sanitizer report, or an image whose size disagrees with its pixel buffer is a bug.
// Build and run: scripts/fuzz.sh png SECONDS (docs/robustness.md).
#include <cstddef>
#include <cstdint>
#include <span>

#include "media/png.hpp"
#include "util/error.hpp"

constexpr std::int64_t kFuzzMaxPixels = std::int64_t{1} << 20;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    // 1 Mpx instead of the 64 Mpx toptrace hash reads: a few bytes can claim a large image, and
    // decoding each such claim would cut the executions per second ~50x. The limit's check is
    // the same code either way (tests/app/test_faults.cpp covers the 64 Mpx one).
    const toptrace::Image image =
        toptrace::media::decode_png(std::span(data, size), "fuzz.png", kFuzzMaxPixels);
    const auto pixels =
        static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
    if (image.width <= 0 || image.height <= 0 || image.rgba.size() != 4 * pixels ||
        pixels > static_cast<std::size_t>(kFuzzMaxPixels))
      __builtin_trap();
  } catch (const toptrace::InputError&) {
    // refused: not a PNG, corrupt, truncated, or too large
  }
  return 0;
}
