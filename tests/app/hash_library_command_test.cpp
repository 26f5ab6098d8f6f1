// `toptrace hash --record` and `--check` through the binary, on real renders (issue 13): a
// figure set recorded, checked unchanged, with ±1 noise, and with the changes a reader notices
// (a recoloured trace, a 2° camera turn, a changed label, a file missing or added); --append,
// --exact, --threshold, --report, another machine's library, and bad input (exit 2, named).
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "golden_render.hpp"
#include "media/png.hpp"
#include "mp4_probe.hpp"
#include "regression/hash_environment.hpp"
#include "regression/image_compare.hpp"
#include "regression/image_hash.hpp"
#include "scene/scene.hpp"
#include "subprocess.hpp"
#include "synthetic_frames.hpp"
#include "toptrace/version.hpp"

namespace toptrace::app {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// Real renders of a shipped scene at 320x240 (viz + render, as `toptrace render` draws them).
class Renders {
 public:
  Renders()
      : frames_(scene::load_scene(fs::path(TOPTRACE_SOURCE_DIR) / "scenes/inclined_C.toml")),
        renderer_(frames_.scene()) {}
  Image still() { return renderer_.render(still_frame()); }
  Image with_view(const options::ViewOptions& view) {
    scene::Scene changed = frames_.scene();
    changed.rendering.view = view;
    return renderer_.render(golden::SceneFrames(changed).still(t()));
  }
  Image trace_recoloured() {
    options::ViewOptions v = view();
    v.style.trace = rgb(0xc62828);
    v.style.trace_old = rgb(0xf2a7a7);
    return with_view(v);
  }
  Image camera_turned(double deg) {
    options::ViewOptions v = view();
    golden::turn_camera(v.camera, deg);
    return with_view(v);
  }
  Image label_changed() {
    viz::FrameScene frame = still_frame();
    for (viz::Label& label : frame.labels)
      if (label.text == "e₁") label.text = "x₁";
    return renderer_.render(frame);
  }
  const regression::Environment& environment() const { return renderer_.environment(); }

 private:
  double t() const { return frames_.scene().simulation.duration; }
  viz::FrameScene still_frame() const { return frames_.still(t()); }
  options::ViewOptions view() const { return frames_.scene().rendering.view; }
  golden::SceneFrames frames_;
  golden::GoldenRenderer renderer_;
};

Renders& renders() {
  static Renders r;  // one simulation and one GL context for the whole binary
  return r;
}

// A figure set: DIR/figs with pictures, DIR/lib.json its library.
struct FigureSet {
  TempDir dir{"hashlib"};
  fs::path figs = dir / "figs";
  fs::path lib = dir / "lib.json";
  FigureSet() { fs::create_directories(figs); }
  void put(const std::string& name, const Image& image) const {
    fs::create_directories((figs / name).parent_path());
    media::write_png(figs / name, image);
  }
  RunResult record(const std::string& flags = "") const {
    return run_toptrace("hash --record '" + lib.string() + "' '" + figs.string() + "' " + flags);
  }
  RunResult check(const std::string& flags = "") const {
    return run_toptrace("hash --check '" + lib.string() + "' '" + figs.string() + "' " + flags);
  }
  Json library() const { return Json::parse(read_file(lib)); }
};

// The check's line for `id` ("" when it printed none).
std::string line_for(const RunResult& r, const std::string& id) {
  std::istringstream lines(r.out);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string status, name;
    words >> status >> name;
    if (name == id || name == id + ":") return line;
  }
  return "";
}

std::string summary(const RunResult& r) {
  const auto at = r.out.find(": ", r.out.find("lib.json"));
  return at == std::string::npos ? "" : r.out.substr(at + 2, r.out.find('\n', at) - at - 2);
}

