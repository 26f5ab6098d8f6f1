// The 3D figures as vector pages beside their PNG (issue 31): a PDF whose page is the PNG's size
// at 0.75 pt a pixel, with its text as text (pdftotext finds it), and an SVG whose trace is one
// path of the trace's points, inside the panel; the surfaces an embedded raster of >= 300 dpi.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "figures/figure_input.hpp"
#include "figures/page.hpp"
#include "figures/panels_3d.hpp"
#include "media/png.hpp"
#include "plot/output.hpp"
#include "render/text_panel.hpp"
#include "render/vector_page.hpp"
#include "temp_dir.hpp"
#include "util/error.hpp"
#include "util/markup.hpp"
#include "util/markup_html.hpp"

namespace toptrace::figures {
namespace {

constexpr const char* kHead = "# Fig. \"V\": \"A trace.\"\n# Shows: the traced axis.\n";
// Nothing in front of the trace (no body, rod, arrows; the far side as bright as the near), so
// every one of its points is visible and the SVG's trace path must hold each of them.
constexpr const char* kBare =
    "[body]\ncone = { mass = 0.1, height = 0.12, radius = 0.06 }\n"
    "[initial]\nomega = [1.5, -0.8, 25.0]\n[simulation]\nduration = 0.6\n"
    "[render]\nsize = \"240x180\"\nmsaa = 1\n"
    "[view.show]\ncone = false\nfixed_point = false\nr3_axis = false\nlab_axes = false\n"
    "k_vector = false\ngravity_vector = false\n"
    "[view.trace]\ndim_back = false\ncoloring = \"solid\"\n";

std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string run(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return out;
  char buffer[4096];
  for (std::size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
  pclose(pipe);
  return out;
}

std::size_t csv_rows(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n - 1;  // the header
}

FigureRecord make_vector_figure(const toptrace::testing::TempDir& dir, const std::string& scene,
                                const std::string& figure) {
  const auto file =
      dir.write("f.toml", std::string(kHead) + scene +
                              "[figure]\nname = \"fig-v\"\nkind = \"trace-panels\"\n" + figure);
  const FigureInput in = read_figure_input(file, "f.toml");
  return make_3d_panels(in, dir.path());
}

TEST(VectorFigure, ThreeDFigureWritesAPdfOfThePngsSizeWithItsTextAsText) {
  const toptrace::testing::TempDir dir("vector-3d");
  const FigureRecord r = make_vector_figure(dir, kBare, "titles = [\"Trace of R3\"]\n");
  EXPECT_EQ(r.files,
            (std::vector<std::string>{"fig-v.png", "fig-v.pdf", "fig-v.svg", "fig-v.csv"}));
  const Image png = media::read_png(dir / "fig-v.png");
  const std::string info = run("pdfinfo '" + (dir / "fig-v.pdf").string() + "'");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(info, m, std::regex("Page size: +([0-9.]+) x ([0-9.]+) pts")))
      << info;
  EXPECT_NEAR(std::stod(m[1]), 0.75 * png.width, 0.01);
  EXPECT_NEAR(std::stod(m[2]), 0.75 * png.height, 0.01);
  const std::string text = run("pdftotext '" + (dir / "fig-v.pdf").string() + "' -");
  EXPECT_NE(text.find("Trace of R3"), std::string::npos) << text;
  // The fonts are embedded (pdffonts' "emb" column says yes for each).
  const std::string fonts = run("pdffonts '" + (dir / "fig-v.pdf").string() + "'");
  EXPECT_NE(fonts.find("DejaVuSans"), std::string::npos) << fonts;
  EXPECT_EQ(fonts.find(" no  "), std::string::npos) << fonts;
}

TEST(VectorFigure, SvgTraceIsOnePathOfTheTracesPointsInsideThePanel) {
  const toptrace::testing::TempDir dir("vector-3d-svg");
  make_vector_figure(dir, kBare, "");
  const std::string svg = read_all(dir / "fig-v.svg");
  // The trace's colour, #1a3f8f, as cairo writes a stroke. Each <path ...> element is cut out
  // by hand: std::regex recurses per character and overflows the stack on a long path (ASan).
  std::vector<std::string> paths;
  for (std::size_t at = svg.find("<path"); at != std::string::npos; at = svg.find("<path", at)) {
    const std::size_t end = svg.find('>', at);
    ASSERT_NE(end, std::string::npos);
    const std::string element = svg.substr(at, end - at);
    at = end;
    if (element.find("stroke:rgb(10.19") == std::string::npos ||
        element.find("%,24.70") == std::string::npos ||
        element.find("%,56.07") == std::string::npos)
      continue;
    const std::size_t d = element.find(" d=\"");
    ASSERT_NE(d, std::string::npos) << element.substr(0, 200);
    paths.push_back(element.substr(d + 4, element.find('"', d + 4) - (d + 4)));
  }
  ASSERT_EQ(paths.size(), 1u) << "the trace is one path";
  const Image png = media::read_png(dir / "fig-v.png");
  std::stringstream d(paths.front());
  std::size_t points = 0;
  for (std::string word; d >> word;) {
    if (word != "M" && word != "L") continue;
    double x = 0, y = 0;
    d >> x >> y;
    ++points;
    EXPECT_GE(x, 0.0);
    EXPECT_LE(x, png.width);  // the page's user space is the PNG's pixels (× 0.75 pt)
    EXPECT_GE(y, 0.0);
    EXPECT_LE(y, png.height);
  }
  // Every point of the trace is visible here; cairo's paths merge a point that continues a
  // segment in the same direction (to its 1/256 px), so a few of the trace's are not written.
  const std::size_t rows = csv_rows(dir / "fig-v.csv");
  EXPECT_LE(points, rows);
  EXPECT_GE(points, 3 * rows / 4);
  // The surfaces are a picture of >= 300 dpi at the page's size.
  EXPECT_NE(svg.find("<image"), std::string::npos);
}

// The renderer's depth buffer hides what it hides in the PNG: a line half behind a surface
// keeps only its front half, split where it passes behind.
TEST(VectorFigure, LinesAreSplitByTheFramesDepth) {
  render::VectorPicture pic;
  pic.width = 100;
  pic.height = 100;
  pic.scene.camera.orthographic = true;
  pic.scene.camera.eye = {0, -5, 0};
  pic.scene.camera.target = {0, 0, 0};
  viz::Polyline line;
  for (int i = 0; i <= 10; ++i) line.points.push_back({-1.0 + 0.2 * i, 0.0, 0.0});
  line.colors = {Color(0.0f, 0.0f, 1.0f, 1.0f)};
  pic.scene.lines.push_back(line);
  std::vector<render::VectorStroke> open = render::vector_strokes(pic);
  ASSERT_EQ(open.size(), 1u);
  ASSERT_EQ(open[0].pieces.size(), 1u);
  EXPECT_EQ(open[0].pieces[0].size(), 11u);
  // A surface in front of the line over the image's right half.
  pic.depth.assign(100 * 100, 1.0f);
  for (int y = 0; y < 100; ++y)
    for (int x = 60; x < 100; ++x) pic.depth[static_cast<std::size_t>(y) * 100 + x] = 0.0f;
  const std::vector<render::VectorStroke> hidden = render::vector_strokes(pic);
  ASSERT_EQ(hidden.size(), 1u);
  ASSERT_EQ(hidden[0].pieces.size(), 1u);
  const std::vector<glm::dvec2>& piece = hidden[0].pieces[0];
  for (const glm::dvec2& p : piece) EXPECT_LE(p.x, 60.5);
  EXPECT_NEAR(piece.back().x, 60.0, 0.5);
  EXPECT_EQ(piece.size(), 8u);  // the 7 points left of the edge (x = −1 … 0.2) and the split
}

}  // namespace
}  // namespace toptrace::figures

