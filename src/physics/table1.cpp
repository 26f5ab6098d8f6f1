#include "physics/table1.hpp"

#include <array>
#include <cmath>
#include <functional>
#include <future>

#include "physics/closed_forms.hpp"
#include "physics/sampling.hpp"
#include "util/angles.hpp"

namespace toptrace::physics {
namespace {

struct Printed {
  int n;
  double theta_max_deg;
  int theta_decimals;
  double phi_dot0;
  int phi_dot0_decimals;
  double phi_dot_max;
  int phi_dot_max_decimals;
};

// Table 1 of the paper as printed ("0,0625" → 0.0625 with 4 decimals; "1, 95" → 1.95).
constexpr std::array<Printed, 8> kPrinted{{
    {1, 175, 0, 0.0625, 4, 39, 0},
    {10, 131, 0, 0.625, 3, 3.9, 1},
    {13, 117, 0, 0.8, 1, 3.0, 1},
    {16, 103, 0, 1, 0, 2.44, 2},
    {20, 74, 0, 1.25, 2, 1.95, 2},
    {23, 46, 0, 1.43, 2, 1.7, 1},
    {25, 11, 0, 1.56, 2, 1.58, 2},
    {26, 4, 0, 1.62, 2, 1.62, 2},
}};

Table1Entry entry(double closed, double integrated, double printed, int decimals) {
  Table1Entry e{closed, integrated, printed, decimals, false};
  e.flagged = std::abs(printed - closed) > 0.5 * std::pow(10.0, -decimals) * (1 + 1e-9);
  return e;
}

// φ̇0 from the integrated motion: the limit t → 0+ of the azimuth rate φ̇(t) of R3 about k
// (precession_rate, which is singular at t = 0 itself), read off the dense output at h, h/2, h/4
// and Richardson-extrapolated twice in t² (φ̇(t) is even in t: cos θ(t) is). At h = 0.04 s,
// θ ≈ 0.008 rad: the t⁶ remainder is ≈ 1e-12 relative, the integration error ≈ 1e-10.
double integrated_phi_dot0(const Model& model, const State& initial,
                           const IntegratorOptions& options) {
  constexpr double kH = 0.04;  // s
  auto integrator = make_integrator(model, initial, options);
  const std::array<double, 3> times = {kH / 4, kH / 2, kH};
  const std::vector<State> s = sample_at(*integrator, times);
  const double f4 = precession_rate(model, s[0]), f2 = precession_rate(model, s[1]),
               f1 = precession_rate(model, s[2]);
  const double r2 = (4 * f4 - f2) / 3, r1 = (4 * f2 - f1) / 3;  // t² removed
  return (16 * r2 - r1) / 15;                                   // t⁴ removed
}

}  // namespace

namespace {

// One row: the closed forms and the integration to the row's first nutation maximum.
Table1Row compute_row(const Model& model, const Table1Setup& setup, const Printed& printed) {
  const LagrangeParams p = lagrange_params(model);
  const AwakenedTop top{p, setup.theta_dot0, kRadPerRev * printed.n};
  const State initial = top.initial();
  const double theta_max = top.theta_max();
  const double t_closed = top.time_to_theta_max();

  // Integrate to the first maximum of the angle between R3 and k: d/dt (R3, k) rises through 0.
  auto integrator = make_integrator(model, initial, setup.integrator);
  const auto event = find_first_rising(
      *integrator, [&](const State& s) { return axis_height_rate(model, s); }, 4 * t_closed + 1);
  double theta_int = NAN, phi_dot_int = NAN, t_int = NAN;
  if (event) {
    theta_int = nutation_angle(model, event->state);
    phi_dot_int = precession_rate(model, event->state);
    t_int = event->t;
  }

  Table1Row row;
  row.n = printed.n;
  row.theta_max_deg = entry(theta_max * kDegPerRad, theta_int * kDegPerRad, printed.theta_max_deg,
                            printed.theta_decimals);
  row.phi_dot0_rev_s = entry(top.phi_dot0() * kRevPerRad,
                             integrated_phi_dot0(model, initial, setup.integrator) * kRevPerRad,
                             printed.phi_dot0, printed.phi_dot0_decimals);
  row.phi_dot_at_theta_max_rev_s =
      entry(top.phi_dot(theta_max) * kRevPerRad, phi_dot_int * kRevPerRad, printed.phi_dot_max,
            printed.phi_dot_max_decimals);
  row.t_max_closed_form = t_closed;
  row.t_max_integrated = t_int;
  return row;
}

}  // namespace

std::vector<Table1Row> compute_table1(const Table1Setup& setup) {
  const Model model = make_model(cone_body(setup.mass, setup.height, setup.radius),
                                 Gravity{setup.a, Eigen::Vector3d::UnitZ()});
  // The rows are independent: each on a thread of its own, so `toptrace table1` takes the time
  // of the slowest rows rather than of all eight (the results do not depend on the threads).
  std::vector<std::future<Table1Row>> rows_ahead;
  for (const Printed& printed : kPrinted)
    rows_ahead.push_back(std::async(std::launch::async, compute_row, std::cref(model),
                                    std::cref(setup), std::cref(printed)));
  std::vector<Table1Row> rows;
  for (std::future<Table1Row>& row : rows_ahead) rows.push_back(row.get());
  return rows;
}

}  // namespace toptrace::physics
