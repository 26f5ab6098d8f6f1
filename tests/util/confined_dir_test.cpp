// Output confinement (util/confined_dir.hpp, AtomicFile with a root): links inside the output
// folder are refused, and links made after the check (a race) cannot redirect the write.
#include "util/confined_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "temp_dir.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace toptrace {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

std::string atomic_file_refusal(const fs::path& path, const fs::path& root) {
  try {
    AtomicFile file(path, root);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(not refused)";
}

void write_through(AtomicFile& file, const std::string& text) {
  std::ofstream(file.temp_path(), std::ios::binary) << text;
  file.commit();
}

std::string contents(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(ConfinedDir, FoldersAreMadeAndTheFileLandsInside) {
  const TempDir dir("confined");
  fs::create_directories(dir / "out");  // the root exists (the commands make it)
  AtomicFile file(dir / "out" / "a" / "b" / "x.txt", dir / "out");
  write_through(file, "inside");
  EXPECT_EQ(contents(dir / "out" / "a" / "b" / "x.txt"), "inside");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "out" / "a" / "b"), {}), 1);  // no temp
}

TEST(ConfinedDir, ALinkedFolderInsideTheRootIsRefused) {
  const TempDir dir("confined-folder");
  fs::create_directories(dir / "out");
  fs::create_directories(dir / "elsewhere");
  fs::create_directory_symlink(dir / "elsewhere", dir / "out" / "link");
  const std::string e = atomic_file_refusal(dir / "out" / "link" / "escape.png", dir / "out");
  EXPECT_NE(e.find("refusing to write through the symbolic link " +
                   (dir / "out" / "link").string() + " (-> " + (dir / "elsewhere").string() + ")"),
            std::string::npos)
      << e;
  EXPECT_TRUE(fs::is_empty(dir / "elsewhere"));
}

TEST(ConfinedDir, ALinkedFileIsRefusedAndItsTargetUntouched) {
  const TempDir dir("confined-file");
  fs::create_directories(dir / "out");
  std::ofstream(dir / "target.png") << "precious";
  fs::create_symlink(dir / "target.png", dir / "out" / "escape.png");
  const std::string e = atomic_file_refusal(dir / "out" / "escape.png", dir / "out");
  EXPECT_NE(e.find("refusing to write through the symbolic link"), std::string::npos) << e;
  EXPECT_EQ(contents(dir / "target.png"), "precious");
}

TEST(ConfinedDir, TheRootItselfMayBeALink) {
  const TempDir dir("confined-root");
  fs::create_directories(dir / "real");
  fs::create_directory_symlink(dir / "real", dir / "out");  // the user's choice: trusted
  AtomicFile file(dir / "out" / "x.txt", dir / "out");
  write_through(file, "ok");
  EXPECT_EQ(contents(dir / "real" / "x.txt"), "ok");
}

TEST(ConfinedDir, AFolderSwappedForALinkAfterTheCheckCannotRedirectTheWrite) {
  const TempDir dir("confined-race");
  fs::create_directories(dir / "out" / "sub");
  fs::create_directories(dir / "elsewhere");
  AtomicFile file(dir / "out" / "sub" / "x.txt", dir / "out");  // checked: sub is a folder
  fs::rename(dir / "out" / "sub", dir / "out" / "moved");       // then the race
  fs::create_directory_symlink(dir / "elsewhere", dir / "out" / "sub");
  write_through(file, "confined");
  EXPECT_TRUE(fs::is_empty(dir / "elsewhere"));
  EXPECT_EQ(contents(dir / "out" / "moved" / "x.txt"), "confined");  // the folder checked
}

TEST(ConfinedDir, AFileSwappedForALinkAfterTheCheckIsReplacedNotFollowed) {
  const TempDir dir("confined-race-file");
  fs::create_directories(dir / "out");
  std::ofstream(dir / "target.png") << "precious";
  AtomicFile file(dir / "out" / "x.png", dir / "out");
  fs::create_symlink(dir / "target.png", dir / "out" / "x.png");  // after the check
  write_through(file, "new");
  EXPECT_EQ(contents(dir / "target.png"), "precious");
  EXPECT_FALSE(fs::is_symlink(dir / "out" / "x.png"));
  EXPECT_EQ(contents(dir / "out" / "x.png"), "new");
}

TEST(ConfinedDir, PathsOutsideTheRootAreRefused) {
  const TempDir dir("confined-outside");
  fs::create_directories(dir / "out");
  const std::string e = atomic_file_refusal(dir / "other.txt", dir / "out");
  EXPECT_NE(e.find("not inside the output folder"), std::string::npos) << e;
}

}  // namespace
}  // namespace toptrace
