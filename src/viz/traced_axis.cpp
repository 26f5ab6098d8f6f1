// The model adapter of TracedAxis (Eigen stays in this file).
#include "viz/traced_axis.hpp"

#include <cmath>

#include "physics/body.hpp"

namespace toptrace::viz {
namespace {
// z(0) counts as e3 within this angle (rad): then R3 and z(t) are one axis.
constexpr double kSameAxis = 1e-9;
}  // namespace

TracedAxis traced_axis(const physics::Model& model, options::TraceAxis choice) {
  TracedAxis axis;
  const Eigen::Vector3d& z0 = model.z0;
  const glm::dvec3 com{z0.x(), z0.y(), z0.z()};
  if (model.L > 0 && std::hypot(z0.x(), z0.y()) > kSameAxis && z0.allFinite()) axis.drawn = com;
  switch (choice) {
    case options::TraceAxis::Automatic:
      axis.body = axis.drawn;
      axis.along_center_of_mass = axis.drawn != glm::dvec3(0.0, 0.0, 1.0);
      break;
    case options::TraceAxis::R1:
    case options::TraceAxis::R2:
    case options::TraceAxis::R3: {
      const int i = choice == options::TraceAxis::R1 ? 0 : choice == options::TraceAxis::R2 ? 1 : 2;
      axis.body = glm::dvec3(0.0);
      axis.body[i] = 1.0;
      break;
    }
    case options::TraceAxis::CenterOfMass:  // the scene refuses it where L = 0
      axis.body = com;
      axis.along_center_of_mass = true;
      break;
  }
  if (axis.along_center_of_mass)
    axis.key = "com";
  else
    axis.key = axis.body.x != 0 ? "R1" : axis.body.y != 0 ? "R2" : "R3";
  axis.unusual_body = !physics::is_lagrange_top(model) || axis.key != "R3";
  return axis;
}

std::string axis_name(const TracedAxis& axis) {
  if (axis.along_center_of_mass) return "z";
  return axis.key == "R1" ? "R₁" : axis.key == "R2" ? "R₂" : "R₃";
}

std::string theta_symbol(const TracedAxis& axis) {
  return axis.key == "R3" ? "θ" : "θ(" + axis_name(axis) + ")";
}

std::string axis_caption(const TracedAxis& axis) {
  if (!axis.unusual_body) return "";
  if (axis.along_center_of_mass) return "traced: z(t), toward the centre of mass C";
  return "traced: " + axis_name(axis) + "(t)";
}

}  // namespace toptrace::viz
