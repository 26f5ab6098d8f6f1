// The 2D figures' legends, limits and print sizes ([figure] legend, xlim, ylim, width, dpi,
// font_size), checked on what was drawn as figures.json records it (plot_area_px, x_range,
// y_range, legend_px): no point of a figure's CSV, and no segment between two of a curve's
// samples, lies under its legend, on every shipped 2D figure; no curve of an automatic axis
// touches the frame; the PDF's page and the PNG's pixels are the print size asked for.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "figures/figure_input.hpp"
#include "figures/figure_kinds.hpp"
#include "figures/figure_set.hpp"
#include "figures/observable_figure.hpp"
#include "figures/plots_2d.hpp"
#include "segment_box.hpp"
#include "temp_dir.hpp"
#include "util/error.hpp"

namespace toptrace::figures {
namespace {

namespace fs = std::filesystem;

// One curve of a figure's CSV: its panel and its samples, in the plotted units.
struct CsvCurve {
  std::string panel, curve;
  std::vector<double> x, y;
};

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (char c : line) {
    if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

// The curves of a 2D figure's CSV, whatever its kind's header: panel,curve,x,y (series,
// phase); n,theta_deg,U_eff_J (potential: one panel); [case,]gamma_rad_s,alpha_rad_s
// (frequency: a panel per case).
std::vector<CsvCurve> read_csv_curves(const fs::path& file, scene::FigureKind kind) {
  std::ifstream in(file);
  std::string header;
  std::getline(in, header);
  const bool with_case = header.rfind("case,", 0) == 0;
  std::vector<CsvCurve> curves;
  for (std::string line; std::getline(in, line);) {
    const std::vector<std::string> f = split_csv_line(line);
    std::string panel, curve;
    double x = 0, y = 0;
    if (kind == scene::FigureKind::Series || kind == scene::FigureKind::Phase) {
      panel = f.at(0), curve = f.at(1), x = std::stod(f.at(2)), y = std::stod(f.at(3));
    } else if (kind == scene::FigureKind::Potential) {
      panel = "U_eff(theta)", curve = f.at(0), x = std::stod(f.at(1)), y = std::stod(f.at(2));
    } else {
      panel = with_case ? f.at(0) : "";
      x = std::stod(f.at(with_case ? 1 : 0)), y = std::stod(f.at(with_case ? 2 : 1));
    }
    if (curves.empty() || curves.back().panel != panel || curves.back().curve != curve)
      curves.push_back({panel, curve, {}, {}});
    curves.back().x.push_back(x);
    curves.back().y.push_back(y);
  }
  return curves;
}

struct Box {
  double x0, y0, x1, y1;
};

// Whether the segment a → b passes through `box` (touching counts).
bool segment_meets(const Box& box, double ax, double ay, double bx, double by) {
  return toptrace::testing::segment_meets_box(box.x0, box.y0, box.x1, box.y1, ax, ay, bx, by);
}

// The segment a → b clipped to `box`; false when none of it is inside.
bool clip_to(const Box& box, double& ax, double& ay, double& bx, double& by) {
  double t0 = 0, t1 = 1;
  const double dx = bx - ax, dy = by - ay;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {ax - box.x0, box.x1 - ax, ay - box.y0, box.y1 - ay};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
  }
  if (t0 > t1) return false;
  const double x0 = ax + t0 * dx, y0 = ay + t0 * dy;
  bx = ax + t1 * dx, by = ay + t1 * dy, ax = x0, ay = y0;
  return true;
}

// A panel's data → PNG pixel, from its figures.json axes entry.
struct PixelMap {
  Box plot;
  double x_lo, x_hi, y_lo, y_hi;
  bool x_log, y_log;
  explicit PixelMap(const nlohmann::json& a)
      : plot{a.at("plot_area_px")[0], a.at("plot_area_px")[1], a.at("plot_area_px")[2],
             a.at("plot_area_px")[3]},
        x_lo(a.at("x_range")[0]),
        x_hi(a.at("x_range")[1]),
        y_lo(a.at("y_range")[0]),
        y_hi(a.at("y_range")[1]),
        x_log(a.at("x_log")),
        y_log(a.at("y_log")) {}
  static double along(double v, double lo, double hi, bool log) {
    return log ? (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo))
               : (v - lo) / (hi - lo);
  }
  double px(double x) const { return plot.x0 + along(x, x_lo, x_hi, x_log) * (plot.x1 - plot.x0); }
  double py(double y) const { return plot.y1 - along(y, y_lo, y_hi, y_log) * (plot.y1 - plot.y0); }
};

// Every CSV sample and every segment between two of a curve's consecutive samples, as drawn
// (clipped to the plot area), stays off the legend's box. Returns the failures, described.
std::vector<std::string> data_under_legends(const nlohmann::json& axes,
                                            const std::vector<CsvCurve>& curves) {
  std::vector<std::string> failures;
  for (const nlohmann::json& a : axes) {
    if (a.at("legend_px").is_null()) continue;
    const nlohmann::json& l = a.at("legend_px");
    const Box legend{l[0], l[1], l[2], l[3]};
    const PixelMap map(a);
    for (const CsvCurve& c : curves) {
      if (c.panel != a.at("panel").get<std::string>()) continue;
      for (std::size_t i = 0; i < c.x.size(); ++i) {
        const double x = map.px(c.x[i]), y = map.py(c.y[i]);
        if (!std::isfinite(x) || !std::isfinite(y)) continue;
        if (i + 1 < c.x.size()) {
          double ax = x, ay = y, bx = map.px(c.x[i + 1]), by = map.py(c.y[i + 1]);
          if (std::isfinite(bx) && std::isfinite(by) && clip_to(map.plot, ax, ay, bx, by) &&
              segment_meets(legend, ax, ay, bx, by))
            failures.push_back(a.at("panel").get<std::string>() + " curve " + c.curve +
                               ": the segment from sample " + std::to_string(i) +
                               " passes under the legend");
        } else if (map.plot.x0 <= x && x <= map.plot.x1 && map.plot.y0 <= y && y <= map.plot.y1 &&
                   segment_meets(legend, x, y, x, y)) {
          failures.push_back(a.at("panel").get<std::string>() + " curve " + c.curve +
                             ": its last sample lies under the legend");
        }
      }
    }
  }
  return failures;
}

nlohmann::json axes_json(const FigureRecord& r) {
  nlohmann::json axes = nlohmann::json::array();
  for (const PlotAxes& a : r.axes)
    axes.push_back({{"panel", a.panel},
                    {"x_log", a.x_log},
                    {"y_log", a.y_log},
                    {"plot_area_px", a.plot_area_px},
                    {"x_range", a.x_range},
                    {"y_range", a.y_range},
                    {"legend_px", a.legend_px ? nlohmann::json(*a.legend_px) : nlohmann::json()}});
  return axes;
}

bool is_2d(scene::FigureKind k) {
  return k == scene::FigureKind::Series || k == scene::FigureKind::Phase ||
         k == scene::FigureKind::Potential || k == scene::FigureKind::Frequency;
}

FigureRecord make_2d(const FigureInput& in, const fs::path& dir) {
  switch (in.def().kind) {
    case scene::FigureKind::Series:
      return make_series(in, dir);
    case scene::FigureKind::Phase:
      return make_phase(in, dir);
    case scene::FigureKind::Potential:
      return make_potential(in, dir);
    default:
      return make_frequency(in, dir);
  }
}

// Every 2D figure of scenes/paper and scenes/textbook, drawn as the set draws it (its kind's
// drawer into a folder): no CSV sample or segment under its legend; and where the limits are
// automatic (series' y, both of a phase portrait), every sample strictly inside the frame, at
// least 2 % of the span from it (the margin is 5 %).
TEST(ShippedPlots, NoDataUnderALegendAndNoCurveOnTheFrame) {
  int figures = 0, legends = 0;
  for (const char* set : {"paper", "textbook"}) {
    const fs::path scenes = fs::path(TOPTRACE_SOURCE_DIR) / "scenes" / set;
    for (const auto& e : fs::directory_iterator(scenes)) {
      if (e.path().extension() != ".toml" || e.path().filename() == "figures.toml") continue;
      const FigureInput in = read_figure_input(e.path(), e.path().filename().string());
      if (!is_2d(in.def().kind)) continue;
      SCOPED_TRACE(e.path().string());
      const toptrace::testing::TempDir dir("shipped-plots");
      const FigureRecord r = make_2d(in, dir.path());
      ++figures;
      const nlohmann::json axes = axes_json(r);
      ASSERT_FALSE(axes.empty());
      const std::vector<CsvCurve> curves =
          read_csv_curves(dir.path() / (r.name + ".csv"), in.def().kind);
      for (const std::string& f : data_under_legends(axes, curves)) ADD_FAILURE() << f;
      for (const nlohmann::json& a : axes) legends += !a.at("legend_px").is_null();
      const bool phase = in.def().kind == scene::FigureKind::Phase;
      if (!phase && in.def().kind != scene::FigureKind::Series) continue;
      for (const nlohmann::json& a : axes) {
        const double x_lo = a.at("x_range")[0], x_hi = a.at("x_range")[1];
        const double y_lo = a.at("y_range")[0], y_hi = a.at("y_range")[1];
        for (const CsvCurve& c : curves) {
          if (c.panel != a.at("panel").get<std::string>() || a.at("y_log").get<bool>()) continue;
          for (std::size_t i = 0; i < c.x.size(); ++i) {
            EXPECT_GT(c.y[i], y_lo + 0.02 * (y_hi - y_lo)) << c.panel << " " << c.curve << " " << i;
            EXPECT_LT(c.y[i], y_hi - 0.02 * (y_hi - y_lo)) << c.panel << " " << c.curve << " " << i;
            if (!phase) continue;
            EXPECT_GT(c.x[i], x_lo + 0.02 * (x_hi - x_lo)) << c.panel << " " << c.curve << " " << i;
            EXPECT_LT(c.x[i], x_hi - 0.02 * (x_hi - x_lo)) << c.panel << " " << c.curve << " " << i;
          }
        }
      }
    }
  }
  EXPECT_GE(figures, 8);  // paper: potential, three frequency; textbook: three series, a phase
  EXPECT_GE(legends, 4);
}

constexpr const char* kPrintHead =
    "# Fig. \"P\": \"Print size.\"\n# Shows: θ.\n"
    "[body]\ncone = { mass = 0.1, height = 0.12, radius = 0.06 }\n"
    "[initial]\nmotion = \"euler\"\ntheta = \"30 deg\"\ntheta_dot = 0\nphi_dot = 0\n"
    "psi_dot = \"10 rev/s\"\n[simulation]\nduration = 0.5\ndt = \"5 ms\"\n";

std::string run_output(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return out;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, pipe)) out += buffer;
  pclose(pipe);
  return out;
}

