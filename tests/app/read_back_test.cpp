// Issue 20's classes of fault, each through the binary: what a command reads back is input
// (a forged result.json, a hash library, a segment's tag), every write is confined (linked job,
// thumbs and thumbnail folders refused), nothing of the user's is deleted or replaced (a report
// folder that is the checked one, a library folder named like thumbnails, an output that is an
// input), and a final path holds a whole result or nothing (a truncated segment, SIGTERM during a
// segment and during a figure set, a refused render, a rerun with fewer frames).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "media/png.hpp"
#include "mp4_probe.hpp"
#include "subprocess.hpp"
#include "temp_dir.hpp"

namespace toptrace::app {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

using toptrace::testing::contains;
using toptrace::testing::kSourceDir;

// The small sweep of tests/sweep/data, two jobs, run into DIR/out.
struct Sweep {
  TempDir dir{"readback-sweep"};
  fs::path out = dir / "out";
  Sweep() {
    fs::copy_file(kSourceDir / "tests/sweep/data/small_scene.toml", dir / "small_scene.toml");
    dir.write("sweep.toml",
              "scene = \"small_scene.toml\"\n[vary]\n\"initial.psi_dot\" = [\"1 rev/s\", "
              "\"10 rev/s\"]\n");
  }
  RunResult run(const std::string& flags = " -q") const {
    return run_toptrace("sweep " + toptrace::testing::shell_quoted(dir / "sweep.toml") + " -o " +
                        toptrace::testing::shell_quoted(out) + flags);
  }
  fs::path result(int job) const { return out / ("job-000" + std::to_string(job)) / "result.json"; }
};

TEST(ReadBack, AForgedResultJsonIsRefusedByKeyAndNothingIsWrittenOutside) {
  const Sweep s;
  ASSERT_EQ(s.run().exit_code, 0);
  const fs::path outside = s.dir / "x";
  Json r = Json::parse(read_file(s.result(1)));
  r["folder"] = "../../../" + outside.lexically_relative("/").string();
  r["outputs"] = {"../../escape.png"};
  std::ofstream(s.result(1)) << r.dump(2);
  Json q = Json::parse(read_file(s.result(0)));
  q["folder"] = "job-0000\" onerror=\"alert(1)";
  std::ofstream(s.result(0)) << q.dump(2);
  const RunResult m = s.run(" --merge");
  EXPECT_EQ(m.exit_code, 2) << m.err;
  EXPECT_TRUE(contains(m.err, "unreadable: job 1 (job-0001): " + s.result(1).string() +
                                  ": outputs[0]: found \"../../escape.png\", expected a path "
                                  "inside the folder (no '..' component)"))
      << m.err;
  EXPECT_TRUE(contains(m.err, "unreadable: job 0 (job-0000): " + s.result(0).string() +
                                  ": job: found job 0 in folder \"job-0000\" onerror"))
      << m.err;
  EXPECT_FALSE(fs::exists(outside));
  EXPECT_FALSE(fs::exists(s.dir / "escape.png"));
  EXPECT_FALSE(fs::exists(s.out / "thumbs"));  // no job was complete
  const std::string page = read_file(s.out / "index.html");
  EXPECT_FALSE(contains(page, "onerror=\"")) << page;  // the text is escaped, not markup
  EXPECT_TRUE(contains(page, "onerror=&quot;alert(1)")) << page;
  // A corrupt one is unreadable with its reason, not "missing".
  std::ofstream(s.result(1)) << "{ \"job\": 1,";
  const RunResult corrupt = s.run(" --merge");
  EXPECT_EQ(corrupt.exit_code, 2);
  EXPECT_TRUE(contains(
      corrupt.err, "unreadable: job 1 (job-0001): " + s.result(1).string() + ": not valid JSON"))
      << corrupt.err;
  EXPECT_FALSE(contains(corrupt.err, "missing: job 1")) << corrupt.err;
  // Running the sweep again redoes both jobs, and the merge is whole again.
  ASSERT_EQ(s.run().exit_code, 0);
  EXPECT_EQ(s.run(" --merge").exit_code, 0);
}

TEST(ReadBack, LinkedJobAndThumbsFoldersAreRefusedAndTheirTargetsUntouched) {
  const Sweep s;
  const fs::path elsewhere = s.dir / "elsewhere";
  fs::create_directories(elsewhere);
  fs::create_directories(s.out);
  fs::create_directory_symlink(elsewhere, s.out / "job-0001");
  const RunResult r = s.run();
  EXPECT_EQ(r.exit_code, 1) << r.err;                                   // job 1 failed, job 0 done
  EXPECT_TRUE(contains(r.err, "failed: job 1 (job-0001): ")) << r.err;  // also with -q
  EXPECT_TRUE(contains(
      r.err, "refusing to write through the symbolic link " + (s.out / "job-0001").string()))
      << r.err;
  EXPECT_TRUE(contains(r.err, "and its failed.json could not be written")) << r.err;
  EXPECT_TRUE(fs::is_empty(elsewhere));
  EXPECT_TRUE(fs::exists(s.result(0)));
  const RunResult m = s.run(" --merge");
  EXPECT_EQ(m.exit_code, 2) << m.err;
  EXPECT_TRUE(contains(m.err, "unreadable: job 1 (job-0001)")) << m.err;
  EXPECT_TRUE(contains(m.err, "symbolic link")) << m.err;
  EXPECT_TRUE(fs::is_empty(elsewhere));
  // A linked thumbs folder: the merge refuses to write through it.
  fs::remove(s.out / "job-0001");
  ASSERT_EQ(s.run().exit_code, 0);
  fs::remove_all(s.out / "thumbs");
  fs::create_directory_symlink(elsewhere, s.out / "thumbs");
  const RunResult t = s.run(" --merge");
  EXPECT_EQ(t.exit_code, 2) << t.err;
  EXPECT_TRUE(
      contains(t.err, "refusing to write through the symbolic link " + (s.out / "thumbs").string()))
      << t.err;
  EXPECT_TRUE(fs::is_empty(elsewhere));
}

TEST(ReadBack, AFailureRecordThatCannotBeWrittenKeepsTheJobsErrorAndTheSweepGoesOn) {
  const Sweep s;
  // Job 0's scene is refused only when it runs: its output folder is a file.
  fs::create_directories(s.out / "job-0000");
  fs::create_directories(s.out / "job-0000" / "end.png");  // the still's name is a folder
  fs::create_directories(s.out / "job-0000" / "failed.json");
  const RunResult r = s.run();
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(contains(r.err, "failed: job 0 (job-0000): ")) << r.err;  // also with -q
  EXPECT_TRUE(contains(r.err, "end.png: it is a folder")) << r.err;
  EXPECT_TRUE(contains(r.err, "and its failed.json could not be written")) << r.err;
  EXPECT_TRUE(contains(r.err, "sweep: 2 of 2 jobs run here, 1 failed")) << r.err;
  EXPECT_TRUE(fs::exists(s.result(1)));
}

// Runs `toptrace ARGS` (in the source folder) and sends it SIGTERM once a file whose name starts
// with `temp` is in `folder` (the work is being written): its exit code ("130\n") and stderr.
std::pair<std::string, std::string> sigterm_once_written(const TempDir& dir,
                                                         const std::string& args,
                                                         const fs::path& folder,
                                                         const std::string& temp) {
  const std::string cmd = "cd " + toptrace::testing::shell_quoted(kSourceDir) + " && ('" +
                          std::string(TOPTRACE_BIN) + "' " + args + " 2>" +
                          toptrace::testing::shell_quoted(dir / "err") +
                          " & pid=$!; for i in $(seq 600); do find " +
                          toptrace::testing::shell_quoted(folder) + " -name '*" + temp +
                          "*' 2>/dev/null | grep -q . && break; sleep 0.05; done; kill -TERM $pid; "
                          "wait $pid; echo $? >" +
                          toptrace::testing::shell_quoted(dir / "code") + ")";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
  return {read_file(dir / "code"), read_file(dir / "err")};
}

// A figure set with one figure (fig-frequency-a) in DIR/scenes.
fs::path one_figure(const TempDir& dir, const std::string& edit_from = "",
                    const std::string& edit_to = "") {
  fs::create_directories(dir / "scenes");
  std::string text = read_file(kSourceDir / "scenes/paper/fig-frequency-a.toml");
  if (!edit_from.empty()) text.replace(text.find(edit_from), edit_from.size(), edit_to);
  std::ofstream(dir / "scenes" / "fig-frequency-a.toml") << text;
  return dir / "scenes";
}

TEST(ReadBack, AFigureNamedLikeTheSetsOwnFilesOrTooLongIsRefusedBeforeAnyWork) {
  for (const std::string name : {"table1", "figures"}) {
    const TempDir dir("readback-figure-name");
    const fs::path scenes =
        one_figure(dir, "name = \"fig-frequency-a\"", "name = \"" + name + "\"");
    const RunResult r = run_toptrace("figures --scenes " + toptrace::testing::shell_quoted(scenes) +
                                     " -o " + toptrace::testing::shell_quoted(dir / "out") + " -q");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    // Refused where the name is written (the scene layer's rule, which `check` applies too).
    EXPECT_TRUE(contains(r.err, "fig-frequency-a.toml:"));
    EXPECT_TRUE(contains(r.err, ": figure.name: found \"" + name +
                                    "\", the name of the figure set's own " + name + "."))
        << r.err;
    EXPECT_FALSE(fs::exists(dir / "out"));
  }
  const TempDir dir("readback-figure-long");
  const fs::path scenes =
      one_figure(dir, "name = \"fig-frequency-a\"", "name = \"" + std::string(300, 'a') + "\"");
  const RunResult r = run_toptrace("figures --scenes " + toptrace::testing::shell_quoted(scenes) +
                                   " -o " + toptrace::testing::shell_quoted(dir / "out") + " -q");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "figure.name: found \"aaaa")) << r.err;
  EXPECT_TRUE(contains(r.err, "(300 characters), expected a file stem of 1 to 100 characters"))
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(ReadBack, AnInterruptedRerunOfAFigureSetLeavesTheEarlierSetAsItWas) {
  const TempDir dir("readback-figures-rerun");
  fs::create_directories(dir / "scenes");
  fs::copy_file(kSourceDir / "scenes/paper/fig-frequency-a.toml",
                dir / "scenes/fig-frequency-a.toml");
  // The paper's sleeping-top video, smaller: 4 s at 30 fps, 320x240 (about a second to render).
  std::string video = read_file(kSourceDir / "scenes/paper/video-sleeping.toml");
  for (const auto& [from, to] :
       {std::pair{"duration = 10.0", "duration = 4.0"},
        std::pair{"size = \"1280x720\"", "size = \"320x240\""}, std::pair{"fps = 60", "fps = 30"}})
    video.replace(video.find(from), std::string(from).size(), to);
  std::ofstream(dir / "scenes/video-sleeping.toml") << video;
  const std::string args = "figures --scenes " + toptrace::testing::shell_quoted(dir / "scenes") +
                           " -o " + toptrace::testing::shell_quoted(dir / "out") + " --quiet";
  ASSERT_EQ(run_toptrace(args).exit_code, 0);
  ASSERT_TRUE(fs::exists(dir / "out" / "index.html"));
  std::map<std::string, std::string> earlier;  // every file of the earlier set, with its bytes
  for (const auto& e : fs::recursive_directory_iterator(dir / "out"))
    earlier[e.path().lexically_relative(dir / "out").string()] =
        e.is_regular_file() ? read_file(e.path()) : "(folder)";
  // Again, with SIGTERM once the video is being encoded (its temporary file is there).
  const auto [code, err] = sigterm_once_written(dir, args, dir / "out", "sleeping.mp4.tmp-");
  EXPECT_EQ(code, "130\n") << err;
  EXPECT_TRUE(contains(err, "nothing in " + (dir / "out").string() + " was changed")) << err;
  // The earlier set, its page and its video as they were: a set goes into place whole or not.
  std::map<std::string, std::string> after;
  for (const auto& e : fs::recursive_directory_iterator(dir / "out"))
    after[e.path().lexically_relative(dir / "out").string()] =
        e.is_regular_file() ? read_file(e.path()) : "(folder)";
  EXPECT_TRUE(after == earlier) << "the folder changed";
  EXPECT_FALSE(has_temp_files(dir / "out"));
}

