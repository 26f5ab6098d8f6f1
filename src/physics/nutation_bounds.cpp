#include "physics/nutation_bounds.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "physics/crossing.hpp"
#include "physics/invariants.hpp"
#include "physics/observable_events.hpp"
#include "physics/observables.hpp"
#include "physics/sampling.hpp"

namespace toptrace::physics {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// f(u) = u̇² of lagrange_nutation_bounds, and the scales its round-off is measured against.
struct NutationCubic {
  double I2 = 0, E = 0, b = 0, m_phi = 0, m_psi = 0;  // E' and b' of the header
  double operator()(double u) const {
    const double p = (m_phi - m_psi * u) / I2;
    return 2 / I2 * (E - b * u) * (1 - u * u) - p * p;
  }
  // f'(u) = a2 u² + a1 u + a0.
  double a2() const { return 6 * b / I2; }
  double a1() const { return -4 * E / I2 - 2 * m_psi * m_psi / (I2 * I2); }
  double a0() const { return -2 * b / I2 + 2 * m_psi * m_phi / (I2 * I2); }
  double derivative(double u) const { return (a2() * u + a1()) * u + a0(); }
  double scale() const {  // of f and f' on [−1, 1]
    const double p = (std::abs(m_phi) + std::abs(m_psi)) / I2;
    return 2 / I2 * (std::abs(E) + std::abs(b)) + p * p;
  }
};

// The critical points of f (roots of f'), ascending; none, one or two.
std::vector<double> critical_points(const NutationCubic& f) {
  const double a = f.a2(), b = f.a1(), c = f.a0();
  std::vector<double> out;
  if (std::abs(a) <= 1e-14 * f.scale()) {  // b' = 0: f is quadratic, f' linear
    if (b != 0) out.push_back(-c / b);
    return out;
  }
  const double disc = b * b - 4 * a * c;
  if (disc < 0) return out;
  const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));  // no cancellation
  out = {q / a, q != 0 ? c / q : -b / (2 * a)};
  std::sort(out.begin(), out.end());
  return out;
}

// A root of f in [lo, hi], where f(lo) and f(hi) differ in sign (or one is 0).
double root_in(const NutationCubic& f, double lo, double hi) {
  return locate_crossing([&](double u) { return f(u); }, lo, hi, f(lo), f(hi));
}

// The root of f next to u0 on the side `dir` (−1: below, +1: above), where f > 0 between u0 and
// it, and f(±1) ≤ 0 closes the bracket. `start` is a point of that side with f(start) > 0.
double next_root(const NutationCubic& f, double start, int dir) {
  const double end = dir < 0 ? -1.0 : 1.0;
  if (f(end) >= 0) return end;
  return dir < 0 ? root_in(f, end, start) : root_in(f, start, end);
}

}  // namespace

std::optional<AngleRange> lagrange_nutation_bounds(const Model& model, const State& initial) {
  if (!omega3_conserved(model)) return std::nullopt;
  const Eigen::Vector3d& w = initial.omega;
  NutationCubic f;
  f.I2 = model.inertia(0, 0);
  f.b = model.b == 0 ? 0.0 : model.b * model.z0.z();  // z(0) = ±e3: the potential is b' u
  const double u0 = std::clamp(initial.R.col(2).dot(model.k), -1.0, 1.0);
  f.E = 0.5 * f.I2 * (w.x() * w.x() + w.y() * w.y()) + f.b * u0;  // E', no cancellation
  f.m_psi = model.inertia(2, 2) * w.z();
  f.m_phi = (initial.R.transpose() * model.k).dot(model.inertia * w);  // (k, m) (hb13)

  // f(u0) = u̇0² ≥ 0 up to round-off. Where it is 0, u0 is a turning point, and the motion goes
  // the way f rises (a double root: it stays, a precession without nutation).
  const double tol = 64 * kEps * f.scale();
  double u1 = u0, u2 = u0;
  if (f(u0) > tol) {
    u1 = next_root(f, u0, -1);
    u2 = next_root(f, u0, +1);
  } else if (const double d = f.derivative(u0); std::abs(d) > tol) {
    const int dir = d > 0 ? +1 : -1;
    // f's largest value on that side is at its critical point there (f(±1) ≤ 0).
    double peak = dir > 0 ? 1.0 : -1.0;
    for (const double c : critical_points(f))
      if (dir > 0 ? (c > u0 && c < peak) : (c < u0 && c > peak)) peak = c;
    const double reached = f(peak) > 0 ? next_root(f, peak, dir) : peak;
    (dir > 0 ? u2 : u1) = reached;
  }
  return AngleRange{std::acos(u2), std::acos(u1)};
}

AngleScan scan_axis_angle(Integrator& integrator, const Model& model, const State& initial,
                          const Eigen::Vector3d& axis, double t_end) {
  // The summaries' own code (observable_events.hpp): θ at both ends and at every turning point.
  const RunSummaries s = summarize_run(integrator, model, initial, t_end, axis);
  AngleScan scan;
  scan.range = {s.theta_min, s.theta_max};
  if (s.first_maximum)
    scan.first_maximum = AngleScan::Maximum{s.first_maximum->t, s.first_maximum->theta};
  return scan;
}

AngleRange axis_angle_range(const Trajectory& trajectory, const Eigen::Vector3d& axis) {
  const Model& model = trajectory.model();
  const std::vector<double>& times = trajectory.times();
  const std::vector<State>& states = trajectory.states();
  AngleRange range;
  range.min = range.max = nutation_angle(model, states.front(), axis);
  const auto include = [&](double theta) {
    range.min = std::min(range.min, theta);
    range.max = std::max(range.max, theta);
  };
  // The samples are ≤ 0.02 rad of rotation apart: two turning points never share an interval.
  double g_prev = axis_height_rate(model, states.front(), axis);
  for (std::size_t i = 1; i < times.size(); ++i) {
    const double g = axis_height_rate(model, states[i], axis);
    if ((g_prev < 0 && g >= 0) || (g_prev > 0 && g <= 0)) {
      // On the interpolant, whose values at the samples differ from the samples' by round-off.
      const auto f = [&](double t) { return axis_height_rate(model, trajectory.at(t), axis); };
      const double f_lo = f(times[i - 1]), f_hi = f(times[i]);
      const double t = (f_lo < 0) != (f_hi < 0) || f_lo == 0 || f_hi == 0
                           ? locate_crossing(f, times[i - 1], times[i], f_lo, f_hi)
                           : (std::abs(f_lo) < std::abs(f_hi) ? times[i - 1] : times[i]);
      include(nutation_angle(model, trajectory.at(t), axis));
    }
    g_prev = g;
  }
  include(nutation_angle(model, states.back(), axis));
  return range;
}

NutationBounds nutation_bounds(const Trajectory& trajectory, const Eigen::Vector3d& axis) {
  if ((axis - Eigen::Vector3d::UnitZ()).norm() <= 1e-12)
    if (const auto cubic =
            lagrange_nutation_bounds(trajectory.model(), trajectory.states().front()))
      return {*cubic, true};
  return {axis_angle_range(trajectory, axis), false};
}

}  // namespace toptrace::physics
