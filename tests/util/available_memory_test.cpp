// What the machine has left for a render: /proc/meminfo and the memory cgroups (v2 and v1).
#include "util/available_memory.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace toptrace {
namespace {

TEST(AvailableMemory, ReadsMemAvailableFromMeminfo) {
  const std::string meminfo =
      "MemTotal:       24567892 kB\nMemFree:         1234567 kB\nMemAvailable:   20000000 kB\n"
      "Buffers:          123456 kB\n";
  EXPECT_EQ(parse_meminfo_available(meminfo), std::uint64_t{20000000} * 1024);
  EXPECT_EQ(parse_meminfo_available("MemTotal: 100 kB\n"), std::nullopt);  // kernels before 3.14
  EXPECT_EQ(parse_meminfo_available("MemAvailable: lots\n"), std::nullopt);
  EXPECT_EQ(parse_meminfo_available("XMemAvailable: 5 kB\n"), std::nullopt);
}

TEST(AvailableMemory, FindsTheCgroupOfEachHierarchy) {
  const std::string v2 = "0::/user.slice/user-1000.slice/session-3.scope\n";
  EXPECT_EQ(parse_cgroup_path(v2), "/user.slice/user-1000.slice/session-3.scope");
  EXPECT_EQ(parse_cgroup_path(v2, "memory"), std::nullopt);
  const std::string hybrid =
      "12:pids:/\n4:memory:/slurm/uid_1000/job_77/step_0\n3:cpu,cpuacct:/slurm\n0::/\n";
  EXPECT_EQ(parse_cgroup_path(hybrid, "memory"), "/slurm/uid_1000/job_77/step_0");
  EXPECT_EQ(parse_cgroup_path(hybrid, "cpuacct"), "/slurm");
  EXPECT_EQ(parse_cgroup_path(hybrid), "/");
  EXPECT_EQ(parse_cgroup_path("4:memory:relative\n", "memory"), std::nullopt);
}

TEST(AvailableMemory, HeadroomIsTheLimitLessTheUsage) {
  EXPECT_EQ(cgroup_headroom("4294967296\n", "1073741824\n"), std::uint64_t{3} << 30);
  EXPECT_EQ(cgroup_headroom("1000\n", "2000\n"), std::uint64_t{0});   // over the limit already
  EXPECT_EQ(cgroup_headroom("max\n", "1073741824\n"), std::nullopt);  // v2: no limit
  EXPECT_EQ(cgroup_headroom("9223372036854771712\n", "5\n"), std::nullopt);  // v1: no limit
  EXPECT_EQ(cgroup_headroom("", "5"), std::nullopt);
}

TEST(AvailableMemory, OnThisMachineIsAtMostTheTotal) {
  std::ifstream in("/proc/meminfo");
  if (!in) GTEST_SKIP() << "/proc/meminfo cannot be read here";
  std::ostringstream text;
  text << in.rdbuf();
  const std::string meminfo = text.str();
  const std::size_t at = meminfo.find("MemTotal:");
  ASSERT_NE(at, std::string::npos);
  const std::uint64_t total = std::stoull(meminfo.substr(at + 9)) * 1024;
  const auto available = available_memory();
  ASSERT_TRUE(available.has_value());
  EXPECT_GT(available->bytes, 0u);
  EXPECT_LE(available->bytes, total);
  EXPECT_FALSE(available->source.empty());
}

}  // namespace
}  // namespace toptrace