TEST(ReadBack, TheReportFolderMustNotBeTheCheckedOneNorHoldTheUsersFiles) {
  const TempDir dir("readback-report");
  const fs::path figs = dir / "figs";
  fs::create_directories(figs);
  const fs::path scene = kSourceDir / "tests/sweep/data/small_scene.toml";
  ASSERT_EQ(run_toptrace("render " + toptrace::testing::shell_quoted(scene) + " --png " +
                         toptrace::testing::shell_quoted(figs / "a.png") + " -q")
                .exit_code,
            0);
  std::ofstream(figs / "notes.diff.png") << "the user's";  // named like a report file
  const std::string lib = toptrace::testing::shell_quoted(dir / "lib.json");
  ASSERT_EQ(
      run_toptrace("hash --record " + lib + " " + toptrace::testing::shell_quoted(figs)).exit_code,
      2)
      << "notes.diff.png is no PNG";
  fs::remove(figs / "notes.diff.png");
  ASSERT_EQ(
      run_toptrace("hash --record " + lib + " " + toptrace::testing::shell_quoted(figs)).exit_code,
      0);
  media::write_png(figs / "notes.diff.png", media::read_png(figs / "a.png"));
  const RunResult same =
      run_toptrace("hash --check " + lib + " " + toptrace::testing::shell_quoted(figs) +
                   " --report " + toptrace::testing::shell_quoted(figs));
  EXPECT_EQ(same.exit_code, 2) << same.err;
  EXPECT_TRUE(contains(same.err, "--report: " + figs.string() + " is a folder being checked"))
      << same.err;
  EXPECT_TRUE(fs::exists(figs / "notes.diff.png"));
  // A folder of the user's holding files with a report's names is refused, not emptied.
  const fs::path mine = dir / "mine";
  fs::create_directories(mine);
  std::ofstream(mine / "index.html") << "my page";
  const RunResult foreign =
      run_toptrace("hash --check " + lib + " " + toptrace::testing::shell_quoted(figs) +
                   " --report " + toptrace::testing::shell_quoted(mine));
  EXPECT_EQ(foreign.exit_code, 2) << foreign.err;
  EXPECT_TRUE(contains(foreign.err,
                       "holds files with a report's names that no report of "
                       "toptrace wrote (index.html)"))
      << foreign.err;
  EXPECT_EQ(read_file(mine / "index.html"), "my page");
  // A report folder of its own is written, and a second report replaces only its own files.
  const fs::path report = dir / "report";
  EXPECT_EQ(run_toptrace("hash --check " + lib + " " + toptrace::testing::shell_quoted(figs) +
                         " --report " + toptrace::testing::shell_quoted(report))
                .exit_code,
            1);  // notes.diff.png is new
  EXPECT_TRUE(fs::exists(report / "notes.diff.png.result.png"));
  fs::remove(figs / "notes.diff.png");
  EXPECT_EQ(run_toptrace("hash --check " + lib + " " + toptrace::testing::shell_quoted(figs) +
                         " --report " + toptrace::testing::shell_quoted(report))
                .exit_code,
            0);
  EXPECT_FALSE(fs::exists(report / "notes.diff.png.result.png"));  // the old report's, removed
  EXPECT_TRUE(fs::exists(report / "index.html"));
}

