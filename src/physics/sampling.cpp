#include "physics/sampling.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "physics/crossing.hpp"
#include "physics/euler_poisson.hpp"
#include "physics/invariants.hpp"

namespace toptrace::physics {
namespace {

// The state at t ∈ [t_begin, t_end]; before the first step only t = 0 is available.
State read(const Integrator& integrator, double t) {
  if (t >= integrator.t_end() || integrator.steps() == 0) return integrator.state();
  return integrator.state_at(t);
}

std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", x);
  return text;
}

void advance_to(Integrator& integrator, double t) {
  while (integrator.t_end() < t) integrator.step();
}

}  // namespace

std::vector<State> sample_at(Integrator& integrator, std::span<const double> times) {
  std::vector<State> out;
  out.reserve(times.size());
  double last = -std::numeric_limits<double>::infinity();
  for (double t : times) {
    if (t < last) throw std::invalid_argument("sample_at: times must be non-decreasing");
    last = t;
    advance_to(integrator, t);
    out.push_back(read(integrator, t));
  }
  return out;
}

double axis_height_rate(const Model& model, const State& s) {
  // d/dt (R3, k) = (k, Ṙ e3) = (k, R (Ω × e3)) by (hb9).
  const Eigen::Vector3d w_cross_e3(s.omega.y(), -s.omega.x(), 0);
  return model.k.dot(s.R * w_cross_e3);
}

double axis_height_rate(const Model& model, const State& s, const Eigen::Vector3d& a) {
  return model.k.dot(s.R * s.omega.cross(a));  // (hb9)
}

std::optional<Event> find_first_rising(Integrator& integrator, const EventFunction& g, double t_max,
                                       const EventOptions& options) {
  const auto checked = [&](double t, double value) {
    if (!std::isfinite(value))
      throw IntegrationError(
          t, "the event function is not finite there (it returned " + number(value) + ")");
    return value;
  };
  double g_prev = checked(integrator.t_end(), g(integrator.state()));
  while (integrator.t_end() < t_max) {
    integrator.step();
    const double g_end = checked(integrator.t_end(), g(integrator.state()));
    if (g_prev < 0 && g_end >= 0) {
      const auto f = [&](double t) { return checked(t, g(integrator.state_at(t))); };
      const double t = locate_crossing(f, integrator.t_begin(), integrator.t_end(), g_prev, g_end,
                                       options.max_iterations);
      if (t > t_max) return std::nullopt;
      return Event{t, integrator.state_at(t)};
    }
    g_prev = g_end;
  }
  return std::nullopt;
}

SpeedBound speed_bound(const Model& model, const State& initial, const Eigen::Vector3d& axis) {
  const double kinetic_max =
      std::max(invariants(model, initial).energy + std::abs(model.b), 0.0);  // (hb13)
  SpeedBound bound;
  bound.omega = 1.01 * std::sqrt(2 * kinetic_max / model.principal_moments.minCoeff());
  bound.axis = bound.omega * axis.norm();
  if (is_lagrange_top(model) && (axis - Eigen::Vector3d::UnitZ()).norm() < 1e-12) {
    const LagrangeParams p = lagrange_params(model);
    const double w3 = initial.omega.z();  // constant: I3 dω3/dt = 0 (hb8)
    const double transverse = std::max(kinetic_max - 0.5 * p.I3 * w3 * w3, 0.0);
    bound.axis = std::min(bound.axis, 1.01 * std::sqrt(2 * transverse / p.I2));
    bound.omega = std::min(bound.omega, std::hypot(w3, bound.axis));  // |Ω|² = ω3² + |Ω × e3|²
  }
  return bound;
}

double speed_floor(const Model& model, const State& initial) {
  const double kinetic_min = invariants(model, initial).energy - std::abs(model.b);  // (hb13)
  double floor = kinetic_min > 0
                     ? 0.99 * std::sqrt(2 * kinetic_min / model.principal_moments.maxCoeff())
                     : 0.0;
  if (is_lagrange_top(model)) floor = std::max(floor, 0.99 * std::abs(initial.omega.z()));
  return std::min(floor, initial.omega.stableNorm());  // finite for |ω_i| up to DBL_MAX / √3
}

double integration_steps_bound(const Model& model, const State& initial,
                               const IntegratorOptions& options, double duration) {
  if (is_fixed_step(options.method)) return std::ceil(duration / options.step);
  return std::max(duration / options.max_step,
                  duration * speed_floor(model, initial) / kMaxAdaptiveStepAngle);
}

