// Pixel buffers of 2 MiB and more: aligned to 2 MiB and advised for transparent huge pages, which
// the kernel reports per mapping in /proc/self/smaps ("THPeligible").
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "util/image.hpp"

namespace toptrace {
namespace {

std::string thp_mode() {
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string line;
  std::getline(in, line);
  return line;  // e.g. "always [madvise] never"
}

// The "THPeligible" value of the mapping that holds `address`, or −1 when not found.
int thp_eligible(const void* address) {
  const auto a = reinterpret_cast<std::uintptr_t>(address);
  std::ifstream smaps("/proc/self/smaps");
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line)) {
    std::uintptr_t lo = 0, hi = 0;
    char dash = 0;
    std::istringstream head(line);
    if (head >> std::hex >> lo >> dash >> hi && dash == '-') {
      inside = lo <= a && a < hi;
      continue;
    }
    if (inside && line.rfind("THPeligible:", 0) == 0) return std::stoi(line.substr(12));
  }
  return -1;
}

TEST(HugePages, LargeImagesAreAlignedAndEligible) {
  Image frame(3840, 2160);  // 33 MB
  const auto address = reinterpret_cast<std::uintptr_t>(frame.rgba.data());
  EXPECT_EQ(address % kHugePageBytes, 0u);
  EXPECT_EQ(frame.rgba.size(), 3840u * 2160 * 4);
  EXPECT_EQ(frame.rgba.front(), 0);  // still zero-initialised
  EXPECT_EQ(frame.rgba.back(), 0);
  const std::string mode = thp_mode();
  if (mode.find("[never]") != std::string::npos || mode.empty())
    GTEST_SKIP() << "transparent huge pages are off on this machine (" << mode << ")";
  EXPECT_EQ(thp_eligible(frame.rgba.data() + kHugePageBytes), 1) << "THP mode: " << mode;
}

TEST(HugePages, SmallImagesUseTheOrdinaryHeap) {
  Image thumbnail(160, 90);
  EXPECT_EQ(thumbnail.rgba.size(), 160u * 90 * 4);
  Image copy = thumbnail;  // copies and moves keep working across both kinds of block
  copy.rgba[0] = 7;
  Image big(1024, 512);
  big = copy;
  EXPECT_EQ(big.rgba.size(), thumbnail.rgba.size());
  EXPECT_EQ(big.rgba[0], 7);
}

TEST(HugePages, AdvisingAPartialRangeTouchesOnlyWholePagesInside) {
  // 3 MiB starting 1 MiB past a 2 MiB boundary holds exactly one whole huge page; advising it must
  // neither fail nor change the bytes.
  std::vector<std::uint8_t, HugePageAllocator<std::uint8_t>> block(6 << 20, 5);
  std::uint8_t* start = block.data() + (1 << 20);
  advise_huge_pages(start, 3 << 20);
  advise_huge_pages(start, 1000);  // no whole page inside: nothing to do
  for (std::size_t i = 0; i < block.size(); i += 4096) ASSERT_EQ(block[i], 5) << i;
}

}  // namespace
}  // namespace toptrace
