// Memory sizes as --max-memory takes them and messages print them.
#include "options/byte_size.hpp"

#include <gtest/gtest.h>

#include "util/error.hpp"

namespace toptrace::options {
namespace {

TEST(ByteSize, ReadsPowersOf1024LikeSlurm) {
  EXPECT_EQ(parse_byte_size("512M", "--max-memory"), std::uint64_t{512} << 20);
  EXPECT_EQ(parse_byte_size("4G", "--max-memory"), std::uint64_t{4} << 30);
  EXPECT_EQ(parse_byte_size("1.5G", "--max-memory"), std::uint64_t{3} << 29);
  EXPECT_EQ(parse_byte_size("2GiB", "--max-memory"), std::uint64_t{2} << 30);
  EXPECT_EQ(parse_byte_size("2gb", "--max-memory"), std::uint64_t{2} << 30);
  EXPECT_EQ(parse_byte_size("1T", "--max-memory"), std::uint64_t{1} << 40);
  EXPECT_EQ(parse_byte_size("64k", "--max-memory"), std::uint64_t{64} << 10);
  EXPECT_EQ(parse_byte_size("800000000", "--max-memory"), std::uint64_t{800000000});
  EXPECT_EQ(parse_byte_size("1000B", "--max-memory"), std::uint64_t{1000});
}

TEST(ByteSize, RefusesWhatIsNotASize) {
  for (const char* bad : {"12Q", "", "G", "-1G", "0", "4 G", "1e30T", "nan", "4GG"}) {
    try {
      parse_byte_size(bad, "--max-memory");
      ADD_FAILURE() << "accepted \"" << bad << "\"";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), std::string("--max-memory: found \"") + bad +
                                           "\", expected a size such as 512M or 4G (K, M, G, "
                                           "T: powers of 1024)");
    }
  }
}

TEST(ByteSize, PrintsTheLargestWholeUnit) {
  EXPECT_EQ(format_bytes(100), "100 bytes");
  EXPECT_EQ(format_bytes(1536), "1.5 KiB");
  EXPECT_EQ(format_bytes(std::uint64_t{870} << 20), "870 MiB");
  EXPECT_EQ(format_bytes(std::uint64_t{3} << 30 | std::uint64_t{400} << 20), "3.4 GiB");
  EXPECT_EQ(format_bytes(std::uint64_t{2} << 40), "2.0 TiB");
}

}  // namespace
}  // namespace toptrace::options