std::pair<int, int> png_size(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  unsigned char b[24] = {};
  in.read(reinterpret_cast<char*>(b), 24);
  const auto be = [&](int at) {
    return (b[at] << 24) | (b[at + 1] << 16) | (b[at + 2] << 8) | b[at + 3];
  };
  return {be(16), be(20)};
}

// width = "8.6 cm" is a PDF page 244 pt wide (8.6 cm is 243.78 pt; the page is whole points),
// its height in the kind's proportion (280 / 430 of it: 159 pt), as pdfinfo reads it; dpi = 600
// makes the PNG 244 × 600 / 72 = 2033 pixels wide; the record's pixels are the PNG's.
TEST(PrintSize, WidthAndDpiSetThePdfPageAndThePngPixels) {
  const toptrace::testing::TempDir dir("print-size");
  const FigureInput in = read_figure_input(
      dir.write("p.toml", std::string(kPrintHead) +
                              "[figure]\nname = \"p\"\nkind = \"series\"\ny = [\"theta\"]\n"
                              "width = \"8.6 cm\"\ndpi = 600\nfont_size = \"8 pt\"\n"),
      "p.toml");
  ASSERT_TRUE(in.def().width_pt.has_value());
  EXPECT_NEAR(*in.def().width_pt, 8.6 / 2.54 * 72, 1e-9);
  EXPECT_EQ(*in.def().dpi, 600);
  EXPECT_EQ(*in.def().font_pt, 8);
  const FigureRecord r = make_series(in, dir.path());
  const std::string info = run_output("pdfinfo '" + (dir.path() / "p.pdf").string() + "'");
  EXPECT_NE(info.find("Page size:       244 x 159 pts"), std::string::npos) << info;
  EXPECT_EQ(png_size(dir.path() / "p.png"), std::make_pair(2033, 1325));
  ASSERT_EQ(r.axes.size(), 1u);
  EXPECT_LE(r.axes[0].plot_area_px[2], 2033);
  EXPECT_LE(r.axes[0].plot_area_px[3], 1325);
  EXPECT_GT(r.axes[0].plot_area_px[2] - r.axes[0].plot_area_px[0], 1500);
  // The default stays: 430 × 280 pt, 300 dpi.
  const FigureInput plain = read_figure_input(
      dir.write("q.toml", std::string(kPrintHead) +
                              "[figure]\nname = \"q\"\nkind = \"series\"\ny = [\"theta\"]\n"),
      "q.toml");
  make_series(plain, dir.path());
  EXPECT_NE(run_output("pdfinfo '" + (dir.path() / "q.pdf").string() + "'")
                .find("Page size:       430 x 280 pts"),
            std::string::npos);
  EXPECT_EQ(png_size(dir.path() / "q.png"), std::make_pair(1792, 1167));
}

