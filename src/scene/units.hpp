#pragma once
// Quantities with units, as users write them in scene files: "30 deg", "10 rev/s", "120 ms".
// Plain numbers are SI; a string is "<number> <unit>" and is converted to SI here.
#include <optional>
#include <string>
#include <string_view>

namespace toptrace::scene {

// What a number in a scene file measures; decides its SI unit and the unit strings it accepts.
enum class Quantity {
  Dimensionless,    // no unit strings accepted
  Length,           // m; also cm, mm
  Mass,             // kg; also g
  Time,             // s; also ms, min
  Angle,            // rad; also deg
  AngularVelocity,  // rad/s; also deg/s, rev/s, rpm
  Acceleration,     // m/s^2 (also written m/s²)
  Inertia,          // kg m^2 (also kg m², kg*m^2)
};

// "a length", "an angular velocity": for "expected ..." in error messages.
std::string_view quantity_name(Quantity q);
// "m", "rad/s", "kg m^2"; empty for Dimensionless.
std::string_view si_unit(Quantity q);
// The unit strings accepted for q, comma separated, e.g. "rad/s, deg/s, rev/s, rpm".
std::string accepted_units(Quantity q);

// A string users could write for q, e.g. "10 rev/s"; for messages and docs.
std::string_view unit_example(Quantity q);

// The outcome of reading a unit string: the SI value, or why it is not one.
struct QuantityParse {
  std::optional<double> value;  // SI, finite, when the text was understood
  std::string problem;          // when not: what was wrong, e.g. "unknown unit 'rev/sec'"
};

// Parses "<number> <unit>" (space optional) into SI units of q. The number must be finite.
QuantityParse parse_quantity(std::string_view text, Quantity q);

}  // namespace toptrace::scene
