// The one reader of input files (util/input_file.hpp): a regular file is read whole; anything else
// is refused by kind without blocking (a FIFO with no writer returns at once); a limit holds
// whether the size is known up front or only found by reading.
#include "util/input_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <string>

#include "temp_dir.hpp"
#include "util/error.hpp"

namespace toptrace {
namespace {

namespace fs = std::filesystem;
using toptrace::testing::TempDir;

std::string input_file_refusal(const fs::path& path, std::size_t limit) {
  try {
    read_input_file(path, limit, "scene file");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(read)";
}

TEST(InputFile, ReadsARegularFileWholeAndThroughALink) {
  const TempDir dir("input-file");
  const fs::path f = dir.write("s.toml", "title = \"x\"\n");
  fs::create_symlink(f, dir.path() / "link.toml");
  EXPECT_EQ(read_input_file(f, 12, "scene file"), "title = \"x\"\n");
  EXPECT_EQ(read_input_file(dir.path() / "link.toml", 12, "scene file"), "title = \"x\"\n");
  EXPECT_EQ(read_input_file(dir.write("empty.toml", ""), 0, "scene file"), "");
}

TEST(InputFile, RefusesWhatIsNotARegularFileByKindWithoutBlocking) {
  const TempDir dir("input-file");
  const fs::path fifo = dir.path() / "fifo.toml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  fs::create_directories(dir.path() / "folder.toml");
  fs::create_symlink("/dev/zero", dir.path() / "zero.toml");
  fs::create_symlink("nowhere", dir.path() / "dangling.toml");
  // The FIFO has no writer: an open without O_NONBLOCK would wait here for ever.
  EXPECT_EQ(input_file_refusal(fifo, 100),
            fifo.string() + ": cannot read the scene file (not a regular file: a FIFO)");
  EXPECT_EQ(input_file_refusal(dir.path() / "folder.toml", 100),
            (dir.path() / "folder.toml").string() +
                ": cannot read the scene file (not a regular file: a folder)");
  EXPECT_EQ(input_file_refusal(dir.path() / "zero.toml", 100),
            (dir.path() / "zero.toml").string() +
                ": cannot read the scene file (not a regular file: a character device)");
  EXPECT_EQ(input_file_refusal(dir.path() / "dangling.toml", 100),
            (dir.path() / "dangling.toml").string() +
                ": cannot read the scene file (No such file or directory)");
  EXPECT_EQ(input_file_refusal(dir.path() / "absent.toml", 100),
            (dir.path() / "absent.toml").string() +
                ": cannot read the scene file (No such file or directory)");
  // The check a folder listing makes says the same words, and lets a regular file pass.
  try {
    require_regular_input_file(fifo, "scene file");
    ADD_FAILURE() << "a FIFO passed";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              fifo.string() + ": cannot read the scene file (not a regular file: a FIFO)");
  }
  EXPECT_NO_THROW(require_regular_input_file(dir.write("s.toml", "x"), "scene file"));
  EXPECT_EQ(non_regular_file_kind(dir.path() / "folder.toml"), "a folder");
  EXPECT_EQ(non_regular_file_kind(dir.path() / "s.toml"), std::nullopt);
}

TEST(InputFile, TheLimitHoldsWhetherTheSizeIsKnownOrFoundByReading) {
  const TempDir dir("input-file");
  const fs::path f = dir.write("big.toml", std::string(1001, 'x'));
  EXPECT_EQ(
      input_file_refusal(f, 1000),
      f.string() + ": cannot read the scene file: it holds 1001 bytes, expected at most 1000");
  EXPECT_EQ(read_input_file(f, 1001, "scene file").size(), 1001u);
  // A file in /proc says it holds 0 bytes and holds more: the reader reads at most limit + 1.
  const fs::path status = "/proc/self/status";
  ASSERT_EQ(fs::file_size(status), 0u);
  EXPECT_EQ(input_file_refusal(status, 10),
            status.string() +
                ": cannot read the scene file: it holds more than 10 bytes, "
                "expected at most 10");
  EXPECT_NE(read_input_file(status, 1 << 20, "scene file").find("Name:"), std::string::npos);
}

}  // namespace
}  // namespace toptrace
