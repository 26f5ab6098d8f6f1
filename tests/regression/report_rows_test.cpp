// The HTML failure pages: file names safe for any id, and the golden suite's shared failure
// folder (FailureReport), which several processes write.
#include <gtest/gtest.h>

#include "media/png.hpp"
#include "regression/failure_report.hpp"
#include "temp_dir.hpp"

namespace toptrace::regression {
namespace {

using toptrace::testing::read_file;
using toptrace::testing::TempDir;

TEST(HashReport, EntryFileNamesAreSafeAndDistinctForAnyId) {
  EXPECT_EQ(report_stem("awakened_n10.frame00055"), "awakened_n10.frame00055");
  EXPECT_EQ(report_stem("plots/a.png"), "plots~2Fa.png");
  EXPECT_EQ(report_stem("talk.mp4#frame150"), "talk.mp4~23frame150");
  EXPECT_EQ(report_stem("a b~&\"c"), "a~20b~7E~26~22c");
  EXPECT_NE(report_stem("a/b.png"), report_stem("a_b.png"));
  EXPECT_NE(report_stem("a~2Fb.png"), report_stem("a/b.png"));
  EXPECT_EQ(html_escape("<a href=\"x\">&</a>"), "&lt;a href=&quot;x&quot;&gt;&amp;&lt;/a&gt;");
}

TEST(FailureReport, WritesPicturesAndOneSummaryForEveryFailure) {
  const TempDir dir;
  const FailureReport report(dir / "golden-failures", "Golden image failures", "<p>intro</p>");
  Image result(320, 240), thumb(160, 120);
  std::fill(result.rgba.begin(), result.rgba.end(), 200);
  std::fill(thumb.rgba.begin(), thumb.rgba.end(), 100);
  const auto index =
      report.add({"one.still", "scenes/one.toml", "failed", "exact", "pHash distance 9 > 4"},
                 {result, std::nullopt, thumb, 8});
  report.add({"two.still", "scenes/two.toml", "failed", "", "no golden <entry>"},
             {result, std::nullopt, std::nullopt, 8});
  for (const char* f : {"one.still.result.png", "one.still.baseline.png", "one.still.diff.png",
                        "one.still.result-thumb.png", "two.still.result.png"})
    EXPECT_TRUE(std::filesystem::exists(dir / "golden-failures" / f)) << f;
  EXPECT_EQ(media::read_png(dir / "golden-failures/one.still.diff.png").width, 160);
  // All 200 against all 100: every thumbnail pixel over 8 levels is red.
  EXPECT_EQ(media::read_png(dir / "golden-failures/one.still.diff.png").pixel(5, 5)[1], 0);
  std::string html = read_file(index);
  EXPECT_NE(html.find("Golden image failures: 2"), std::string::npos);
  EXPECT_NE(html.find("<p>intro</p>"), std::string::npos);
  EXPECT_NE(html.find("pHash distance 9 &gt; 4"), std::string::npos);
  EXPECT_NE(html.find("no golden &lt;entry&gt;"), std::string::npos);
  EXPECT_NE(html.find("exact check"), std::string::npos);
  EXPECT_NE(html.find("<img src=\"one.still.diff.png\""), std::string::npos);

  report.keep_only({"one.still"});  // two.still's test is gone
  EXPECT_FALSE(std::filesystem::exists(dir / "golden-failures/two.still.result.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "golden-failures/one.still.result.png"));
  EXPECT_NE(read_file(index).find("Golden image failures: 1"), std::string::npos);
  report.add({"two.still", "scenes/two.toml", "failed", "", "again"}, {result, {}, {}, 8});

  report.clear("one.still");  // it passes now
  EXPECT_FALSE(std::filesystem::exists(dir / "golden-failures/one.still.result.png"));
  html = read_file(index);
  EXPECT_NE(html.find("Golden image failures: 1"), std::string::npos);
  EXPECT_EQ(html.find("one.still"), std::string::npos);
}

}  // namespace
}  // namespace toptrace::regression
