// Inputs through the binary: every path flag of every command refuses an empty value by name
// (it was taken for "not given": `render --png ""` wrote the scene's default outputs instead), and
// a figures.toml or scene that is not a regular file is refused by `check` and `figures` in the
// same words, without blocking, before anything is written.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "app/commands.hpp"
#include "subprocess.hpp"

namespace toptrace::app {
namespace {

namespace fs = std::filesystem;
using toptrace::testing::kSourceDir;
using toptrace::testing::shell_quoted;

template <class M>
struct FlagMemberType;
template <class T, class C>
struct FlagMemberType<T C::*> {
  using type = T;
};

// "COMMAND NAMES" of every flag whose value is text and that is not marked a path
// (FlagSpec::file_path and the like), and the same of those that are.
struct TextFlags {
  std::set<std::string> paths, others;
};
template <class... Cmd>
TextFlags text_flags_of(CommandList<Cmd...>) {
  TextFlags out;
  const auto add = [&out](const auto& spec) {
    for (const auto& flag : spec.flags) {
      const bool text = std::visit(
          [](auto field) {
            using T = typename FlagMemberType<decltype(field)>::type;
            return std::is_same_v<T, std::string> || std::is_same_v<T, std::vector<std::string>> ||
                   std::is_same_v<T, std::optional<std::string>>;
          },
          flag.field);
      if (text)
        (flag.path_kind.empty() ? out.others : out.paths).insert(spec.name + " " + flag.names);
    }
  };
  (add(Cmd::spec()), ...);
  return out;
}

// A new flag whose value is text is a path (and then refuses "") or is listed here as not one.
TEST(EmptyPaths, EveryTextFlagIsAPathOrNamedHereAsNotOne) {
  const TextFlags flags = text_flags_of(Commands{});
  const std::set<std::string> not_paths = {
      "simulate --format", "simulate --columns", "simulate --events", "table1 --format",
      "render --at",       "render --size",      "render --duration", "render --length",
      "render --shutter",  "render --plot",      "render --backend",  "render --max-memory",
      "render --segment",  "sweep --shard",      "sweep --jobs",      "hash --format"};
  EXPECT_EQ(flags.others, not_paths);
  EXPECT_EQ(flags.paths.size(), 22u);  // each one a case of the next test
}

TEST(EmptyPaths, EveryPathFlagOfEveryCommandRefusesAnEmptyValueByName) {
  const TempDir dir("empty-paths");
  const std::string good = shell_quoted(kSourceDir / "scenes/sleeping.toml");
  const std::string sweep =
      shell_quoted(dir.write("sweep.toml", "scene = " + std::string("\"") +
                                               (kSourceDir / "scenes/sleeping.toml").string() +
                                               "\"\n[vary]\n\"initial.omega3\" = [\"1 rev/s\"]\n"));
  const std::string png = shell_quoted(dir.write("a.png", "x"));
  const std::string q = shell_quoted(dir.path());
  struct Case {
    std::string args;
    std::string flag;
    std::string kind;
  };
  const std::vector<Case> cases = {
      {"check ''", "scenes", "a file path"},
      {"simulate ''", "scene", "a file path"},
      {"simulate " + good + " -o ''", "--output", "a file path"},
      {"table1 -o ''", "--output", "a file path"},
      {"render ''", "scenes", "a file path"},
      {"render " + good + " -o ''", "--output-dir", "a folder path"},
      {"render " + good + " --png ''", "--png", "a file path"},
      {"render " + good + " --mp4 ''", "--mp4", "a file path"},
      {"render " + good + " --frames ''", "--frames", "a folder path"},
      {"render " + good + " --gltf ''", "--gltf", "a file path"},
      {"render " + good + " " + good + " --side-by-side ''", "--side-by-side", "a file path"},
      {"figures -o ''", "--output-dir", "a folder path"},
      {"figures --scenes '' -o " + q + "/f", "--scenes", "a folder path"},
      {"sweep ''", "sweep", "a file path"},
      {"sweep " + sweep + " -o ''", "--output-dir", "a folder path"},
      {"merge '' " + png, "output", "a file path"},
      {"merge " + q + "/j.mp4 ''", "segments", "a file path"},
      {"hash ''", "images", "a file or folder path"},
      {"hash --compare " + png + " ''", "images", "a file or folder path"},
      {"hash --compare " + png + " " + png + " --diff ''", "--diff", "a file path"},
      {"hash --record '' " + q, "--record", "a file path"},
      {"hash --check '' " + q, "--check", "a file path"},
      {"hash --check " + q + "/lib.json " + q + " --report ''", "--report", "a folder path"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args);
    const RunResult r = run_toptrace(c.args + " -q 2>&1 </dev/null");
    EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
    EXPECT_NE((r.out + r.err).find(c.flag + ": found \"\", expected " + c.kind), std::string::npos)
        << r.out << r.err;
  }
  // Nothing written: not the scene's default outputs, not a folder.
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir.path())) left.push_back(e.path().filename());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"a.png", "sweep.toml"}));
}

