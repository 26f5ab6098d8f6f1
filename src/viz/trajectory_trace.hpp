#pragma once
// The trace of R3 (or of another body axis, traced_axis.hpp) sampled from a physics::Trajectory
// finely enough to stay smooth at any zoom.
#include <glm/vec3.hpp>
#include <vector>

namespace toptrace::physics {
class Trajectory;
}

namespace toptrace::viz {

struct TracePoints {
  std::vector<glm::dvec3> points;  // R3(t) (or R(t) a), unit vectors, oldest first
  std::vector<double> times;       // s, same size
};

// Samples A = R a (R3 for the default a = e3; a unit, body axes) on [t0, t1] (clamped to the
// trajectory) so consecutive points are at most `max_step_deg` apart on the unit sphere: the
// step follows the axis's angular speed |dA/dt| = |Ω × a| (A' = R (Ω × a)) and is halved where
// the chord still comes out longer. Both ends are included. Empty when t1 < t0.
TracePoints trace_points(const physics::Trajectory& trajectory, double t0, double t1,
                         double max_step_deg = 0.5, const glm::dvec3& axis = {0.0, 0.0, 1.0});

// At most how many points trace_points gives over `seconds` of motion when the axis moves at
// most `axis_speed` rad/s on the sphere (physics::speed_bound): one per 0.8 max_step_deg.
double trace_points_bound(double seconds, double axis_speed, double max_step_deg = 0.5);
// Memory a trace point holds while a frame is drawn: the point and its time (40 bytes), the
// frame's polyline point and colour (28) and its line vertices (2 × 20, in ours and the GL
// driver's buffers), with room for the vectors' growth.
inline constexpr double kTracePointBytes = 160;

}  // namespace toptrace::viz
