#pragma once
// From the body's state and the trace of R3 to the decoration list of one frame.
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>
#include <span>

#include "options/view_options.hpp"
#include "viz/frame_scene.hpp"

namespace toptrace::physics {
struct State;
}  // namespace toptrace::physics

namespace toptrace::viz {

// `trace` holds points on the unit sphere (tips of R3), oldest first; `trace_times` is empty or
// holds their times (same size, non-decreasing), used for tail_seconds and time colouring
// (without times the points count as evenly spaced). `k` is the unit vector against gravity.
FrameScene build_frame(const glm::dmat3& R, const glm::dvec3& k, std::span<const glm::dvec3> trace,
                       const options::ViewOptions& options,
                       std::span<const double> trace_times = {});

// The same from a physics::State (R's columns are the body axes in lab axes).
FrameScene build_frame(const physics::State& state, const glm::dvec3& k,
                       std::span<const glm::dvec3> trace, const options::ViewOptions& options,
                       std::span<const double> trace_times = {});

// Columns R1, R2, R3 of a physics::State as a GLM matrix.
glm::dmat3 rotation_of(const physics::State& state);

}  // namespace toptrace::viz
