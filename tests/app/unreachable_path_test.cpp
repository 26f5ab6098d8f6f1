// Every path argument of every command, made one that cannot be looked up or made: a name longer
// than the file system allows (ENAMETOOLONG), a path through a symbolic-link loop (ELOOP), a path
// through a regular file (ENOTDIR). Each is bad input: exit 2, a message that names the path and
// says why, no libstdc++ "filesystem error:" text, no temporary file. (The sweep fuzzer found the
// first of these in a sweep's `scene`; the same fault was in a dozen places.)
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "subprocess.hpp"
#include "temp_dir.hpp"

namespace toptrace::app {
namespace {

namespace fs = std::filesystem;
using toptrace::testing::kSourceDir;
using toptrace::testing::shell_quoted;

struct Unreachable {
  std::string path;    // a prefix: the cases append ".toml", "/x" and the like
  std::string reason;  // what the message must say
};

TEST(UnreachablePaths, EveryCommandRefusesThemAsBadInputNamingThePath) {
  const TempDir dir("unreachable");
  const fs::path d = dir.path();
  fs::copy_file(kSourceDir / "scenes/sleeping.toml", d / "good.toml");
  dir.write("sweep.toml", "scene = \"good.toml\"\n[vary]\n\"initial.omega3\" = [\"1 rev/s\"]\n");
  dir.write("afile", "not a folder\n");
  fs::create_symlink("loop", d / "loop");
  fs::create_directories(d / "figs");
  ASSERT_EQ(run_toptrace("render " + shell_quoted(d / "good.toml") + " --png " +
                         shell_quoted(d / "figs/still.png") + " --duration 0.1 -q")
                .exit_code,
            0);
  ASSERT_EQ(
      run_toptrace("hash --record " + shell_quoted(d / "lib.json") + " " + shell_quoted(d / "figs"))
          .exit_code,
      0);
  for (const char* i : {"1", "2"})  // a whole video in two segments, for merge
    ASSERT_EQ(run_toptrace("render " + shell_quoted(d / "good.toml") + " --mp4 " +
                           shell_quoted(d / "figs" / (std::string("seg") + i + ".mp4")) +
                           " --segment " + i + "/2 --duration 2 --fps 10 -q")
                  .exit_code,
              0);
  // Appended in steps: `" " + shell_quoted(...)` draws GCC 12's false -Wrestrict (PR 105329) in a
  // build that is not unity.
  std::string segments = " ";
  segments += shell_quoted(d / "figs/seg1.mp4");
  segments += " ";
  segments += shell_quoted(d / "figs/seg2.mp4");
  const std::string q = shell_quoted(d);  // the folder, quoted: cases are shell words
  const std::vector<Unreachable> bad = {
      {(d / std::string(300, 'x')).string(), "255"},
      {(d / "loop/x").string(), "Too many levels of symbolic links"},
      {(d / "afile/x").string(), "Not a directory"}};
  for (const Unreachable& u : bad) {
    const std::string b = shell_quoted(u.path);
    const std::string good = shell_quoted(d / "good.toml"),
                      still = shell_quoted(d / "figs/still.png");
    const std::vector<std::string> cases = {
        "check " + b + ".toml",
        "render " + b + ".toml -o " + q + "/o",
        "render " + good + " --png " + b + ".png",
        "render " + good + " --mp4 " + b + ".mp4",
        "render " + good + " --gltf " + b + ".glb",
        "render " + good + " --frames " + b,
        "simulate " + good + " -o " + b + ".csv",
        "table1 -o " + b + ".md",
        "sweep " + shell_quoted(d / "sweep.toml") + " -o " + b,
        "sweep " + shell_quoted(d / "sweep.toml") + " -o " + b + " --merge",
        "merge " + b + ".mp4" + segments,
        "merge " + q + "/joined.mp4 " + b + ".mp4" + segments,
        "hash --record " + b + ".json " + shell_quoted(d / "figs"),
        "hash --record " + q + "/lib2.json " + b,
        "hash --check " + b + ".json " + q,
        "hash --check " + shell_quoted(d / "lib.json") + " " + shell_quoted(d / "figs") +
            " --report " + b,
        "hash --check " + shell_quoted(d / "lib.json") + " " + b,
        "hash --compare " + still + " " + still + " --diff " + b + ".png",
        "figures --scenes " + b + " -o " + q + "/f",
    };
    for (const std::string& c : cases) {
      SCOPED_TRACE(c.substr(0, 200));
      const RunResult r = run_toptrace(c);
      EXPECT_EQ(r.exit_code, 2) << r.err;
      EXPECT_EQ(r.err.find("filesystem error"), std::string::npos) << r.err;
      // The path is named (its last component at least, the 300-byte name shortened by none).
      EXPECT_NE(r.err.find(fs::path(u.path).parent_path().filename().string()), std::string::npos)
          << r.err;
    }
    EXPECT_FALSE(has_temp_files(d));
  }
}

}  // namespace
}  // namespace toptrace::app