TEST(HashRecord, WritesEveryPngAndThreeFramesOfEveryMp4WithThumbnailsAndEnvironment) {
  const FigureSet set;
  set.put("still.png", renders().still());
  set.put("sub/turned.png", renders().camera_turned(30));
  // 11 frames: 0, 5 and 10 are kept.
  const RunResult video =
      run_toptrace("render " + std::string(TOPTRACE_SOURCE_DIR) + "/scenes/sleeping.toml --mp4 '" +
                   (set.figs / "talk.mp4").string() + "' --size 160x120 --fps 10 --duration 1 -q");
  ASSERT_EQ(video.exit_code, 0) << video.err;

  const RunResult r = set.record();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(
      r.out.find("lib.json: 5 entries; thumbnails in " + (set.dir / "lib.thumbs").string() + "/\n"),
      std::string::npos)
      << r.out;
  const Json lib = set.library();
  EXPECT_EQ(lib.at("version"), 2);
  const Json& env = lib.at("environments").at(0);
  EXPECT_EQ(env.at("toptrace"), kVersion);
  EXPECT_EQ(env.at("gl_renderer"), renders().environment().gl_renderer);
  EXPECT_EQ(env.at("mesa"), renders().environment().mesa);
  EXPECT_EQ(env.at("cpu_vendor"), regression::cpu_vendor());
  std::vector<std::string> ids;
  for (const auto& [id, e] : lib.at("entries").items()) ids.push_back(id);
  EXPECT_EQ(ids, (std::vector<std::string>{"still.png", "sub/turned.png", "talk.mp4#frame0",
                                           "talk.mp4#frame10", "talk.mp4#frame5"}));

  // The hashes are those of the decoded pixels; the video's frames decoded independently.
  const media::testing::DecodedMp4 decoded = media::testing::decode_mp4(set.figs / "talk.mp4");
  ASSERT_EQ(decoded.rgba.size(), 11u);
  const std::pair<std::string, Image> pictures[] = {
      {"still.png", media::read_png(set.figs / "still.png")},
      {"sub/turned.png", media::read_png(set.figs / "sub/turned.png")},
      {"talk.mp4#frame0", decoded.rgba[0]},
      {"talk.mp4#frame5", decoded.rgba[5]},
      {"talk.mp4#frame10", decoded.rgba[10]}};
  for (const auto& [id, image] : pictures) {
    SCOPED_TRACE(id);
    const Json& e = lib.at("entries").at(id);
    ASSERT_EQ(e.at("baselines").size(), 1u);
    const Json& b = e.at("baselines")[0];
    const regression::ImageHashes h = regression::hash_image(image);
    EXPECT_EQ(b.at("sha256"), h.sha256);
    EXPECT_EQ(b.at("phash"), regression::hash_hex(h.phash));
    EXPECT_EQ(b.at("dhash"), regression::hash_hex(h.dhash));
    EXPECT_EQ(b.at("width"), image.width);
    EXPECT_EQ(b.at("height"), image.height);
    EXPECT_EQ(b.at("thumbnail"), "lib.thumbs/" + h.sha256 + ".png");
    EXPECT_EQ(media::read_png(set.dir / b.at("thumbnail").get<std::string>()).rgba,
              media::thumbnail(image).rgba);
  }
  EXPECT_EQ(lib.at("entries").at("talk.mp4#frame5").at("file"), "talk.mp4");
  EXPECT_EQ(lib.at("entries").at("talk.mp4#frame5").at("frame"), 5);
  EXPECT_EQ(lib.at("entries").at("sub/turned.png").at("kind"), "png");

  const RunResult same = set.check();
  EXPECT_EQ(same.exit_code, 0) << same.out << same.err;
  EXPECT_EQ(summary(same),
            "5 entries: 5 match (0 exact, 5 perceptual), 0 differ, 0 missing, 0 new, 0 unreadable");
  const RunResult exact = set.check("--exact");
  EXPECT_EQ(exact.exit_code, 0) << exact.out << exact.err;
  EXPECT_EQ(summary(exact),
            "5 entries: 5 match (5 exact, 0 perceptual), 0 differ, 0 missing, 0 new, 0 unreadable");
}