TEST(ReadBack, RecordingNeverRemovesOrWritesThroughWhatIsNotTheLibrarys) {
  const TempDir dir("readback-record");
  const fs::path scene = kSourceDir / "tests/sweep/data/small_scene.toml";
  // The folder recorded is itself named like the library's thumbnails: refused, kept.
  const fs::path originals = dir / "lib.thumbs";
  fs::create_directories(originals);
  ASSERT_EQ(run_toptrace("render " + toptrace::testing::shell_quoted(scene) + " --png " +
                         toptrace::testing::shell_quoted(originals / "a.png") + " -q")
                .exit_code,
            0);
  const RunResult named =
      run_toptrace("hash --record " + toptrace::testing::shell_quoted(dir / "lib.json") + " " +
                   toptrace::testing::shell_quoted(originals));
  EXPECT_EQ(named.exit_code, 2) << named.err;
  EXPECT_TRUE(contains(named.err, "is the library's thumbnail folder")) << named.err;
  EXPECT_TRUE(fs::exists(originals / "a.png"));
  // A PNG of the user's in the thumbnail folder survives a new recording.
  const fs::path figs = dir / "figs";
  fs::create_directories(figs);
  fs::copy_file(originals / "a.png", figs / "a.png");
  ASSERT_EQ(run_toptrace("hash --record " + toptrace::testing::shell_quoted(dir / "lib.json") +
                         " " + toptrace::testing::shell_quoted(figs))
                .exit_code,
            0);
  EXPECT_TRUE(fs::exists(originals / "a.png"));
  // A linked thumbnail folder is refused and its target untouched.
  const fs::path elsewhere = dir / "elsewhere";
  fs::create_directories(elsewhere);
  fs::create_directory_symlink(elsewhere, dir / "other.thumbs");
  const RunResult linked =
      run_toptrace("hash --record " + toptrace::testing::shell_quoted(dir / "other.json") + " " +
                   toptrace::testing::shell_quoted(figs));
  EXPECT_EQ(linked.exit_code, 2) << linked.err;
  EXPECT_TRUE(contains(
      linked.err, "refusing to write through the symbolic link " + (dir / "other.thumbs").string()))
      << linked.err;
  EXPECT_TRUE(fs::is_empty(elsewhere));
  EXPECT_FALSE(fs::exists(dir / "other.json"));
  // A file that is not a library is not replaced by one.
  std::ofstream(dir / "data.json") << "{\"mine\": true}\n";
  const RunResult json =
      run_toptrace("hash --record " + toptrace::testing::shell_quoted(dir / "data.json") + " " +
                   toptrace::testing::shell_quoted(figs));
  EXPECT_EQ(json.exit_code, 2) << json.err;
  EXPECT_TRUE(contains(json.err, "--record replaces only a hash library")) << json.err;
  EXPECT_EQ(read_file(dir / "data.json"), "{\"mine\": true}\n");
}

