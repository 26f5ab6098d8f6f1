// Recording a folder's pictures into a hash library and checking the folder against it, in
// process, on synthetic figures: what each status means, --append, stale thumbnails, nothing
// written on a bad file, the library's own folders not searched, the report's files.
#include "regression/folder_check.hpp"

#include <gtest/gtest.h>

#include <regex>

#include "media/png.hpp"
#include "regression/library_record.hpp"
#include "regression/report_rows.hpp"
#include "synthetic_frames.hpp"
#include "temp_dir.hpp"
#include "util/error.hpp"

namespace toptrace::regression {
namespace {

using toptrace::testing::read_file;
using toptrace::testing::TempDir;

constexpr int kFoldersW = 320, kFoldersH = 240;
const Environment kFoldersHere{"0.1.0",           "22.3.6",       "llvmpipe",
                               "4.5 Mesa 22.3.6", "AuthenticAMD", "osmesa"};

Image figure(const media::testing::FigureOptions& o = {}) {
  return media::testing::trace_figure(kFoldersW, kFoldersH, o);
}
Image red() {
  return figure({.trace_rgb = {200, 30, 30}});
}

void put(const std::filesystem::path& p, const Image& image) {
  std::filesystem::create_directories(p.parent_path());
  media::write_png(p, image);
}

RecordOptions here(bool append = false) {
  RecordOptions o;
  o.environment = kFoldersHere;
  o.append = append;
  return o;
}

std::map<std::string, EntryStatus> statuses(const FolderCheck& c) {
  std::map<std::string, EntryStatus> out;
  for (const CheckedEntry& e : c.entries) out[e.id] = e.status;
  return out;
}

const CheckedEntry& entry(const FolderCheck& c, const std::string& id) {
  for (const CheckedEntry& e : c.entries)
    if (e.id == id) return e;
  throw std::runtime_error("no entry " + id);
}

FolderCheck check_figs_folder(const TempDir& dir, const CheckOptions& o = {}) {
  const auto lib = dir / "lib.json";
  return check_folders(lib, read_hash_library(lib), {dir / "figs"}, o);
}

std::vector<std::string> thumbs(const TempDir& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir / "lib.thumbs"))
    names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(HashFolders, RecordsEveryPictureWithItsHashesThumbnailAndEnvironment) {
  const TempDir dir;
  put(dir / "figs/a.png", figure());
  put(dir / "figs/sub/b.png", red());
  const RecordResult r = record_library(dir / "lib.json", {dir / "figs"}, here());
  EXPECT_EQ(r.entries, 2u);
  EXPECT_EQ(r.new_entries, 2u);
  const HashLibrary l = read_hash_library(dir / "lib.json");
  ASSERT_EQ(l.environments, std::vector<Environment>{kFoldersHere});
  ASSERT_EQ(l.entries.size(), 2u);
  const LibraryEntry& b = l.entries.at("sub/b.png");
  EXPECT_EQ(b.file, "sub/b.png");
  EXPECT_EQ(b.kind, "png");
  ASSERT_EQ(b.baselines.size(), 1u);
  const ImageHashes h = hash_image(red());
  EXPECT_EQ(b.baselines[0].sha256, h.sha256);
  EXPECT_EQ(b.baselines[0].phash, h.phash);
  EXPECT_EQ(b.baselines[0].dhash, h.dhash);
  EXPECT_EQ(b.baselines[0].width, kFoldersW);
  EXPECT_EQ(b.baselines[0].thumbnail, "lib.thumbs/" + h.sha256 + ".png");
  EXPECT_EQ(media::read_png(dir / b.baselines[0].thumbnail).rgba, media::thumbnail(red()).rgba);
  EXPECT_EQ(thumbs(dir).size(), 2u);
}

TEST(HashFolders, CheckSaysWhatMatchesDiffersIsMissingNewOrUnreadable) {
  const TempDir dir;
  put(dir / "figs/a.png", figure());
  put(dir / "figs/b.png", figure({.camera_turn_deg = 10}));
  put(dir / "figs/c.png", figure({.sectors = false}));
  record_library(dir / "lib.json", {dir / "figs"}, here());
  EXPECT_EQ(check_figs_folder(dir).exit_code(), 0);

  put(dir / "figs/a.png", media::testing::with_unit_noise(figure(), 1));  // passes
  put(dir / "figs/b.png", red());                                         // differs
  std::filesystem::remove(dir / "figs/c.png");                            // missing
  put(dir / "figs/d.png", figure());                                      // new
  dir.write("figs/e.png", "\x89PNG\r\n\x1a\n truncated");                 // unreadable
  FolderCheck c = check_figs_folder(dir);
  EXPECT_EQ(statuses(c), (std::map<std::string, EntryStatus>{{"a.png", EntryStatus::Match},
                                                             {"b.png", EntryStatus::Differs},
                                                             {"c.png", EntryStatus::Missing},
                                                             {"d.png", EntryStatus::New},
                                                             {"e.png", EntryStatus::Unreadable}}));
  EXPECT_EQ(c.exit_code(), 2);
  EXPECT_NE(entry(c, "e.png").message.find((dir / "figs/e.png").string() + ": cannot read PNG"),
            std::string::npos);
  EXPECT_NE(entry(c, "b.png").message.find("looks different"), std::string::npos);
  EXPECT_EQ(entry(c, "a.png").check->best.kind, CheckKind::Perceptual);
  std::filesystem::remove(dir / "figs/e.png");
  EXPECT_EQ(check_figs_folder(dir).exit_code(), 1);
}

TEST(HashFolders, AMovedFileIsNewWithTheMissingEntrysPixels) {
  const TempDir dir;
  put(dir / "figs/old/a.png", figure());
  record_library(dir / "lib.json", {dir / "figs"}, here());
  std::filesystem::create_directories(dir / "figs/new");
  std::filesystem::rename(dir / "figs/old/a.png", dir / "figs/new/a.png");
  const FolderCheck c = check_figs_folder(dir);
  EXPECT_EQ(entry(c, "old/a.png").status, EntryStatus::Missing);
  EXPECT_EQ(entry(c, "new/a.png").message,
            "not in the library; the same pixels as the missing entry old/a.png (moved?)");
}

TEST(HashFolders, AppendAddsABaselineOnlyForPixelsNoBaselineHas) {
  const TempDir dir;
  put(dir / "figs/a.png", figure());
  put(dir / "figs/b.png", figure({.sectors = false}));
  record_library(dir / "lib.json", {dir / "figs"}, here());
  put(dir / "figs/a.png", red());
  EXPECT_EQ(check_figs_folder(dir).exit_code(), 1);
  RecordOptions elsewhere = here(true);
  elsewhere.environment.cpu_vendor = "GenuineIntel";
  const RecordResult r = record_library(dir / "lib.json", {dir / "figs"}, elsewhere);
  EXPECT_EQ(r.new_baselines, 1u);
  EXPECT_EQ(r.unchanged, 1u);
  EXPECT_EQ(r.new_entries, 0u);
  const HashLibrary l = read_hash_library(dir / "lib.json");
  ASSERT_EQ(l.entries.at("a.png").baselines.size(), 2u);
  EXPECT_EQ(l.entries.at("a.png").baselines[1].environment, 1);
  EXPECT_EQ(l.environments.size(), 2u);
  EXPECT_EQ(check_figs_folder(dir).exit_code(), 0);  // the red one is accepted now
  put(dir / "figs/a.png", figure());
  EXPECT_EQ(check_figs_folder(dir).exit_code(), 0);  // and the first still is

  // Again: nothing new. A picture gone is kept, a new one added.
  std::filesystem::remove(dir / "figs/b.png");
  put(dir / "figs/c.png", figure({.camera_turn_deg = 5}));
  const RecordResult again = record_library(dir / "lib.json", {dir / "figs"}, here(true));
  EXPECT_EQ(again.new_baselines, 0u);
  EXPECT_EQ(again.unchanged, 1u);
  EXPECT_EQ(again.new_entries, 1u);
  EXPECT_EQ(again.kept, 1u);
  EXPECT_EQ(read_hash_library(dir / "lib.json").entries.size(), 3u);
  EXPECT_EQ(thumbs(dir).size(), 4u);  // a (2), b, c
}

TEST(HashFolders, RecordingAfreshRemovesThumbnailsNoBaselineNames) {
  const TempDir dir;
  put(dir / "figs/a.png", figure());
  record_library(dir / "lib.json", {dir / "figs"}, here());
  put(dir / "figs/a.png", red());
  record_library(dir / "lib.json", {dir / "figs"}, here());
  EXPECT_EQ(thumbs(dir), std::vector<std::string>{hash_image(red()).sha256 + ".png"});
}

TEST(HashFolders, AnUnreadableFileWritesNothing) {
  const TempDir dir;
  put(dir / "figs/a.png", figure());
  dir.write("figs/bad.png", "not a PNG");
  const RecordResult r = record_library(dir / "lib.json", {dir / "figs"}, here());
  ASSERT_EQ(r.unreadable.size(), 1u);
  EXPECT_EQ(r.unreadable[0].relative, "bad.png");
  EXPECT_NE(r.unreadable[0].error.find((dir / "figs/bad.png").string()), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "lib.json"));
  EXPECT_FALSE(std::filesystem::exists(dir / "lib.thumbs"));
  EXPECT_THROW(record_library(dir / "absent/lib.json", {dir / "figs"}, here()), InputError);
}

