// `toptrace figures` refuses bad input before it writes anything: a broken scene names its file
// and line, an output folder that cannot be made is refused before any work; exit code 2.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "media/png.hpp"
#include "subprocess.hpp"

namespace toptrace::app {
namespace {

namespace fs = std::filesystem;

const fs::path kPaper = fs::path(TOPTRACE_SOURCE_DIR) / "scenes" / "paper";

TEST(FiguresCommand, ABrokenSceneIsRefusedByNameAndNothingIsWritten) {
  const TempDir dir("figures_bad_scene");
  const fs::path scenes = dir.path() / "scenes";
  fs::create_directories(scenes);
  fs::copy_file(kPaper / "fig-frequency-a.toml", scenes / "fig-frequency-a.toml");
  std::ifstream in(kPaper / "fig-potential.toml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  text.replace(text.find("\"10 rev/s\""), 10, "\"10 rev/min\"");  // psi_dot: a unit it lacks
  std::ofstream(scenes / "fig-potential.toml") << text;
  fs::copy_file(kPaper / "fig-frequency-b.toml", scenes / "no-caption.toml");
  {
    std::ifstream b(scenes / "no-caption.toml");
    std::string t((std::istreambuf_iterator<char>(b)), {});
    std::ofstream(scenes / "no-caption.toml") << t.substr(t.find('\n') + 1);  // drop line 1
  }
  const fs::path out = dir.path() / "out";
  const RunResult r =
      run_toptrace("figures --scenes " + scenes.string() + " -o " + out.string() + " --quiet");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("fig-potential.toml:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("initial.psi_dot: found the string \"10 rev/min\""), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("no-caption.toml:1:1: expected the figure set's caption line"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("2 of 3 scene files"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(FiguresCommand, AnOutputFolderThatCannotBeMadeIsRefusedBeforeAnyWork) {
  const TempDir dir("figures_bad_dir");
  const fs::path blocker = dir.write("a-file", "not a folder\n");
  const RunResult r =
      run_toptrace("figures --scenes " + kPaper.string() + " -o " + (blocker / "paper").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("cannot create the output folder"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("figures: fig-"), std::string::npos) << "work began: " << r.err;
}

TEST(FiguresCommand, AnEmptyScenesFolderIsBadInput) {
  const TempDir dir("figures_empty");
  const RunResult r = run_toptrace("figures --scenes " + dir.path().string() + " -o " +
                                   (dir.path() / "out").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no scene files (*.toml) in it"), std::string::npos) << r.err;
}

// SIGINT or SIGTERM mid-figure-set: exit 130, the files written so far complete (every PNG
// decodes), no temporary file, and no index.html (the page of a set that is not whole).
TEST(FiguresCommand, InterruptKeepsCompleteFilesAndWritesNoPage) {
  for (const char* signal : {"INT", "TERM"}) {
    const TempDir dir(std::string("figures_interrupt_") + signal);
    const fs::path out = dir / "paper", code = dir / "code";
    // Built by appending: GCC 12 warns falsely (-Wrestrict) on "literal" + string&&.
    std::string cmd = "(cd ";
    cmd += TOPTRACE_SOURCE_DIR;
    cmd += " && ";
    cmd += TOPTRACE_BIN;
    cmd += " figures -o " + out.string() + " --quiet 2>" + (dir / "err").string();
    // Signal once the first figure file is in place (the set is under way), at most after 60 s.
    cmd += " & pid=$!; for i in $(seq 600); do [ -n \"$(find " + out.string();
    cmd += " -name '*.png' 2>/dev/null)\" ] && break; sleep 0.1; done; kill -";
    cmd += signal;
    cmd += " $pid; wait $pid; echo $? > " + code.string() + ")";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    EXPECT_EQ(read_file(code), "130\n") << signal << read_file(dir / "err");
    const std::string err = read_file(dir / "err");
    EXPECT_NE(err.find(std::string("figures: interrupted by SIG") + signal), std::string::npos)
        << err;
    EXPECT_NE(err.find("index.html was not written"), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(out / "index.html"));
    EXPECT_FALSE(has_temp_files(out));
    int pngs = 0;
    for (const auto& e : fs::recursive_directory_iterator(out))
      if (e.path().extension() == ".png") {
        ++pngs;
        EXPECT_NO_THROW(media::read_png(e.path())) << e.path();
      }
    EXPECT_GT(pngs, 0);
  }
}

}  // namespace
}  // namespace toptrace::app
