// Issue 12's finding through the binary: a symbolic link inside the output folder must not let a
// scene write outside it (`[[output]] path = "link/escape.png"` with out/link -> /elsewhere wrote
// /elsewhere/escape.png, exit 0). Now each kind of output is refused, exit 2, nothing outside.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "subprocess.hpp"

namespace toptrace::app {
namespace {

namespace fs = std::filesystem;

// A small scene whose one output is `output` (a TOML [[output]] body).
fs::path scene_with(const TempDir& dir, const std::string& output) {
  std::string text =
      "title = \"Confinement\"\n[body]\ncone = { mass = 0.1, height = 0.12, radius = 0.06 }\n"
      "[initial]\nmotion = \"sleeping\"\nomega3 = \"10 rev/s\"\n[simulation]\nduration = 0.2\n"
      "[render]\nsize = \"64x48\"\n[animation]\nfps = 10\n[[output]]\n";
  text += output;
  const fs::path path = dir / "scene.toml";
  std::ofstream(path) << text;
  return path;
}

struct Escape {
  TempDir dir{"confinement"};
  fs::path out = dir / "out", elsewhere = dir / "elsewhere";
  Escape() {
    fs::create_directories(out);
    fs::create_directories(elsewhere);
    fs::create_directory_symlink(elsewhere, out / "link");
  }
  RunResult render(const std::string& output) const {
    return run_toptrace("render " + scene_with(dir, output).string() + " -o " + out.string() +
                        " -q");
  }
};

void expect_refused(const RunResult& r, const Escape& e) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("refusing to write through the symbolic link " + (e.out / "link").string()),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(fs::is_empty(e.elsewhere)) << "something was written outside the output folder";
}

TEST(OutputConfinement, AStillThroughALinkedFolderIsRefused) {
  const Escape e;
  expect_refused(e.render("kind = \"png\"\npath = \"link/escape.png\"\n"), e);
}

TEST(OutputConfinement, AnMp4ThroughALinkedFolderIsRefused) {
  const Escape e;
  expect_refused(e.render("kind = \"mp4\"\npath = \"link/escape.mp4\"\n"), e);
}

TEST(OutputConfinement, FramesIntoALinkedFolderAreRefused) {
  const Escape e;
  expect_refused(e.render("kind = \"frames\"\npath = \"link\"\n"), e);
}

TEST(OutputConfinement, ALinkedFileIsRefusedAndItsTargetKept) {
  const Escape e;
  std::ofstream(e.dir / "precious.png") << "keep me";
  fs::create_symlink(e.dir / "precious.png", e.out / "end.png");
  const RunResult r = e.render("kind = \"png\"\npath = \"end.png\"\n");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(
      r.err.find("refusing to write through the symbolic link " + (e.out / "end.png").string()),
      std::string::npos)
      << r.err;
  std::ifstream in(e.dir / "precious.png");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "keep me");
}

TEST(OutputConfinement, FlagPathsInsideTheOutputFolderAreConfinedToo) {
  const Escape e;
  const RunResult r =
      run_toptrace("render " + scene_with(e.dir, "kind = \"png\"\npath = \"a.png\"\n").string() +
                   " -o " + e.out.string() + " --png link/escape.png -q");
  expect_refused(r, e);
}

TEST(OutputConfinement, OrdinaryNestedOutputsStillWork) {
  const Escape e;
  const RunResult r = e.render("kind = \"png\"\npath = \"stills/end.png\"\n");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_regular_file(e.out / "stills" / "end.png"));
}

}  // namespace
}  // namespace toptrace::app