// xlim and ylim are the limits drawn (a limit inside the data clips the curve at the frame);
// one pair per panel; legend = "upper left" puts it there even over data, "none" draws none.
TEST(PlotKeys, LimitsAndLegendAreWhatIsDrawn) {
  const toptrace::testing::TempDir dir("plot-keys");
  const FigureInput in = read_figure_input(
      dir.write("l.toml",
                std::string(kPrintHead) +
                    "[figure]\nname = \"l\"\nkind = \"series\"\n"
                    "y = [\"theta\", \"phi_dot\"]\nlabels = [\"a\", \"b\"]\n"
                    "xlim = [0.1, 0.4]\nylim = [[20, 40], [-1, 30]]\n"
                    "legend = \"upper left\"\n"
                    "[figure.vary]\n\"initial.psi_dot\" = [\"10 rev/s\", \"12 rev/s\"]\n"),
      "l.toml");
  const FigureRecord r = make_series(in, dir.path());
  ASSERT_EQ(r.axes.size(), 2u);
  EXPECT_EQ(r.axes[0].x_range, (std::array<double, 2>{0.1, 0.4}));
  EXPECT_EQ(r.axes[1].x_range, (std::array<double, 2>{0.1, 0.4}));
  EXPECT_EQ(r.axes[0].y_range, (std::array<double, 2>{20, 40}));
  EXPECT_EQ(r.axes[1].y_range, (std::array<double, 2>{-1, 30}));
  ASSERT_TRUE(r.axes[0].legend_px.has_value());  // the first panel carries the legend
  EXPECT_FALSE(r.axes[1].legend_px.has_value());
  const auto& l = *r.axes[0].legend_px;
  const auto& p = r.axes[0].plot_area_px;
  EXPECT_GT(l[0], p[0]);
  EXPECT_LT(l[0] - p[0], 0.1 * (p[2] - p[0]));  // at the left
  EXPECT_GT(l[1], p[1]);
  EXPECT_LT(l[1] - p[1], 0.1 * (p[3] - p[1]));  // at the top
  const FigureInput none = read_figure_input(
      dir.write("n.toml", std::string(kPrintHead) +
                              "[figure]\nname = \"n\"\nkind = \"phase\"\nx = \"theta\"\n"
                              "y = \"theta_dot\"\nlegend = \"none\"\n"),
      "n.toml");
  EXPECT_FALSE(make_phase(none, dir.path()).axes.at(0).legend_px.has_value());
}

