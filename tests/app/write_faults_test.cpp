// Fault injection through the real binary (issue 20): every command that writes is run once to
// count its writes, then with each of its 1st, 2nd, ..., n-th writes failing — ENOSPC from
// there on (a full disk stays full), and EIO just once (a failing disk) — by an
// LD_PRELOAD shim (write_fault_shim.cpp) that fails writes under the output folder only. After
// each run: exit code 1, the reason in the message, no temporary file, and every file there is a
// whole one: byte for byte the file the faultless run wrote, or the one that was there before.
// The same shim raises SIGINT at the first write and SIGTERM at the middle one, for the commands
// whose result is whole or absent: each stops with exit 130 (or completes), and again every file
// is whole. The scenes are 64x48 and a few frames, so that each test takes a few seconds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "small_figure_set.hpp"
#include "subprocess.hpp"
#include "temp_dir.hpp"

namespace toptrace::app {
namespace {

namespace fs = std::filesystem;
using Files = std::map<std::string, std::string>;  // relative path -> bytes

using toptrace::testing::kSourceDir;

// Every regular file under `dir`, by path relative to it.
Files snapshot(const fs::path& dir) {
  Files files;
  if (!fs::exists(dir)) return files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[e.path().lexically_relative(dir).string()] = read_file(e.path());
  return files;
}

void restore(const fs::path& dir, const Files& files) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& [name, bytes] : files) {
    fs::create_directories((dir / name).parent_path());
    std::ofstream(dir / name, std::ios::binary) << bytes;
  }
}

enum class Fault { Enospc, Eio, Sigterm, Sigint };

struct Run {
  int exit_code = -1;
  std::string err;
  long writes = 0;  // under the output folder, as the shim counted them
};

// `toptrace ARGS` with the shim: under `out`, the `at`-th write (0: none) fails or is signalled.
Run run_failing(const fs::path& work, const fs::path& out, const std::string& args, long at,
                Fault fault) {
  const fs::path count = work / "count", err = work / "stderr";
  fs::remove(count);
  std::string env = "LD_PRELOAD='" + std::string(WRITE_FAULT_SHIM) + "' TOPTRACE_FAULT_DIR='" +
                    out.string() + "' TOPTRACE_FAULT_AT=" + std::to_string(at) +
                    " TOPTRACE_FAULT_COUNT_FILE='" + count.string() + "'";
  switch (fault) {
    case Fault::Enospc:
      env += " TOPTRACE_FAULT_ERRNO=ENOSPC";  // and every later write
      break;
    case Fault::Eio:
      env += " TOPTRACE_FAULT_ERRNO=EIO TOPTRACE_FAULT_ONCE=1";
      break;
    case Fault::Sigterm:
      env += " TOPTRACE_FAULT_SIGNAL=TERM";
      break;
    case Fault::Sigint:
      env += " TOPTRACE_FAULT_SIGNAL=INT";
      break;
  }
#ifdef TOPTRACE_SANITIZED
  env += " ASAN_OPTIONS=verify_asan_link_order=0";  // the shim is preloaded before ASan
#endif
  const std::string command = "cd '" + kSourceDir.string() + "' && env " + env + " '" +
                              TOPTRACE_BIN + "' " + args + " >/dev/null 2>'" + err.string() + "'";
  const int status = std::system(command.c_str());
  Run r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = read_file(err);
  const std::string n = read_file(count);
  r.writes = n.empty() ? -1 : std::stol(n);
  return r;
}

// A command writing into `out`, from the inputs `prepare` makes under `in` and the state of
// `out` before it runs (`before`).
struct Case {
  std::string args;
  int reference_exit = 0;
};

// Every file under `out` is whole: as the faultless run wrote it, or as it was before.
void expect_whole_files(const fs::path& out, const Files& whole, const Files& before,
                        const std::string& reason) {
  EXPECT_FALSE(has_temp_files(out));
  for (const auto& [name, bytes] : snapshot(out)) {
    const std::string file = fs::path(name).filename().string();
    if (file == ".toptrace-files" || file == ".toptrace-figures") {  // a record: whole JSON
      EXPECT_TRUE(nlohmann::json::accept(bytes)) << name;
      continue;
    }
    if (file == "failed.json") {  // a sweep job's failure, with the reason
      EXPECT_NE(bytes.find(reason), std::string::npos) << name << ": " << bytes;
      continue;
    }
    const bool as_written = whole.count(name) && whole.at(name) == bytes;
    const bool as_before = before.count(name) && before.at(name) == bytes;
    EXPECT_TRUE(as_written || as_before) << name << " is not a whole file";
  }
}

