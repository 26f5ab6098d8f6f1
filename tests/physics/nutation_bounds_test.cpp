// The circles θ1, θ2: a Lagrange top's cubic in cos θ against the integrated motion's extremes
// (events on the dense output), the closed form θmax (an19), precessions without nutation, and
// the extremes of any other body from a Trajectory against those from the integrator.
#include "physics/nutation_bounds.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "physics/euler_angles.hpp"
#include "physics/invariants.hpp"
#include "physics/run_report.hpp"
#include "physics_test_util.hpp"

namespace toptrace::physics {
namespace {

constexpr double kDeg = 180 / std::numbers::pi;
// The tolerance, 1e-7° = 1.7e-9 rad: the integration at 1e-13 and the event location
// (2^-49 in t) are both far below it.
constexpr double kBoundsTolDeg = 1e-7;

AngleScan integrated(const Model& m, const State& s, double t_end) {
  auto integrator = make_integrator(m, s, {Method::Adaptive, 1e-13});
  return scan_axis_angle(*integrator, m, s, Eigen::Vector3d::UnitZ(), t_end);
}

State euler_start(const Eigen::Vector3d& k, const EulerAngles& e, const EulerRates& r) {
  State s;
  s.R = frame_along_k(k) * rotation_from_euler(e);
  s.omega = omega_from_euler_rates(e, r);
  return s;
}

struct Start {
  const char* name;
  Eigen::Vector3d k;
  EulerAngles e;
  EulerRates r;
};

// Nutating tops, inside the band and at a turning point (the cusps of θ̇0 = φ̇0 = 0), with k
// tilted so R(0) ≠ 1 and the cubic's momenta are not those of the start's frame.
TEST(NutationBounds, LagrangeTopIntegratedExtremesAreTheRootsOfTheCubic) {
  const std::vector<Start> starts = {
      {"inside the band",
       Eigen::Vector3d::UnitZ(),
       {0.3, 0.5, 0.0},
       {0.5, 1.0, 2 * std::numbers::pi * 10}},
      {"cusps",
       Eigen::Vector3d::UnitZ(),
       {0.0, std::numbers::pi / 6, 0.0},
       {0.0, 0.0, 2 * std::numbers::pi * 6}},
      {"tilted k",
       Eigen::Vector3d(0.4, -0.2, 0.89).normalized(),
       {1.0, 1.2, -0.7},
       {-0.8, 2.0, 2 * std::numbers::pi * 5}},
      {"below the horizontal",
       Eigen::Vector3d::UnitZ(),
       {0.0, 2.4, 0.0},
       {0.6, -0.5, 2 * std::numbers::pi * 3}},
  };
  for (const Start& st : starts) {
    SCOPED_TRACE(st.name);
    const Model m = testing::cone_model(st.k);
    const State s = euler_start(st.k, st.e, st.r);
    const std::optional<AngleRange> cubic = lagrange_nutation_bounds(m, s);
    ASSERT_TRUE(cubic.has_value());
    const AngleScan scan = integrated(m, s, 4.0);  // several nutation periods
    EXPECT_LT(cubic->min, cubic->max - 1e-3);
    EXPECT_NEAR(scan.range.min * kDeg, cubic->min * kDeg, kBoundsTolDeg);
    EXPECT_NEAR(scan.range.max * kDeg, cubic->max * kDeg, kBoundsTolDeg);
    ASSERT_TRUE(scan.first_maximum.has_value());
    EXPECT_NEAR(scan.first_maximum->theta * kDeg, cubic->max * kDeg, kBoundsTolDeg);
    // The Trajectory of the pictures sees the same circles.
    const Trajectory traj(m, s, {Method::Adaptive, 1e-13}, 4.0);
    const AngleRange drawn = axis_angle_range(traj, Eigen::Vector3d::UnitZ());
    EXPECT_NEAR(drawn.min * kDeg, cubic->min * kDeg, 1e-6);
    EXPECT_NEAR(drawn.max * kDeg, cubic->max * kDeg, 1e-6);
    EXPECT_TRUE(nutation_bounds(traj, Eigen::Vector3d::UnitZ()).from_cubic);
  }
}

// The awakened top starts at the vertical (θ1 = 0) and reaches θmax of (an19).
TEST(NutationBounds, AwakenedTopReachesTheClosedFormThetaMax) {
  const Model m = testing::cone_model();
  for (int n : {1, 10, 20, 26}) {
    SCOPED_TRACE(n);
    const AwakenedTop top{lagrange_params(m), 0.2, 2 * std::numbers::pi * n};
    const AngleRange cubic = *lagrange_nutation_bounds(m, top.initial());
    EXPECT_EQ(cubic.min, 0.0);
    EXPECT_NEAR(cubic.max * kDeg, top.theta_max() * kDeg, 1e-9);
    const AngleScan scan = integrated(m, top.initial(), top.time_to_theta_max() + 0.5);
    EXPECT_NEAR(scan.range.max * kDeg, cubic.max * kDeg, kBoundsTolDeg);
    EXPECT_NEAR(scan.first_maximum->t, top.time_to_theta_max(), 1e-8);
  }
}

// Precessions without nutation: both circles are one.
TEST(NutationBounds, PrecessionsWithoutNutationHaveOneCircle) {
  const Model sleeping_model = testing::cone_model();
  const AngleRange asleep = *lagrange_nutation_bounds(sleeping_model, SleepingTop{30}.initial());
  EXPECT_EQ(asleep.min, 0.0);
  EXPECT_EQ(asleep.max, 0.0);
  const Model h = testing::cone_model(Eigen::Vector3d::UnitY());
  const HorizontalTop horizontal{lagrange_params(h), 2 * std::numbers::pi * 20};
  const AngleRange flat = *lagrange_nutation_bounds(h, horizontal.initial());
  EXPECT_NEAR(flat.min * kDeg, 90.0, 1e-6);
  EXPECT_NEAR(flat.max * kDeg, 90.0, 1e-6);
  const double beta = 30 * std::numbers::pi / 180;
  const Model im = testing::cone_model(Eigen::Vector3d(0, std::sin(beta), std::cos(beta)));
  const InclinedTop inclined{lagrange_params(im), std::sin(beta), std::cos(beta), 3.0};
  const AngleRange cone = *lagrange_nutation_bounds(im, inclined.initial());
  EXPECT_NEAR(cone.min * kDeg, 30.0, 1e-6);
  EXPECT_NEAR(cone.max * kDeg, 30.0, 1e-6);
}

// Any other body has no cubic: its circles are the extremes of the integrated motion, the same
// from the Trajectory a picture is drawn from as from the integrator's own dense output.
TEST(NutationBounds, OtherBodiesUseTheIntegratedExtremes) {
  BodyDef body;
  body.inertia << 2.0e-3, 1.0e-4, -5.0e-5, 1.0e-4, 3.0e-3, 2.0e-4, -5.0e-5, 2.0e-4, 1.6e-3;
  body.mass = 0.2;
  body.com = Eigen::Vector3d(0.01, -0.02, 0.05);
  const Model m = make_model(body, Gravity{});
  EXPECT_FALSE(omega3_conserved(m));
  State s;
  s.omega = Eigen::Vector3d(1.5, -0.8, 25.0);
  EXPECT_FALSE(lagrange_nutation_bounds(m, s).has_value());
  const Eigen::Vector3d z0 = m.z0;
  auto integrator = make_integrator(m, s, {Method::Adaptive, 1e-13});
  const AngleScan scan = scan_axis_angle(*integrator, m, s, z0, 2.0);
  const Trajectory traj(m, s, {Method::Adaptive, 1e-13}, 2.0);
  const NutationBounds b = nutation_bounds(traj, z0);
  EXPECT_FALSE(b.from_cubic);
  EXPECT_NEAR(b.range.min * kDeg, scan.range.min * kDeg, 1e-6);
  EXPECT_NEAR(b.range.max * kDeg, scan.range.max * kDeg, 1e-6);
  EXPECT_GT(scan.range.max - scan.range.min, 0.05);  // it does nutate
  // The dense samples of a fine grid never leave the range, and come within 1e-4 rad of both.
  double lo = 10, hi = -10;
  for (double t = 0; t <= 2.0; t += 1e-4) {
    const State x = traj.at(t);
    const double theta = std::acos(std::clamp((x.R * z0).dot(m.k), -1.0, 1.0));
    EXPECT_GE(theta, b.range.min - 1e-9);
    EXPECT_LE(theta, b.range.max + 1e-9);
    lo = std::min(lo, theta);
    hi = std::max(hi, theta);
  }
  EXPECT_NEAR(lo, b.range.min, 1e-4);
  EXPECT_NEAR(hi, b.range.max, 1e-4);
}

// Ω3 is an integral exactly where the body is symmetric about R3 with its centre of mass on the
// R3 line (or no torque); the drift says so.
TEST(NutationBounds, Omega3IsConservedOnlyForBodiesSymmetricAboutR3) {
  EXPECT_TRUE(omega3_conserved(testing::cone_model()));
  BodyDef hanging = cone_body(0.1, 0.12, 0.06);
  hanging.com = Eigen::Vector3d(0, 0, -0.09);
  EXPECT_TRUE(omega3_conserved(make_model(hanging, Gravity{})));
  BodyDef off = cone_body(0.1, 0.12, 0.06);
  off.com = Eigen::Vector3d(0.01, 0, 0.09);
  EXPECT_FALSE(omega3_conserved(make_model(off, Gravity{})));
  EXPECT_TRUE(omega3_conserved(make_model(off, Gravity{0.0, Eigen::Vector3d::UnitZ()})));
  BodyDef asym = cone_body(0.1, 0.12, 0.06);
  asym.inertia(0, 0) *= 1.3;
  EXPECT_FALSE(omega3_conserved(make_model(asym, Gravity{})));
  State s;
  s.omega = Eigen::Vector3d(1, 2, 30);
  EXPECT_FALSE(InvariantTracker(make_model(asym, Gravity{}), s).drift().omega3_invariant);
  EXPECT_TRUE(InvariantTracker(testing::cone_model(), s).drift().omega3_invariant);
}

// A sweep's θ range is the dense output's: for the n = 10 top the largest sample at dt = 0.01 s
// falls short of θmax, the report's maximum does not.
TEST(NutationBounds, RunReportRangeComesFromEventsNotSamples) {
  const Model m = testing::cone_model();
  const AwakenedTop top{lagrange_params(m), 0.2, 2 * std::numbers::pi * 10};
  const RunReport r = report_run(m, top.initial(), {Method::Adaptive, 1e-12}, 3.0, 0.01);
  EXPECT_NEAR(r.theta_max * kDeg, top.theta_max() * kDeg, kBoundsTolDeg);
  EXPECT_EQ(r.theta_min, 0.0);
  ASSERT_TRUE(r.first_maximum.has_value());
  EXPECT_LE(r.first_maximum->theta, r.theta_max);
  EXPECT_NEAR(r.first_maximum->t, top.time_to_theta_max(), 1e-8);
  double sampled = 0;
  auto integrator = make_integrator(m, top.initial(), {Method::Adaptive, 1e-12});
  std::vector<double> times;
  for (int i = 0; i <= 300; ++i) times.push_back(0.01 * i);
  for (const State& s : sample_at(*integrator, times))
    sampled = std::max(sampled, std::acos(std::clamp(s.R(2, 2), -1.0, 1.0)));
  EXPECT_GT(r.theta_max - sampled, 1e-4);  // what the samples alone missed
}

}  // namespace
}  // namespace toptrace::physics
