#include "physics/euler_angles.hpp"

#include <cmath>
#include <stdexcept>

namespace toptrace::physics {

Eigen::Matrix3d rotation_from_euler(const EulerAngles& e) {
  const double cf = std::cos(e.phi), sf = std::sin(e.phi);
  const double ct = std::cos(e.theta), st = std::sin(e.theta);
  const double cp = std::cos(e.psi), sp = std::sin(e.psi);
  Eigen::Matrix3d R;                                              // (6.3)
  R << cp * cf - sp * ct * sf, -sp * cf - cp * ct * sf, st * sf,  //
      cp * sf + sp * ct * cf, -sp * sf + cp * ct * cf, -st * cf,  //
      sp * st, cp * st, ct;
  return R;
}

EulerAngles euler_from_rotation(const Eigen::Matrix3d& R) {
  EulerAngles e;
  const double s = std::hypot(R(0, 2), R(1, 2));  // sinθ from the third column of (6.3)
  e.theta = std::atan2(s, R(2, 2));
  if (s > 1e-12) {
    e.phi = std::atan2(R(0, 2), -R(1, 2));
    e.psi = std::atan2(R(2, 0), R(2, 1));
  } else if (R(2, 2) > 0) {  // θ = 0: R = Rz(φ + ψ)
    e.phi = 0;
    e.psi = std::atan2(R(1, 0), R(0, 0));
  } else {  // θ = π: R = Rz(φ) Rx(π) Rz(ψ), only φ − ψ is defined
    e.phi = 0;
    e.psi = std::atan2(-R(0, 1), R(0, 0));
  }
  return e;
}

Eigen::Vector3d omega_from_euler_rates(const EulerAngles& e, const EulerRates& r) {
  const double st = std::sin(e.theta), ct = std::cos(e.theta);
  const double sp = std::sin(e.psi), cp = std::cos(e.psi);
  return {r.phi_dot * st * sp + r.theta_dot * cp,  //
          r.phi_dot * st * cp - r.theta_dot * sp,  //
          r.phi_dot * ct + r.psi_dot};
}

EulerRates euler_rates_from_omega(const EulerAngles& e, const Eigen::Vector3d& w) {
  const double st = std::sin(e.theta), ct = std::cos(e.theta);
  if (std::abs(st) < 1e-12) throw std::domain_error("Euler rates are singular at sin(theta) = 0");
  const double sp = std::sin(e.psi), cp = std::cos(e.psi);
  EulerRates r;
  r.theta_dot = w.x() * cp - w.y() * sp;
  r.phi_dot = (w.x() * sp + w.y() * cp) / st;
  r.psi_dot = w.z() - r.phi_dot * ct;
  return r;
}

Eigen::Matrix3d frame_along_k(const Eigen::Vector3d& k_in) {
  const Eigen::Vector3d k = k_in.normalized();
  const double c = k.z();  // cos of the turn
  if (1 + c < 1e-12) return Eigen::Vector3d(1, -1, -1).asDiagonal();
  // Rodrigues with v = e3 × k, |v| = sin of the turn: Q = 1 + [v]× + [v]×² / (1 + c).
  Eigen::Matrix3d vx;
  vx << 0, 0, k.x(),  //
      0, 0, k.y(),    //
      -k.x(), -k.y(), 0;
  return Eigen::Matrix3d::Identity() + vx + vx * vx / (1 + c);
}

EulerPacked euler_pack(const LagrangeEulerTop& top, const EulerAngles& e, const EulerRates& r) {
  const double ct = std::cos(e.theta), st = std::sin(e.theta);
  const double m_psi = top.I3 * (r.psi_dot + r.phi_dot * ct);      // (ss6.1)
  const double p_phi = top.I2 * r.phi_dot * st * st + m_psi * ct;  // bracket of (ss6.2)
  return {e.phi, e.theta, e.psi, p_phi, r.theta_dot, m_psi};
}

namespace {
double phi_dot_of(const LagrangeEulerTop& top, const EulerPacked& y) {
  const double st = std::sin(y[1]);
  return (y[3] - y[5] * std::cos(y[1])) / (top.I2 * st * st);
}
}  // namespace

void euler_unpack(const LagrangeEulerTop& top, const EulerPacked& y, EulerAngles& e,
                  EulerRates& r) {
  e = {y[0], y[1], y[2]};
  r.phi_dot = phi_dot_of(top, y);
  r.theta_dot = y[4];
  r.psi_dot = y[5] / top.I3 - r.phi_dot * std::cos(y[1]);  // (ss6.1)
}

void euler_rhs(const LagrangeEulerTop& top, EulerForm form, const EulerPacked& y,
               EulerPacked& dydt) {
  const double phi = y[0], theta = y[1], theta_dot = y[4], m_psi = y[5];
  const double st = std::sin(theta), ct = std::cos(theta);
  const double phi_dot = phi_dot_of(top, y);
  // Generalised force −∂U/∂θ and −∂U/∂φ of the potential in each Lagrangian.
  double force_theta = 0, force_phi = 0;
  if (form == EulerForm::Paper) {
    force_theta = top.b * (top.k3 * st + top.k2 * ct * std::cos(phi));  // (ss6.3)
    force_phi = -top.b * top.k2 * st * std::sin(phi);                   // (ss6.2)
  } else {
    force_theta = top.b * st;  // from (ss7.1): U = b cosθ
  }
  dydt[0] = phi_dot;
  dydt[1] = theta_dot;
  dydt[2] = m_psi / top.I3 - phi_dot * ct;  // (ss6.1)
  dydt[3] = force_phi;                      // (ss6.2)
  // (ss6.3): −I2 θ̈ + I2 φ̇² sinθ cosθ − m_ψ sinθ φ̇ + F_θ = 0
  dydt[4] = (top.I2 * phi_dot * phi_dot * st * ct - m_psi * st * phi_dot + force_theta) / top.I2;
  dydt[5] = 0;  // (ss6.1)
}

}  // namespace toptrace::physics
