#pragma once
// Drivers over an Integrator: samples at given times, events, a dense trajectory for pictures.
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "physics/integrator.hpp"

namespace toptrace::physics {

// States at the given non-decreasing times ≥ the integrator's current t_begin, from the dense
// output (the step size is never shortened to hit a sample time).
std::vector<State> sample_at(Integrator& integrator, std::span<const double> times);

// The first time in (t_begin, t_max] where g(state) crosses zero going up (g < 0 before,
// g ≥ 0 after), located on the dense output by TOMS 748 to a relative 2^-49 (≤ 1e-13 s for
// t < 50 s). When TOMS 748 reaches its iteration cap first, bisection of the bracket it left
// finishes the job to the same tolerance. Returns nullopt when none. Leaves the integrator past
// the event. Throws IntegrationError when g is not finite (naming the time).
struct Event {
  double t = 0;
  State state;
};
struct EventOptions {
  int max_iterations = 200;  // evaluations of g that TOMS 748 may spend on one bracket
};
using EventFunction = std::function<double(const State&)>;
std::optional<Event> find_first_rising(Integrator& integrator, const EventFunction& g, double t_max,
                                       const EventOptions& options = {});

// d/dt (R3, k) = (k, R (Ω × e3)): zero at turning points of the nutation angle. It rises through
// zero at a maximum of the angle between R3 and k. The same for any body axis a (unit, body
// axes): d/dt (R a, k) = (k, R (Ω × a)) (hb9).
double axis_height_rate(const Model& model, const State& s);
double axis_height_rate(const Model& model, const State& s, const Eigen::Vector3d& a);

// Samples on a grid fine enough to interpolate anywhere to ~1e-9 rad: the spacing keeps
// |Ω| Δt ≤ max_angle_per_sample. `at(t)` is cubic Hermite in R and Ω, re-orthonormalised.
// At most kMaxTrajectorySamples samples (kTrajectorySampleBytes each): a motion too fast to draw
// over its duration throws IntegrationError naming the time reached instead of exhausting memory.
inline constexpr std::size_t kMaxTrajectorySamples = 10'000'000;
// How fast a motion from `initial` can ever turn, for sizing memory before integrating it.
// Energy (hb13) is conserved and the potential b (K, z(0)) lies in [−|b|, |b|], so the kinetic
// energy stays below E + |b| and |Ω|² ≤ 2 (E + |b|) / I_min. For a Lagrange top and a = e3,
// ω3 is constant (the third of (hb8) with I1 = I2), which bounds the axis better:
// |Ω × e3|² = ω1² + ω2² ≤ 2 (E + |b| − ½ I3 ω3²) / I2, and |Ω|² by ω3² + that. 1% is added for
// integration error.
struct SpeedBound {
  double omega = 0;  // ≥ |Ω(t)|, rad/s
  double axis = 0;   // ≥ |Ω(t) × a|, the speed of the body axis a on the unit sphere, rad/s
};
SpeedBound speed_bound(const Model& model, const State& initial, const Eigen::Vector3d& axis);

// How slowly a motion from `initial` can ever turn, for a lower bound on its integration work:
// the potential b (K, z(0)) lies in [−|b|, |b|], so the kinetic energy stays above E − |b|
// (hb13) and |Ω|² ≥ 2 (E − |b|) / I_max; for a Lagrange top |Ω| ≥ |ω3|, which is constant (the
// third of (hb8) with I1 = I2). 1% is taken off for integration error. Often 0 (a top that may
// come to rest), never above |Ω(0)|.
double speed_floor(const Model& model, const State& initial);

// The most one adaptive step (adaptive, dopri5) turns the body, with margin. Measured on heavy
// symmetric and asymmetric tops from 1 to 1e6 rad/s over 2000 rad of rotation, tolerances 1e-3
// (the loosest a scene may give), 1e-6 and 1e-10: Bulirsch–Stoer's longest step turned 7.2 rad
// (tolerance 1e-3; 1.0 to 2.5 rad at 1e-10), Dormand–Prince's 1.9 rad; on average a
// Bulirsch–Stoer step at 1e-10 turns ~1.3 rad. tests/physics/work_bound_test.cpp holds the bound.
inline constexpr double kMaxAdaptiveStepAngle = 20.0;  // rad

// At least how many steps make_integrator(model, initial, options) takes to reach `duration`:
// duration / step for a fixed-step method; for an adaptive one the larger of duration /
// max_step and duration × speed_floor / kMaxAdaptiveStepAngle. A lower bound, so that a motion
// refused for it (scene/work_estimate.hpp) would certainly have run out of its step budget.
double integration_steps_bound(const Model& model, const State& initial,
                               const IntegratorOptions& options, double duration);

// About how many samples the pictures' Trajectory of `duration` takes: one per
// max_angle_per_sample of rotation at |Ω(0)| (|Ω| stays near it for a fast top). The Trajectory
// refuses a motion for which it is above kMaxTrajectorySamples, and scene/work_estimate.hpp
// before any work, both in the words of too_fast_to_draw.
double trajectory_samples_expected(const State& initial, double duration,
                                   double max_angle_per_sample = 0.02);
std::string too_fast_to_draw(double expected, double duration, double max_angle_per_sample = 0.02);

// At most how many samples Trajectory(model, initial, ., duration) takes (of kTrajectoryBytes
// each): one per max_angle_per_sample of rotation at most speed_bound's |Ω|, and at most one
// per microsecond.
inline constexpr std::size_t kTrajectorySampleBytes = 128;  // t, R, Ω, dΩ/dt
double trajectory_samples_bound(const Model& model, const State& initial, double duration,
                                double max_angle_per_sample = 0.02);

class Trajectory {
 public:
  Trajectory(const Model& model, const State& initial, const IntegratorOptions& options,
             double duration, double max_angle_per_sample = 0.02);
  double duration() const { return duration_; }
  const std::vector<double>& times() const { return times_; }
  const std::vector<State>& states() const { return states_; }
  State at(double t) const;  // t clamped to [0, duration]
  const Model& model() const { return model_; }

 private:
  Model model_;
  double duration_ = 0;
  std::vector<double> times_;
  std::vector<State> states_;
  std::vector<Eigen::Vector3d> omega_dots_;
};

}  // namespace toptrace::physics