TEST(HashCheck, UnitNoisePassesAndChangesAReaderNoticesFail) {
  const FigureSet set;
  const Image base = renders().still();
  for (const char* name : {"trace.png", "camera.png", "camera-.png", "label.png", "noise.png"})
    set.put(name, base);
  ASSERT_EQ(set.record().exit_code, 0);
  set.put("trace.png", renders().trace_recoloured());
  set.put("camera.png", renders().camera_turned(2));
  set.put("camera-.png", renders().camera_turned(-2));
  set.put("label.png", renders().label_changed());
  set.put("noise.png", media::testing::with_unit_noise(base, 7));

  const RunResult r = set.check();
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  for (const char* name : {"trace.png", "camera.png", "camera-.png"}) {
    const std::string line = line_for(r, name);
    EXPECT_EQ(
        line.rfind(std::string("differs    ") + name + " (perceptual check): looks different: ", 0),
        0u)
        << r.out;
    EXPECT_NE(line.find("pHash distance "), std::string::npos) << line;
    EXPECT_NE(line.find("thumbnail pixels over 8 levels: "), std::string::npos) << line;
  }
  EXPECT_EQ(line_for(r, "noise.png"), "") << r.out;  // ±1 level passes
  // Labels scale with the image (9 px at 240 px): e₁ → x₁ is below what the 160-px thumbnail
  // resolves, so only the exact check sees it (the golden library checks its texts as strings).
  EXPECT_EQ(line_for(r, "label.png"), "") << r.out;
  EXPECT_EQ(summary(r),
            "5 entries: 2 match (0 exact, 2 perceptual), 3 differ, 0 missing, 0 new, 0 unreadable");

  // --exact, same environment: ±1 noise changes the pixels, so it fails too.
  const RunResult exact = set.check("--exact");
  EXPECT_EQ(exact.exit_code, 1);
  EXPECT_NE(line_for(exact, "label.png").find("sha256 differs"), std::string::npos) << exact.out;
  EXPECT_NE(line_for(exact, "noise.png").find("(exact check): pHash distance"), std::string::npos)
      << exact.out;
  EXPECT_NE(line_for(exact, "noise.png").find("sha256 differs (required: same environment)"),
            std::string::npos);

  // --threshold is the thumbnail pixels' level: at 255 no pixel counts, and what is left are the
  // 64-bit hashes, which miss a recoloured trace (the reason the thumbnails are compared).
  const RunResult loose = set.check("--threshold 255");
  EXPECT_EQ(line_for(loose, "trace.png"), "") << loose.out;
  EXPECT_EQ(line_for(loose, "noise.png"), "");
}

TEST(HashCheck, AMissingAndANewFileFailAndAMoveIsNamed) {
  const FigureSet set;
  set.put("a.png", renders().still());
  set.put("b.png", renders().trace_recoloured());
  ASSERT_EQ(set.record().exit_code, 0);
  fs::remove(set.figs / "a.png");
  set.put("c.png", renders().camera_turned(20));
  RunResult r = set.check();
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(line_for(r, "a.png"),
            "missing    a.png: in the library, not found under " + set.figs.string());
  EXPECT_EQ(line_for(r, "c.png"), "new        c.png: not in the library");
  EXPECT_EQ(line_for(r, "b.png"), "");
  fs::remove(set.figs / "c.png");
  fs::rename(set.figs / "b.png", set.figs / "moved.png");
  r = set.check();
  EXPECT_EQ(line_for(r, "moved.png"),
            "new        moved.png: not in the library; the same pixels as the missing entry b.png "
            "(moved?)");
}

TEST(HashRecord, AppendAcceptsTheCurrentPictureAsAnotherBaseline) {
  const FigureSet set;
  const Image base = renders().still(), red = renders().trace_recoloured();
  set.put("a.png", base);
  set.put("b.png", renders().camera_turned(20));
  ASSERT_EQ(set.record().exit_code, 0);
  set.put("a.png", red);
  ASSERT_EQ(set.check().exit_code, 1);

  const RunResult appended = set.record("--append");
  ASSERT_EQ(appended.exit_code, 0) << appended.err;
  EXPECT_NE(appended.out.find("lib.json: 2 entries (0 new, 1 with another baseline, 1 unchanged, "
                              "0 kept though not found)"),
            std::string::npos)
      << appended.out;
  const Json lib = set.library();
  const Json& baselines = lib.at("entries").at("a.png").at("baselines");
  ASSERT_EQ(baselines.size(), 2u);
  EXPECT_EQ(baselines[0].at("sha256"), regression::pixel_sha256(base));
  EXPECT_EQ(baselines[1].at("sha256"), regression::pixel_sha256(red));
  EXPECT_EQ(set.check().exit_code, 0) << set.check().out;  // the new picture is accepted
  set.put("a.png", base);
  const RunResult first = set.check("--exact");
  EXPECT_EQ(first.exit_code, 0) << first.out;  // and the first still is, exactly
  // Appending the same pictures again adds nothing.
  EXPECT_NE(set.record("--append").out.find("(0 new, 0 with another baseline, 2 unchanged"),
            std::string::npos);
  EXPECT_EQ(set.library().at("entries").at("a.png").at("baselines").size(), 2u);
}

