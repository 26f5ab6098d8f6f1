#include "physics/closed_forms.hpp"

#include <algorithm>
#include <boost/math/special_functions/ellint_1.hpp>
#include <cmath>
#include <stdexcept>

namespace toptrace::physics {
namespace {
Eigen::Matrix3d rot_y(double a) {
  Eigen::Matrix3d R;
  R << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return R;
}
Eigen::Matrix3d rot_z(double a) {
  Eigen::Matrix3d R;
  R << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return R;
}
}  // namespace

// ---------------------------------------------------------------- sleeping top
State SleepingTop::initial() const {
  return {Eigen::Matrix3d::Identity(), {0, 0, omega0}};
}
Eigen::Matrix3d SleepingTop::R(double t) const {
  return rot_z(omega0 * t);
}  // (an4)
Eigen::Vector3d SleepingTop::omega(double) const {
  return {0, 0, omega0};
}

// ---------------------------------------------------------------- awakened top
double AwakenedTop::phi_dot0() const {
  return p.I3 / (2 * p.I2 - p.I3) * psi_dot0;
}  // (an10)
double AwakenedTop::m_psi() const {
  return 2 * p.I2 * p.I3 / (2 * p.I2 - p.I3) * psi_dot0;
}  // (an10)
double AwakenedTop::gamma() const {
  return m_psi() * m_psi() / p.I2;
}  // (an15)
double AwakenedTop::delta() const {
  return p.I2 * theta_dot0 * theta_dot0;
}  // (an19)
double AwakenedTop::energy() const {
  return 0.5 * (delta() + gamma()) + p.b;
}  // (an14)

double AwakenedTop::U_eff(double theta) const {
  return gamma() / (1 + std::cos(theta)) + p.b * std::cos(theta);  // (an18)
}

double AwakenedTop::theta_of_least_U_eff() const {
  // dU_eff/dθ = sinθ [γ/(1 + cosθ)² − b] (an18) vanishes at (1 + cosθ)² = γ/b.
  const double c = -1 + std::sqrt(gamma() / p.b);
  return c < 1 ? std::acos(c) : 0.0;
}

double awakened_least_at_vertical_spin(const LagrangeParams& p) {
  const double m_psi = 2 * std::sqrt(p.b * p.I2);        // γ = m_ψ²/I2 = 4b
  return (2 * p.I2 - p.I3) * m_psi / (2 * p.I2 * p.I3);  // (an10) solved for ψ̇0
}

double AwakenedTop::phi_dot(double theta) const {
  return m_psi() / (p.I2 * (1 + std::cos(theta)));  // (an9)
}

double AwakenedTop::theta_dot(double theta) const {
  const double c = 1 + std::cos(theta);
  const double radicand = ((energy() - p.b * std::cos(theta)) * c - gamma()) / c;  // (an15)
  return std::sqrt(2 / p.I2) * std::sqrt(std::max(radicand, 0.0));
}

double AwakenedTop::cos_theta_max() const {
  const double s = (gamma() + delta()) / (4 * p.b);
  return s - std::sqrt((1 + s) * (1 + s) - gamma() / p.b);  // (an19)
}

double AwakenedTop::theta_max() const {
  return std::acos(cos_theta_max());
}

double AwakenedTop::time_to_theta_max() const {
  // (an16) with x = 1 − cosθ: ∫₀^{x_max} dx / √(x f(x)) = √(2/I2) t, where
  // f(x) = (E − b + b x)(2 − x) − γ = b (x_max − x)(x − x₂), x₂ = −δ/(b x_max) < 0.
  // x = x_max sin²u turns it into 2 ∫₀^{π/2} du / √(b x_max sin²u + δ/x_max) = 2 K(m)/√(A + B),
  // with A = b x_max, B = δ/x_max, m = A/(A + B): a complete elliptic integral of the first kind.
  const double x_max = 1 - cos_theta_max();
  const double A = p.b * x_max, B = delta() / x_max;
  const double k = std::sqrt(A / (A + B));
  const double integral = 2 * boost::math::ellint_1(k) / std::sqrt(A + B);
  return std::sqrt(p.I2 / 2) * integral;
}

State AwakenedTop::initial() const {
  // (6.3) at θ = φ = ψ = 0: Ω = (θ̇0, 0, φ̇0 + ψ̇0).
  return {Eigen::Matrix3d::Identity(), {theta_dot0, 0, psi_dot0 + phi_dot0()}};
}

// ---------------------------------------------------------------- horizontal precession
double HorizontalTop::theta_dot0() const {
  return p.b / (p.I3 * psi_dot0);
}  // (an24)

Eigen::Matrix3d HorizontalTop::R(double t) const {
  return rot_y(theta_dot0() * t) * rot_z(psi_dot0 * t);  // (an23)
}

Eigen::Vector3d HorizontalTop::omega(double t) const {
  const double w = theta_dot0();
  return {w * std::sin(psi_dot0 * t), w * std::cos(psi_dot0 * t), psi_dot0};
}

State HorizontalTop::initial() const {
  return {Eigen::Matrix3d::Identity(), omega(0)};
}

// ---------------------------------------------------------------- inclined precession
double InclinedTop::A() const {
  return p.b / p.I3;
}  // (an33)
double InclinedTop::C() const {
  return (p.I2 - p.I3) / p.I3;
}  // (an33)
double InclinedTop::alpha() const {
  return A() / gamma + C() * k3 * gamma;
}  // (an33)
double InclinedTop::c() const {
  return k2 * gamma;
}  // (an32)
double InclinedTop::omega3() const {
  return p.b / (p.I3 * gamma) + p.I2 * k3 * gamma / p.I3;  // (an32)
}

Eigen::Matrix3d InclinedTop::R(double t) const {
  const double cg = std::cos(gamma * t), sg = std::sin(gamma * t);
  const double ca = std::cos(alpha() * t), sa = std::sin(alpha() * t);
  const double q = k2 * k2 + k3 * k3 * cg, w = k2 * k3 * (1 - cg);
  Eigen::Matrix3d R;                                              // (an28)
  R << cg * ca - k3 * sg * sa, -cg * sa - k3 * sg * ca, k2 * sg,  //
      k3 * sg * ca + q * sa, -k3 * sg * sa + q * ca, w,           //
      -k2 * sg * ca + w * sa, k2 * sg * sa + w * ca, k3 * k3 + k2 * k2 * cg;
  return R;
}

Eigen::Vector3d InclinedTop::omega(double t) const {
  return {c() * std::sin(alpha() * t), c() * std::cos(alpha() * t), omega3()};  // (an31)
}

State InclinedTop::initial() const {
  return {Eigen::Matrix3d::Identity(), omega(0)};
}

InclinedAnalysis analyse_inclined(const LagrangeParams& p, double k3) {
  InclinedAnalysis out;
  const double A = p.b / p.I3, C = (p.I2 - p.I3) / p.I3;
  const bool symmetric = moments_equal(p.I2, p.I3, std::max(p.I2, p.I3));
  if (std::abs(k3) <= kHorizontalK3) {
    out.case_letter = 'H';
    out.description = "horizontal top (k3 = 0): alpha = b/(I3 gamma), as (an24)";
    return out;
  }
  if (symmetric) {
    out.case_letter = 'E';
    out.description = "E: totally symmetric top (2h = r, C = 0): alpha = b/(I3 gamma) (an39)";
    return out;
  }
  const double Ck3 = C * k3;
  if (Ck3 < 0) {
    out.case_letter = C < 0 ? 'A' : 'B';
    out.description =
        C < 0 ? "A: low top above the horizon (an34)" : "B: high top below the horizon (an35)";
    out.gamma_crit = std::sqrt(-A / Ck3);  // α(γcrit) = 0: precession without rotation (A2)
  } else {
    out.case_letter = C > 0 ? 'C' : 'D';
    out.description =
        C > 0 ? "C: high top above the horizon (an36)" : "D: low top below the horizon (an38)";
    out.gamma_crit = std::sqrt(A / Ck3);      // the extreme of α(γ) (C2)
    out.alpha_crit = 2 * std::sqrt(A * Ck3);  // α(γcrit) = 2 √((I2 − I3) b k3)/I3 (C1)
  }
  return out;
}

GammaRoots gammas_for_alpha(const LagrangeParams& p, double k3, double alpha) {
  const double A = p.b / p.I3, C = (p.I2 - p.I3) / p.I3;
  GammaRoots r;
  if (C == 0 || std::abs(k3) <= kHorizontalK3) {  // (an24), (an39): α = A/γ
    if (alpha != 0) r = {1, A / alpha, A / alpha};
    return r;
  }
  const double disc = alpha * alpha - 4 * A * C * k3;  // (an37)
  if (disc < -1e-14 * alpha * alpha) return r;
  const double root = std::sqrt(std::max(disc, 0.0));
  r.minus = (alpha - root) / (2 * C * k3);
  r.plus = (alpha + root) / (2 * C * k3);
  r.count = root == 0 ? 1 : 2;
  return r;
}

}  // namespace toptrace::physics