// The faultless run of `c`: what it writes, and how many writes.
struct Reference {
  Files before, whole;
  long writes = 0;
};

Reference reference_run(const TempDir& dir, const Case& c) {
  const fs::path out = dir / "out";
  fs::create_directories(out);
  Reference ref;
  ref.before = snapshot(out);
  const Run r = run_failing(dir.path(), out, c.args, 0, Fault::Enospc);
  EXPECT_EQ(r.exit_code, c.reference_exit) << c.args << "\n" << r.err;
  EXPECT_GT(r.writes, 0) << c.args << ": the shim saw no write (not preloaded?)";
  ref.whole = snapshot(out);
  ref.writes = r.writes;
  std::printf("%ld writes: %s\n", r.writes, c.args.c_str());  // docs/robustness.md quotes them
  return ref;
}

struct Injection {
  long at;  // the write that fails or is signalled (1-based)
  Fault fault;
};

// Which writes fail: every one of them with each error (ENOSPC from there on, EIO at that write
// alone), two processes a write, the whole test some seconds. The sanitizer pass, several times
// slower, fails the middle write (ENOSPC) and the last (EIO): the error paths' leaks and
// undefined behaviour are what it adds.
std::vector<Injection> failures(long writes) {
  std::vector<Injection> plan;
#ifdef TOPTRACE_SANITIZED
  plan.push_back({(writes + 1) / 2, Fault::Enospc});
  plan.push_back({writes, Fault::Eio});
#else
  for (long n = 1; n <= writes; ++n) {
    plan.push_back({n, Fault::Enospc});
    plan.push_back({n, Fault::Eio});
  }
#endif
  return plan;
}

// Where a signal comes: SIGINT at the first write, SIGTERM (Slurm's) at the middle one. Not in
// the sanitizer pass: ReadBack's signal tests run there.
std::vector<Injection> signals(long writes) {
#ifdef TOPTRACE_SANITIZED
  (void)writes;
  return {};
#else
  return {{1, Fault::Sigint}, {(writes + 1) / 2, Fault::Sigterm}};
#endif
}

const char* reason_of(Fault fault) {
  switch (fault) {
    case Fault::Enospc:
      return "No space left on device";
    case Fault::Eio:
      return "Input/output error";
    case Fault::Sigterm:
      return "interrupted by SIGTERM";
    case Fault::Sigint:
      return "interrupted by SIGINT";
  }
  return "";
}

// Runs `c` once faultless to count its writes, then with writes failing (and, with
// `interruptible`, signalled) as planned above, and checks what is left each time: a failure
// exits 1 with the reason; a signal stops it (exit 130, saying so) or, at its last writes, lets
// it complete; every file is whole either way.
void expect_whole_after_faults(const TempDir& dir, const Case& c, bool interruptible = true) {
  const fs::path out = dir / "out";
  const Reference ref = reference_run(dir, c);
  std::vector<Injection> plan = failures(ref.writes);
  if (interruptible)
    for (const Injection& i : signals(ref.writes)) plan.push_back(i);
  for (const Injection& i : plan) {
    const std::string reason = reason_of(i.fault);
    SCOPED_TRACE(c.args + ": " + reason + " at write " + std::to_string(i.at) + " of " +
                 std::to_string(ref.writes));
    restore(out, ref.before);
    const Run r = run_failing(dir.path(), out, c.args, i.at, i.fault);
    const bool signalled = i.fault == Fault::Sigterm || i.fault == Fault::Sigint;
    if (signalled && r.exit_code == c.reference_exit) {
      EXPECT_EQ(snapshot(out), ref.whole) << "completed, but not as the faultless run";
      continue;
    }
    EXPECT_EQ(r.exit_code, signalled ? 130 : 1) << r.err;
    EXPECT_NE(r.err.find(reason), std::string::npos) << r.err;
    expect_whole_files(out, ref.whole, ref.before, signalled ? "" : reason);
  }
  restore(out, ref.before);
}