TEST(HashCheck, ALibraryFromAnotherMachineChecksPerceptuallyEvenWithExact) {
  const FigureSet set;
  const Image base = renders().still();
  set.put("a.png", base);
  set.put("b.png", renders().camera_turned(20));
  ASSERT_EQ(set.record().exit_code, 0);
  Json lib = set.library();
  lib["environments"][0]["gl_renderer"] = "llvmpipe (LLVM 16.0.6, 256 bits)";
  lib["environments"][0]["cpu_vendor"] = "GenuineIntel";
  std::ofstream(set.lib) << lib.dump(2);
  set.put("a.png", media::testing::with_unit_noise(base, 2));  // what another CPU might give

  const RunResult r = set.check("--exact --report '" + (set.dir / "report").string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(summary(r),
            "2 entries: 2 match (0 exact, 2 perceptual), 0 differ, 0 missing, 0 new, 0 unreadable");
  EXPECT_NE(r.out.find("baselines recorded elsewhere were checked perceptually: "
                       "toptrace " +
                       std::string(kVersion) + ", Mesa "),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("GenuineIntel"), std::string::npos);
  const std::string html = read_file(set.dir / "report/index.html");
  EXPECT_NE(html.find("every entry matches"), std::string::npos);
  EXPECT_NE(html.find("<tr class=\"match\"><th>a.png</th><td>perceptual check</td>"),
            std::string::npos);
  EXPECT_NE(html.find("sha256 differs (not required: other environment)"), std::string::npos);
  // The same library with the same pixels, on the recorded machine, is checked exactly.
  set.put("a.png", base);
  ASSERT_EQ(set.record().exit_code, 0);
  EXPECT_NE(set.check("--exact").out.find("(2 exact, 0 perceptual)"), std::string::npos);
}

TEST(HashCheck, TheReportShowsBaselineResultAndDiffReadableFromItsFolder) {
  const FigureSet set;
  const Image base = renders().still();
  set.put("plots/a.png", base);
  set.put("b.png", base);
  ASSERT_EQ(set.record().exit_code, 0);
  const Image red = renders().trace_recoloured();
  set.put("plots/a.png", red);
  const fs::path out = set.dir / "report";
  const RunResult r = set.check("--report '" + out.string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("report: " + (out / "index.html").string() + "\n"), std::string::npos);
  const std::string html = read_file(out / "index.html");
  EXPECT_NE(html.find("1 of 2 entries do not match"), std::string::npos);
  EXPECT_NE(html.find("<tr class=\"differs\"><th>plots/a.png</th><td>differs<br><small>perceptual "
                      "check</small></td>"),
            std::string::npos)
      << html;
  const std::regex link("(?:src|href)=\"([^\"]*)\"");
  std::set<std::string> targets;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), link); it != std::sregex_iterator();
       ++it)
    targets.insert((*it)[1]);
  EXPECT_EQ(targets,
            (std::set<std::string>{"plots~2Fa.png.baseline.png", "plots~2Fa.png.diff.png",
                                   "plots~2Fa.png.result-thumb.png", "plots~2Fa.png.result.png"}));
  for (const std::string& t : targets) EXPECT_TRUE(fs::exists(out / t)) << t;
  // Baseline: the library's thumbnail; result: the file now, full size and as a thumbnail;
  // diff: red where the two thumbnails differ by more than 8 levels.
  EXPECT_EQ(media::read_png(out / "plots~2Fa.png.baseline.png").rgba, media::thumbnail(base).rgba);
  EXPECT_EQ(media::read_png(out / "plots~2Fa.png.result.png").rgba, red.rgba);
  EXPECT_EQ(media::read_png(out / "plots~2Fa.png.result-thumb.png").rgba,
            media::thumbnail(red).rgba);
  const regression::PixelDiff expected =
      regression::compare(media::thumbnail(base), media::thumbnail(red), 8);
  EXPECT_EQ(media::read_png(out / "plots~2Fa.png.diff.png").rgba, expected.diff.rgba);
  EXPECT_GT(expected.pixels_over, 19);
}