TEST(InputFiles, CheckAndFiguresRefuseAFigureSetFileOrSceneThatIsNotARegularFileAlike) {
  const TempDir dir("input-files");
  const fs::path scenes = dir.path() / "set";
  fs::create_directories(scenes);
  fs::copy_file(kSourceDir / "scenes/paper/fig-awakened.toml", scenes / "fig-awakened.toml");
  const fs::path set_file = scenes / "figures.toml";
  const std::string out = (dir.path() / "out").string();
  struct Kind {
    std::string what;
    void (*make)(const fs::path&);
  };
  const std::vector<Kind> kinds = {
      {"a FIFO", [](const fs::path& p) { ASSERT_EQ(::mkfifo(p.c_str(), 0600), 0); }},
      {"a folder", [](const fs::path& p) { fs::create_directories(p); }},
      {"a character device", [](const fs::path& p) { fs::create_symlink("/dev/zero", p); }},
  };
  for (const Kind& k : kinds) {
    SCOPED_TRACE(k.what);
    k.make(set_file);
    const std::string want = set_file.string() +
                             ": cannot read the figure set file (not a regular file: " + k.what +
                             ")";
    const RunResult check = run_toptrace("check " + shell_quoted(set_file) + " </dev/null");
    EXPECT_EQ(check.exit_code, 2) << check.err;
    EXPECT_NE(check.err.find(want), std::string::npos) << check.err;
    const RunResult figures = run_toptrace("figures --scenes " + shell_quoted(scenes) + " -o " +
                                           shell_quoted(out) + " -q </dev/null");
    EXPECT_EQ(figures.exit_code, 2) << figures.err;
    EXPECT_NE(figures.err.find(want), std::string::npos) << figures.err;
    EXPECT_FALSE(fs::exists(out));
    fs::remove(set_file);
  }
  // A scene: `check` of a FIFO returned only when something wrote to it; in the set's folder, a
  // FIFO named like a scene was skipped while `check` refused it.
  const fs::path fifo = scenes / "fig-fifo.toml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string want =
      fifo.string() + ": cannot read the scene file (not a regular file: a FIFO)";
  const RunResult check = run_toptrace("check " + shell_quoted(fifo) + " </dev/null");
  EXPECT_EQ(check.exit_code, 2) << check.err;
  EXPECT_NE(check.err.find(want), std::string::npos) << check.err;
  const RunResult figures = run_toptrace("figures --scenes " + shell_quoted(scenes) + " -o " +
                                         shell_quoted(out) + " -q </dev/null");
  EXPECT_EQ(figures.exit_code, 2) << figures.err;
  EXPECT_NE(figures.err.find(want), std::string::npos) << figures.err;
  EXPECT_FALSE(fs::exists(out));
}

