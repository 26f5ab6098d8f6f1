#pragma once
// The Euler–Poisson equations of a heavy body with a fixed point, frame-free form.
#include <array>

#include "physics/body.hpp"
#include "physics/state.hpp"

namespace toptrace::physics {

// (hb8): I Ω̇ = [IΩ, Ω] + b [Rᵀk, z(0)], for a general symmetric inertia tensor.
Eigen::Vector3d omega_dot(const Model& model, const Eigen::Matrix3d& R,
                          const Eigen::Vector3d& omega);

// (hb9): Ṙ_ij = −ε_jkm Ω_k R_im, i.e. Ṙ = R [Ω]×.
Eigen::Matrix3d rotation_dot(const Eigen::Matrix3d& R, const Eigen::Vector3d& omega);

// Packed state for integrators: R column-major (9 numbers), then Ω (3).
using Packed = std::array<double, 12>;
Packed pack(const State& s);
State unpack(const Packed& y);

// (hb8, hb9) on the packed state. No allocation.
void euler_poisson_rhs(const Model& model, const Packed& y, Packed& dydt);

// The reduced system (hb10, hb11) on y = (Ω, K), K = Rᵀk. For a diagonal inertia tensor this is
// (hb14, hb15) written out in components.
using ReducedPacked = std::array<double, 6>;
void reduced_rhs(const Model& model, const ReducedPacked& y, ReducedPacked& dydt);

}  // namespace toptrace::physics