// Cuts `file` to its first half.
void truncate(const fs::path& file) {
  const std::string bytes = read_file(file);
  std::ofstream(file, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
}

TEST(HashCheck, CorruptFilesAreNamedWithExit2AndTheRestIsStillChecked) {
  const FigureSet set;
  set.put("a.png", renders().still());
  set.put("b.png", renders().still());
  ASSERT_EQ(
      run_toptrace("render " + std::string(TOPTRACE_SOURCE_DIR) + "/scenes/sleeping.toml --mp4 '" +
                   (set.figs / "v.mp4").string() + "' --size 160x120 --fps 10 --duration 2 -q")
          .exit_code,
      0);
  ASSERT_EQ(set.record().exit_code, 0);
  set.put("b.png", renders().trace_recoloured());
  truncate(set.figs / "a.png");
  truncate(set.figs / "v.mp4");
  std::ofstream(set.figs / "junk.png", std::ios::binary) << "\x89PNG\r\n\x1a\ngarbage";

  const RunResult r = set.check();
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("toptrace: error: 3 files could not be read: ", 0), 0u) << r.err;
  for (const char* name : {"a.png", "junk.png", "v.mp4"}) {
    EXPECT_NE(r.err.find((set.figs / name).string() + ": "), std::string::npos) << r.err;
    EXPECT_EQ(line_for(r, name).rfind("unreadable", 0), 0u) << r.out;
  }
  EXPECT_NE(r.err.find("v.mp4: truncated or corrupt"), std::string::npos) << r.err;
  EXPECT_EQ(line_for(r, "b.png").rfind("differs", 0), 0u) << r.out;  // still checked
  // The video's frames are not also reported missing.
  EXPECT_EQ(r.out.find("v.mp4#frame"), std::string::npos) << r.out;

  // Recording a folder with a corrupt file writes nothing.
  const fs::path fresh = set.dir / "fresh.json";
  const RunResult rec =
      run_toptrace("hash --record '" + fresh.string() + "' '" + set.figs.string() + "'");
  EXPECT_EQ(rec.exit_code, 2);
  EXPECT_NE(rec.err.find("nothing was written to " + fresh.string()), std::string::npos) << rec.err;
  EXPECT_FALSE(fs::exists(fresh));
  EXPECT_FALSE(fs::exists(set.dir / "fresh.thumbs"));
}

TEST(HashCheck, BadLibrariesFoldersAndFlagsAreExit2WithTheirName) {
  const FigureSet set;
  set.put("a.png", renders().still());
  ASSERT_EQ(set.record().exit_code, 0);
  std::string json = read_file(set.lib);
  const std::string lib = set.lib.string(), figs = set.figs.string();
  const std::pair<std::string, std::string> cases[] = {
      {"hash --check '" + lib + "' '" + (set.dir / "absent").string() + "'",
       (set.dir / "absent").string() + ": no such folder"},
      {"hash --check '" + (set.dir / "none.json").string() + "' '" + figs + "'",
       (set.dir / "none.json").string() + ": cannot read the hash library"},
      {"hash --record '" + (set.dir / "no/such/lib.json").string() + "' '" + figs + "'",
       "its folder " + (set.dir / "no/such").string() + " does not exist"},
      {"hash --append --check '" + lib + "' '" + figs + "'", "--append needs --record"},
      {"hash --exact --record '" + lib + "' '" + figs + "'", "--exact needs --check"},
      {"hash --record '" + lib + "' --check '" + lib + "' '" + figs + "'",
       "--compare, --record and --check are different modes"},
      {"hash --record '" + lib + "' '" + figs + "' --report x", "--report needs --check"},
      {"hash --record '" + lib + "' '" + figs + "' --threshold 3",
       "--threshold needs --compare or --check"},
      {"hash --check '" + lib + "'", "--check needs at least one folder"},
      {"hash --check '" + lib + "' '" + figs + "' --format json",
       "--format json is not available with --record or --check"},
      {"hash --check '" + lib + "' '" + figs + "' --report '" + lib + "'",
       "--report: " + lib + " is a file, expected a folder"},
      {"hash --record '" + figs + "' '" + figs + "'",
       "--record: " + figs + " is a folder, expected a library file"},
  };
  for (const auto& [args, message] : cases) {
    const RunResult r = run_toptrace(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
  }
  // A library from a newer toptrace, and one that is not JSON.
  json.replace(json.find("\"version\": 2"), 12, "\"version\": 9");
  std::ofstream(set.lib) << json;
  RunResult r = set.check();
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "toptrace: error: " + lib +
                       ": library version 9 was written by a newer toptrace; this one reads "
                       "versions 1 to 2: update toptrace, or record the library again\n");
  std::ofstream(set.lib) << "{ not json";
  r = set.check();
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(lib + ": not valid JSON"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace toptrace::app
