// The hash library file (version 2, and version 1 as the golden library first had it): every
// field round-trips, the refusals name the file and the key, a newer version is refused; the
// environment's comparison; the id matching both checks use.
#include "regression/hash_library.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "regression/hash_environment.hpp"
#include "temp_dir.hpp"
#include "util/error.hpp"

namespace toptrace::regression {
namespace {

using toptrace::testing::read_file;
using toptrace::testing::TempDir;

const Environment kLibraryHere{
    "0.1.0",        "22.3.6", "llvmpipe (LLVM 15.0.6, 256 bits)", "4.5 (Core Profile) Mesa 22.3.6",
    "AuthenticAMD", "osmesa"};

HashLibrary sample() {
  HashLibrary l;
  l.environments = {kLibraryHere, kLibraryHere};
  l.environments[1].cpu_vendor = "GenuineIntel";
  const Baseline a{1920,
                   1080,
                   std::string(64, 'a'),
                   0x0123456789abcdefULL,
                   0xfedcba9876543210ULL,
                   "figures.thumbs/" + std::string(64, 'a') + ".png",
                   0};
  Baseline b = a;
  b.sha256 = std::string(64, 'b');
  b.phash = 1;
  b.thumbnail = "figures.thumbs/" + std::string(64, 'b') + ".png";
  b.environment = 1;
  l.entries["plots/a.png"] = {"plots/a.png", "png", -1, std::nullopt, {a, b}, std::nullopt};
  l.entries["talk.mp4#frame150"] = {"talk.mp4", "mp4", 150, std::nullopt, {a}, std::nullopt};
  l.entries["a.frame00010"] = {
      "scenes/a.toml", "frame", 10,
      1.0 / 3,         {a},     "t      =   0.333 s\nφ̇      =  -0.419 rev/s\n|ΔE|/E = 1.2e-12"};
  return l;
}

std::string library_error_of(const std::filesystem::path& file) {
  try {
    read_hash_library(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(HashLibraryFile, RoundTripsEveryFieldInVersion2) {
  const TempDir dir;
  const HashLibrary l = sample();
  write_hash_library(dir / "figures.json", l);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"figures.json"}) << "no temporary left";
  const HashLibrary back = read_hash_library(dir / "figures.json");
  EXPECT_EQ(back.version, 2);
  EXPECT_EQ(back.environments, l.environments);
  EXPECT_EQ(back.entries, l.entries);  // t = 1/3 too: shortest round-trip digits
  const nlohmann::json json = nlohmann::json::parse(read_file(dir / "figures.json"));
  EXPECT_EQ(json.at("version"), 2);
  const auto& entry = json.at("entries").at("talk.mp4#frame150");
  EXPECT_EQ(entry.at("file"), "talk.mp4");
  EXPECT_EQ(entry.at("frame"), 150);
  EXPECT_FALSE(entry.contains("t"));
  EXPECT_FALSE(entry.contains("text"));
  EXPECT_EQ(json.at("entries").at("a.frame00010").at("text"),
            "t      =   0.333 s\nφ̇      =  -0.419 rev/s\n|ΔE|/E = 1.2e-12");
  EXPECT_EQ(entry.at("baselines")[0].at("phash"), "0123456789abcdef");
  EXPECT_EQ(json.at("entries").at("plots/a.png").at("baselines")[1].at("environment"), 1);
  EXPECT_EQ(json.at("environments")[0].at("toptrace"), "0.1.0");
}

// The golden library's first format: one environment, one baseline per entry, "scene".
TEST(HashLibraryFile, ReadsVersion1AsOneEnvironmentAndOneBaselineEach) {
  const TempDir dir;
  dir.write("v1.json", R"({
  "version": 1,
  "environment": {"mesa": "22.3.6", "gl_renderer": "llvmpipe", "gl_version": "4.5 Mesa 22.3.6",
                  "cpu_vendor": "AuthenticAMD", "backend": "osmesa"},
  "images": {
    "a.frame00010": {"scene": "scenes/a.toml", "kind": "frame", "t": 0.6416666666666667,
                     "frame": 10, "width": 320, "height": 240, "sha256": ")" +
                           std::string(64, 'c') + R"(", "phash": "a61b9d6cd3c46c83",
                     "dhash": "28b80d0d0d27060c", "thumbnail": "thumbs/a.frame00010.png"},
    "a.still": {"scene": "scenes/a.toml", "kind": "still", "t": 2, "width": 320, "height": 240,
                "sha256": ")" +
                           std::string(64, 'd') + R"(", "phash": "e6679999c6646983",
                "dhash": "08080d050d330e0c", "thumbnail": "thumbs/a.still.png"}
  }
})");
  const HashLibrary l = read_hash_library(dir / "v1.json");
  EXPECT_EQ(l.version, 1);
  ASSERT_EQ(l.environments.size(), 1u);
  EXPECT_EQ(l.environments[0].toptrace, "");
  EXPECT_EQ(l.environments[0].gl_renderer, "llvmpipe");
  ASSERT_EQ(l.entries.size(), 2u);
  const LibraryEntry& frame = l.entries.at("a.frame00010");
  EXPECT_EQ(frame.file, "scenes/a.toml");
  EXPECT_EQ(frame.kind, "frame");
  EXPECT_EQ(frame.frame, 10);
  EXPECT_EQ(frame.t, 0.6416666666666667);
  ASSERT_EQ(frame.baselines.size(), 1u);
  EXPECT_EQ(frame.baselines[0].sha256, std::string(64, 'c'));
  EXPECT_EQ(frame.baselines[0].phash, 0xa61b9d6cd3c46c83ULL);
  EXPECT_EQ(frame.baselines[0].thumbnail, "thumbs/a.frame00010.png");
  EXPECT_EQ(frame.baselines[0].environment, 0);
  EXPECT_EQ(l.entries.at("a.still").frame, -1);
  // Written again it is version 2 with the same content.
  write_hash_library(dir / "v2.json", l);
  const HashLibrary v2 = read_hash_library(dir / "v2.json");
  EXPECT_EQ(v2.version, 2);
  EXPECT_EQ(v2.entries, l.entries);
  EXPECT_EQ(v2.environments, l.environments);
}

TEST(HashLibraryFile, RefusesANewerVersionSayingSo) {
  const TempDir dir;
  std::string json = to_json(sample());
  json.replace(json.find("\"version\": 2"), 12, "\"version\": 3");
  dir.write("v3.json", json);
  EXPECT_EQ(library_error_of(dir / "v3.json"),
            (dir / "v3.json").string() +
                ": library version 3 was written by a newer toptrace; this one reads versions 1 "
                "to 2: update toptrace, or record the library again");
  dir.write("v0.json", R"({"version": 0})");
  EXPECT_EQ(library_error_of(dir / "v0.json"),
            (dir / "v0.json").string() + ": unknown library version 0");
}

TEST(HashLibraryFile, RefusesBadFilesNamingTheFileAndTheKey) {
  const TempDir dir;
  const std::string json = to_json(sample());
  auto with = [&](const std::string& from, const std::string& to) {
    std::string text = json;
    text.replace(text.find(from), from.size(), to);
    return text;
  };
  const std::pair<std::string, std::string> cases[] = {
      {with("\"sha256\"", "\"sha_256\""),
       "entries.a.frame00010.baselines[0]: missing key 'sha256'"},
      {with("\"phash\": \"0123456789abcdef\"", "\"phash\": \"01234\""),
       "entries.a.frame00010.baselines[0]: key 'phash': perceptual hash '01234' must be 16 hex "
       "digits, found 5 characters"},
      {with("\"environment\": 1", "\"environment\": 2"),
       "entries.plots/a.png.baselines[1]: environment 2 is not in 'environments' (0..1)"},
      {with("\"width\": 1920", "\"width\": \"wide\""),
       "entries.a.frame00010.baselines[0]: key 'width' must be an integer"},
      {with("\"file\": \"talk.mp4\"", "\"file\": 4"),
       "entries.talk.mp4#frame150: key 'file' must be a string"},
      {"{\"version\": 2, \"environments\": []}", "missing key 'entries'"},
      {"[1, 2]", "expected a JSON object"},
      {"{\"version\": 2,", "not valid JSON: "},
  };
  for (const auto& [text, message] : cases) {
    dir.write("bad.json", text);
    EXPECT_EQ(
        library_error_of(dir / "bad.json").rfind((dir / "bad.json").string() + ": " + message, 0),
        0u)
        << library_error_of(dir / "bad.json");
  }
  EXPECT_EQ(library_error_of(dir / "absent.json"),
            (dir / "absent.json").string() + ": cannot read the hash library (No such file or directory)");
}

TEST(HashLibraryFile, ThumbnailsLieBesideTheLibraryNamedByTheirPixels) {
  EXPECT_EQ(thumbs_folder("ci/figures.json"), std::filesystem::path("ci/figures.thumbs"));
  EXPECT_EQ(thumbs_folder("figures.json"), std::filesystem::path("figures.thumbs"));
  EXPECT_EQ(thumbnail_path("ci/figures.json", "ab12"), "figures.thumbs/ab12.png");
}

TEST(HashLibraryIds, EveryIdOnceSortedWithItsEntryAndItsIndexNow) {
  const HashLibrary l = sample();
  const std::vector<IdMatch> m = match_ids(l, {"new.png", "plots/a.png"});
  ASSERT_EQ(m.size(), 4u);
  EXPECT_EQ(m[0].id, "a.frame00010");
  EXPECT_EQ(m[0].entry, &l.entries.at("a.frame00010"));
  EXPECT_FALSE(m[0].current);  // missing now
  EXPECT_EQ(m[1].id, "new.png");
  EXPECT_EQ(m[1].entry, nullptr);  // new
  EXPECT_EQ(m[1].current, 0u);
  EXPECT_EQ(m[2].id, "plots/a.png");
  EXPECT_EQ(m[2].current, 1u);
  EXPECT_NE(m[2].entry, nullptr);
  EXPECT_EQ(m[3].id, "talk.mp4#frame150");
}

TEST(HashEnvironment, ExactPixelsOnlyInTheSameKnownEnvironment) {
  EXPECT_TRUE(exact_applies(kLibraryHere, kLibraryHere));
  Environment other = kLibraryHere;
  other.cpu_vendor = "GenuineIntel";  // llvmpipe's pixels differ across CPU vendors
  EXPECT_FALSE(exact_applies(kLibraryHere, other));
  other = kLibraryHere;
  other.toptrace = "0.2.0";
  EXPECT_FALSE(exact_applies(kLibraryHere, other));
  const Environment unknown = environment_without_gl("0.1.0");
  EXPECT_EQ(unknown.gl_renderer, "unknown");
  EXPECT_EQ(unknown.mesa, "unknown");
  EXPECT_FALSE(exact_applies(unknown, unknown));
}

TEST(HashEnvironment, ReadsMesaFromTheGlVersionAndTheCpuVendor) {
  const Environment e = environment_from_gl("0.1.0", "osmesa", "llvmpipe (LLVM 15.0.6, 256 bits)",
                                            "4.5 (Core Profile) Mesa 22.3.6");
  EXPECT_EQ(e.mesa, "22.3.6");
  EXPECT_EQ(e.cpu_vendor, cpu_vendor());
  EXPECT_NE(e.cpu_vendor, "");
  EXPECT_EQ(environment_from_gl("0.1.0", "egl", "NVIDIA H100", "4.6.0 NVIDIA 550").mesa, "");
  EXPECT_EQ(describe(e), "toptrace 0.1.0, Mesa 22.3.6, llvmpipe (LLVM 15.0.6, 256 bits), " +
                             cpu_vendor() + ", osmesa");
}

}  // namespace
}  // namespace toptrace::regression
