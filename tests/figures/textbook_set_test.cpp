// The second example figure set, scenes/textbook/, rendered whole (small 3D panels, a few
// thousand samples): every figure it names, its own page (title, source, intro, no Table 1),
// the data beside each plot in the plotted units, and the numbers a physicist would check.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "figures/figure_set.hpp"
#include "temp_dir.hpp"

namespace toptrace::figures {
namespace {

namespace fs = std::filesystem;

TEST(TextbookSet, RendersEveryFigureWithAPageOfItsOwn) {
  const toptrace::testing::TempDir dir("textbook-set");
  const fs::path scenes = fs::path(TOPTRACE_SOURCE_DIR) / "scenes" / "textbook";
  const FigureSetResult r = make_figure_set({scenes, dir.path(), true});
  ASSERT_FALSE(r.interrupted);
  std::set<std::string> files;
  for (const auto& e : fs::directory_iterator(dir.path())) files.insert(e.path().filename());
  // What it planned before drawing is what it wrote, and its record holds exactly that.
  {
    const nlohmann::json manifest =
        nlohmann::json::parse(toptrace::testing::read_file(dir.path() / "figures.json"));
    std::set<std::string> listed(r.files.begin(), r.files.end()), recorded;
    for (const nlohmann::json& f : manifest.at("files")) EXPECT_TRUE(listed.count(f)) << f;
    EXPECT_EQ(manifest.at("files").size(), r.files.size());
    const nlohmann::json record =
        nlohmann::json::parse(toptrace::testing::read_file(dir.path() / ".toptrace-figures"));
    for (const nlohmann::json& f : record.at("files")) recorded.insert(f.get<std::string>());
    std::set<std::string> on_disk = files;
    on_disk.erase(".toptrace-figures");
    EXPECT_EQ(recorded, listed);
    EXPECT_EQ(on_disk, listed);
  }
  for (const std::string stem : {"fig-angles", "fig-phase", "fig-energy", "fig-body-angles"})
    for (const std::string ext : {".png", ".pdf", ".svg", ".csv"})
      EXPECT_TRUE(files.count(stem + ext)) << stem + ext;
  for (const std::string f : {"fig-top-trace.png", "fig-top-trace.csv", "fig-body-trace.png",
                              "fig-body-trace.csv", "figures.json", "index.html"})
    EXPECT_TRUE(files.count(f)) << f;
  EXPECT_FALSE(files.count("table1.md"));  // table1 = false (the default)

  const nlohmann::json manifest =
      nlohmann::json::parse(toptrace::testing::read_file(dir.path() / "figures.json"));
  std::map<std::string, nlohmann::json> by_name;
  for (const nlohmann::json& f : manifest.at("figures")) by_name[f.at("name")] = f;
  EXPECT_EQ(by_name.at("fig-angles").at("kind"), "series");
  EXPECT_EQ(by_name.at("fig-phase").at("kind"), "phase");
  const nlohmann::json& axes = by_name.at("fig-angles").at("axes");
  ASSERT_EQ(axes.size(), 3u);
  EXPECT_EQ(axes[0].at("y"), "theta");
  EXPECT_EQ(axes[0].at("y_unit"), "deg");
  EXPECT_EQ(axes[1].at("y_unit"), "rad/s");
  EXPECT_EQ(axes[2].at("x_unit"), "s");
  EXPECT_TRUE(by_name.at("fig-energy").at("axes")[0].at("y_log").get<bool>());
  // What was drawn: the plot area in pixels of the PNG (three stacked panels: 430 × 390 pt, 1792 ×
  // 1625 at 300 dpi), the limits (the series' time axis is the run), the legend's box or null (one
  // curve: no legend).
  for (const nlohmann::json& a : axes) {
    ASSERT_EQ(a.at("plot_area_px").size(), 4u);
    EXPECT_LT(a.at("plot_area_px")[0].get<double>(), a.at("plot_area_px")[2].get<double>());
    EXPECT_LT(a.at("plot_area_px")[1].get<double>(), a.at("plot_area_px")[3].get<double>());
    EXPECT_LE(a.at("plot_area_px")[2].get<double>(), 1792);
    EXPECT_LE(a.at("plot_area_px")[3].get<double>(), 1625);
    EXPECT_EQ(a.at("x_range"), nlohmann::json::array({0.0, 1.0}));
    EXPECT_TRUE(a.at("legend_px").is_null());
  }
  const nlohmann::json& phase = by_name.at("fig-phase").at("axes")[0];
  ASSERT_EQ(phase.at("legend_px").size(), 4u);  // three curves and t = 0: a legend, inside
  EXPECT_GT(phase.at("legend_px")[0].get<double>(), phase.at("plot_area_px")[0].get<double>());
  EXPECT_LT(phase.at("legend_px")[2].get<double>(), phase.at("plot_area_px")[2].get<double>());
  // The orbit starts at θ = 30°, with a margin to the left frame.
  EXPECT_LT(phase.at("x_range")[0].get<double>(), 30 - 1);
  // Two integrators on one plot: RK4's energy drifts, the geometric method's stays smaller.
  const nlohmann::json& runs = by_name.at("fig-energy").at("runs");
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].at("integrator"), "rk4");
  EXPECT_EQ(runs[1].at("integrator"), "geometric");
  // The top's circles are the cubic's roots, θ1 = 30° where it was let go at rest.
  const nlohmann::json& top = by_name.at("fig-top-trace").at("runs")[0];
  EXPECT_EQ(top.at("theta_bounds_from"), "cubic");
  EXPECT_NEAR(top.at("theta_bounds_deg")[0].get<double>(), 30.0, 1e-7);
  const nlohmann::json& body = by_name.at("fig-body-trace").at("runs")[0];
  EXPECT_EQ(body.at("theta_bounds_from"), "integrated");
  EXPECT_EQ(body.at("traced_axis"), "com");