TEST(ReadBack, AForgedHashLibraryIsRefusedByKey) {
  const TempDir dir("readback-library");
  const fs::path figs = dir / "figs";
  fs::create_directories(figs);
  ASSERT_EQ(run_toptrace(
                "render " +
                toptrace::testing::shell_quoted(kSourceDir / "tests/sweep/data/small_scene.toml") +
                " --png " + toptrace::testing::shell_quoted(figs / "a.png") + " -q")
                .exit_code,
            0);
  const fs::path lib = dir / "lib.json";
  ASSERT_EQ(run_toptrace("hash --record " + toptrace::testing::shell_quoted(lib) + " " +
                         toptrace::testing::shell_quoted(figs))
                .exit_code,
            0);
  const Json good = Json::parse(read_file(lib));
  struct Case {
    std::string key, value, says;
  };
  for (const Case& c : {
           Case{"thumbnail", "../../../../etc/some.png",
                "entries.a.png.baselines[0]: key 'thumbnail': found \"../../../../etc/some.png\", "
                "expected a path inside the folder (no '..' component)"},
           Case{"thumbnail", "/etc/some.png", "expected a path relative to the folder"},
           Case{"sha256", std::string(64, 'Z'), "key 'sha256' must be 64 lowercase hex digits"},
       }) {
    Json forged = good;
    forged["entries"]["a.png"]["baselines"][0][c.key] = c.value;
    std::ofstream(lib) << forged.dump(2);
    const RunResult r = run_toptrace("hash --check " + toptrace::testing::shell_quoted(lib) + " " +
                                     toptrace::testing::shell_quoted(figs) + " --report " +
                                     toptrace::testing::shell_quoted(dir / "report"));
    EXPECT_EQ(r.exit_code, 2) << c.value << "\n" << r.err;
    EXPECT_TRUE(contains(r.err, lib.string() + ": ")) << r.err;
    EXPECT_TRUE(contains(r.err, c.says)) << r.err;
    EXPECT_FALSE(fs::exists(dir / "report"));
  }
}