// What the plot would refuse while drawing (markup, a text too long) was refused by `figures` only
// then, without file:line:column, after the other figures were rewritten; `check` passed it. Now
// both refuse it in the same words, `figures` before it writes anything. And a log axis of values
// that are all 0 (energy_error of a body at rest), refused while drawing with advice no scene key
// could follow, is drawn: an empty panel, said in a note.
TEST(InputFiles, CheckRefusesWhatFiguresWouldAndFiguresRefusesItBeforeWriting) {
  const TempDir dir("one-validation-path");
  const fs::path scenes = dir.path() / "set";
  fs::create_directories(scenes);
  fs::copy_file(kSourceDir / "scenes/paper/fig-awakened.toml", scenes / "fig-awakened.toml");
  std::string angles = read_file(kSourceDir / "scenes/textbook/fig-angles.toml");
  const std::string y = "y = [\"theta\", \"phi_dot\", \"psi_dot\"]";
  ASSERT_NE(angles.find(y), std::string::npos);
  angles.replace(angles.find(y), y.size(), "y = [\"theta\"]\ntitles = [\"a^\"]");
  const fs::path bad = dir.write("set/fig-bad.toml", angles);
  const std::string out = (dir.path() / "out").string();
  const auto line = 1 + std::count(angles.begin(), angles.begin() + angles.find("titles"), '\n');
  const std::string title_refusal = bad.string() + ":" + std::to_string(line) +
                                    ":11: figure.titles[0]: found text that is not plot markup: "
                                    "nothing after '^' in \"a^\"";
  const RunResult check = run_toptrace("check " + shell_quoted(bad));
  EXPECT_EQ(check.exit_code, 2) << check.err;
  EXPECT_NE(check.err.find(title_refusal), std::string::npos) << check.err;
  const RunResult figures =
      run_toptrace("figures --scenes " + shell_quoted(scenes) + " -o " + shell_quoted(out) + " -q");
  EXPECT_EQ(figures.exit_code, 2) << figures.err;
  EXPECT_NE(figures.err.find(title_refusal), std::string::npos) << figures.err;
  EXPECT_FALSE(fs::exists(out));  // nothing written, not even the folder

  // energy_error of a body at rest upright: every sample 0 on a log axis.
  std::string rest = read_file(kSourceDir / "scenes/textbook/fig-angles.toml");
  for (const auto& [from, to] :
       std::vector<std::pair<std::string, std::string>>{{y, "y = [\"energy_error\"]"},
                                                        {"theta = \"30 deg\"", "theta = 0"},
                                                        {"psi_dot = \"10 rev/s\"", "psi_dot = 0"},
                                                        {"duration = 1.0", "duration = 0.1"}}) {
    ASSERT_NE(rest.find(from), std::string::npos) << from;
    rest.replace(rest.find(from), from.size(), to);
  }
  fs::remove(bad);
  fs::remove(scenes / "fig-awakened.toml");
  dir.write("set/fig-rest.toml", rest);
  EXPECT_EQ(run_toptrace("check " + shell_quoted(scenes / "fig-rest.toml")).exit_code, 0);
  const RunResult drawn =
      run_toptrace("figures --scenes " + shell_quoted(scenes) + " -o " + shell_quoted(out) + " -q");
  EXPECT_EQ(drawn.exit_code, 0) << drawn.err;
  EXPECT_TRUE(fs::exists(fs::path(out) / "fig-angles.png"));
  EXPECT_NE(read_file(fs::path(out) / "figures.json")
                .find("energy_error: every sample is 0 (the energy is kept to the last bit"),
            std::string::npos);
}

// `check DIR/figures.toml` refuses what concerns several scenes at once, as `figures` does
// before any work: two scenes naming one figure, an `order` entry no scene makes. The whole list
// of refusals is bounded (a million bad names: 50 named, then how many more).
TEST(InputFiles, CheckOfAFigureSetFileRefusesWhatTheWholeSetWould) {
  const TempDir dir("check-the-set");
  const fs::path scenes = dir.path() / "set";
  fs::create_directories(scenes);
  fs::copy_file(kSourceDir / "scenes/textbook/fig-angles.toml", scenes / "fig-angles.toml");
  fs::copy_file(kSourceDir / "scenes/textbook/fig-angles.toml", scenes / "fig-twice.toml");
  std::string order = "title = \"A set\"\norder = [";
  for (int i = 0; i < 60; ++i)
    order += (i ? ", " : "") + std::string("\"missing-") + std::to_string(i) + "\"";
  order += "]\n";
  const fs::path set_file = dir.write("set/figures.toml", order);
  const RunResult check = run_toptrace("check " + shell_quoted(set_file));
  EXPECT_EQ(check.exit_code, 2) << check.err;
  EXPECT_NE(check.err.find("figure.name: found \"fig-angles\", which another scene in"),
            std::string::npos)
      << check.err;
  EXPECT_NE(check.err.find("found \"missing-0\", which no scene in"), std::string::npos)
      << check.err;
  EXPECT_NE(check.err.find("... and 11 more"), std::string::npos) << check.err;  // 61 refusals
  EXPECT_EQ(check.err.find("missing-59"), std::string::npos) << check.err;
  const std::string out = (dir.path() / "out").string();
  const RunResult figures =
      run_toptrace("figures --scenes " + shell_quoted(scenes) + " -o " + shell_quoted(out) + " -q");
  EXPECT_EQ(figures.exit_code, 2) << figures.err;
  EXPECT_NE(figures.err.find("... and 11 more"), std::string::npos) << figures.err;
  EXPECT_FALSE(fs::exists(out));
  fs::remove(scenes / "fig-twice.toml");
  dir.write("set/figures.toml", "title = \"A set\"\norder = [\"fig-angles\"]\n");
  const RunResult fine = run_toptrace("check " + shell_quoted(set_file));
  EXPECT_EQ(fine.exit_code, 0) << fine.err;
  EXPECT_NE(fine.out.find("1 figures"), std::string::npos) << fine.out;
}