std::string plot_key_refusal(const std::string& figure) {
  const toptrace::testing::TempDir dir("plot-key-refusals");
  try {
    read_figure_input(dir.write("k.toml", std::string(kPrintHead) + figure), "k.toml");
  } catch (const InputError& e) {
    const std::string what = e.what();
    return what.substr(what.find("k.toml"));
  }
  return "accepted";
}

// Every refusal names the file, line, column and key, what was found and what was expected.
TEST(PlotKeys, RefusalsNameTheFileLineColumnAndKey) {
  const std::string series = "[figure]\nname = \"f\"\nkind = \"series\"\ny = [\"theta\"]\n";
  EXPECT_EQ(plot_key_refusal(series + "legend = \"top left\"\n"),
            "k.toml:18:10: figure.legend: found \"top left\", expected one of: \"auto\", "
            "\"outside\", \"none\", \"upper left\", \"upper right\", \"lower left\", \"lower "
            "right\"");
  EXPECT_EQ(plot_key_refusal(series + "width = 8.6\n"),
            "k.toml:18:9: figure.width: found the number 8.6, expected a length with its unit "
            "(cm, mm, in or pt), e.g. \"8.6 cm\"");
  EXPECT_EQ(plot_key_refusal(series + "width = \"8.6 furlongs\"\n"),
            "k.toml:18:9: figure.width: found \"8.6 furlongs\", expected a length with its unit "
            "(cm, mm, in or pt), e.g. \"8.6 cm\"");
  EXPECT_EQ(plot_key_refusal(series + "width = \"1 mm\"\n"),
            "k.toml:18:9: figure.width: found \"1 mm\" (2.834645669 pt), expected 72 pt to 1440 "
            "pt (1 in to 20 in)");
  EXPECT_EQ(plot_key_refusal(series + "font_size = \"30 pt\"\n"),
            "k.toml:18:13: figure.font_size: found \"30 pt\" (30 pt), expected 4 pt to 24 pt "
            "(0.05555555556 in to 0.3333333333 in)");
  EXPECT_EQ(plot_key_refusal(series + "dpi = 5000\n"),
            "k.toml:18:7: figure.dpi: found the integer 5000, expected pixels per inch from 72 "
            "to 1200");
  EXPECT_EQ(plot_key_refusal(series + "ylim = [3, 1]\n"),
            "k.toml:18:8: figure.ylim: found [3, 1], expected finite limits with lo < hi");
  EXPECT_EQ(plot_key_refusal(series + "ylim = [[0, 1], [0, 2]]\n"),
            "k.toml:18:8: figure.ylim: found 2 pairs, expected [lo, hi] for every panel, or 1 "
            "pair, one per panel");
  EXPECT_EQ(plot_key_refusal(series + "xlim = \"0 to 1\"\n"),
            "k.toml:18:8: figure.xlim: found the string \"0 to 1\", expected [lo, hi]: two "
            "numbers in the plotted units (deg, rad/s, s, J)");
  EXPECT_EQ(plot_key_refusal("[figure]\nname = \"f\"\nkind = \"series\"\ny = [\"energy_error\"]\n"
                             "ylim = [0, 1e-9]\n"),
            "k.toml:18:8: figure.ylim: found [0, 1e-09] on a log axis, expected 0 < lo < hi (a "
            "log axis shows values > 0 only)");
  EXPECT_EQ(
      plot_key_refusal("[figure]\nname = \"f\"\nkind = \"trace-panels\"\nwidth = \"8.6 cm\"\n"),
      "k.toml:17:9: figure.width: kind = \"trace-panels\" takes no key \"width\" (it is a key of "
      "kind \"potential\", \"frequency\", \"series\", \"phase\"); expected one of: \"name\", "
      "\"kind\", \"at\", \"columns\", \"titles\", \"vary\"");
  EXPECT_EQ(plot_key_refusal(series + "width = \"20 in\"\ndpi = 1200\n"),
            "k.toml:19:7: figure.dpi: found 1200, which makes the PNG 24000 pixels wide; expected "
            "at most 12000 (a lower dpi, or a smaller width)");
}

}  // namespace
}  // namespace toptrace::figures
