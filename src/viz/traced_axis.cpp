// The model adapter of TracedAxis (Eigen stays in this file).
#include "viz/traced_axis.hpp"

#include <cmath>

#include "physics/body.hpp"

namespace toptrace::viz {
namespace {
// z(0) counts as e3 within this angle (rad): then R3 and z(t) are one axis.
constexpr double kSameAxis = 1e-9;
}  // namespace

TracedAxis traced_axis(const physics::Model& model) {
  TracedAxis axis;
  axis.unusual_body = !physics::is_lagrange_top(model);
  const Eigen::Vector3d& z0 = model.z0;
  if (model.L > 0 && std::hypot(z0.x(), z0.y()) > kSameAxis && z0.allFinite()) {
    axis.body = {z0.x(), z0.y(), z0.z()};
    axis.along_center_of_mass = true;
  }
  return axis;
}

std::string axis_name(const TracedAxis& axis) {
  return axis.along_center_of_mass ? "z" : "R₃";
}

std::string axis_caption(const TracedAxis& axis) {
  if (!axis.unusual_body) return "";
  if (axis.along_center_of_mass) return "traced: z(t), toward the centre of mass C";
  return "traced: R₃(t)";
}

}  // namespace toptrace::viz
