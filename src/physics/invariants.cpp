#include "physics/invariants.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace toptrace::physics {

Invariants invariants(const Model& model, const State& s) {
  Invariants inv;
  const Eigen::Vector3d K = s.R.transpose() * model.k;
  const Eigen::Vector3d M = model.inertia * s.omega;
  inv.energy = 0.5 * s.omega.dot(M) + model.b * K.dot(model.z0);  // (hb13)
  inv.k_dot_m = K.dot(M);                                         // (hb13)
  inv.K_norm = K.norm();                                          // (hb13)
  inv.orthogonality = (s.R.transpose() * s.R - Eigen::Matrix3d::Identity()).norm();
  inv.omega3 = s.omega.z();  // (hb16): Ω̇3 = 0 for the Lagrange top
  return inv;
}

bool omega3_conserved(const Model& model) {
  const Eigen::Matrix3d& I = model.inertia;
  const double largest = model.principal_moments.maxCoeff();
  const bool symmetric = moments_equal(I(0, 1), 0, largest) && moments_equal(I(0, 2), 0, largest) &&
                         moments_equal(I(1, 2), 0, largest) &&
                         moments_equal(I(0, 0), I(1, 1), largest);
  const bool on_axis = std::hypot(model.z0.x(), model.z0.y()) <= 1e-12;
  return symmetric && (on_axis || model.b == 0);
}

InvariantTracker::InvariantTracker(const Model& model, const State& initial)
    : model_(model), initial_(invariants(model, initial)) {
  drift_.omega3_invariant = omega3_conserved(model);
  const double kinetic = 0.5 * initial.omega.dot(model.inertia * initial.omega);
  energy_scale_ = std::max(std::abs(initial_.energy), kinetic + std::abs(model.b));
  if (!(energy_scale_ > 0)) energy_scale_ = 1;
  add(initial);
}

void InvariantTracker::add(const State& s) {
  const Invariants inv = invariants(model_, s);
  drift_.energy_rel =
      std::max(drift_.energy_rel, std::abs(inv.energy - initial_.energy) / energy_scale_);
  drift_.k_dot_m_abs = std::max(drift_.k_dot_m_abs, std::abs(inv.k_dot_m - initial_.k_dot_m));
  drift_.K_norm_abs = std::max(drift_.K_norm_abs, std::abs(inv.K_norm - 1));
  drift_.orthogonality = std::max(drift_.orthogonality, inv.orthogonality);
  drift_.omega3_abs = std::max(drift_.omega3_abs, std::abs(inv.omega3 - initial_.omega3));
}

double InvariantTracker::relative_energy_error(const State& s) const {
  return std::abs(invariants(model_, s).energy - initial_.energy) / energy_scale_;
}

std::string InvariantTracker::summary() const {
  char buf[640];
  std::snprintf(buf, sizeof buf,
                "invariants: E0 = %.12g J, (k,m)0 = %.12g J s, Omega3(0) = %.12g rad/s\n"
                "drift: max |dE|/E_scale = %.3e, max |d(k,m)| = %.3e J s, max ||K|-1| = %.3e, "
                "max ||R^T R - 1|| = %.3e, ",
                initial_.energy, initial_.k_dot_m, initial_.omega3, drift_.energy_rel,
                drift_.k_dot_m_abs, drift_.K_norm_abs, drift_.orthogonality);
  std::string out = buf;
  if (drift_.omega3_invariant) {
    std::snprintf(buf, sizeof buf, "max |dOmega3| = %.3e rad/s\n", drift_.omega3_abs);
  } else {  // a changing Ω3 is this body's motion, not an integrator's error
    std::snprintf(buf, sizeof buf,
                  "Omega3 is not an invariant of this body (it moved by up to %.3e rad/s)\n",
                  drift_.omega3_abs);
  }
  return out + buf;
}

}  // namespace toptrace::physics