// The small scene at 30 fps for `seconds`: 30 s + 1 frames, GOPs of 60.
std::string render_args(const fs::path& mp4, double seconds) {
  return "render " +
         toptrace::testing::shell_quoted(kSourceDir / "tests/sweep/data/small_scene.toml") +
         " --mp4 " + toptrace::testing::shell_quoted(mp4) + " --fps 30 --duration " +
         std::to_string(seconds) + " -q";
}

TEST(ReadBack, SegmentsWhoseLastGopIsALoneFrameAreJoined) {
  const TempDir dir("readback-lone");
  // 121 frames: GOPs of 60, 60 and 1; segment 2 of 2 is 61 frames, the last a GOP of its own.
  ASSERT_EQ(run_toptrace(render_args(dir / "whole.mp4", 4)).exit_code, 0);
  for (int i = 1; i <= 2; ++i)
    ASSERT_EQ(run_toptrace(render_args(dir / ("s" + std::to_string(i) + ".mp4"), 4) +
                           " --segment " + std::to_string(i) + "/2")
                  .exit_code,
              0);
  const RunResult m = run_toptrace("merge " + toptrace::testing::shell_quoted(dir / "j.mp4") + " " +
                                   toptrace::testing::shell_quoted(dir / "s1.mp4") + " " +
                                   toptrace::testing::shell_quoted(dir / "s2.mp4"));
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_TRUE(contains(m.err, "(2 segments, 121 frames, 4.033 s)")) << m.err;
  const auto whole = media::testing::decode_mp4(dir / "whole.mp4");
  const auto joined = media::testing::decode_mp4(dir / "j.mp4");
  ASSERT_EQ(joined.rgba.size(), 121u);
  for (std::size_t k = 0; k < whole.rgba.size(); ++k)
    EXPECT_EQ(joined.rgba[k].rgba, whole.rgba[k].rgba) << "frame " << k;
}

