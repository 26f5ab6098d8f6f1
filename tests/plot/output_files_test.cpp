// Files that are what they claim: PNG size, PDF fonts and text, SVG XML and viewBox; atomic
// writes and the errors for paths that cannot be written.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "plot/output.hpp"
#include "plot_test_util.hpp"
#include "sample_figures.hpp"
#include "util/error.hpp"

namespace toptrace::plot {
namespace {

using testing::TempDir;

std::string read(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(OutputFiles, WritesTheThreeFormatsBesideTheStem) {
  TempDir dir;
  const auto paths = write_figure(samples::effective_potential(), dir / "pote.v2");
  ASSERT_EQ(paths.size(), 3u);
  EXPECT_EQ(paths[0], dir / "pote.v2.png");
  EXPECT_EQ(paths[1], dir / "pote.v2.pdf");
  EXPECT_EQ(paths[2], dir / "pote.v2.svg");
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"pote.v2.pdf", "pote.v2.png", "pote.v2.svg"}));
}

TEST(OutputFiles, PngSizeIsPointsTimesDpiOver72) {
  const Figure f = samples::effective_potential();  // 255 × 180 pt
  for (double dpi : {300.0, 150.0, 72.0}) {
    const Image image = testing::decode_png(render_bytes(f, Format::Png, {.dpi = dpi}));
    EXPECT_EQ(image.width, static_cast<int>(std::lround(255 * dpi / 72))) << dpi;
    EXPECT_EQ(image.height, static_cast<int>(std::lround(180 * dpi / 72))) << dpi;
    EXPECT_EQ(image.pixel(0, 0)[3], 255);  // opaque white background
    EXPECT_TRUE(testing::is_white(image, 0, 0));
  }
}

TEST(OutputFiles, PdfEmbedsDejaVuAndHasAFixedDate) {
  const std::string pdf = render_bytes(samples::effective_potential(), Format::Pdf);
  EXPECT_EQ(pdf.rfind("%PDF-1.", 0), 0u);
  EXPECT_NE(pdf.find("/FontFile2"), std::string::npos);   // an embedded TrueType font program
  EXPECT_NE(pdf.find("+DejaVuSans"), std::string::npos);  // its subset name
  EXPECT_NE(pdf.find("/CreationDate (20000101000000Z)"), std::string::npos);
  EXPECT_NE(pdf.find("/MediaBox [ 0 0 255 180 ]"), std::string::npos);
}

TEST(OutputFiles, PdfTextIsExtractableWithRealMinusSigns) {
  if (!testing::have_tool("pdftotext")) GTEST_SKIP() << "pdftotext (poppler-utils) not installed";
  TempDir dir;
  write_figure(samples::effective_potential(), dir / "pote", {Format::Pdf});
  int status = -1;
  const std::string text = testing::run("pdftotext " + (dir / "pote.pdf").string() + " -", &status);
  ASSERT_EQ(status, 0);
  EXPECT_NE(text.find("θ (deg)"), std::string::npos) << text;
  EXPECT_NE(text.find("eff"), std::string::npos);
  EXPECT_NE(text.find("n = 23"), std::string::npos);
  EXPECT_NE(text.find("\u22120.1"), std::string::npos);  // U+2212, not "-0.1"
  EXPECT_EQ(text.find("-0.1"), std::string::npos);
}

TEST(OutputFiles, SvgIsWellFormedXmlWithTheViewBoxInPoints) {
  const std::string svg = render_bytes(samples::frequency(), Format::Svg);  // 400 × 170 pt
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("width=\"400pt\" height=\"170pt\" viewBox=\"0 0 400 170\""),
            std::string::npos);
  if (!testing::have_tool("xmllint")) GTEST_SKIP() << "xmllint (libxml2-utils) not installed";
  TempDir dir;
  { std::ofstream(dir / "f.svg", std::ios::binary) << svg; }
  int status = -1;
  testing::run("xmllint --noout " + (dir / "f.svg").string() + " 2>&1", &status);
  EXPECT_EQ(status, 0);
}

TEST(OutputFiles, MissingFolderIsAnInputErrorNamingThePathAndLeavesNothing) {
  TempDir dir;
  const auto stem = dir / "missing" / "fig";
  try {
    write_figure(samples::effective_potential(), stem, {Format::Png});
    FAIL() << "written";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "missing" / "fig.png").string()), std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(dir.entries().empty());
}

TEST(OutputFiles, UnwritableFolderIsAnInputErrorAndLeavesNothing) {
  TempDir dir;
  { std::ofstream(dir / "blocker") << "a file where a folder should be"; }
  try {
    write_figure(samples::effective_potential(), dir / "blocker" / "fig", {Format::Pdf});
    FAIL() << "written";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("blocker/fig.pdf"), std::string::npos) << e.what();
  }
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"blocker"});
  EXPECT_EQ(read(dir / "blocker"), "a file where a folder should be");
}

TEST(OutputFiles, InvalidFigureIsRefusedBeforeAnyFile) {
  TempDir dir;
  Figure f = samples::effective_potential();
  f.panels[0].curves[1].y.pop_back();
  try {
    write_figure(f, dir / "fig");
    FAIL() << "written";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "figure.panels[0].curves[1]: x has 2 values but y has 1");
  }
  EXPECT_TRUE(dir.entries().empty());
}

TEST(OutputFiles, ValidationNamesTheField) {
  auto message = [](Figure f) {
    try {
      render_bytes(f, Format::Svg);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  Figure f = samples::frequency();
  f.panels[1].y.min = 5, f.panels[1].y.max = 5;
  EXPECT_EQ(message(f), "figure.panels[1].y: min = 5 must be below max = 5");
  f = samples::frequency();
  f.panels[0].x.label = "γ_{crit";
  EXPECT_EQ(message(f), "figure.panels[0].x.label: missing '}' in \"γ_{crit\"");
  f = samples::frequency();
  f.panels[0].y.log = true;
  EXPECT_EQ(message(f), "figure.panels[0].y: log axis with min = -40 (must be > 0)");
  f = samples::frequency();
  f.width_pt = 40;
  EXPECT_NE(message(f).find("is too small for its panels and labels"), std::string::npos);
  EXPECT_THROW(render_bytes(samples::frequency(), Format::Png, {.dpi = 5}), InputError);
}

}  // namespace
}  // namespace toptrace::plot