// A small scene with every kind of output: a still, an MP4, its frames (5 frames, 64x48) and
// the motion as glTF.
fs::path write_scene(const TempDir& dir, const std::string& outputs) {
  return dir.write("in.toml",
                   "title = \"Faults\"\n[body]\ncone = { mass = 0.1, height = 0.12, radius = "
                   "0.06 }\n[initial]\nmotion = \"sleeping\"\nomega3 = \"10 rev/s\"\n"
                   "[simulation]\nduration = 0.4\n[render]\nsize = \"64x48\"\nmsaa = 1\n"
                   "[animation]\nfps = 10\n" +
                       outputs);
}

TEST(WriteFaults, RenderOfEveryOutputKind) {
  const TempDir dir("faults-render");
  const fs::path scene = write_scene(dir,
                                     "[[output]]\nkind = \"png\"\npath = \"still.png\"\n"
                                     "[[output]]\nkind = \"mp4\"\npath = \"video/v.mp4\"\n"
                                     "[[output]]\nkind = \"frames\"\npath = \"frames\"\n"
                                     "[[output]]\nkind = \"gltf\"\npath = \"motion.glb\"\n");
  expect_whole_after_faults(dir,
                            {"render " + toptrace::testing::shell_quoted(scene) + " -o " +
                             toptrace::testing::shell_quoted(dir / "out") + " -q"},
                            false);
}

TEST(WriteFaults, RenderOfASegmentAndTheirMerge) {
  const TempDir dir("faults-segment");
  const fs::path scene = write_scene(dir, "");
  // 41 frames at 10 fps in GOPs of 20: three GOPs, two segments.
  const std::string flags = " --duration 4 --fps 10 -q";
  const Case segment{"render " + toptrace::testing::shell_quoted(scene) + " --mp4 " +
                     toptrace::testing::shell_quoted(dir / "out" / "seg1.mp4") + " --segment 1/2" +
                     flags};
  expect_whole_after_faults(dir, segment);
  fs::create_directories(dir / "in");
  for (int i = 1; i <= 2; ++i)
    ASSERT_EQ(run_toptrace("render " + toptrace::testing::shell_quoted(scene) + " --mp4 " +
                           toptrace::testing::shell_quoted(dir / "in" /
                                                           ("seg" + std::to_string(i) + ".mp4")) +
                           " --segment " + std::to_string(i) + "/2" + flags)
                  .exit_code,
              0);
  fs::remove_all(dir / "out");
  fs::create_directories(dir / "out");
  const Case merge{"merge -q " + toptrace::testing::shell_quoted(dir / "out" / "joined.mp4") + " " +
                   toptrace::testing::shell_quoted(dir / "in" / "seg1.mp4") + " " +
                   toptrace::testing::shell_quoted(dir / "in" / "seg2.mp4")};
  expect_whole_after_faults(dir, merge);
}

TEST(WriteFaults, SweepJobsAndTheirMerge) {
  const TempDir dir("faults-sweep");
  write_scene(dir, "[[output]]\nkind = \"png\"\npath = \"end.png\"\n");  // two 64x48 stills
  const fs::path sweep =
      dir.write("sweep.toml",
                "scene = \"in.toml\"\n[vary]\n\"initial.omega3\" = [\"1 rev/s\", \"10 rev/s\"]\n");
  const std::string base = "sweep " + toptrace::testing::shell_quoted(sweep) + " -o " +
                           toptrace::testing::shell_quoted(dir / "out");
  expect_whole_after_faults(dir, {base + " -q"});
  ASSERT_EQ(run_toptrace(base + " -q").exit_code, 0);  // the jobs, for the merge
  expect_whole_after_faults(dir, {base + " --merge"});
}

