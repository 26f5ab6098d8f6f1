// The caption a figure-set scene opens with: the paper's label and caption, then what it shows.
#include "figures/scene_caption.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <vector>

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

std::string caption_refusal(const std::string& text) {
  try {
    parse_scene_caption(text, "c.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(read)";
}

// The caption line's grammar was two regexes; the hand-written reader must accept exactly what
// they accepted and read the same parts. The regexes are the reference here (short lines only:
// std::regex recurses once per character).
TEST(SceneCaption, TheHandWrittenReaderAcceptsWhatTheRegexesDid) {
  const std::regex figure(R"re(^#\s*Fig\.\s*"([^"]+)"\s*:\s*"(.+)"\s*$)re");
  const std::regex video(R"re(^#\s*Video\s*:\s*"(.+)"\s*$)re");
  const std::vector<std::string> lines = {
      "# Fig. \"Awak_1\": \"Trajectory of R3.\"",
      "#Fig.\"A\":\"B\"",
      "#  \tFig.  \"A b\"  :  \"a \"quoted\" caption\"  \t\r",
      "# Fig. \"A\": \"B\" x",
      "# Fig. \"A\": \"\"",
      "# Fig. \"\": \"B\"",
      "# Fig. \"A\" \"B\"",
      "# Fig \"A\": \"B\"",
      "# fig. \"A\": \"B\"",
      "# Fig. \"A: \"B\"",
      "# Fig. \"A\": \"B\r\"",
      "# Fig. \"A\": \"B\rC\"",
      "# Fig. \"A\rB\": \"C\"",
      "# Fig. \"A\": \"\"\"",
      "# Fig. \"A\": \"B",
      "# Fig. \"A\":",
      "# Video: \"A top.\"",
      "#Video:\"x\"",
      "# Video : \"x\" \"y\" ",
      "# Video: \"\"",
      "# Video: x",
      "# Videos: \"x\"",
      "#",
      "",
      "Fig. \"A\": \"B\"",
      " # Fig. \"A\": \"B\"",
      "# Fig. \"A\": \"B\"\v\f",
  };
  for (const std::string& line : lines) {
    SCOPED_TRACE(line);
    std::smatch m;
    std::string want = "(refused)";
    if (std::regex_match(line, m, figure))
      want = std::string(m[1]) + "|" + std::string(m[2]);
    else if (std::regex_match(line, m, video))
      want = "|" + std::string(m[1]);
    std::string got = "(refused)";
    try {
      const SceneCaption c = parse_scene_caption(line + "\n# Shows: it.\n", "c.toml");
      got = c.label + "|" + c.caption;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("c.toml:1:1: expected the figure set's caption line"),
                std::string::npos)
          << e.what();
    }
    EXPECT_EQ(got, want);
  }
}

// A 30 000-character caption line crashed `check` and `figures` (SIGSEGV: std::regex_match
// recursed once per character). Now the reader is linear and bounds each part by name.
TEST(SceneCaption, OverLongLinesAreRefusedByLineNotCrashed) {
  const std::string shows = "\n# Shows: it.\n";
  EXPECT_EQ(caption_refusal("# Fig. \"A\": \"" + std::string(30000, 'x') + "\"" + shows),
            "c.toml:1:1: the caption line is 30014 bytes long, expected at most 2000 (# Fig. "
            "\"<label>\": \"<the paper's caption>\"; say more in the # Shows: lines)");
  EXPECT_EQ(caption_refusal("# " + std::string(1000000, '#') + shows).substr(0, 40),
            "c.toml:1:1: the caption line is 1000002 ");
  EXPECT_EQ(caption_refusal("# Fig. \"" + std::string(150, 'L') + "\": \"B\"" + shows),
            "c.toml:1:1: the label \"" + std::string(40, 'L') +
                "...\" is 150 bytes long, expected at most 100, e.g. \"Awak_1\"");
  std::string many = "# Fig. \"A\": \"B\"\n";
  for (int i = 0; i < 100; ++i) many += "# Shows: " + std::string(100, 's') + "\n";
  EXPECT_EQ(caption_refusal(many),
            "c.toml:81:1: the \"# Shows:\" comment lines hold more than 8000 bytes, expected a "
            "paragraph of at most that");
  EXPECT_EQ(caption_refusal("# Fig. \"A\": \"" + std::string(1986, 'x') + "\"" + shows), "(read)");
}

}  // namespace
}  // namespace toptrace::figures
