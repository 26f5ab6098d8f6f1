#include "scene/units.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <vector>

#include "scene/edit_distance.hpp"
#include "util/angles.hpp"

namespace toptrace::scene {
namespace {

struct Unit {
  Quantity quantity;
  std::string_view name;
  double to_si;  // SI value of one of this unit
};

// The first unit listed for each quantity is its SI unit.
constexpr std::array kUnits = {
    Unit{Quantity::Length, "m", 1.0},
    Unit{Quantity::Length, "cm", 1e-2},
    Unit{Quantity::Length, "mm", 1e-3},
    Unit{Quantity::Mass, "kg", 1.0},
    Unit{Quantity::Mass, "g", 1e-3},
    Unit{Quantity::Time, "s", 1.0},
    Unit{Quantity::Time, "ms", 1e-3},
    Unit{Quantity::Time, "min", 60.0},
    Unit{Quantity::Angle, "rad", 1.0},
    Unit{Quantity::Angle, "deg", kRadPerDeg},
    Unit{Quantity::AngularVelocity, "rad/s", 1.0},
    Unit{Quantity::AngularVelocity, "deg/s", kRadPerDeg},
    Unit{Quantity::AngularVelocity, "rev/s", kRadPerRev},
    Unit{Quantity::AngularVelocity, "rpm", kRadPerRev / 60},
    Unit{Quantity::Acceleration, "m/s^2", 1.0},
    Unit{Quantity::Acceleration, "m/s²", 1.0},
    Unit{Quantity::Inertia, "kg m^2", 1.0},
    Unit{Quantity::Inertia, "kg m²", 1.0},
    Unit{Quantity::Inertia, "kg*m^2", 1.0},
};

std::string_view trim(std::string_view s) {
  const auto space = [](char c) { return c == ' ' || c == '\t'; };
  while (!s.empty() && space(s.front())) s.remove_prefix(1);
  while (!s.empty() && space(s.back())) s.remove_suffix(1);
  return s;
}

// 'text', built by appending: GCC 12 warns falsely (-Wrestrict, bug 105329) on "'" + string&&.
std::string quoted(std::string_view text) {
  std::string out(1, '\'');
  out.append(text);
  out += '\'';
  return out;
}

const Unit* find_unit(std::string_view name) {
  for (const Unit& u : kUnits)
    if (u.name == name) return &u;
  return nullptr;
}

}  // namespace

std::string_view quantity_name(Quantity q) {
  switch (q) {
    case Quantity::Dimensionless:
      return "a plain number";
    case Quantity::Length:
      return "a length";
    case Quantity::Mass:
      return "a mass";
    case Quantity::Time:
      return "a time";
    case Quantity::Angle:
      return "an angle";
    case Quantity::AngularVelocity:
      return "an angular velocity";
    case Quantity::Acceleration:
      return "an acceleration";
    case Quantity::Inertia:
      return "a moment of inertia";
  }
  return "a number";
}

std::string_view si_unit(Quantity q) {
  for (const Unit& u : kUnits)
    if (u.quantity == q) return u.name;
  return {};
}

std::string_view unit_example(Quantity q) {
  switch (q) {
    case Quantity::Dimensionless:
      return "1.0";
    case Quantity::Length:
      return "12 cm";
    case Quantity::Mass:
      return "100 g";
    case Quantity::Time:
      return "120 ms";
    case Quantity::Angle:
      return "30 deg";
    case Quantity::AngularVelocity:
      return "10 rev/s";
    case Quantity::Acceleration:
      return "9.8 m/s^2";
    case Quantity::Inertia:
      return "9.18e-4 kg m^2";
  }
  return "1.0";
}

std::string accepted_units(Quantity q) {
  std::string list;
  for (const Unit& u : kUnits) {
    if (u.quantity != q) continue;
    if (!list.empty()) list += ", ";
    list += u.name;
  }
  return list;
}

QuantityParse parse_quantity(std::string_view text, Quantity q) {
  std::string_view rest = trim(text);
  if (!rest.empty() && rest.front() == '+') rest.remove_prefix(1);  // from_chars refuses '+'
  double number = 0;
  const auto [end, ec] = std::from_chars(rest.data(), rest.data() + rest.size(), number);
  if (ec != std::errc{} || rest.empty())
    return {std::nullopt, quoted(text) + " does not start with a number"};
  if (!std::isfinite(number)) return {std::nullopt, quoted(text) + " is not a finite number"};
  const std::string_view unit = trim(rest.substr(static_cast<std::size_t>(end - rest.data())));
  if (q == Quantity::Dimensionless)
    return {std::nullopt, quoted(text) + " is a string; this value takes no unit"};
  if (unit.empty())
    return {std::nullopt, quoted(text) + " has no unit (write a plain number for SI)"};

  if (const Unit* u = find_unit(unit)) {
    if (u->quantity == q) {
      const double si = number * u->to_si;
      if (!std::isfinite(si)) return {std::nullopt, quoted(text) + " overflows"};
      return {si, {}};
    }
    return {std::nullopt,
            quoted(unit) + " is a unit of " + std::string(quantity_name(u->quantity))};
  }
  std::vector<std::string_view> same_quantity;
  for (const Unit& u : kUnits)
    if (u.quantity == q) same_quantity.push_back(u.name);
  std::string problem = "unknown unit '" + std::string(unit) + "'";
  const std::string_view near = nearest_name(unit, same_quantity);
  if (!near.empty()) problem += " (did you mean '" + std::string(near) + "'?)";
  return {std::nullopt, problem};
}

}  // namespace toptrace::scene