namespace toptrace::figures {
namespace {

// The lowest and highest row with ink in a panel's coverage, and its rightmost column.
struct Ink {
  int top = -1, bottom = -1, right = -1;
};
Ink ink_of(const render::TextPanel& p) {
  Ink ink;
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x)
      if (p.text[static_cast<std::size_t>(y) * p.width + x] > 64) {
        if (ink.top < 0) ink.top = y;
        ink.bottom = y;
        ink.right = std::max(ink.right, x);
      }
  return ink;
}

// One markup everywhere (issue 31): a 3D title's subscript is drawn lowered and smaller (not
// "_{" literally), as the 2D plots draw it; the PDF's text and the page say the same.
TEST(VectorFigure, ThreeDTitlesDrawTheMarkupOfThe2DPlots) {
  const render::TextPanel marked =
      render::rasterise_text_panel("θ_{0}", 40.0f, 0.0f, "DejaVu Sans", true);
  const render::TextPanel plain =
      render::rasterise_text_panel("θ0", 40.0f, 0.0f, "DejaVu Sans", true);
  const render::TextPanel literal =
      render::rasterise_text_panel("θ_{0}", 40.0f, 0.0f, "DejaVu Sans", false);
  const Ink m = ink_of(marked), p = ink_of(plain), l = ink_of(literal);
  EXPECT_GT(m.bottom, p.bottom + 3) << "the subscript is lowered";
  EXPECT_LT(m.right, p.right - 3) << "and smaller";
  EXPECT_GT(l.right, p.right + 10) << "as text, _{ and } take their own cells";

  const toptrace::testing::TempDir dir("vector-3d-markup");
  const FigureRecord r = make_vector_figure(dir, kBare, "titles = [\"Top θ_{0} at rest\"]\n");
  const std::string text = run("pdftotext '" + (dir / "fig-v.pdf").string() + "' -");
  // The subscript is a run of its own, lowered: pdftotext puts it on a line below.
  EXPECT_NE(text.find("Top θ at rest"), std::string::npos) << text;
  EXPECT_NE(text.find("0"), std::string::npos) << text;
  EXPECT_EQ(text.find("_{"), std::string::npos) << text;
  ASSERT_EQ(r.runs.size(), 1u);
  EXPECT_EQ(r.runs[0].title, "Top θ_{0} at rest");  // the record keeps the raw text
  EXPECT_EQ(markup_to_html(r.runs[0].title), "Top θ<sub>0</sub> at rest");
  const std::string page = figure_set_page({r}, {});
  EXPECT_NE(page.find("Top θ<sub>0</sub> at rest"), std::string::npos);

  // The 2D plot draws the same title's subscript as a run of its own: no "_{" in its text.
  plot::Figure f;
  plot::Panel panel;
  panel.title = "Top θ_{0} at rest";
  plot::Curve c;
  c.x = {0, 1};
  c.y = {0, 1};
  panel.curves.push_back(c);
  f.panels.push_back(panel);
  const std::string pdf = plot::render_bytes(f, plot::Format::Pdf);
  const auto file = dir.write("plot.pdf", pdf);
  const std::string plot_text = run("pdftotext '" + file.string() + "' -");
  EXPECT_NE(plot_text.find("θ"), std::string::npos) << plot_text;
  EXPECT_EQ(plot_text.find("_{"), std::string::npos) << plot_text;
}

// `check` refuses a 3D title the pictures cannot draw, naming file:line:column.
TEST(VectorFigure, CheckRefusesBrokenMarkupInA3DTitle) {
  const toptrace::testing::TempDir dir("vector-3d-bad");
  const auto file = dir.write("f.toml", std::string(kHead) + kBare +
                                            "[figure]\nname = \"fig-v\"\nkind = \"trace-panels\"\n"
                                            "titles = [\"θ_{0\"]\n");
  try {
    read_figure_input(file, "f.toml");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":25:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("figure.titles[0]"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not plot markup"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace toptrace::figures