// A FIFO where a picture, a video segment or a sweep file is read: refused by name at once (the
// PNG reader, libavformat and the folder walk of `hash --record` would have waited for a writer).
TEST(InputFiles, APictureSegmentOrSweepFileThatIsAFifoIsRefusedNotWaitedOn) {
  const TempDir dir("input-fifos");
  const fs::path figs = dir.path() / "figs";
  fs::create_directories(figs);
  const fs::path png = figs / "still.png", mp4 = dir.path() / "seg.mp4",
                 sweep = dir.path() / "sweep.toml";
  for (const fs::path& p : {png, mp4, sweep}) ASSERT_EQ(::mkfifo(p.c_str(), 0600), 0);
  const std::string fifo = " (not a regular file: a FIFO)";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"hash " + shell_quoted(png), png.string() + ": cannot read the PNG" + fifo},
      {"hash --record " + shell_quoted(dir.path() / "lib.json") + " " + shell_quoted(figs),
       png.string() + ": cannot read the PNG" + fifo},
      {"merge " + shell_quoted(dir.path() / "joined.mp4") + " " + shell_quoted(mp4),
       mp4.string() + ": cannot read the segment" + fifo},
      {"sweep " + shell_quoted(sweep) + " --list",
       sweep.string() + ": cannot read the sweep file" + fifo},
  };
  for (const auto& [args, want] : cases) {
    SCOPED_TRACE(args);
    const RunResult r = run_toptrace(args + " </dev/null");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(want), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir.path() / "lib.json"));
  EXPECT_FALSE(fs::exists(dir.path() / "joined.mp4"));
}

// A 30 000-character caption line killed `check` and `figures` with SIGSEGV (std::regex_match
// recursed once per character); now both refuse it by line, exit 2, and figures writes nothing.
TEST(InputFiles, AHugeCaptionLineIsRefusedByCheckAndFiguresNotACrash) {
  const TempDir dir("input-caption");
  fs::create_directories(dir.path() / "set");
  std::string scene = read_file(kSourceDir / "scenes/textbook/fig-angles.toml");
  scene =
      "# Fig. \"A\": \"" + std::string(30000, 'x') + "\"\n" + scene.substr(scene.find('\n') + 1);
  const fs::path file = dir.write("set/fig-caption.toml", scene);
  const std::string want =
      file.string() + ":1:1: the caption line is 30014 bytes long, expected at most 2000";
  const RunResult check = run_toptrace("check " + shell_quoted(file));
  EXPECT_EQ(check.exit_code, 2) << check.err.substr(0, 300);
  EXPECT_NE(check.err.find(want), std::string::npos) << check.err.substr(0, 300);
  const RunResult figures = run_toptrace("figures --scenes " + shell_quoted(dir.path() / "set") +
                                         " -o " + shell_quoted(dir.path() / "out") + " -q");
  EXPECT_EQ(figures.exit_code, 2) << figures.err.substr(0, 300);
  EXPECT_NE(figures.err.find(want), std::string::npos) << figures.err.substr(0, 300);
  EXPECT_FALSE(fs::exists(dir.path() / "out"));
}

}  // namespace
}  // namespace toptrace::app
