#pragma once
// Euler angles of (6.3): R = Rz(φ) Rx(θ) Rz(ψ); the Lagrange top's Euler-angle equations.
#include <Eigen/Core>
#include <array>

namespace toptrace::physics {

struct EulerAngles {
  double phi = 0;    // φ, precession angle, rad
  double theta = 0;  // θ, nutation angle: angle between R3 and e3, rad, in [0, π]
  double psi = 0;    // ψ, proper rotation, rad
};

struct EulerRates {
  double phi_dot = 0;    // φ̇, rad/s
  double theta_dot = 0;  // θ̇, rad/s
  double psi_dot = 0;    // ψ̇, rad/s
};

// (6.3).
Eigen::Matrix3d rotation_from_euler(const EulerAngles& e);
// Inverse of (6.3), θ in [0, π]. At θ = 0 or π only φ ± ψ is defined: there φ = 0.
EulerAngles euler_from_rotation(const Eigen::Matrix3d& R);
// Ω = −½ ε (RᵀṘ) for R(φ, θ, ψ) of (6.3):
// Ω1 = φ̇ sinθ sinψ + θ̇ cosψ, Ω2 = φ̇ sinθ cosψ − θ̇ sinψ, Ω3 = φ̇ cosθ + ψ̇.
Eigen::Vector3d omega_from_euler_rates(const EulerAngles& e, const EulerRates& r);
// The inverse; needs sinθ ≠ 0 (throws std::domain_error when |sinθ| < 1e-12).
EulerRates euler_rates_from_omega(const EulerAngles& e, const Eigen::Vector3d& omega);

// The lab frame whose third axis is the unit vector k, as the rotation Q whose columns are its
// axes in the scene's lab axes: the smallest rotation taking e3 to k (the identity for k = e3,
// the half turn about e1 for k = −e3). The Euler angles of a body "about k" are those of Qᵀ R.
Eigen::Matrix3d frame_along_k(const Eigen::Vector3d& k);

// The Lagrange top with z(0) = e3 and k = (0, k2, k3), in Euler angles.
struct LagrangeEulerTop {
  double I2 = 0;  // kg m²
  double I3 = 0;  // kg m²
  double b = 0;   // a μ L, J
  double k2 = 0;  // k = (0, k2, k3)
  double k3 = 1;
};

enum class EulerForm {
  Paper,     // from (ss7): potential b[k3 cosθ − k2 sinθ cosφ], equations (ss6.1)–(ss6.3)
  Textbook,  // from (ss7.1): potential b cosθ, whatever k is
};

// y = (φ, θ, ψ, p_φ, θ̇, m_ψ) with p_φ = I2 φ̇ sin²θ + m_ψ cosθ and m_ψ = I3 (ψ̇ + φ̇ cosθ)
// (ss6.1): the momenta keep the equations first order. Singular at sinθ = 0.
using EulerPacked = std::array<double, 6>;
EulerPacked euler_pack(const LagrangeEulerTop& top, const EulerAngles& e, const EulerRates& r);
void euler_unpack(const LagrangeEulerTop& top, const EulerPacked& y, EulerAngles& e, EulerRates& r);
void euler_rhs(const LagrangeEulerTop& top, EulerForm form, const EulerPacked& y,
               EulerPacked& dydt);

}  // namespace toptrace::physics
