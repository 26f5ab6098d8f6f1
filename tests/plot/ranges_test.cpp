// Automatic and explicit axis limits.
#include "plot/ranges.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "util/error.hpp"

namespace toptrace::plot {
namespace {

Panel with_curve(std::vector<double> x, std::vector<double> y) {
  Panel p;
  p.curves.push_back({std::move(x), std::move(y), {}, ""});
  return p;
}

TEST(Ranges, AutomaticLimitsAddTheMarginOfTheSpan) {
  const Panel p = with_curve({0, 10}, {-1, 3});
  const Range x = axis_range(p, Direction::X, "x"), y = axis_range(p, Direction::Y, "y");
  EXPECT_DOUBLE_EQ(x.min, 0.0);  // x: no margin by default
  EXPECT_DOUBLE_EQ(x.max, 10.0);
  EXPECT_DOUBLE_EQ(y.min, -1.0 - 0.05 * 4);
  EXPECT_DOUBLE_EQ(y.max, 3.0 + 0.05 * 4);
}

TEST(Ranges, NonFinitePointsAndMarkersAndLinesCount) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Panel p = with_curve({0, 1, 2}, {1, nan, 100});  // x = 1 is not drawn
  p.y.margin = 0;
  p.markers.push_back({.x = 5, .y = -2});
  p.lines.push_back({.orientation = RefLine::Orientation::Horizontal, .value = 7});
  const Range x = axis_range(p, Direction::X, "x"), y = axis_range(p, Direction::Y, "y");
  EXPECT_DOUBLE_EQ(x.max, 5.0);
  EXPECT_DOUBLE_EQ(y.min, -2.0);
  EXPECT_DOUBLE_EQ(y.max, 100.0);
}

TEST(Ranges, ExplicitLimitsWinAndOneSidedOnesKeepTheOtherAutomatic) {
  Panel p = with_curve({0, 10}, {0, 1});
  p.x.min = 2;
  EXPECT_DOUBLE_EQ(axis_range(p, Direction::X, "x").min, 2.0);
  EXPECT_DOUBLE_EQ(axis_range(p, Direction::X, "x").max, 10.0);
  p.x.max = 20;
  EXPECT_DOUBLE_EQ(axis_range(p, Direction::X, "x").max, 20.0);
}

TEST(Ranges, LogAxesSnapToDecadesAndIgnoreNonPositiveValues) {
  Panel p = with_curve({0, 1, 2, 3}, {0.0, -1.0, 2e-7, 3e-3});
  p.y.log = true;
  const Range y = axis_range(p, Direction::Y, "y");
  EXPECT_DOUBLE_EQ(y.min, -7.0);
  EXPECT_DOUBLE_EQ(y.max, -2.0);
  EXPECT_TRUE(std::isnan(to_axis(0.0, true)));
  EXPECT_DOUBLE_EQ(to_axis(1e-3, true), -3.0);
}

TEST(Ranges, LogAxisWithoutPositiveDataIsRefused) {
  Panel p = with_curve({0, 1}, {0.0, -1.0});
  p.y.log = true;
  try {
    axis_range(p, Direction::Y, "figure.panels[0].y");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "figure.panels[0].y: log axis without positive data needs explicit min and max");
  }
}

TEST(Ranges, ASingleValueGetsASpanAroundIt) {
  Panel p = with_curve({3, 3}, {5, 5});
  p.y.margin = 0;
  const Range y = axis_range(p, Direction::Y, "y");
  EXPECT_DOUBLE_EQ(y.min, 4.5);
  EXPECT_DOUBLE_EQ(y.max, 5.5);
}

}  // namespace
}  // namespace toptrace::plot