  // The θ panel of fig-angles: starts at 30° and stays between the top's two circles.
  std::ifstream csv(dir.path() / "fig-angles.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "panel,curve,x,y");
  const double th1 = top.at("theta_bounds_deg")[0], th2 = top.at("theta_bounds_deg")[1];
  int theta_rows = 0;
  while (std::getline(csv, line)) {
    if (line.rfind("theta,", 0) != 0) continue;
    const double y = std::stod(line.substr(line.rfind(',') + 1));
    EXPECT_GE(y, th1 - 1e-7);
    EXPECT_LE(y, th2 + 1e-7);
    ++theta_rows;
  }
  EXPECT_EQ(theta_rows, 1001);  // 1 s every 1 ms

  const std::string page = toptrace::testing::read_file(dir.path() / "index.html");
  EXPECT_NE(page.find("<title>Nutation of a heavy symmetric top and of an asymmetric heavy body "
                      "— toptrace</title>"),
            std::string::npos);
  EXPECT_NE(page.find("<h1>Nutation of a heavy symmetric top"), std::string::npos);
  EXPECT_NE(page.find("<cite>H. Goldstein, C. Poole, J. Safko, Classical Mechanics, 3rd ed., § "
                      "5.7</cite>: “The nutation angle θ(t)"),
            std::string::npos);
  EXPECT_NE(page.find("from the scene files in <code>" + scenes.generic_string() + "/</code>"),
            std::string::npos);
  EXPECT_EQ(page.find("The paper’s caption"), std::string::npos);
  EXPECT_EQ(page.find("id=\"table1\""), std::string::npos);
  EXPECT_LT(page.find("id=\"fig-angles\""), page.find("id=\"fig-phase\""));
  EXPECT_LT(page.find("id=\"fig-phase\""), page.find("id=\"fig-energy\""));
  EXPECT_NE(page.find("the log axis shows values &gt; 0 only"), std::string::npos);
}

// A folder without figures.toml: the page says plainly the figures are the folder's own.
TEST(TextbookSet, AFolderWithoutFiguresTomlSaysItsFiguresAreItsOwn) {
  const toptrace::testing::TempDir dir("own-set");
  const fs::path scenes = dir.path() / "mine";
  fs::create_directories(scenes);
  fs::copy_file(fs::path(TOPTRACE_SOURCE_DIR) / "scenes" / "textbook" / "fig-angles.toml",
                scenes / "fig-angles.toml");
  make_figure_set({scenes, dir.path() / "out", true});
  const std::string page = toptrace::testing::read_file(dir.path() / "out" / "index.html");
  EXPECT_NE(page.find("These figures are the folder’s own"), std::string::npos);
  EXPECT_NE(
      page.find("<h1>The figures of the scene files in " + scenes.generic_string() + "/</h1>"),
      std::string::npos);
  EXPECT_NE(page.find("<figcaption>Caption: “"), std::string::npos);
}

}  // namespace
}  // namespace toptrace::figures
