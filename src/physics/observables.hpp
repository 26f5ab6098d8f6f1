#pragma once
// What a reader watches on the top, measured about k (not e3), frame-free: the nutation angle,
// the precession rate of the azimuth plane and the proper rotation rate. Each is measured for
// the body axis `a` (unit, body axes; the symmetry axis R3 = R e3 by default, or z(t) = R z(0),
// the direction of the centre of mass, for a body without one): its lab direction is A = R a.
#include "physics/body.hpp"
#include "physics/state.hpp"

namespace toptrace::physics {

// θ: the angle between A (R3) and k, in [0, π].
double nutation_angle(const Model& model, const State& s);
double nutation_angle(const Model& model, const State& s, const Eigen::Vector3d& a);

// φ̇ = ((A × Ȧ), k) / (1 − (A, k)²), with Ȧ = R (Ω × a) (hb9). For A ≠ ±k; at A = k use
// precession_rate_at_pole. (an9) for the awakened top.
double precession_rate(const Model& model, const State& s);
double precession_rate(const Model& model, const State& s, const Eigen::Vector3d& a);

// The limit where A = k, from second derivatives: φ̇ = ((Ȧ × Ä), k) / (2 |Ȧ|²), with Ȧ and
// Ä from (hb8, hb9).
double precession_rate_at_pole(const Model& model, const State& s);
double precession_rate_at_pole(const Model& model, const State& s, const Eigen::Vector3d& a);

// A counts as ±k (its azimuth about k is undefined there) when 1 − |(A, k)| is below this.
inline constexpr double kPoleTolerance = 1e-9;
bool at_pole(const Model& model, const State& s);
bool at_pole(const Model& model, const State& s, const Eigen::Vector3d& a);

// φ̇ about k wherever A is: precession_rate, or its pole limit precession_rate_at_pole at_pole.
// NaN for a top asleep at the pole (A = ±k and not moving: no azimuth turns).
double azimuth_rate(const Model& model, const State& s);
double azimuth_rate(const Model& model, const State& s, const Eigen::Vector3d& a);

// ψ̇ = (Ω, a) − φ̇ cosθ ((6.3) read about k; (Ω, e3) = Ω3), with φ̇ = azimuth_rate ((Ω, a) for
// a sleeping top).
double spin_rate(const Model& model, const State& s);
double spin_rate(const Model& model, const State& s, const Eigen::Vector3d& a);

}  // namespace toptrace::physics
