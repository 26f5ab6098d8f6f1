#include "physics/observables.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "physics/euler_poisson.hpp"

namespace toptrace::physics {
namespace {
Eigen::Vector3d axis_rate(const State& s) {  // Ṙ3 = R (Ω × e3) (hb9)
  return s.R * Eigen::Vector3d(s.omega.y(), -s.omega.x(), 0);
}
}  // namespace

double nutation_angle(const Model& model, const State& s) {
  const Eigen::Vector3d r3 = s.R.col(2);
  return std::atan2(r3.cross(model.k).norm(), r3.dot(model.k));
}

double precession_rate(const Model& model, const State& s) {
  const Eigen::Vector3d r3 = s.R.col(2);
  const double c = r3.dot(model.k);
  return r3.cross(axis_rate(s)).dot(model.k) / (1 - c * c);
}

double precession_rate_at_pole(const Model& model, const State& s) {
  const Eigen::Vector3d w = s.omega;
  const Eigen::Vector3d w_dot = omega_dot(model, s.R, w);  // (hb8)
  const Eigen::Vector3d e3 = Eigen::Vector3d::UnitZ();
  // R̈3 = d/dt [R (Ω × e3)] = R (Ω × (Ω × e3) + Ω̇ × e3) by (hb9).
  const Eigen::Vector3d r3_dot = s.R * w.cross(e3);
  const Eigen::Vector3d r3_ddot = s.R * (w.cross(w.cross(e3)) + w_dot.cross(e3));
  return r3_dot.cross(r3_ddot).dot(model.k) / (2 * r3_dot.squaredNorm());
}

bool at_pole(const Model& model, const State& s) {
  return 1 - std::abs(s.R.col(2).dot(model.k)) < kPoleTolerance;
}

double azimuth_rate(const Model& model, const State& s) {
  return at_pole(model, s) ? precession_rate_at_pole(model, s) : precession_rate(model, s);
}

double spin_rate(const Model& model, const State& s) {
  if (at_pole(model, s) && axis_rate(s).squaredNorm() == 0) return s.omega.z();  // asleep
  return s.omega.z() - azimuth_rate(model, s) * s.R.col(2).dot(model.k);
}

}  // namespace toptrace::physics
