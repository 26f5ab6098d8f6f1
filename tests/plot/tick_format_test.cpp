// Tick labels: common decimals, the minus sign, powers of ten.
#include "plot/tick_format.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace toptrace::plot {
namespace {

std::vector<std::string> labels(const std::vector<double>& ticks, bool log = false) {
  const TickFormat f = choose_tick_format(ticks, log);
  std::vector<std::string> out;
  for (double t : ticks) out.push_back(format_tick(t, f));
  return out;
}

TEST(TickFormat, QuartersGetTwoDecimalsAndARealMinusSign) {
  // PLplot's own labels would print −0.75 as "-0.7" (one decimal, hyphen).
  EXPECT_EQ(labels({-1.0, -0.75, -0.5, -0.25, 0.0, 0.25}),
            (std::vector<std::string>{"\u22121.00", "\u22120.75", "\u22120.50", "\u22120.25",
                                      "0.00", "0.25"}));
}

TEST(TickFormat, IntegersGetNoDecimalsAndTenthsOne) {
  EXPECT_EQ(labels({0, 30, 60, 90}), (std::vector<std::string>{"0", "30", "60", "90"}));
  EXPECT_EQ(labels({-0.1, 0.0, 0.1, 0.2}),
            (std::vector<std::string>{"\u22120.1", "0.0", "0.1", "0.2"}));
}

TEST(TickFormat, AccumulatedRoundingDoesNotAddDecimals) {
  // plbox adds the step repeatedly: 0.1 + 0.1 + 0.1 = 0.30000000000000004.
  EXPECT_EQ(labels({0.1, 0.1 + 0.1, 0.1 + 0.1 + 0.1}),
            (std::vector<std::string>{"0.1", "0.2", "0.3"}));
}

TEST(TickFormat, NegativeZeroHasNoSign) {
  EXPECT_EQ(labels({-1e-17, 0.5}), (std::vector<std::string>{"0.0", "0.5"}));
  EXPECT_EQ(with_minus_sign("-0.00"), "0.00");
  EXPECT_EQ(with_minus_sign("-12"), "\u221212");
}

TEST(TickFormat, TinyAndHugeValuesUseAPowerOfTen) {
  EXPECT_EQ(labels({0.0, 2e-4, 4e-4, 6e-4}),
            (std::vector<std::string>{"0", "2\u00D710^{\u22124}", "4\u00D710^{\u22124}",
                                      "6\u00D710^{\u22124}"}));
  EXPECT_EQ(labels({1e5, 1.5e5}), (std::vector<std::string>{"1.0\u00D710^{5}", "1.5\u00D710^{5}"}));
}

TEST(TickFormat, LogAxisDecadesArePowersOfTen) {
  EXPECT_EQ(labels({-6, -5, 0, 2}, true),
            (std::vector<std::string>{"10^{\u22126}", "10^{\u22125}", "10^{0}", "10^{2}"}));
  EXPECT_EQ(format_tick(std::log10(2.0), choose_tick_format({}, true)), "2");
}

}  // namespace
}  // namespace toptrace::plot
