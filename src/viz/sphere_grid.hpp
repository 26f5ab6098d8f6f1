#pragma once
// Latitude and longitude circles of the unit sphere about a pole, and the trace polyline.
#include <glm/vec3.hpp>
#include <span>
#include <vector>

#include "options/view_options.hpp"
#include "viz/frame_scene.hpp"

namespace toptrace::viz {

// Two unit vectors completing `pole` to a right-handed orthonormal basis (u, v, pole).
void complete_basis(const glm::dvec3& pole, glm::dvec3& u, glm::dvec3& v);

// Circles every `step_deg` of latitude (excluding the poles) and of longitude (great circles
// through the poles), `segments` points each, closed. The equator gets `equator_color`.
std::vector<Polyline> sphere_grid(const glm::dvec3& pole, double step_deg, int segments,
                                  const Color& color, const Color& equator_color, float width_px);

// The trace polyline with per-point colours, after the tail cut. Empty when fewer than 2 points.
Polyline trace_polyline(std::span<const glm::dvec3> points, std::span<const double> times,
                        const options::StyleOptions& style, const options::TraceOptions& options);

}  // namespace toptrace::viz
