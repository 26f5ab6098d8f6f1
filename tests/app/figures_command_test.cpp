// `toptrace figures` refuses bad input before it writes anything: a broken scene names its file
// and line, an output folder that cannot be made is refused before any work; exit code 2.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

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

// One validation path: every bad figure scene `figures` refuses, `check` refuses with the same
// message (file:line:column: key: ...), each in a folder of its own; a scene in a subfolder of
// --scenes is named in a warning, and figures.toml is checked by both.
TEST(FiguresCommand, CheckRefusesEveryFigureSceneThatFiguresRefusesWithTheSameMessage) {
  const TempDir dir("figures_check_same");
  const std::string head = "# Fig. \"K\": \"A kind.\"\n# Shows: it.\n";
  const std::string top =
      "[body]\ncone = { mass = 0.1, height = 0.12, radius = 0.06 }\n"
      "[initial]\nmotion = \"euler\"\ntheta = \"30 deg\"\ntheta_dot = 0\nphi_dot = 0\n"
      "psi_dot = \"10 rev/s\"\n[simulation]\nduration = 0.5\n";
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"caption", top + "[figure]\nname = \"f\"\nkind = \"series\"\ny = [\"theta\"]\n"},
      {"kind", head + top + "[figure]\nname = \"f\"\nkind = \"serie\"\n"},
      {"observable", head + top + "[figure]\nname = \"f\"\nkind = \"series\"\ny = [\"thetaa\"]\n"},
      {"other-kinds-key",
       head + top + "[figure]\nname = \"f\"\nkind = \"video\"\ny = [\"theta\"]\n"},
      {"variants", head + top + "[figure]\nname = \"f\"\nkind = \"frequency\"\n"},
      {"titles", head + top +
                     "[figure]\nname = \"f\"\nkind = \"series\"\ny = [\"theta\", \"phi\"]\n"
                     "titles = [\"one\"]\n"},
      {"set-name", head + top +
                       "[figure]\nname = \"table1\"\nkind = \"phase\"\nx = \"theta\"\n"
                       "y = \"theta_dot\"\n"}};
  for (const auto& [name, text] : bad) {
    const fs::path scenes = dir.path() / name;
    fs::create_directories(scenes);
    const fs::path file = scenes / (name + ".toml");
    std::ofstream(file) << text;
    const RunResult checked = run_toptrace("check " + file.string());
    const RunResult figured = run_toptrace("figures --scenes " + scenes.string() + " -o " +
                                           (dir.path() / "out").string() + " --quiet");
    EXPECT_EQ(checked.exit_code, 2) << name << ": " << checked.out << checked.err;
    EXPECT_EQ(figured.exit_code, 2) << name << ": " << figured.err;
    // check's line: "toptrace: error: MESSAGE"; figures lists MESSAGE among the refusals.
    const std::string prefix = "toptrace: error: ";
    ASSERT_EQ(checked.err.rfind(prefix, 0), 0u) << name << ": " << checked.err;
    const std::string message =
        checked.err.substr(prefix.size(), checked.err.find('\n') - prefix.size());
    EXPECT_NE(message.find(file.string()), std::string::npos) << name << ": " << message;
    EXPECT_NE(figured.err.find(message + "\n"), std::string::npos)
        << name << ": check said\n  " << message << "\nfigures said\n  " << figured.err;
  }
  EXPECT_FALSE(fs::exists(dir.path() / "out"));

  // figures.toml: an unknown key refused by both, a scene in a subfolder named.
  const fs::path set = dir.path() / "set";
  fs::create_directories(set / "more");
  std::ofstream(set / "figures.toml") << "title = \"T\"\ntable = true\n";
  std::ofstream(set / "a.toml") << head + top +
                                       "[figure]\nname = \"a\"\nkind = \"series\"\n"
                                       "y = [\"theta\"]\n";
  std::ofstream(set / "more" / "b.toml") << head + top;
  const RunResult checked = run_toptrace("check " + (set / "figures.toml").string());
  const RunResult figured = run_toptrace("figures --scenes " + set.string() + " -o " +
                                         (dir.path() / "out").string() + " --quiet");
  EXPECT_EQ(checked.exit_code, 2);
  EXPECT_EQ(figured.exit_code, 2);
  const std::string key = (set / "figures.toml").string() + ":2:1: table: unknown key 'table'";
  EXPECT_NE(checked.err.find(key), std::string::npos) << checked.err;
  EXPECT_NE(figured.err.find(key), std::string::npos) << figured.err;
  EXPECT_NE(figured.err.find("figures: warning: " + (set / "more" / "b.toml").string() +
                             " is in a subfolder of " + set.string() + " and not part of this set"),
            std::string::npos)
      << figured.err;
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
// SIGINT/SIGTERM once the set is under way (its first figure drawn, in the staging folder): exit
// 130, and the folder as it was, here holding a file of the user's: a set is whole or absent.
TEST(FiguresCommand, InterruptLeavesTheFolderAsItWas) {
  for (const char* signal : {"INT", "TERM"}) {
    const TempDir dir(std::string("figures_interrupt_") + signal);
    const fs::path out = dir / "paper", code = dir / "code";
    fs::create_directories(out);
    std::ofstream(out / "notes.txt") << "the user's";
    // Built by appending: GCC 12 warns falsely (-Wrestrict) on "literal" + string&&.
    std::string cmd = "(cd ";
    cmd += TOPTRACE_SOURCE_DIR;
    cmd += " && ";
    cmd += TOPTRACE_BIN;
    cmd += " figures -o " + out.string() + " --quiet 2>" + (dir / "err").string();
    // Signal once the first figure file is drawn (the set is under way), at most after 60 s.
    cmd += " & pid=$!; for i in $(seq 600); do [ -n \"$(find " + out.string();
    cmd += " -name '*.png' 2>/dev/null)\" ] && break; sleep 0.1; done; kill -";
    cmd += signal;
    cmd += " $pid; wait $pid; echo $? > " + code.string() + ")";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    EXPECT_EQ(read_file(code), "130\n") << signal << read_file(dir / "err");
    const std::string err = read_file(dir / "err");
    EXPECT_NE(err.find(std::string("figures: interrupted by SIG") + signal), std::string::npos)
        << err;
    EXPECT_NE(err.find("nothing in " + out.string() + " was changed"), std::string::npos) << err;
    EXPECT_NE(err.find("index.html was not written"), std::string::npos) << err;
    std::vector<std::string> listing;
    for (const auto& e : fs::recursive_directory_iterator(out))
      listing.push_back(e.path().lexically_relative(out).string());
    EXPECT_EQ(listing, std::vector<std::string>{"notes.txt"});
    EXPECT_EQ(read_file(out / "notes.txt"), "the user's");
  }
}

}  // namespace
}  // namespace toptrace::app
