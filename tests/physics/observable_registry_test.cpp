// The observables by name: the list the issue gives, the Euler angles about k read back from a
// start built by (6.3), their unwrapping over a run, their rates against finite differences, and
// the default columns against the quantities they always were.
#include "physics/observable_registry.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <numbers>
#include <set>
#include <string>

#include "physics/euler_angles.hpp"
#include "physics/integrator.hpp"
#include "physics/invariants.hpp"
#include "physics/observables.hpp"
#include "physics/sampling.hpp"
#include "physics_test_util.hpp"

namespace toptrace::physics {
namespace {

std::vector<std::size_t> columns_of(const std::vector<std::string>& names) {
  std::vector<std::size_t> out;
  for (const std::string& n : names) out.push_back(*find_observable(n));
  return out;
}

const std::vector<std::string> kEuler = {"theta", "phi", "psi", "theta_dot", "phi_dot", "psi_dot"};

TEST(ObservableRegistry, HoldsExactlyTheNamesOfTheIssueWithTheirKinds) {
  std::set<std::string> names;
  for (const ObservableSpec& s : observable_specs()) names.insert(std::string(s.name));
  const std::set<std::string> wanted = {"t",       "theta",   "phi",    "psi",          "theta_dot",
                                        "phi_dot", "psi_dot", "energy", "energy_error", "k_dot_m",
                                        "R11",     "R12",     "R13",    "R21",          "R22",
                                        "R23",     "R31",     "R32",    "R33",          "Omega1",
                                        "Omega2",  "Omega3"};
  EXPECT_EQ(names, wanted);
  EXPECT_EQ(observable_specs().size(), wanted.size());  // no name twice
  EXPECT_EQ(observable_specs()[*find_observable("theta")].kind, ObservableKind::Angle);
  EXPECT_EQ(observable_specs()[*find_observable("phi_dot")].kind, ObservableKind::Rate);
  EXPECT_EQ(observable_specs()[*find_observable("energy")].kind, ObservableKind::Energy);
  EXPECT_EQ(observable_specs()[*find_observable("R23")].kind, ObservableKind::MatrixEntry);
  EXPECT_EQ(si_unit(ObservableKind::Rate), "rad/s");
  EXPECT_FALSE(find_observable("Theta").has_value());
}

// θ, φ, ψ and their rates of a start built by (6.3) come back as given, here with k tilted: the
// angles are those relative to the lab frame along k (frame_along_k), R(0) = Q Rz Rx Rz.
TEST(ObservableRegistry, EulerAnglesAndRatesReadBackAtTheStartAboutATiltedK) {
  const Eigen::Vector3d k = Eigen::Vector3d(0.3, -0.5, 0.81).normalized();
  const Model m = testing::cone_model(k);
  const Eigen::Matrix3d Q = frame_along_k(k);
  EXPECT_LT((Q * Eigen::Vector3d::UnitZ() - k).norm(), 1e-15);
  EXPECT_LT((Q.transpose() * Q - Eigen::Matrix3d::Identity()).norm(), 1e-15);
  EXPECT_NEAR(Q.determinant(), 1.0, 1e-15);
  for (const EulerAngles e :
       {EulerAngles{0.4, 0.7, -2.1}, EulerAngles{-3.0, 2.9, 1.2}, EulerAngles{2.5, 0.05, 0.3}}) {
    const EulerRates r{-1.3, 0.25, 40.0};
    State s;
    s.R = Q * rotation_from_euler(e);
    s.omega = omega_from_euler_rates(e, r);
    ObservableReader reader(m, s, columns_of(kEuler));
    std::vector<double> v;
    reader.read(0, s, v);
    EXPECT_NEAR(v[0], e.theta, 1e-12);
    EXPECT_NEAR(v[1], e.phi, 1e-12);
    EXPECT_NEAR(v[2], e.psi, 1e-12);
    EXPECT_NEAR(v[3], r.theta_dot, 1e-11);
    EXPECT_NEAR(v[4], r.phi_dot, 1e-11);
    EXPECT_NEAR(v[5], r.psi_dot, 1e-11);
  }
}

// At the vertical only φ + ψ is defined: φ is the azimuth R3 leaves in, so the awakened top reads
// θ = φ = ψ = 0, θ̇ = θ̇0 and the pole limits φ̇0 (an10), ψ̇0 at t = 0.
TEST(ObservableRegistry, AtThePoleTheAwakenedTopReadsItsClosedForm) {
  const Model m = testing::cone_model();
  const AwakenedTop top{lagrange_params(m), 0.2, 2 * std::numbers::pi * 10};
  ObservableReader reader(m, top.initial(), columns_of(kEuler));
  std::vector<double> v;
  reader.read(0, top.initial(), v);
  EXPECT_EQ(v[0], 0.0);
  EXPECT_NEAR(v[1], 0.0, 1e-15);
  EXPECT_NEAR(v[2], 0.0, 1e-15);
  EXPECT_NEAR(v[3], 0.2, 1e-15);
  EXPECT_NEAR(v[4], top.phi_dot0(), 1e-12);
  EXPECT_NEAR(v[5], top.psi_dot0, 1e-9);
  // A sleeping top (300 rad/s: stable, (an4)) does not move: along the integrated run φ stays 0,
  // φ̇ = 0 and ψ̇ = Ω3, whatever round-off does to Ω1, Ω2.
  const SleepingTop asleep{300};
  auto integrator = make_integrator(m, asleep.initial(), {Method::Adaptive, 1e-12});
  std::vector<double> times;
  for (int i = 0; i <= 100; ++i) times.push_back(0.01 * i);
  ObservableReader still(m, asleep.initial(), columns_of(kEuler));
  const std::vector<State> states = sample_at(*integrator, times);
  for (std::size_t i = 0; i < states.size(); ++i) {
    still.read(times[i], states[i], v);
    EXPECT_LT(v[0], 1e-9);
    EXPECT_EQ(v[1], 0.0) << times[i];
    EXPECT_EQ(v[4], 0.0) << times[i];
    EXPECT_NEAR(v[5], 300.0, 1e-9);
  }
}

// Over many precession turns and thousands of spin turns, φ and ψ are continuous (each step is
// what the rates say, never off by 2π), θ is the angle between R3 and k, and the rates are the
// derivatives of the angles (central differences over ±10 µs).
TEST(ObservableRegistry, UnwrappedAnglesAreContinuousAndTheRatesAreTheirDerivatives) {
  const Eigen::Vector3d k(0, std::sin(0.35), std::cos(0.35));
  const Model m = testing::cone_model(k);
  State start;
  start.omega =
      Eigen::Vector3d(0, 0, 2 * std::numbers::pi * 8);  // fast spin, let go tilted: many loops
  const IntegratorOptions o{Method::Adaptive, 1e-12};
  auto integrator = make_integrator(m, start, o);
  const double dt = 0.004;  // ψ turns 0.2 rad a sample
  std::vector<double> times;
  for (int i = 0; i <= 2500; ++i) times.push_back(dt * i);
  const std::vector<State> states = sample_at(*integrator, times);
  ObservableReader reader(m, start, columns_of(kEuler));
  std::vector<std::vector<double>> rows(times.size());
  for (std::size_t i = 0; i < times.size(); ++i) reader.read(times[i], states[i], rows[i]);
  for (std::size_t i = 1; i < times.size(); ++i) {
    const auto& a = rows[i - 1];
    const auto& b = rows[i];
    EXPECT_NEAR(b[0], std::acos(states[i].R.col(2).dot(k)), 1e-9);
    // The trapezoid of the rates over one sample is within 0.01 rad of the step: no 2π jumps.
    EXPECT_NEAR(b[1] - a[1], 0.5 * (a[4] + b[4]) * dt, 1e-2) << times[i];
    EXPECT_NEAR(b[2] - a[2], 0.5 * (a[5] + b[5]) * dt, 1e-2) << times[i];
  }
  EXPECT_GT(rows.back()[2] - rows.front()[2],
            2 * std::numbers::pi * 70);  // ψ ran on past ±π many times
  EXPECT_GT(rows.back()[1] - rows.front()[1], 2 * std::numbers::pi);  // φ: more than a turn about k
  // Rates as derivatives: (x(t + h) - x(t - h)) / 2h, whose own error h² x'''/6 is ~1e-6 rad/s.
  const double h = 1e-5;
  for (double t : {0.3, 2.71, 6.5}) {
    auto again = make_integrator(m, start, o);
    const std::vector<double> around{t - h, t, t + h};
    const std::vector<State> s = sample_at(*again, around);
    ObservableReader local(m, start, columns_of(kEuler));
    std::vector<double> lo, mid, hi;
    local.read(t - h, s[0], lo);
    local.read(t, s[1], mid);
    local.read(t + h, s[2], hi);
    for (std::size_t c = 0; c < 3; ++c)
      EXPECT_NEAR((hi[c] - lo[c]) / (2 * h), mid[c + 3], 1e-4 * std::max(1.0, std::abs(mid[c + 3])))
          << "t = " << t << ", column " << c;
  }
}

// The default columns of `simulate` are R, Ω, E and (k, m) as they always were, and
// energy_error is |E − E0|/|E0|.
TEST(ObservableRegistry, DefaultColumnsAreTheStateAndItsInvariants) {
  const Model m = testing::cone_model(Eigen::Vector3d(0.1, 0.2, 0.97).normalized());
  State s0;
  s0.omega = Eigen::Vector3d(0.3, -0.2, 50);
  std::vector<std::string> names;
  std::string header(kDefaultSampleColumns);
  for (std::size_t a = 0, b; a <= header.size(); a = b + 1) {
    b = std::min(header.find(',', a), header.size());
    names.push_back(header.substr(a, b - a));
  }
  names.push_back("energy_error");
  ObservableReader reader(m, s0, columns_of(names));
  const State s = testing::integrate_to(m, s0, {Method::RK4, 0, 1e-3}, 0.5);
  std::vector<double> v;
  reader.read(0, s0, v);
  EXPECT_EQ(v.back(), 0.0);
  reader.read(0.5, s, v);
  ASSERT_EQ(v.size(), 16u);
  EXPECT_EQ(v[0], 0.5);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_EQ(v[static_cast<std::size_t>(1 + 3 * i + j)], s.R(i, j));
  for (int i = 0; i < 3; ++i) EXPECT_EQ(v[static_cast<std::size_t>(10 + i)], s.omega[i]);
  const Invariants inv = invariants(m, s), inv0 = invariants(m, s0);
  EXPECT_EQ(v[13], inv.energy);
  EXPECT_EQ(v[14], inv.k_dot_m);
  EXPECT_EQ(v[15], std::abs(inv.energy - inv0.energy) / std::abs(inv0.energy));
  EXPECT_GT(v[15], 0.0);  // RK4 at 1 ms drifts measurably
}

// Every observable has its symbol in the plot markup and a unit of its kind; the units and their
// factors are the ones users read (deg, rev/s = 1/2π rad/s, deg/s = 180/π rad/s), the labels
// are "symbol (unit)", and the plain form is the Unicode text the HUD and the page draw.
TEST(ObservableRegistry, EveryObservableHasItsSymbolAndUnits) {
  for (const ObservableSpec& s : observable_specs()) {
    EXPECT_FALSE(s.symbol.empty()) << s.name;
    EXPECT_FALSE(unit_choices(s.kind).empty()) << s.name;
    EXPECT_EQ(unit_choices(s.kind).front().name, si_unit(s.kind)) << s.name;  // SI first
    EXPECT_EQ(unit_choices(s.kind).front().per_si, 1.0) << s.name;
  }
  EXPECT_EQ(observable("theta").symbol, "θ");
  EXPECT_EQ(observable("theta_dot").symbol, "\\dot{θ}");
  EXPECT_EQ(observable("phi_dot").symbol, "\\dot{φ}");
  EXPECT_EQ(observable("psi_dot").symbol, "\\dot{ψ}");
  EXPECT_EQ(observable("Omega2").symbol, "Ω_{2}");
  EXPECT_EQ(observable("energy_error").symbol, "|E − E_{0}|/|E_{0}|");
  EXPECT_THROW(observable("Theta"), std::out_of_range);

  EXPECT_EQ(unit_names(ObservableKind::Rate), "\"rad/s\", \"rev/s\", \"deg/s\"");
  EXPECT_EQ(unit_names(ObservableKind::Angle), "\"rad\", \"deg\"");
  EXPECT_DOUBLE_EQ(find_unit(ObservableKind::Rate, "rev/s")->per_si, 1 / (2 * std::numbers::pi));
  EXPECT_DOUBLE_EQ(find_unit(ObservableKind::Rate, "deg/s")->per_si, 180 / std::numbers::pi);
  EXPECT_FALSE(find_unit(ObservableKind::Rate, "rpm").has_value());
  EXPECT_FALSE(find_unit(ObservableKind::Angle, "rev/s").has_value());
  EXPECT_EQ(plotted_unit(ObservableKind::Angle).name, "deg");
  EXPECT_EQ(plotted_unit(ObservableKind::Rate).name, "rad/s");  // figures: SI rates
  EXPECT_EQ(shown_unit(ObservableKind::Rate, kDefaultHudRateUnit).name, "rev/s");
  EXPECT_EQ(shown_unit(ObservableKind::Rate, "deg/s").suffix, " deg/s");
  EXPECT_EQ(shown_unit(ObservableKind::Angle, "deg/s").name, "deg");  // only rates follow it

  EXPECT_EQ(axis_label(observable("theta"), plotted_unit(ObservableKind::Angle)), "θ (deg)");
  EXPECT_EQ(axis_label(observable("phi_dot"), shown_unit(ObservableKind::Rate, "rev/s")),
            "\\dot{φ} (rev/s)");
  EXPECT_EQ(axis_label(observable("energy_error"), plotted_unit(ObservableKind::Dimensionless)),
            "|E − E_{0}|/|E_{0}|");
  EXPECT_EQ(plain_symbol("\\dot{φ}"), "φ\u0307");
  EXPECT_EQ(plain_symbol(observable("energy_error").symbol), "|E − E₀|/|E₀|");
  EXPECT_EQ(plain_symbol("R_{11}"), "R₁₁");
  EXPECT_EQ(plain_symbol("x^2"), "x²");
  EXPECT_EQ(plain_symbol("U_{eff}"), "Ueff");  // no Unicode subscript letters: on the line
  EXPECT_EQ(plain_symbol("\\bf{a}\\_b"), "a_b");
}

// About another body axis a, θ, φ̇, ψ̇ and θ̇ are those of observables.hpp for A = R a (θ̇ against
// a central difference of θ over ±1e-5 s); φ and ψ, R3's Euler angles, are refused there. About
// e3 the reader is the Euler one, whose values match the axis formulas to round-off.
TEST(ObservableRegistry, ReadsTheAngleAndRatesOfATracedAxis) {
  const Model m = testing::cone_model();
  State s0;
  s0.R = Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 0.3, 0).normalized()).toRotationMatrix();
  s0.omega = Eigen::Vector3d(1.1, -0.7, 30);
  const std::vector<std::size_t> cols = columns_of({"theta", "phi_dot", "psi_dot", "theta_dot"});
  const Eigen::Vector3d a = Eigen::Vector3d(1, 0, 0);
  auto integrator = make_integrator(m, s0, {Method::Adaptive, 1e-12, 1e-4});
  const double t = 0.3, h = 1e-5;
  const std::vector<State> st = sample_at(*integrator, std::vector<double>{t - h, t, t + h});
  std::vector<double> v, before, after;
  ObservableReader(m, s0, cols, a).read(t, st[1], v);
  ObservableReader(m, s0, cols, a).read(t - h, st[0], before);
  ObservableReader(m, s0, cols, a).read(t + h, st[2], after);
  EXPECT_DOUBLE_EQ(v[0], nutation_angle(m, st[1], a));
  EXPECT_DOUBLE_EQ(v[1], azimuth_rate(m, st[1], a));
  EXPECT_DOUBLE_EQ(v[2], spin_rate(m, st[1], a));
  EXPECT_NEAR(v[3], (after[0] - before[0]) / (2 * h), 1e-6 * std::max(1.0, std::abs(v[3])));
  EXPECT_THROW(ObservableReader(m, s0, columns_of({"phi"}), a), std::invalid_argument);
  EXPECT_THROW(ObservableReader(m, s0, columns_of({"psi"}), a), std::invalid_argument);
  std::vector<double> r3;
  ObservableReader(m, s0, cols).read(t, st[1], r3);
  EXPECT_NEAR(r3[0], nutation_angle(m, st[1]), 1e-14);
  EXPECT_NEAR(r3[1], azimuth_rate(m, st[1]), 1e-12 * std::abs(r3[1]));
  EXPECT_NEAR(r3[2], spin_rate(m, st[1]), 1e-12 * std::abs(r3[2]));
}

}  // namespace
}  // namespace toptrace::physics
