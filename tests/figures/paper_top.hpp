#pragma once
// The paper's numbers for the tests, computed here from the cone of (an17) and the formulas as
// printed, independently of src/physics: what the figure set's data must agree with.
#include <cmath>
#include <numbers>

namespace toptrace::figures::testing {

struct Cone {  // (an17): mass μ, height h, radius r, fixed point at the vertex; g = a
  double mass = 0.1, height = 0.12, radius = 0.06, a = 9.8;
  double I2() const { return 0.6 * mass * (radius * radius / 4 + height * height); }
  double I3() const { return 0.3 * mass * radius * radius; }
  double b() const { return a * mass * 0.75 * height; }  // (hb1) with L = 3h/4
};

struct Awakened {  // (an10), (an14), (an15), (an18) for ψ̇0 = 2πn and θ̇0
  Cone cone;
  double n = 10, theta_dot0 = 0.2;
  double m_psi() const {
    const double I2 = cone.I2(), I3 = cone.I3();
    return 2 * I2 * I3 / (2 * I2 - I3) * 2 * std::numbers::pi * n;
  }
  double gamma() const { return m_psi() * m_psi() / cone.I2(); }
  double energy() const { return 0.5 * (cone.I2() * theta_dot0 * theta_dot0 + gamma()) + cone.b(); }
  double U(double theta) const {
    return gamma() / (1 + std::cos(theta)) + cone.b() * std::cos(theta);
  }
  // θmax: the root of U(θ) = E past the least U (bisection), rad.
  double theta_max() const {
    double lo = least_theta(), hi = std::numbers::pi - 1e-12;
    if (U(lo) >= energy()) return lo;
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (U(mid) < energy() ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }
  // Where U is least: dU/dθ = sinθ (γ/(1 + cosθ)² − b) = 0.
  double least_theta() const {
    const double c = -1 + std::sqrt(gamma() / cone.b());
    return c < 1 ? std::acos(c) : 0.0;
  }
};

}  // namespace toptrace::figures::testing
