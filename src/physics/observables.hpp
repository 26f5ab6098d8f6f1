#pragma once
// What a reader watches on the top, measured about k (not e3), frame-free: the nutation angle,
// the precession rate of the azimuth plane and the proper rotation rate.
#include "physics/body.hpp"
#include "physics/state.hpp"

namespace toptrace::physics {

// θ: the angle between R3 and k, in [0, π].
double nutation_angle(const Model& model, const State& s);

// φ̇ = ((R3 × Ṙ3), k) / (1 − (R3, k)²), with Ṙ3 = R (Ω × e3) (hb9). For R3 ≠ ±k; at R3 = k use
// precession_rate_at_pole. (an9) for the awakened top.
double precession_rate(const Model& model, const State& s);

// The limit where R3 = k, from second derivatives: φ̇ = ((Ṙ3 × R̈3), k) / (2 |Ṙ3|²), with Ṙ3 and
// R̈3 from (hb8, hb9).
double precession_rate_at_pole(const Model& model, const State& s);

// R3 counts as ±k (the azimuth of R3 about k is undefined there) when 1 − |(R3, k)| is below this.
inline constexpr double kPoleTolerance = 1e-9;
bool at_pole(const Model& model, const State& s);

// φ̇ about k wherever R3 is: precession_rate, or its pole limit precession_rate_at_pole at_pole.
// NaN for a top asleep at the pole (R3 = ±k and not moving: no azimuth turns).
double azimuth_rate(const Model& model, const State& s);

// ψ̇ = Ω3 − φ̇ cosθ ((6.3) read about k), with φ̇ = azimuth_rate (Ω3 for a sleeping top).
double spin_rate(const Model& model, const State& s);

}  // namespace toptrace::physics
