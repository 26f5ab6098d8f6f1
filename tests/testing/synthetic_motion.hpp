#pragma once
// A hand-made precessing and nutating top for tests and benchmarks, independent of physics:
// R = Rz(φ) Rx(θ) Rz(ψ) (the z-x-z Euler angles of (6.3)) with φ = Ω_p t, θ = θ0 + Δθ sin(ω_n t),
// ψ = ω_s t. The trace is R3(t) = (sin θ sin φ, −sin θ cos φ, cos θ).
#include <cmath>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>
#include <vector>

namespace toptrace::testing {

struct SyntheticTop {
  double precession = 0.9;     // Ω_p, rad/s
  double theta0 = 0.55;        // mean nutation angle, rad
  double nutation = 0.18;      // Δθ, rad
  double nutation_rate = 7.0;  // ω_n, rad/s
  double spin = 3.0;           // ω_s, rad/s

  double phi(double t) const { return precession * t; }
  double theta(double t) const { return theta0 + nutation * std::sin(nutation_rate * t); }
  double psi(double t) const { return spin * t; }

  glm::dmat3 rotation(double t) const {
    const double f = phi(t), q = theta(t), p = psi(t);
    const glm::dmat3 rz_phi(std::cos(f), std::sin(f), 0, -std::sin(f), std::cos(f), 0, 0, 0, 1);
    const glm::dmat3 rx(1, 0, 0, 0, std::cos(q), std::sin(q), 0, -std::sin(q), std::cos(q));
    const glm::dmat3 rz_psi(std::cos(p), std::sin(p), 0, -std::sin(p), std::cos(p), 0, 0, 0, 1);
    return rz_phi * rx * rz_psi;
  }
  glm::dvec3 axis(double t) const { return rotation(t)[2]; }

  // n + 1 points evenly in time over [0, t_end], oldest first.
  std::vector<glm::dvec3> trace(double t_end, int n, std::vector<double>* times = nullptr) const {
    std::vector<glm::dvec3> points;
    for (int i = 0; i <= n; ++i) {
      const double t = t_end * i / n;
      points.push_back(axis(t));
      if (times) times->push_back(t);
    }
    return points;
  }
};

}  // namespace toptrace::testing
