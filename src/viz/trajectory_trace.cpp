#include "viz/trajectory_trace.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "physics/sampling.hpp"

namespace toptrace::viz {

namespace {

glm::dvec3 axis_of(const physics::State& s, const glm::dvec3& a) {
  if (a == glm::dvec3(0.0, 0.0, 1.0)) return {s.R(0, 2), s.R(1, 2), s.R(2, 2)};
  const Eigen::Vector3d v = s.R * Eigen::Vector3d(a.x, a.y, a.z);
  return {v.x(), v.y(), v.z()};
}

// |dA/dt| = |Ω × a| (√(Ω1² + Ω2²) for R3), rad/s.
double axis_speed(const physics::State& s, const glm::dvec3& a) {
  if (a == glm::dvec3(0.0, 0.0, 1.0)) return std::hypot(s.omega.x(), s.omega.y());
  return s.omega.cross(Eigen::Vector3d(a.x, a.y, a.z)).norm();
}

}  // namespace

TracePoints trace_points(const physics::Trajectory& trajectory, double t0, double t1,
                         double max_step_deg, const glm::dvec3& axis) {
  TracePoints out;
  t0 = std::clamp(t0, 0.0, trajectory.duration());
  t1 = std::clamp(t1, 0.0, trajectory.duration());
  if (t1 < t0) return out;
  const double max_angle = glm::radians(std::max(max_step_deg, 1e-3));
  const double cos_max = std::cos(max_angle);
  const double min_dt = std::max(1e-9, 1e-9 * (t1 - t0));
  physics::State s = trajectory.at(t0);
  double t = t0;
  out.points.push_back(axis_of(s, axis));
  out.times.push_back(t);
  while (t < t1) {
    // 0.8 of the step the current speed allows; a sleeping top (speed 0) still moves on.
    double dt = std::min(t1 - t, 0.8 * max_angle / std::max(axis_speed(s, axis), 1e-12));
    physics::State next = trajectory.at(t + dt);
    while (dt > min_dt && glm::dot(axis_of(next, axis), out.points.back()) < cos_max) {
      dt *= 0.5;
      next = trajectory.at(t + dt);
    }
    t = dt >= t1 - t ? t1 : t + dt;
    s = next;
    out.points.push_back(axis_of(s, axis));
    out.times.push_back(t);
  }
  return out;
}

double trace_points_bound(double seconds, double axis_speed, double max_step_deg) {
  const double max_angle = glm::radians(std::max(max_step_deg, 1e-3));
  return std::max(seconds, 0.0) * axis_speed / (0.8 * max_angle) + 2;
}

}  // namespace toptrace::viz