TEST(ReadBack, ATruncatedOrForgedSegmentIsRefusedByNameBeforeAnyWork) {
  const TempDir dir("readback-truncated");
  for (int i = 1; i <= 2; ++i)
    ASSERT_EQ(run_toptrace(render_args(dir / ("s" + std::to_string(i) + ".mp4"), 3.4) +
                           " --segment " + std::to_string(i) + "/2")
                  .exit_code,
              0);
  const std::string s2 = read_file(dir / "s2.mp4");
  const std::string join = "merge " + toptrace::testing::shell_quoted(dir / "j.mp4") + " " +
                           toptrace::testing::shell_quoted(dir / "s1.mp4") + " ";
  // Its last bytes cut off: the index (moov, at the front) is whole, the data is not.
  dir.write("cut.mp4", s2.substr(0, s2.size() - 100));
  RunResult r = run_toptrace(join + toptrace::testing::shell_quoted(dir / "cut.mp4"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, (dir / "cut.mp4").string() + ": segment 2/2 is not whole")) << r.err;
  EXPECT_FALSE(fs::exists(dir / "j.mp4"));
  // A tag forged to claim 10^12 segments (same length: the file stays a valid MP4).
  std::string forged = s2;
  const std::string tag = "segment 2/2 frames 60+43 of 103";
  ASSERT_NE(forged.find(tag), std::string::npos);
  forged.replace(forged.find(tag), tag.size(), "segment 2/1000000000000 frames 0+1");
  dir.write("forged.mp4", forged);
  r = run_toptrace(join + toptrace::testing::shell_quoted(dir / "forged.mp4"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, (dir / "forged.mp4").string() + ": its segment tag")) << r.err;
  EXPECT_LT(r.peak_kib, 400 * 1024) << "a forged count must not make 10^12 of anything";
  EXPECT_FALSE(fs::exists(dir / "j.mp4"));
  // Merging onto an input, or into a folder, is refused before any work; the input stays.
  const std::string s1 = read_file(dir / "s1.mp4");
  r = run_toptrace("merge " + toptrace::testing::shell_quoted(dir / "s1.mp4") + " " +
                   toptrace::testing::shell_quoted(dir / "s1.mp4") + " " +
                   toptrace::testing::shell_quoted(dir / "s2.mp4"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "merge: " + (dir / "s1.mp4").string() + " is also an input"))
      << r.err;
  EXPECT_EQ(read_file(dir / "s1.mp4"), s1);
  fs::create_directories(dir / "folder.mp4");
  r = run_toptrace("merge " + toptrace::testing::shell_quoted(dir / "folder.mp4") + " " +
                   toptrace::testing::shell_quoted(dir / "s1.mp4") + " " +
                   toptrace::testing::shell_quoted(dir / "s2.mp4"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "is a folder, expected the joined MP4's file name")) << r.err;
}

