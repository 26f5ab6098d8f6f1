// `toptrace figures -o OUT` into a folder that holds the user's own files (issue 29): a file, a
// folder or a link of the user's at any path of the set is refused by name before any work and
// the folder is left byte for byte as it was; the set replaces and removes only what its record
// (OUT/.toptrace-figures) lists; its write probe takes no name a user's file can have. A set
// that fails or is interrupted leaving the folder as it was: write_faults_test.cpp.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "small_figure_set.hpp"
#include "subprocess.hpp"

namespace toptrace::app {
namespace {

namespace fs = std::filesystem;
using toptrace::testing::kSourceDir;
using toptrace::testing::shell_quoted;

// Everything under `dir`, by relative path: a file's bytes, a link's target, "(folder)".
std::map<std::string, std::string> folder_listing(const fs::path& dir) {
  std::map<std::string, std::string> entries;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = e.path().lexically_relative(dir).string();
    if (e.is_symlink())
      entries[name] = "link to " + fs::read_symlink(e.path()).string();
    else if (e.is_directory())
      entries[name] = "(folder)";
    else
      entries[name] = "file: " + read_file(e.path());
  }
  return entries;
}

// A set of one plot figure and one tiny video (so it has a three/ folder too): 0.4 s at 10 fps,
// 64x48, well under a second to make.
fs::path small_set_with_a_video(const TempDir& dir, bool video = true) {
  fs::remove_all(dir / "scenes");
  return toptrace::testing::write_small_figure_set(dir / "scenes", video);
}

RunResult figures_into(const fs::path& scenes, const fs::path& out) {
  return run_toptrace("figures --scenes " + shell_quoted(scenes) + " -o " + shell_quoted(out) +
                      " --quiet");
}

bool mentions(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(FiguresFolder, AUsersEntryAtAnyPathOfTheSetIsRefusedByNameAndNothingChanges) {
  const TempDir dir("figures-folder-users");
  const fs::path scenes = small_set_with_a_video(dir), out = dir / "out";
  fs::create_directories(out / "three");
  fs::create_directories(out / "fig-frequency-a.csv");  // a folder of the user's
  std::ofstream(out / "index.html") << "my page";
  std::ofstream(out / "figures.json") << "{\"figures\": [], \"files\": [\"index.html\"]}\n";
  std::ofstream(out / "viewer.js") << "my viewer";
  std::ofstream(out / "three" / "GLTFLoader.js") << "my loader";
  std::ofstream(out / "three" / "mine.js") << "not a path of the set";
  std::ofstream(out / "fig-frequency-a.png") << "my picture";
  std::ofstream(out / ".toptrace-write-check") << "my file named like the old probe";
  std::ofstream(out / "notes.txt") << "my notes";
  fs::create_symlink("notes.txt", out / "sleeping.glb");  // a link of the user's
  const auto before = folder_listing(out);
  const RunResult r = figures_into(scenes, out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  for (const char* path : {"index.html", "figures.json", "viewer.js", "three/GLTFLoader.js",
                           "fig-frequency-a.png", "fig-frequency-a.csv", "sleeping.glb"})
    EXPECT_TRUE(mentions(r.err, (out / path).string())) << path << "\n" << r.err;
  for (const char* path : {"three/mine.js", "notes.txt", ".toptrace-write-check"})
    EXPECT_FALSE(mentions(r.err, (out / path).string())) << path << "\n" << r.err;
  EXPECT_TRUE(mentions(r.err, "no figure set recorded there")) << r.err;
  EXPECT_TRUE(mentions(r.err, "nothing was written")) << r.err;
  EXPECT_TRUE(mentions(r.err, "choose another -o")) << r.err;
  EXPECT_EQ(folder_listing(out), before);

  // Where the set's three/ goes, a file; and a file of the user's named like the set's record.
  const fs::path other = dir / "other";
  fs::create_directories(other);
  std::ofstream(other / "three") << "my file";
  std::ofstream(other / ".toptrace-figures") << "my own notes, not JSON";
  const auto other_before = folder_listing(other);
  const RunResult r2 = figures_into(scenes, other);
  EXPECT_EQ(r2.exit_code, 2) << r2.err;
  EXPECT_TRUE(mentions(r2.err, (other / "three").string())) << r2.err;
  EXPECT_EQ(folder_listing(other), other_before);
  fs::remove(other / "three");
  const RunResult r3 = figures_into(scenes, other);
  EXPECT_EQ(r3.exit_code, 2) << r3.err;
  EXPECT_TRUE(mentions(r3.err, (other / ".toptrace-figures").string())) << r3.err;
  EXPECT_EQ(folder_listing(other).at(".toptrace-figures"), "file: my own notes, not JSON");
  EXPECT_FALSE(fs::exists(other / "index.html"));
}

TEST(FiguresFolder, TheSetGoesBesideTheUsersFilesAndASecondRunReplacesOnlyItsOwn) {
  const TempDir dir("figures-folder-rerun");
  const fs::path scenes = small_set_with_a_video(dir), out = dir / "out";
  fs::create_directories(out / "three");
  std::ofstream(out / "notes.txt") << "my notes";
  std::ofstream(out / ".toptrace-write-check") << "mine";
  std::ofstream(out / "three" / "mine.js") << "mine too";
  // A still of `render` in the same folder: its own output, not the set's.
  const fs::path scene = kSourceDir / "tests/sweep/data/small_scene.toml";
  ASSERT_EQ(run_toptrace("render " + shell_quoted(scene) + " --png " +
                         shell_quoted(out / "still.png") + " -q")
                .exit_code,
            0);
  const std::string still = read_file(out / "still.png");
  const auto users = [&](const std::map<std::string, std::string>& listing) {
    std::map<std::string, std::string> mine;
    for (const char* name : {"notes.txt", ".toptrace-write-check", "three/mine.js", "still.png"})
      if (listing.count(name)) mine[name] = listing.at(name);
    return mine;
  };
  const auto users_before = users(folder_listing(out));
  ASSERT_EQ(users_before.size(), 4u);
  const RunResult first = figures_into(scenes, out);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const auto set = folder_listing(out);
  for (const char* path : {"index.html", "figures.json", "viewer.js", "three/three.min.js",
                           "three/LICENSE", "sleeping.mp4", "sleeping.viewer.js",
                           "fig-frequency-a.svg", ".toptrace-figures", "three/.toptrace-figures"})
    EXPECT_TRUE(set.count(path)) << path;
  EXPECT_EQ(users(set), users_before);
  // No staging folder or temporary file is left.
  for (const auto& [path, what] : set) EXPECT_FALSE(mentions(path, ".tmp-")) << path;

  // Again: the set replaces its own files (the same bytes), the user's stay.
  const RunResult second = figures_into(scenes, out);
  ASSERT_EQ(second.exit_code, 0) << second.err;
  EXPECT_EQ(folder_listing(out), set);

  // The video gone from the scenes: its files, viewer.js and three.js go; the user's stay,
  // three/ with them (it holds mine.js).
  small_set_with_a_video(dir, false);
  const RunResult third = figures_into(scenes, out);
  ASSERT_EQ(third.exit_code, 0) << third.err;
  const auto after = folder_listing(out);
  for (const char* path : {"viewer.js", "three/three.min.js", "three/.toptrace-figures",
                           "sleeping.mp4", "sleeping.glb", "sleeping.viewer.js"})
    EXPECT_FALSE(after.count(path)) << path;
  EXPECT_TRUE(after.count("index.html"));
  EXPECT_EQ(users(after), users_before);
  EXPECT_EQ(read_file(out / "still.png"), still);
}

}  // namespace
}  // namespace toptrace::app
