#include "physics/euler_poisson.hpp"

#include <Eigen/Geometry>

namespace toptrace::physics {

namespace {

// Ω̇ = I⁻¹ ([IΩ, Ω] + b [K, z(0)]): the right-hand side of (hb8) with K = Rᵀk, and of (hb10).
Eigen::Vector3d euler_rhs(const Model& model, const Eigen::Vector3d& omega,
                          const Eigen::Vector3d& K) {
  const Eigen::Vector3d torque = (model.inertia * omega).cross(omega) + model.b * K.cross(model.z0);
  return model.inertia_inv * torque;
}

}  // namespace

Eigen::Vector3d omega_dot(const Model& model, const Eigen::Matrix3d& R,
                          const Eigen::Vector3d& omega) {
  return euler_rhs(model, omega, R.transpose() * model.k);  // (hb8), K = Rᵀk (hb10.1)
}

Eigen::Matrix3d rotation_dot(const Eigen::Matrix3d& R, const Eigen::Vector3d& w) {
  // (hb9): Ṙ_ij = −ε_jkm Ω_k R_im, column j of Ṙ is R (Ω × e_j).
  Eigen::Matrix3d hat;
  hat << 0, -w.z(), w.y(),  //
      w.z(), 0, -w.x(),     //
      -w.y(), w.x(), 0;
  return R * hat;
}

Packed pack(const State& s) {
  Packed y{};
  Eigen::Map<Eigen::Matrix3d>(y.data()) = s.R;
  Eigen::Map<Eigen::Vector3d>(y.data() + 9) = s.omega;
  return y;
}

State unpack(const Packed& y) {
  State s;
  s.R = Eigen::Map<const Eigen::Matrix3d>(y.data());
  s.omega = Eigen::Map<const Eigen::Vector3d>(y.data() + 9);
  return s;
}

void euler_poisson_rhs(const Model& model, const Packed& y, Packed& dydt) {
  const Eigen::Map<const Eigen::Matrix3d> R(y.data());
  const Eigen::Map<const Eigen::Vector3d> w(y.data() + 9);
  Eigen::Map<Eigen::Matrix3d>(dydt.data()) = rotation_dot(R, w);          // (hb9)
  Eigen::Map<Eigen::Vector3d>(dydt.data() + 9) = omega_dot(model, R, w);  // (hb8)
}

void reduced_rhs(const Model& model, const ReducedPacked& y, ReducedPacked& dydt) {
  const Eigen::Map<const Eigen::Vector3d> w(y.data());
  const Eigen::Map<const Eigen::Vector3d> K(y.data() + 3);
  Eigen::Map<Eigen::Vector3d>(dydt.data()) = euler_rhs(model, w, K);  // (hb10)
  Eigen::Map<Eigen::Vector3d>(dydt.data() + 3) = -w.cross(K);         // (hb11)
}

}  // namespace toptrace::physics
