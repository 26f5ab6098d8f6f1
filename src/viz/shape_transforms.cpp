#include "viz/shape_transforms.hpp"

#include <algorithm>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "viz/sphere_grid.hpp"

namespace toptrace::viz {

glm::dmat4 placed_along(const glm::dvec3& origin, const glm::dvec3& axis, double radius) {
  const glm::dvec3 w = glm::normalize(axis);
  glm::dvec3 u, v;
  complete_basis(w, u, v);
  glm::dmat4 m(1.0);
  m[0] = glm::dvec4(radius * u, 0.0);
  m[1] = glm::dvec4(radius * v, 0.0);
  m[2] = glm::dvec4(axis, 0.0);
  m[3] = glm::dvec4(origin, 1.0);
  return m;
}

glm::dmat4 placed_ball(const glm::dvec3& centre, double radius) {
  return glm::scale(glm::translate(glm::dmat4(1.0), centre), glm::dvec3(radius));
}

std::vector<MeshInstance> arrow_meshes(const Arrow& arrow) {
  const double length = glm::length(arrow.vector);
  if (length <= 0.0) return {};
  const glm::dvec3 dir = arrow.vector / length;
  const double head = std::min(arrow.head_length, 0.5 * length);
  const glm::dvec3 tip = arrow.origin + arrow.vector;
  MeshInstance cone;
  cone.shape = Shape::Cone;
  cone.color = arrow.color;
  // The unit cone's vertex is at local z = 0: put it at the tip, base toward the origin.
  cone.transform = placed_along(tip, -head * dir, arrow.head_radius);
  if (arrow.shaft_width_px > 0.0f) return {cone};
  MeshInstance shaft;
  shaft.shape = Shape::Cylinder;
  shaft.color = arrow.color;
  shaft.transform = placed_along(arrow.origin, (length - head) * dir, arrow.shaft_radius);
  return {shaft, cone};
}

Polyline arrow_shaft(const Arrow& arrow) {
  Polyline line;
  const double length = glm::length(arrow.vector);
  if (arrow.shaft_width_px <= 0.0f || length <= 0.0) return line;
  const double head = std::min(arrow.head_length, 0.5 * length);
  line.points = {glm::vec3(arrow.origin),
                 glm::vec3(arrow.origin + (1.0 - 0.5 * head / length) * arrow.vector)};
  line.colors = {arrow.color};
  line.width_px = arrow.shaft_width_px;
  return line;
}

}  // namespace toptrace::viz
