// Automatic and explicit axis limits.
#include "plot/ranges.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include "plot/axis_ticks.hpp"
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

// ------------------------------------------------ degenerate data: a representable span

// `count` doubles from `v` up, one ulp apart.
std::vector<double> ulp_run(double v, int count) {
  std::vector<double> out;
  for (int i = 0; i < count; ++i, v = std::nextafter(v, HUGE_VAL)) out.push_back(v);
  return out;
}

Range y_range_of(const std::vector<double>& y, bool log = false) {
  Panel p = with_curve(std::vector<double>(y.size(), 0.0), y);
  p.y.log = log;
  return axis_range(p, Direction::Y, "y");
}

// What every range must be for PLplot's tick loop to end: finite, min < max, and a span far
// above the ulp of its limits (kMinRelativeSpan) and of normal size (kMinAxisSpan).
void expect_representable(const Range& r, const std::vector<double>& data) {
  ASSERT_TRUE(std::isfinite(r.min) && std::isfinite(r.max)) << r.min << " " << r.max;
  ASSERT_LT(r.min, r.max);
  const double magnitude = std::max(std::fabs(r.min), std::fabs(r.max));
  EXPECT_GE(r.span(), kMinRelativeSpan * magnitude * (1 - 1e-12));
  EXPECT_GE(r.span(), kMinAxisSpan);
  EXPECT_LE(magnitude, kMaxAxisMagnitude);
  for (double v : data)  // data within the limits stays inside the range
    if (std::fabs(v) <= kMaxAxisMagnitude) {
      EXPECT_LE(r.min, v);
      EXPECT_GE(r.max, v);
    }
}

TEST(RangesDegenerate, ValuesWithinFourUlpOfOneGetASpanAroundThem) {
  const std::vector<double> y = ulp_run(1.0, 5);
  const Range r = y_range_of(y);
  expect_representable(r, y);
  EXPECT_NEAR(r.min / 2 + r.max / 2, 1.0, 1e-15);
}

TEST(RangesDegenerate, ValuesWithinFourUlpOf1e300GetASpanAroundThem) {
  const std::vector<double> y = ulp_run(1e300, 5);
  expect_representable(y_range_of(y), y);
}

TEST(RangesDegenerate, DenormalValuesGetANormalSpanAroundZero) {
  const std::vector<double> y = ulp_run(std::numeric_limits<double>::denorm_min(), 5);
  const Range r = y_range_of(y);
  expect_representable(r, y);
  EXPECT_DOUBLE_EQ(r.span(), kMinAxisSpan);
  // One denormal alone (its 0.2 × |v| span rounds to 0) too.
  expect_representable(y_range_of({5e-324}), {5e-324});
}

TEST(RangesDegenerate, HugeValuesOfBothSignsStayFinite) {
  const double big = std::numeric_limits<double>::max();
  for (const std::vector<double>& y : std::vector<std::vector<double>>{
           {-1e308, 1e308}, {big, big}, {-big, big}, {-big}, {1e308, 1e308 * 0.999}}) {
    const Range r = y_range_of(y);
    expect_representable(r, y);
    EXPECT_LE(r.max, kMaxAxisMagnitude);
    EXPECT_GE(r.min, -kMaxAxisMagnitude);
  }
}

TEST(RangesDegenerate, ExplicitLimitsAnUlpApartAreWidened) {
  Panel p = with_curve({0, 1}, {1, 1});
  p.y.min = 1.0;
  p.y.max = std::nextafter(1.0, 2.0);
  expect_representable(axis_range(p, Direction::Y, "y"), {});
  p.y.log = true;  // log10 of them: 0 and 1e-16 decades
  expect_representable(axis_range(p, Direction::Y, "y"), {});
}

TEST(RangesDegenerate, LogAxesOfUlpWideOrHugeDataSpanWholeDecades) {
  const Range r = y_range_of(ulp_run(1e-300, 5), true);
  EXPECT_DOUBLE_EQ(r.min, -300.0);
  EXPECT_DOUBLE_EQ(r.max, -299.0);
  const Range wide = y_range_of({5e-324, 1e308}, true);
  EXPECT_DOUBLE_EQ(wide.min, -324.0);
  EXPECT_DOUBLE_EQ(wide.max, 308.0);
}

TEST(RangesDegenerate, NonFiniteLimitsNeverReachIt) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(representable_range(nan, 1.0), std::invalid_argument);
  EXPECT_THROW(representable_range(0.0, HUGE_VAL), std::invalid_argument);
}

TEST(TickStep, AnIntervalTooFineForTheRangeIsWidenedToAtMostTheCap) {
  EXPECT_DOUBLE_EQ(bounded_tick_step({0, 10}, 0.0), 0.0);  // automatic stays automatic
  EXPECT_DOUBLE_EQ(bounded_tick_step({0, 10}, 2.5), 2.5);  // a fitting one is kept
  for (const auto& [range, step] : std::vector<std::pair<Range, double>>{
           {{0, 1}, 1e-12}, {{0, 1e300}, 1e-300}, {{-1e300, 1e300}, 5e-324}, {{0, 49}, 0.999}}) {
    const double s = bounded_tick_step(range, step);
    EXPECT_LE(range.span() / s, kMaxTicks - 1) << range.max << " " << step;
    EXPECT_GT(range.span() / s, (kMaxTicks - 1) / 10.0) << "the smallest nice step that fits";
    const double mantissa = s / std::pow(10.0, std::floor(std::log10(s) + 1e-9));
    EXPECT_TRUE(std::fabs(mantissa - 1) < 1e-9 || std::fabs(mantissa - 2) < 1e-9 ||
                std::fabs(mantissa - 5) < 1e-9)
        << s;
  }
}

}  // namespace
}  // namespace toptrace::plot

namespace toptrace::plot {
namespace {

// Automatic limits land on round numbers, never narrower than the data and its margin, and stay
// representable (finite, min < max) on data at the ends of what an axis may span.
TEST(NiceRange, RoundsOutToAOneTwoFiveStep) {
  const Range a = nice_range({23.76, 161.04});  // a phase portrait's θ with its 5 % margin
  EXPECT_EQ(a.min, 20);
  EXPECT_EQ(a.max, 165);
  const Range b = nice_range({-16.16, 16.16});
  EXPECT_EQ(b.min, -17);
  EXPECT_EQ(b.max, 17);
  for (const Range r : {Range{1.0, 1.0 + 4e-9}, Range{-1e300, 1e300}, Range{1e-300, 2e-300},
                        Range{-3.3e-7, 8.1e-7}}) {
    const Range n = nice_range(r);
    EXPECT_LE(n.min, r.min);
    EXPECT_GE(n.max, r.max);
    EXPECT_TRUE(std::isfinite(n.min) && std::isfinite(n.max) && n.min < n.max);
    // At most 1.5 × wider, or as wide as representable_range makes it (1e-290 at least).
    EXPECT_LE(n.span(), std::max(1.5 * r.span(), representable_range(r.min, r.max).span()));
  }
}

}  // namespace
}  // namespace toptrace::plot
