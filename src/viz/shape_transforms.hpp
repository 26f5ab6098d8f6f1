#pragma once
// Transforms that place the unit shapes of FrameScene, and arrows as shapes.
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "viz/frame_scene.hpp"

namespace toptrace::viz {

// Maps local z ∈ [0, 1] onto origin → origin + axis, and local x, y to radius·(u, v) with
// (u, v, axis/|axis|) right-handed orthonormal. `axis` must not be zero.
glm::dmat4 placed_along(const glm::dvec3& origin, const glm::dvec3& axis, double radius);

// A ball of `radius` at `centre`.
glm::dmat4 placed_ball(const glm::dvec3& centre, double radius);

// The head (Cone, vertex at the arrow's tip) and, for a cylinder shaft, the shaft (Cylinder) of
// an arrow. Empty for a zero-length arrow. The head shrinks for arrows shorter than twice its
// length.
std::vector<MeshInstance> arrow_meshes(const Arrow& arrow);

// The line shaft of an arrow with shaft_width_px > 0, from the origin to the middle of the head
// (so the line's end hides inside it); no points otherwise.
Polyline arrow_shaft(const Arrow& arrow);

}  // namespace toptrace::viz
