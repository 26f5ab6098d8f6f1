// Which files of a figure set are pictures and under which ids.
#include "regression/picture_files.hpp"

#include <gtest/gtest.h>

#include "media/mp4_writer.hpp"
#include "media/png.hpp"
#include "synthetic_frames.hpp"
#include "temp_dir.hpp"
#include "util/error.hpp"

namespace toptrace::regression {
namespace {

using toptrace::testing::TempDir;

void png(const std::filesystem::path& p) {
  std::filesystem::create_directories(p.parent_path());
  media::write_png(p, media::testing::moving_disc_frame(32, 24, 0));
}

std::string find_error_of(const std::vector<std::filesystem::path>& dirs) {
  try {
    find_picture_files(dirs, {});
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(PictureFiles, EveryPngAndMp4UnderTheFoldersSortedByRelativePath) {
  const TempDir dir;
  png(dir / "figs/b.png");
  png(dir / "figs/sub/a.PNG");
  png(dir / "figs/thumbs/skip.png");
  dir.write("figs/notes.txt", "not a picture");
  dir.write("figs/c.png.tmp-1-0", "a temporary");
  dir.write("figs/talk.Mp4", "");
  const auto files = find_picture_files({dir / "figs"}, {dir / "figs/thumbs"});
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[0].relative, "b.png");
  EXPECT_FALSE(files[0].video);
  EXPECT_EQ(files[0].path, dir / "figs/b.png");
  EXPECT_EQ(files[1].relative, "sub/a.PNG");
  EXPECT_EQ(files[2].relative, "talk.Mp4");
  EXPECT_TRUE(files[2].video);
}

TEST(PictureFiles, SeveralFoldersShareOneIdSpace) {
  const TempDir dir;
  png(dir / "one/a.png");
  png(dir / "two/b.png");
  const auto files = find_picture_files({dir / "one", dir / "two"}, {});
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[1].relative, "b.png");
  // The same folder twice (however written) is one folder.
  EXPECT_EQ(find_picture_files({dir / "one", dir / "two/../one/"}, {}).size(), 1u);
  png(dir / "two/a.png");
  EXPECT_EQ(find_error_of({dir / "one", dir / "two"}),
            "a.png is under both " + (dir / "one/a.png").string() + " and " +
                (dir / "two/a.png").string() + ": the folders' pictures would share an id");
}

TEST(PictureFiles, AFolderThatIsNotThereIsBadInput) {
  const TempDir dir;
  dir.write("file.png", "");
  EXPECT_EQ(find_error_of({dir / "absent"}), (dir / "absent").string() + ": no such folder");
  EXPECT_EQ(find_error_of({dir / "file.png"}), (dir / "file.png").string() + ": not a folder");
}

TEST(PictureFiles, AVideoGivesItsFirstMiddleAndLastFrameAsIds) {
  const TempDir dir;
  media::Mp4Options o;
  o.width = 32;
  o.height = 24;
  o.fps = {10, 1};
  media::Mp4Writer writer(dir / "talk.mp4", o);
  for (int k = 0; k < 7; ++k) writer.write(media::testing::moving_disc_frame(32, 24, k));
  writer.finish();
  const std::vector<Picture> p = read_pictures({dir / "talk.mp4", "talk.mp4", true});
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0].id, "talk.mp4#frame0");
  EXPECT_EQ(p[1].id, "talk.mp4#frame3");
  EXPECT_EQ(p[2].id, "talk.mp4#frame6");
  EXPECT_EQ(p[2].frame, 6);
  EXPECT_EQ(p[2].kind, "mp4");
  EXPECT_EQ(p[2].file, "talk.mp4");
  png(dir / "a.png");
  const std::vector<Picture> still = read_pictures({dir / "a.png", "a.png", false});
  ASSERT_EQ(still.size(), 1u);
  EXPECT_EQ(still[0].id, "a.png");
  EXPECT_EQ(still[0].kind, "png");
  EXPECT_EQ(still[0].image.width, 32);
}

}  // namespace
}  // namespace toptrace::regression