TEST(ReadBack, SigtermDuringASegmentLeavesNoSegment) {
  const TempDir dir("readback-sigterm");
  const fs::path seg = dir / "seg.mp4";
  // A long segment: SIGTERM once its temporary file is there (the frames are being encoded).
  const auto [code, err] = sigterm_once_written(dir, render_args(seg, 60) + " --segment 1/2",
                                                dir.path(), "seg.mp4.tmp-");
  EXPECT_EQ(code, "130\n") << err;
  EXPECT_TRUE(contains(err, "a segment is written whole or not at all")) << err;
  EXPECT_FALSE(fs::exists(seg)) << "a present segment must be a whole one";
  EXPECT_FALSE(has_temp_files(dir.path()));
}

TEST(ReadBack, ARefusedRenderMakesNoFolderAndARerunLeavesNoStaleFrames) {
  const TempDir dir("readback-render");
  const fs::path scene = kSourceDir / "tests/sweep/data/small_scene.toml";
  const RunResult refused =
      run_toptrace("render " + toptrace::testing::shell_quoted(scene) + " -o " +
                   toptrace::testing::shell_quoted(dir / "out") + " --max-memory 1M -q");
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_FALSE(fs::exists(dir / "out")) << "a refused render made its output folder";
  const std::string frames =
      " --frames frames --fps 10 -q -o " + toptrace::testing::shell_quoted(dir / "out");
  ASSERT_EQ(
      run_toptrace("render " + toptrace::testing::shell_quoted(scene) + frames + " --duration 0.8")
          .exit_code,
      0);
  ASSERT_TRUE(fs::exists(dir / "out/frames/frame_00008.png"));
  std::ofstream(dir / "out/frames/frame_00009.png") << "the user's, not a recorded frame";
  ASSERT_EQ(
      run_toptrace("render " + toptrace::testing::shell_quoted(scene) + frames + " --duration 0.4")
          .exit_code,
      0);
  EXPECT_TRUE(fs::exists(dir / "out/frames/frame_00004.png"));
  for (int k = 5; k <= 8; ++k)
    EXPECT_FALSE(fs::exists(dir / "out/frames" / ("frame_0000" + std::to_string(k) + ".png")))
        << "stale frame " << k;
  EXPECT_TRUE(fs::exists(dir / "out/frames/frame_00009.png")) << "not the render's to remove";
  // A render onto its own scene file is refused.
  const fs::path copy = dir / "s.toml";
  fs::copy_file(scene, copy);
  const RunResult onto = run_toptrace("render " + toptrace::testing::shell_quoted(copy) +
                                      " --png " + toptrace::testing::shell_quoted(copy));
  EXPECT_EQ(onto.exit_code, 2) << onto.err;
  EXPECT_TRUE(contains(onto.err, "is also an input")) << onto.err;
  EXPECT_EQ(read_file(copy), read_file(scene));
}