TEST(HashFolders, TheLibrarysThumbnailsAndTheReportAreNotPicturesOfTheSet) {
  const TempDir dir;
  put(dir / "figs/a.png", figure());
  const auto lib = dir / "figs/lib.json";
  record_library(lib, {dir / "figs"}, here());
  CheckOptions o;
  o.report = dir / "figs/report";
  put(dir / "figs/a.png", red());
  const FolderCheck c = check_folders(lib, read_hash_library(lib), {dir / "figs"}, o);
  EXPECT_EQ(c.entries.size(), 1u);
  EXPECT_EQ(c.entries[0].status, EntryStatus::Differs);
  // Checked again: the report's own pictures are not new entries.
  EXPECT_EQ(check_folders(lib, read_hash_library(lib), {dir / "figs"}, o).entries.size(), 1u);
}

TEST(HashFolders, TheReportShowsEveryProblemWithRelativeLinksOnly) {
  const TempDir dir;
  put(dir / "figs/a.png", figure());
  put(dir / "figs/sub/b.png", figure());
  put(dir / "figs/c.png", figure());
  record_library(dir / "lib.json", {dir / "figs"}, here());
  put(dir / "figs/a.png", red());
  std::filesystem::remove(dir / "figs/c.png");
  put(dir / "figs/n.png", figure());
  CheckOptions o;
  o.report = dir / "report";
  // An earlier report in the folder (old.png was new then): its files are recorded as the
  // report's, so this one removes them; a file of the user's stays.
  put(dir / "figs/old.png", red());
  check_figs_folder(dir, o);
  ASSERT_TRUE(std::filesystem::exists(dir / "report/old.png.result.png"));
  std::filesystem::remove(dir / "figs/old.png");
  dir.write("report/keep.txt", "not ours");
  check_figs_folder(dir, o);
  const std::string html = read_file(dir / "report/index.html");
  EXPECT_NE(html.find("3 of 4 entries do not match"), std::string::npos);
  EXPECT_NE(html.find("<tr class=\"differs\"><th>a.png"), std::string::npos);
  EXPECT_NE(html.find("<tr class=\"missing\"><th>c.png"), std::string::npos);
  EXPECT_NE(html.find("<tr class=\"new\"><th>n.png"), std::string::npos);
  EXPECT_NE(html.find("<tr class=\"match\"><th>sub/b.png</th><td>perceptual check</td>"),
            std::string::npos);
  const std::regex link("(?:src|href)=\"([^\"]*)\"");
  int links = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), link); it != std::sregex_iterator();
       ++it, ++links) {
    const std::string target = (*it)[1];
    EXPECT_EQ(target.find('/'), std::string::npos) << target;  // in the folder itself
    EXPECT_TRUE(std::filesystem::exists(dir / "report" / target)) << target;
  }
  // a: baseline, result, diff, full size (each an img and a link); c: baseline; n: result, full.
  EXPECT_EQ(links, 2 * (4 + 1 + 2));
  EXPECT_FALSE(std::filesystem::exists(dir / "report/old.png.result.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "report/keep.txt"));
  EXPECT_EQ(media::read_png(dir / "report/a.png.diff.png").width, 160);
  // A file named like a report's that no report wrote is the user's: the check refuses the
  // folder before any work rather than remove or replace it.
  dir.write("report/mine.diff.png", "the user's");
  try {
    check_figs_folder(dir, o);
    ADD_FAILURE() << "a folder with the user's report-like file was written";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no report of toptrace wrote (mine.diff.png)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(read_file(dir / "report/mine.diff.png"), "the user's");
  EXPECT_TRUE(std::filesystem::exists(dir / "report/index.html"));
}

}  // namespace
}  // namespace toptrace::regression
