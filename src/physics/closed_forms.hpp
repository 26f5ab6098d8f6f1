#pragma once
// The paper's closed-form motions of the Lagrange top, with the Ω(0) that starts each from R(0)
// = 1.
#include <Eigen/Core>
#include <optional>
#include <string>

#include "physics/body.hpp"
#include "physics/state.hpp"

namespace toptrace::physics {

// Sleeping top (an1–an4): z(0) = k = e3, Ω(0) = (0, 0, Ω0). Stationary rotation about k.
struct SleepingTop {
  double omega0 = 0;  // Ω0, rad/s

  State initial() const;              // R = 1, Ω = (0, 0, Ω0)
  Eigen::Matrix3d R(double t) const;  // (an4)
  Eigen::Vector3d omega(double t) const;
};

// Awakened top (an5–an19): z(0) = k = e3, θ(0) = φ(0) = ψ(0) = 0, θ̇(0) = θ̇0, ψ̇(0) = ψ̇0.
// At θ = 0, (6.3) gives Ω(0) = (θ̇0, 0, ψ̇0 + φ̇0), with φ̇0 from (an10).
struct AwakenedTop {
  LagrangeParams p;
  double theta_dot0 = 0;  // θ̇0, rad/s
  double psi_dot0 = 0;    // ψ̇0, rad/s

  double phi_dot0() const;  // (an10): φ̇0 = I3/(2I2 − I3) ψ̇0
  double m_psi() const;     // (an10): m_ψ = 2 I2 I3/(2I2 − I3) ψ̇0 = I3 (ψ̇0 + φ̇0) (an6)
  double gamma() const;     // (an15): γ = m_ψ²/I2
  double delta() const;     // (an19): δ = I2 θ̇0²
  double energy() const;    // (an14): E = ½ (I2 θ̇0² + m_ψ²/I2) + b
  double U_eff(double theta) const;  // (an18): γ/(1 + cosθ) + b cosθ
  // Where U_eff is least: cosθ = −1 + √(γ/b) while γ < 4b, else θ = 0 (a fast top).
  double theta_of_least_U_eff() const;
  double phi_dot(double theta) const;    // (an9): m_ψ / (I2 (1 + cosθ))
  double theta_dot(double theta) const;  // (an15), the non-negative root
  double cos_theta_max() const;          // (an19)
  double theta_max() const;              // acos of (an19), rad
  double time_to_theta_max() const;  // (an16) integrated from x = 0 to x_max = 1 − cosθmax, s
  State initial() const;
};

// The spin ψ̇0 from which an awakened top's U_eff is least at θ = 0 (γ = 4b: m_ψ = 2 √(b I2),
// ψ̇0 = (2I2 − I3) m_ψ / (2 I2 I3) by (an10)), rad/s. The paper: "greater than 24 rev/s".
double awakened_least_at_vertical_spin(const LagrangeParams& p);

// Horizontal precession (an20–an24): k = e2, z(0) = e3, Ω(0) = (0, θ̇0, ψ̇0) with θ̇0 = b/(I3 ψ̇0).
struct HorizontalTop {
  LagrangeParams p;
  double psi_dot0 = 0;  // ψ̇0, rad/s

  double theta_dot0() const;              // (an24)
  Eigen::Matrix3d R(double t) const;      // (an23): Ry(θ̇0 t) Rz(ψ̇0 t)
  Eigen::Vector3d omega(double t) const;  // Ω = (θ̇0 sin ψ̇0t, θ̇0 cos ψ̇0t, ψ̇0)
  State initial() const;
};

// Inclined precession without nutation (an26–an39): k = (0, k2, k3), z(0) = e3, precession rate γ.
// R(t) = R_k(γt) Rz(αt) (an28), Ω = (c sin αt, c cos αt, Ω3) (an31), Ω(0) = (0, k2 γ, Ω3).
struct InclinedTop {
  LagrangeParams p;
  double k2 = 0;  // k = (0, k2, k3), unit
  double k3 = 0;
  double gamma = 0;  // γ, precession frequency, rad/s (≠ 0)

  double A() const;                       // (an33): b/I3
  double C() const;                       // (an33): (I2 − I3)/I3
  double alpha() const;                   // (an33): A/γ + C k3 γ, equal to (an30) with (an32)
  double c() const;                       // (an32): k2 γ
  double omega3() const;                  // (an32): b/(I3 γ) + I2 k3 γ / I3
  Eigen::Matrix3d R(double t) const;      // (an28), written out as in the paper
  Eigen::Vector3d omega(double t) const;  // (an31)
  State initial() const;
};

// |k3| at or below this is the horizontal case (an20–an24), k3 = 0: an inclination of exactly
// 90° gives k3 = cos(π/2) = 6e-17 in doubles, which would otherwise be a case A–D with
// γcrit = √(A/(C k3)) ~ 1e8 rad/s. 1e-12 is an inclination within 1e-12 rad of 90°.
inline constexpr double kHorizontalK3 = 1e-12;

// The α(γ) relation of a given top and inclination, its critical points and cases A–E.
struct InclinedAnalysis {
  char case_letter = 'E';   // 'A'..'E' per (an34)–(an39); 'H' horizontal (|k3| <= kHorizontalK3)
  std::string description;  // one line, e.g. "C: high top above the horizon"
  std::optional<double> gamma_crit;  // A: α(γcrit) = 0; C, D: the γ of the extreme α; rad/s
  std::optional<double> alpha_crit;  // C, D: α(γcrit) = 2 sqrt(A C k3) (C1–C3), rad/s
};
InclinedAnalysis analyse_inclined(const LagrangeParams& p, double k3);

// (an37): the precession frequencies γ for a given rotation frequency α, for C k3 ≠ 0 (with
// |k3| <= kHorizontalK3 or C = 0: the single root of α = A/γ, (an24) and (an39)).
// None when α² < 4 A C k3 (C1, D1), one double root at equality (C2), two otherwise (C3).
struct GammaRoots {
  int count = 0;
  double minus = 0;  // (α − √(α² − 4ACk3)) / (2Ck3)
  double plus = 0;   // (α + √(α² − 4ACk3)) / (2Ck3)
};
GammaRoots gammas_for_alpha(const LagrangeParams& p, double k3, double alpha);

}  // namespace toptrace::physics