TEST(ReadBack, SweepFlagsAndSlurmVariablesThatContradictThemselvesAreRefused) {
  const Sweep s;
  RunResult r = s.run(" --jobs ''");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "--jobs: found \"\"")) << r.err;
  EXPECT_FALSE(fs::exists(s.out));
  for (const std::string env :
       {"SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_MIN=3 SLURM_ARRAY_TASK_MAX=1",
        "SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_COUNT=4 SLURM_ARRAY_TASK_MIN=0 "
        "SLURM_ARRAY_TASK_MAX=1",
        "SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_MIN=0"}) {
    const std::string cmd = "env " + env + " '" + std::string(TOPTRACE_BIN) + "' sweep " +
                            toptrace::testing::shell_quoted(s.dir / "sweep.toml") + " -o " +
                            toptrace::testing::shell_quoted(s.out) + " -q 2>" +
                            (s.dir / "err").string() + "; echo $? >" + (s.dir / "code").string();
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    EXPECT_EQ(read_file(s.dir / "code"), "2\n") << env << ": " << read_file(s.dir / "err");
    EXPECT_TRUE(contains(read_file(s.dir / "err"), "SLURM_ARRAY_TASK_"))
        << read_file(s.dir / "err");
    EXPECT_FALSE(fs::exists(s.out)) << env;
  }
  // zip keeps the job cap; an error in a table the sweep made points into the sweep file.
  std::string values;
  for (int i = 0; i <= 100000; ++i) values += (i ? ", " : "") + std::to_string(0.1 + i * 1e-6);
  const fs::path zip =
      s.dir.write("zip.toml",
                  "scene = \"small_scene.toml\"\ncombine = \"zip\"\n[vary]\n\"initial.theta_dot\" "
                  "= [" +
                      values + "]\n");
  r = run_toptrace("sweep " + toptrace::testing::shell_quoted(zip) + " --list");
  EXPECT_EQ(r.exit_code, 2) << r.err.substr(0, 400);
  EXPECT_TRUE(contains(r.err, "expected at most 100000 jobs")) << r.err.substr(0, 400);
  const fs::path made = s.dir.write(
      "made.toml", "scene = \"small_scene.toml\"\n[vary]\n\"figure.kind\" = [\"video\"]\n");
  r = run_toptrace("sweep " + toptrace::testing::shell_quoted(made) + " --list");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  // [figure] is made by the sweep (the scene has none); its missing name is the sweep file's.
  EXPECT_TRUE(contains(r.err, made.string() + ":3:")) << r.err;
  EXPECT_TRUE(contains(r.err, "figure.name: missing required key 'name'")) << r.err;
  EXPECT_FALSE(contains(r.err, "small_scene.toml:1:1")) << r.err;
}

}  // namespace
}  // namespace toptrace::app
