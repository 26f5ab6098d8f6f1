// Drawing commands start themselves again with glibc's malloc on transparent huge pages where the
// kernel gives them only on request (app/huge_page_restart.hpp). The decision is checked case by
// case; the restart itself is read from the dynamic loader (LD_DEBUG=libs prints "transferring
// control" once per program start) and must not change what a render writes.
#include "app/huge_page_restart.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "subprocess.hpp"

namespace toptrace::app {
namespace {

namespace fs = std::filesystem;

TEST(HugePageRestart, AddsTheTunableOnlyWhereTheKernelWaitsToBeAsked) {
  EXPECT_EQ(huge_page_tunables(nullptr, nullptr, "always [madvise] never"),
            "glibc.malloc.hugetlb=1");
  // Other tunables the user set are kept.
  EXPECT_EQ(huge_page_tunables("glibc.malloc.arena_max=2", nullptr, "always [madvise] never"),
            "glibc.malloc.arena_max=2:glibc.malloc.hugetlb=1");
  // Already there (the user's choice, or this is the restarted process): no second restart.
  EXPECT_EQ(huge_page_tunables("glibc.malloc.hugetlb=0", nullptr, "always [madvise] never"),
            std::nullopt);
  EXPECT_EQ(huge_page_tunables("glibc.malloc.hugetlb=1", nullptr, "always [madvise] never"),
            std::nullopt);
  // Turned off, or nothing to gain: huge pages for all memory already, or none at all.
  EXPECT_EQ(huge_page_tunables(nullptr, "0", "always [madvise] never"), std::nullopt);
  EXPECT_EQ(huge_page_tunables(nullptr, "1", "always [madvise] never"), "glibc.malloc.hugetlb=1");
  EXPECT_EQ(huge_page_tunables(nullptr, nullptr, "[always] madvise never"), std::nullopt);
  EXPECT_EQ(huge_page_tunables(nullptr, nullptr, "always madvise [never]"), std::nullopt);
  EXPECT_EQ(huge_page_tunables(nullptr, nullptr, ""), std::nullopt);
}

std::string thp_mode() {
  std::string mode;
  std::getline(std::ifstream("/sys/kernel/mm/transparent_hugepage/enabled"), mode);
  return mode;
}

int program_starts(const std::string& loader_log) {
  const std::regex start("transferring control: ");
  return static_cast<int>(std::distance(
      std::sregex_iterator(loader_log.begin(), loader_log.end(), start), std::sregex_iterator()));
}

TEST(HugePageRestart, ARenderStartsOnceMoreAndWritesTheSamePicture) {
  const TempDir dir("huge-page-restart");
  const std::string scene = std::string(TOPTRACE_SOURCE_DIR) + "/scenes/sleeping.toml";
  // The children inherit these (each test is a process of its own under ctest).
  ::setenv("LD_DEBUG", "libs", 1);
  ::unsetenv("GLIBC_TUNABLES");
  const auto render = [&](const char* huge_pages, const fs::path& png) {
    ::setenv("TOPTRACE_HUGE_PAGES", huge_pages, 1);
    return run_toptrace("render '" + scene + "' --png '" + png.string() + "' --size 320x180 -q");
  };
  const RunResult restarted = render("1", dir / "a.png");
  const RunResult direct = render("0", dir / "b.png");
  ASSERT_EQ(restarted.exit_code, 0) << restarted.err;
  ASSERT_EQ(direct.exit_code, 0) << direct.err;
  EXPECT_EQ(program_starts(direct.err), 1);
  const std::string mode = thp_mode();
  if (mode.find("[madvise]") != std::string::npos)
    EXPECT_EQ(program_starts(restarted.err), 2) << "THP mode: " << mode;
  else
    EXPECT_EQ(program_starts(restarted.err), 1) << "THP mode: " << mode;
  EXPECT_EQ(read_file(dir / "a.png"), read_file(dir / "b.png"));
  // A light command never restarts: it has nothing large to allocate.
  ::unsetenv("TOPTRACE_HUGE_PAGES");
  const RunResult check = run_toptrace("check '" + scene + "'");
  ::unsetenv("LD_DEBUG");
  EXPECT_EQ(check.exit_code, 0) << check.err;
  EXPECT_EQ(program_starts(check.err), 1);
}

}  // namespace
}  // namespace toptrace::app
