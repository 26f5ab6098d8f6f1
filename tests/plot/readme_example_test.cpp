// The example of src/plot/README.md, as written there: it compiles and writes three files.
#include <gtest/gtest.h>

#include <vector>

#include "plot/output.hpp"
#include "plot_test_util.hpp"

namespace toptrace::plot {
namespace {

TEST(ReadmeExample, DesignatedInitialisersBuildAFigureThatIsWritten) {
  testing::TempDir dir;
  const std::vector<double> theta_deg = {0, 45, 90, 135, 180}, u = {0.1, 0.08, 0.06, 0.07, 0.2};
  // --- as in the README ---
  plot::Panel p;
  p.x.label = "θ (deg)";
  p.x.min = 0;
  p.x.max = 180;
  p.x.tick_step = 30;
  p.y.label = "U_{eff}(θ) (J)";
  p.curves.push_back({theta_deg, u, {.width_pt = 1.2}, "n = 10"});
  p.markers.push_back({.x = 101.4, .y = 0.053, .label = "minimum"});
  p.lines.push_back({.orientation = plot::RefLine::Orientation::Horizontal, .value = 0.117});
  plot::Figure fig{.width_pt = 255, .height_pt = 180, .panels = {p}};
  // ---
  const auto paths = plot::write_figure(fig, dir / "pote");
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"pote.pdf", "pote.png", "pote.svg"}));
  ASSERT_EQ(paths.size(), 3u);
}

}  // namespace
}  // namespace toptrace::plot
