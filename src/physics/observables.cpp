#include "physics/observables.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "physics/euler_poisson.hpp"

namespace toptrace::physics {
namespace {
const Eigen::Vector3d kE3 = Eigen::Vector3d::UnitZ();

Eigen::Vector3d axis_rate(const State& s, const Eigen::Vector3d& a) {  // Ȧ = R (Ω × a) (hb9)
  return s.R * s.omega.cross(a);
}
}  // namespace

double nutation_angle(const Model& model, const State& s, const Eigen::Vector3d& a) {
  const Eigen::Vector3d axis = s.R * a;
  return std::atan2(axis.cross(model.k).norm(), axis.dot(model.k));
}

double precession_rate(const Model& model, const State& s, const Eigen::Vector3d& a) {
  const Eigen::Vector3d axis = s.R * a;
  const double c = axis.dot(model.k);
  return axis.cross(axis_rate(s, a)).dot(model.k) / (1 - c * c);
}

double precession_rate_at_pole(const Model& model, const State& s, const Eigen::Vector3d& a) {
  const Eigen::Vector3d w = s.omega;
  const Eigen::Vector3d w_dot = omega_dot(model, s.R, w);  // (hb8)
  // Ä = d/dt [R (Ω × a)] = R (Ω × (Ω × a) + Ω̇ × a) by (hb9).
  const Eigen::Vector3d axis_dot = s.R * w.cross(a);
  const Eigen::Vector3d axis_ddot = s.R * (w.cross(w.cross(a)) + w_dot.cross(a));
  return axis_dot.cross(axis_ddot).dot(model.k) / (2 * axis_dot.squaredNorm());
}

bool at_pole(const Model& model, const State& s, const Eigen::Vector3d& a) {
  return 1 - std::abs((s.R * a).dot(model.k)) < kPoleTolerance;
}

double azimuth_rate(const Model& model, const State& s, const Eigen::Vector3d& a) {
  return at_pole(model, s, a) ? precession_rate_at_pole(model, s, a) : precession_rate(model, s, a);
}

double spin_rate(const Model& model, const State& s, const Eigen::Vector3d& a) {
  const double along = s.omega.dot(a);
  if (at_pole(model, s, a) && axis_rate(s, a).squaredNorm() == 0) return along;  // asleep
  return along - azimuth_rate(model, s, a) * (s.R * a).dot(model.k);
}

double nutation_angle(const Model& model, const State& s) {
  return nutation_angle(model, s, kE3);
}
double precession_rate(const Model& model, const State& s) {
  return precession_rate(model, s, kE3);
}
double precession_rate_at_pole(const Model& model, const State& s) {
  return precession_rate_at_pole(model, s, kE3);
}
bool at_pole(const Model& model, const State& s) {
  return at_pole(model, s, kE3);
}
double azimuth_rate(const Model& model, const State& s) {
  return azimuth_rate(model, s, kE3);
}
double spin_rate(const Model& model, const State& s) {
  return spin_rate(model, s, kE3);
}

}  // namespace toptrace::physics
