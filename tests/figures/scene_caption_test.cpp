// The caption a figure-set scene opens with: the paper's label and caption, then what it shows.
#include "figures/scene_caption.hpp"

#include <gtest/gtest.h>

#include "temp_dir.hpp"
#include "util/error.hpp"

namespace toptrace::figures {
namespace {

TEST(SceneCaption, ReadsLabelCaptionAndTheShowsParagraph) {
  const toptrace::testing::TempDir dir("caption");
  const auto file = dir.write(
      "f.toml",
      "# Fig. \"Horiz\": \"Horizontal precession of the Lagrange top around of gravity vector.\"\n"
      "# Shows: R3 sweeps the plane (an23),\n#   one turn.\n#\n# More.\ntitle = \"x\"\n# not "
      "this\n");
  const SceneCaption c = read_scene_caption(file);
  EXPECT_EQ(c.label, "Horiz");
  EXPECT_EQ(c.caption, "Horizontal precession of the Lagrange top around of gravity vector.");
  EXPECT_EQ(c.shows, "R3 sweeps the plane (an23), one turn. More.");
}

TEST(SceneCaption, VideosHaveNoLabel) {
  const toptrace::testing::TempDir dir("caption");
  const SceneCaption c =
      read_scene_caption(dir.write("v.toml", "# Video: \"A top.\"\n# Shows: it turns.\n"));
  EXPECT_EQ(c.label, "");
  EXPECT_EQ(c.caption, "A top.");
  EXPECT_EQ(c.shows, "it turns.");
}

TEST(SceneCaption, RefusesAFileWithoutCaptionOrShows) {
  const toptrace::testing::TempDir dir("caption");
  try {
    read_scene_caption(dir.write("a.toml", "# A scene\ntitle = \"x\"\n"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a.toml:1:1: expected the figure set's caption line"),
              std::string::npos)
        << e.what();
  }
  try {
    read_scene_caption(dir.write("b.toml", "# Fig. \"X\": \"Y\"\ntitle = \"x\"\n"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("b.toml:2:1: expected a comment line \"# Shows: ...\""),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace toptrace::figures