double trajectory_samples_expected(const State& initial, double duration,
                                   double max_angle_per_sample) {
  return duration * initial.omega.stableNorm() / max_angle_per_sample;
}

std::string too_fast_to_draw(double expected, double duration, double max_angle_per_sample) {
  return "the pictures would need about " + number(expected) + " trajectory samples (one per " +
         number(max_angle_per_sample) + " rad of rotation over " + number(duration) +
         " s), more than " + number(static_cast<double>(kMaxTrajectorySamples));
}

double trajectory_samples_bound(const Model& model, const State& initial, double duration,
                                double max_angle_per_sample) {
  const double by_angle =
      duration * speed_bound(model, initial, Eigen::Vector3d::UnitZ()).omega / max_angle_per_sample;
  return std::min(by_angle, duration / 1e-6) + 10;  // + the first sample and the 8 longest steps
}

Trajectory::Trajectory(const Model& model, const State& initial, const IntegratorOptions& options,
                       double duration, double max_angle_per_sample)
    : model_(model), duration_(duration) {
  if (!(duration >= 0)) throw std::invalid_argument("Trajectory: duration must be ≥ 0");
  if (!(max_angle_per_sample > 0)) throw std::invalid_argument("Trajectory: bad sample angle");
  // One sample per max_angle_per_sample of rotation: refuse at once what cannot fit (|Ω| stays
  // near |Ω(0)| for fast tops), and check as it goes for the rest.
  const double expected = trajectory_samples_expected(initial, duration, max_angle_per_sample);
  if (expected > static_cast<double>(kMaxTrajectorySamples))
    throw IntegrationError(0, too_fast_to_draw(expected, duration, max_angle_per_sample) +
                                  "; shorten the duration or slow the top");
  // Room for as many samples as the motion can take: no vector ever moves (a move held the old
  // and the new copy at once), and what pipeline/memory_estimate counts is what is used. Pages
  // reserved and never written cost no memory.
  const double most =
      std::min(trajectory_samples_bound(model, initial, duration, max_angle_per_sample),
               static_cast<double>(kMaxTrajectorySamples));
  times_.reserve(static_cast<std::size_t>(most));
  states_.reserve(static_cast<std::size_t>(most));
  omega_dots_.reserve(static_cast<std::size_t>(most));
  auto integrator = make_integrator(model, initial, options);
  State s = initial;
  double t = 0;
  const double max_dt = std::max(duration / 8, 1e-6);
  while (true) {
    times_.push_back(t);
    states_.push_back(s);
    omega_dots_.push_back(omega_dot(model_, s.R, s.omega));
    if (t >= duration) break;
    if (times_.size() >= kMaxTrajectorySamples)
      throw IntegrationError(
          t, "the pictures need more than " + number(static_cast<double>(kMaxTrajectorySamples)) +
                 " trajectory samples by then (|Omega| = " + number(s.omega.norm()) +
                 " rad/s is too fast to draw over this duration)");
    const double rate = std::max(s.omega.norm(), 1e-9);
    t = std::min(duration, t + std::clamp(max_angle_per_sample / rate, 1e-6, max_dt));
    advance_to(*integrator, t);
    s = read(*integrator, t);
  }
}

State Trajectory::at(double t) const {
  t = std::clamp(t, 0.0, duration_);
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  if (it == times_.begin()) return states_.front();
  if (it == times_.end()) return states_.back();
  const std::size_t i = static_cast<std::size_t>(it - times_.begin()) - 1;
  const double h = times_[i + 1] - times_[i];
  const double s = (t - times_[i]) / h;
  // Cubic Hermite basis on [0, 1].
  const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
  const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
  const State& a = states_[i];
  const State& b = states_[i + 1];
  const Eigen::Matrix3d R = h00 * a.R + h10 * h * rotation_dot(a.R, a.omega) + h01 * b.R +
                            h11 * h * rotation_dot(b.R, b.omega);
  State out;
  out.R = Eigen::Quaterniond(R).normalized().toRotationMatrix();  // back onto SO(3)
  out.omega =
      h00 * a.omega + h10 * h * omega_dots_[i] + h01 * b.omega + h11 * h * omega_dots_[i + 1];
  return out;
}

}  // namespace toptrace::physics
