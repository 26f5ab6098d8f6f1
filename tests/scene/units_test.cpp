// Unit strings: each accepted unit converts to SI; wrong units and non-numbers are explained.
#include "scene/units.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace toptrace::scene {
namespace {

double si(std::string_view text, Quantity q) {
  const QuantityParse p = parse_quantity(text, q);
  EXPECT_TRUE(p.value.has_value()) << text << ": " << p.problem;
  return p.value.value_or(0);
}

std::string problem(std::string_view text, Quantity q) {
  const QuantityParse p = parse_quantity(text, q);
  EXPECT_FALSE(p.value.has_value()) << text;
  return p.problem;
}

TEST(Units, AnglesAndRates) {
  EXPECT_DOUBLE_EQ(si("30 deg", Quantity::Angle), std::numbers::pi / 6);
  EXPECT_DOUBLE_EQ(si("0.5 rad", Quantity::Angle), 0.5);
  EXPECT_DOUBLE_EQ(si("11 deg/s", Quantity::AngularVelocity), 11 * std::numbers::pi / 180);
  EXPECT_DOUBLE_EQ(si("10 rev/s", Quantity::AngularVelocity), 20 * std::numbers::pi);
  EXPECT_DOUBLE_EQ(si("600 rpm", Quantity::AngularVelocity), 20 * std::numbers::pi);
  EXPECT_DOUBLE_EQ(si("0.2 rad/s", Quantity::AngularVelocity), 0.2);
  EXPECT_DOUBLE_EQ(si("-3 rev/s", Quantity::AngularVelocity), -6 * std::numbers::pi);
}

TEST(Units, TimesLengthsMassesAndOthers) {
  EXPECT_DOUBLE_EQ(si("5 s", Quantity::Time), 5);
  EXPECT_DOUBLE_EQ(si("120 ms", Quantity::Time), 0.12);
  EXPECT_DOUBLE_EQ(si("2 min", Quantity::Time), 120);
  EXPECT_DOUBLE_EQ(si("12 cm", Quantity::Length), 0.12);
  EXPECT_DOUBLE_EQ(si("60 mm", Quantity::Length), 0.06);
  EXPECT_DOUBLE_EQ(si("100 g", Quantity::Mass), 0.1);
  EXPECT_DOUBLE_EQ(si("9.8 m/s^2", Quantity::Acceleration), 9.8);
  EXPECT_DOUBLE_EQ(si("9.18e-4 kg m^2", Quantity::Inertia), 9.18e-4);
}

TEST(Units, SpacingAndSigns) {
  EXPECT_DOUBLE_EQ(si("5s", Quantity::Time), 5);
  EXPECT_DOUBLE_EQ(si("  +2.5   s ", Quantity::Time), 2.5);
  EXPECT_DOUBLE_EQ(si("1e-3 s", Quantity::Time), 1e-3);
}

TEST(Units, UnknownUnitSuggestsNearest) {
  const std::string p = problem("10 rev/sec", Quantity::AngularVelocity);
  EXPECT_NE(p.find("unknown unit 'rev/sec'"), std::string::npos) << p;
  EXPECT_NE(p.find("did you mean 'rev/s'"), std::string::npos) << p;
}

TEST(Units, UnitOfAnotherQuantityIsNamed) {
  const std::string p = problem("5 s", Quantity::AngularVelocity);
  EXPECT_NE(p.find("'s' is a unit of a time"), std::string::npos) << p;
}

TEST(Units, RefusesNonNumbersMissingUnitsAndNonFinite) {
  EXPECT_NE(problem("fast", Quantity::AngularVelocity).find("does not start with a number"),
            std::string::npos);
  EXPECT_NE(problem("12", Quantity::Length).find("has no unit"), std::string::npos);
  EXPECT_NE(problem("nan deg", Quantity::Angle).find("not a finite number"), std::string::npos);
  EXPECT_NE(problem("inf s", Quantity::Time).find("not a finite number"), std::string::npos);
  EXPECT_NE(problem("1e308 min", Quantity::Time).find("overflows"), std::string::npos);
  EXPECT_NE(problem("3 deg", Quantity::Dimensionless).find("takes no unit"), std::string::npos);
}

TEST(Units, NamesForMessages) {
  EXPECT_EQ(quantity_name(Quantity::AngularVelocity), "an angular velocity");
  EXPECT_EQ(si_unit(Quantity::AngularVelocity), "rad/s");
  EXPECT_EQ(accepted_units(Quantity::AngularVelocity), "rad/s, deg/s, rev/s, rpm");
  EXPECT_EQ(accepted_units(Quantity::Time), "s, ms, min");
}

}  // namespace
}  // namespace toptrace::scene
