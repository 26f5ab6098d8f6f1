#pragma once
// From the body's state and the trace of R3 to the decoration list of one frame.
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "options/view_options.hpp"
#include "viz/frame_scene.hpp"

namespace toptrace::physics {
struct State;
}  // namespace toptrace::physics

namespace toptrace::viz {

// The axis the body is drawn along and the one traced (viz/traced_axis.hpp), the body's motion
// during the frame's exposure, and the circles the traced axis moves between. The default is
// R3 for both, drawn as an instant, without circles.
struct AxisView {
  glm::dvec3 body{0.0, 0.0, 1.0};    // unit, body axes: the cone's axis (and the rod's)
  std::optional<glm::dvec3> traced;  // unit, body axes: the rod and tip ball where not `body`
  std::string tip_label;             // label at the tip ball ("z"); empty: none
  std::string caption;               // image text naming the traced axis; empty: none
  double spin_sweep_rad = 0;         // the body's turn about it during the exposure, rad
  std::vector<double> bound_angles;  // circles about k at these angles from k, rad, dashed
};

// `trace` holds points on the unit sphere (tips of the axis), oldest first; `trace_times` is empty
// or holds their times (same size, non-decreasing), used for tail_seconds and time colouring
// (without times the points count as evenly spaced). `k` is the unit vector against gravity.
FrameScene build_frame(const glm::dmat3& R, const glm::dvec3& k, std::span<const glm::dvec3> trace,
                       const options::ViewOptions& options,
                       std::span<const double> trace_times = {}, const AxisView& axis = {});

// The same from a physics::State (R's columns are the body axes in lab axes).
FrameScene build_frame(const physics::State& state, const glm::dvec3& k,
                       std::span<const glm::dvec3> trace, const options::ViewOptions& options,
                       std::span<const double> trace_times = {}, const AxisView& axis = {});

// A right-handed orthonormal body frame whose third column is the unit vector `a` (the identity
// for e3; else its first column is e1 made orthogonal to a, or e2 where a is near e1): the
// frame the cone's sectors are fixed in when it is drawn along a.
glm::dmat3 frame_along(const glm::dvec3& a);

// Columns R1, R2, R3 of a physics::State as a GLM matrix.
glm::dmat3 rotation_of(const physics::State& state);

}  // namespace toptrace::viz