// A folder of two pictures and its library (recorded into `dir`/lib.json).
void pictures(const TempDir& dir) {
  const fs::path scene = write_scene(dir, "");
  for (const char* at : {"0.1", "0.3"})
    ASSERT_EQ(run_toptrace("render " + toptrace::testing::shell_quoted(scene) + " --png " +
                           toptrace::testing::shell_quoted(dir / "figs" /
                                                           (std::string("at") + at + ".png")) +
                           " --at " + at + " -q")
                  .exit_code,
              0);
}

TEST(WriteFaults, HashRecordCheckReportAndCompare) {
  const TempDir dir("faults-hash");
  fs::create_directories(dir / "figs");
  pictures(dir);
  const Case record{"hash --record " + toptrace::testing::shell_quoted(dir / "out" / "lib.json") +
                    " " + toptrace::testing::shell_quoted(dir / "figs")};
  expect_whole_after_faults(dir, record);
  ASSERT_EQ(run_toptrace("hash --record " + toptrace::testing::shell_quoted(dir / "lib.json") +
                         " " + toptrace::testing::shell_quoted(dir / "figs"))
                .exit_code,
            0);
  fs::remove(dir / "figs" / "at0.1.png");  // one entry missing, one new: the report shows both
  fs::copy_file(dir / "figs" / "at0.3.png", dir / "figs" / "new.png");
  fs::remove_all(dir / "out");
  const Case check{"hash --check " + toptrace::testing::shell_quoted(dir / "lib.json") + " " +
                       toptrace::testing::shell_quoted(dir / "figs") + " --report " +
                       toptrace::testing::shell_quoted(dir / "out" / "report"),
                   1};
  expect_whole_after_faults(dir, check);
  fs::remove_all(dir / "out");
  expect_whole_after_faults(
      dir,
      {"hash --compare " + toptrace::testing::shell_quoted(dir / "figs" / "at0.3.png") + " " +
       toptrace::testing::shell_quoted(dir / "figs" / "new.png") + " --diff " +
       toptrace::testing::shell_quoted(dir / "out" / "diff.png")},
      false);
}

TEST(WriteFaults, SimulateAndTable1) {
  const TempDir dir("faults-simulate");
  const fs::path scene = write_scene(dir, "");
  const Case simulate{"simulate " + toptrace::testing::shell_quoted(scene) + " --dt 0.001 -o " +
                      toptrace::testing::shell_quoted(dir / "out" / "s.csv")};
  expect_whole_after_faults(dir, simulate);
  fs::remove_all(dir / "out");
  expect_whole_after_faults(
      dir, {"table1 -o " + toptrace::testing::shell_quoted(dir / "out" / "t.md")}, false);
}

// One plot figure (PNG, PDF, SVG and CSV through Cairo and the writer), Table 1, the page.
TEST(WriteFaults, AFigureSet) {
  const TempDir dir("faults-figures");
  fs::create_directories(dir / "scenes");
  fs::copy_file(kSourceDir / "scenes/paper/fig-frequency-a.toml",
                dir / "scenes/fig-frequency-a.toml");
  const Case figures{"figures --scenes " + toptrace::testing::shell_quoted(dir / "scenes") +
                     " -o " + toptrace::testing::shell_quoted(dir / "out") + " --quiet"};
  expect_whole_after_faults(dir, figures);
}

// Every entry under `dir` (files, folders, links), by path relative to it.
std::vector<std::string> entries_under(const fs::path& dir) {
  std::vector<std::string> entries;
  if (!fs::exists(dir)) return entries;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    entries.push_back(e.path().lexically_relative(dir).string());
  std::sort(entries.begin(), entries.end());
  return entries;
}

// A figure set of one plot figure and, with `video`, a tiny video (0.4 s at 10 fps, 64x48: its
// MP4, glTF, NAME.viewer.js, viewer.js and three/) in `dir`/NAME.
fs::path figure_set_scenes(const TempDir& dir, const std::string& name, bool video) {
  return toptrace::testing::write_small_figure_set(dir / name, video);
}

bool is_record(const std::string& path) {
  return fs::path(path).filename() == ".toptrace-figures";
}

