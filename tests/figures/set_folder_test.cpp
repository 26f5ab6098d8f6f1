// The figure set's folder (figures/set_folder.hpp) in-process: the set goes into place whole,
// beside the user's files; a set that wrote other files than it planned, or over which a file of
// the user's appeared while it was drawn, changes nothing. Through the binary, with faults and
// signals: tests/app/figures_folder_safety_test.cpp, tests/app/write_faults_test.cpp.
#include "figures/set_folder.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "temp_dir.hpp"
#include "util/error.hpp"

namespace toptrace::figures {
namespace {

namespace fs = std::filesystem;

// Every entry under `dir`: a file's bytes, "(folder)" for a folder.
std::map<std::string, std::string> set_folder_listing(const fs::path& dir) {
  std::map<std::string, std::string> entries;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    entries[e.path().lexically_relative(dir).string()] =
        e.is_directory() ? "(folder)" : toptrace::testing::read_file(e.path());
  return entries;
}

const std::vector<std::string> kPlan = {"a.csv", "three/b.js", "figures.json", "index.html"};

void stage_the_plan(const SetFolder& folder, const std::string& text) {
  std::ofstream(folder.stage() / "a.csv") << text;
  std::ofstream(folder.stage("three") / "b.js") << text;
  std::ofstream(folder.stage() / "figures.json") << text;
  std::ofstream(folder.stage() / "index.html") << text;
}

TEST(SetFolder, TheSetGoesIntoPlaceWholeBesideTheUsersFilesAndReplacesOnlyItsOwn) {
  const toptrace::testing::TempDir dir("set-folder");
  const fs::path out = dir / "out";
  fs::create_directories(out);
  std::ofstream(out / "notes.txt") << "mine";
  {
    SetFolder folder(out, kPlan, {"three"});
    stage_the_plan(folder, "first");
    folder.commit(kPlan);
  }
  auto listing = set_folder_listing(out);
  EXPECT_EQ(listing.at("notes.txt"), "mine");
  EXPECT_EQ(listing.at("a.csv"), "first");
  EXPECT_EQ(listing.at("three/b.js"), "first");
  EXPECT_EQ(listing.count("three/.toptrace-figures"), 1u);
  EXPECT_EQ(listing.size(), 8u);  // notes, a, figures.json, index, record, three/, b, its record
  // Again: its own files replaced, nothing else.
  {
    SetFolder folder(out, kPlan, {"three"});
    stage_the_plan(folder, "second");
    folder.commit(kPlan);
  }
  listing = set_folder_listing(out);
  EXPECT_EQ(listing.at("index.html"), "second");
  EXPECT_EQ(listing.at("three/b.js"), "second");
  EXPECT_EQ(listing.at("notes.txt"), "mine");
  EXPECT_EQ(listing.size(), 8u);
}

TEST(SetFolder, ASetThatWroteOtherFilesThanPlannedOrFailsChangesNothing) {
  const toptrace::testing::TempDir dir("set-folder-refused");
  const fs::path out = dir / "out";
  fs::create_directories(out);
  {
    SetFolder folder(out, kPlan, {"three"});
    stage_the_plan(folder, "first");
    folder.commit(kPlan);
  }
  std::ofstream(out / "notes.txt") << "mine";
  const auto before = set_folder_listing(out);
  {  // wrote a file it did not plan
    SetFolder folder(out, kPlan, {"three"});
    stage_the_plan(folder, "second");
    std::vector<std::string> written = kPlan;
    written.push_back("extra.png");
    EXPECT_THROW(folder.commit(written), RuntimeError);
  }
  EXPECT_EQ(set_folder_listing(out), before);
  {  // says it wrote a file it did not
    SetFolder folder(out, kPlan, {"three"});
    std::ofstream(folder.stage() / "a.csv") << "second";
    EXPECT_THROW(folder.commit(kPlan), RuntimeError);
  }
  EXPECT_EQ(set_folder_listing(out), before);
  {  // an exception while drawing: nothing goes into place
    SetFolder folder(out, kPlan, {"three"});
    std::ofstream(folder.stage() / "a.csv") << "second";
  }
  EXPECT_EQ(set_folder_listing(out), before);
  // A file of the user's appearing at a planned path while the set is drawn is not replaced.
  const fs::path fresh = dir / "fresh";
  fs::create_directories(fresh);
  {
    SetFolder folder(fresh, kPlan, {"three"});
    stage_the_plan(folder, "set");
    std::ofstream(fresh / "index.html") << "the user's, meanwhile";
    try {
      folder.commit(kPlan);
      ADD_FAILURE() << "committed over the user's file";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find((fresh / "index.html").string()), std::string::npos)
          << e.what();
    }
  }
  EXPECT_EQ(set_folder_listing(fresh),
            (std::map<std::string, std::string>{{"index.html", "the user's, meanwhile"}}));
}

}  // namespace
}  // namespace toptrace::figures
