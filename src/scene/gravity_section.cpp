// [gravity]: g (the paper's a) and k, the unit vector against gravity, in lab axes.
#include <array>
#include <cmath>

#include "scene/sections.hpp"

namespace toptrace::scene {
namespace {

constexpr std::array<std::string_view, 2> kGravityKeys = {"g", "k"};
constexpr double kMaxG = 1000;  // m/s², documented limit

}  // namespace

GravityInput read_gravity(const TableReader& root, Scene& scene) {
  GravityInput input;
  input.table = root.optional_table("gravity");
  scene.gravity = physics::Gravity{};  // g = 9.8, k = e3 unless written (or set by a preset)
  if (!input.table) return input;
  const TableReader& t = *input.table;
  t.refuse_unknown_keys(kGravityKeys);

  if (const std::optional<double> g = t.optional_number("g", Quantity::Acceleration)) {
    if (!(*g >= 0 && *g <= kMaxG))
      t.fail("g", "found " + format_number(*g) + ", expected 0 <= g <= " + format_number(kMaxG) +
                      " m/s^2 (g is the magnitude; the direction is k)");
    scene.gravity.a = *g;
  }
  if (const std::optional<Vector3> k = t.optional_vector3("k", Quantity::Dimensionless)) {
    const Eigen::Vector3d v((*k)[0], (*k)[1], (*k)[2]);
    const double norm = v.norm();
    if (!(norm > 0)) t.fail("k", "found the zero vector, expected a unit vector against gravity");
    if (std::abs(norm - 1) > kUnitTolerance)
      t.fail("k", "found a vector of length " + format_number(norm) +
                      ", expected a unit vector (length within " + format_number(kUnitTolerance) +
                      " of 1); e.g. [" + format_number(v.x() / norm) + ", " +
                      format_number(v.y() / norm) + ", " + format_number(v.z() / norm) + "]");
    scene.gravity.k = v / norm;
    input.k_given = true;
  }
  return input;
}

}  // namespace toptrace::scene