// `figures` into `out` as it is now (the user's files, an earlier set, or no folder at all), with
// every write failing (ENOSPC from there on, EIO once) and SIGINT at the first write, SIGTERM at
// the middle one: a set is whole or absent. Refused, failed or stopped (exit 1 with the reason,
// 130): the folder exactly as it was, every entry and every byte, no staging folder, no
// temporary file, no folder made. Completed (a signal at the last writes; a failure when the
// record's last update, after the set is in place, fails: the earlier set's files it no longer
// writes then stay, still recorded): exit 0, the faultless run's files.
void expect_figure_set_whole_or_absent(const TempDir& dir, const std::string& args) {
  const fs::path out = dir / "out";
  const bool absent = !fs::exists(out);
  const Files before = snapshot(out);
  const std::vector<std::string> entries_before = entries_under(out);
  const Run ref = run_failing(dir.path(), out, args, 0, Fault::Enospc);
  ASSERT_EQ(ref.exit_code, 0) << ref.err;
  ASSERT_GT(ref.writes, 0) << "the shim saw no write (not preloaded?)";
  const Files whole = snapshot(out);
  std::printf("%ld writes: %s\n", ref.writes, args.c_str());
  std::vector<Injection> plan = failures(ref.writes);
  for (const Injection& i : signals(ref.writes)) plan.push_back(i);
  for (const Injection& i : plan) {
    const std::string reason = reason_of(i.fault);
    SCOPED_TRACE(args + ": " + reason + " at write " + std::to_string(i.at) + " of " +
                 std::to_string(ref.writes));
    if (absent)
      fs::remove_all(out);
    else
      restore(out, before);
    ASSERT_EQ(entries_under(out), entries_before);
    const Run r = run_failing(dir.path(), out, args, i.at, i.fault);
    if (r.exit_code == 0) {
      const Files now = snapshot(out);
      for (const auto& [name, bytes] : whole)
        if (!is_record(name)) {
          EXPECT_TRUE(now.count(name) && now.at(name) == bytes) << name;
        }
      for (const auto& [name, bytes] : now)
        if (!whole.count(name)) {
          EXPECT_TRUE(before.count(name) && before.at(name) == bytes) << name;
        }
      EXPECT_FALSE(has_temp_files(out));
      continue;
    }
    const bool signalled = i.fault == Fault::Sigterm || i.fault == Fault::Sigint;
    EXPECT_EQ(r.exit_code, signalled ? 130 : 1) << r.err;
    EXPECT_NE(r.err.find(reason), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("nothing in " + out.string() + " was changed"), std::string::npos)
        << r.err;
    EXPECT_EQ(entries_under(out), entries_before);
    EXPECT_TRUE(snapshot(out) == before) << "a file changed";
    EXPECT_EQ(fs::exists(out), !absent);
  }
  if (absent)
    fs::remove_all(out);
  else
    restore(out, before);
}

// The set into a folder holding the user's files, at none of its paths (at one: refused before
// any write, figures_folder_safety_test.cpp); then over the set before it, with the user's files
// beside it, the new set dropping the video (its files and three/ are the earlier set's to
// remove); and into a folder that is not there yet.
TEST(WriteFaults, AFigureSetIntoAFolderHoldingTheUsersFiles) {
  const TempDir dir("faults-figures-users");
  const fs::path with_video = figure_set_scenes(dir, "scenes", true);
  const fs::path without = figure_set_scenes(dir, "scenes-no-video", false);
  const fs::path out = dir / "out";
  fs::create_directories(out / "three");
  std::ofstream(out / "notes.txt") << "the user's notes";
  std::ofstream(out / ".toptrace-write-check") << "the user's, named like the old write probe";
  std::ofstream(out / "three" / "mine.js") << "the user's script";
  const auto figures = [&](const fs::path& scenes) {
    return "figures --scenes " + toptrace::testing::shell_quoted(scenes) + " -o " +
           toptrace::testing::shell_quoted(out) + " --quiet";
  };
  expect_figure_set_whole_or_absent(dir, figures(with_video));
  ASSERT_EQ(run_toptrace(figures(with_video)).exit_code, 0);  // the earlier set
  expect_figure_set_whole_or_absent(dir, figures(without));
  fs::remove_all(out);
  expect_figure_set_whole_or_absent(dir, figures(without));
}

}  // namespace
}  // namespace toptrace::app
