#pragma once
// The two circles about k between which a body axis moves: θ1 ≤ θ(t) ≤ θ2, θ the angle between
// A = R a and k. For a Lagrange top's R3 they are the roots of the cubic that energy and the two
// conserved momenta give for u = cos θ; for any other body or axis, the extremes of the
// integrated motion, located as events on the dense output (turning points, d/dt (A, k) = 0).
#include <optional>

#include "physics/integrator.hpp"

namespace toptrace::physics {

class Trajectory;

struct AngleRange {
  double min = 0;  // rad, in [0, π]
  double max = 0;  // rad
};

// For a body with Ω3 conserved and the centre of mass on the R3 line (omega3_conserved), with
// u = cos θ = (R3, k), m_ψ = I3 Ω3 and m_φ = (k, m) (hb13):
//   u̇² = f(u) = (2/I2) (E' − b' u)(1 − u²) − (m_φ − m_ψ u)² / I2²,
// E' = E − m_ψ²/(2 I3) = ½ I2 (Ω1² + Ω2²) + b' u0 and b' = b (z(0), e3). f(±1) ≤ 0 ≤ f(u0):
// the motion stays between the roots u1 ≤ u0 ≤ u2 in [−1, 1] next to u0, θ1 = acos u2 and
// θ2 = acos u1 (equal for a precession without nutation). Nothing for any other body.
std::optional<AngleRange> lagrange_nutation_bounds(const Model& model, const State& initial);

// The range of the angle between A = R a and k over [t_begin, t_end] of `integrator` as it steps
// on: its value at both ends and at every turning point, each located on the dense output by
// TOMS 748 (the steps are split so that no two turning points fall in one piece: pieces of at
// most 0.5 / |Ω|max, speed_bound). `first_maximum` gets the first interior maximum, if any.
struct AngleScan {
  AngleRange range;
  struct Maximum {
    double t = 0;      // s
    double theta = 0;  // rad
  };
  std::optional<Maximum> first_maximum;
};
AngleScan scan_axis_angle(Integrator& integrator, const Model& model, const State& initial,
                          const Eigen::Vector3d& axis, double t_end);

// The same on a Trajectory's interpolant, over its whole duration (what its pictures show).
AngleRange axis_angle_range(const Trajectory& trajectory, const Eigen::Vector3d& axis);

// θ1, θ2 of a picture of `trajectory` tracing `axis`: the cubic's roots where they apply (R3 of
// a body with omega3_conserved), else the integrated extremes.
struct NutationBounds {
  AngleRange range;
  bool from_cubic = false;  // true: the roots of f(u); false: the extremes over [0, duration]
};
NutationBounds nutation_bounds(const Trajectory& trajectory, const Eigen::Vector3d& axis);

}  // namespace toptrace::physics
