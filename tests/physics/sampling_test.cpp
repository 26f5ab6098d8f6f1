// Dense output: samples at exact times, events, and the fine trajectory used by pictures.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <numbers>

#include "physics_test_util.hpp"

namespace toptrace::physics {
namespace {}

TEST(Sampling, SamplesAtExactTimesFromDenseOutput) {
  const Model m = testing::cone_model(Eigen::Vector3d::UnitY());
  const HorizontalTop top{lagrange_params(m), 2 * std::numbers::pi * 10};
  for (Method method : {Method::Adaptive, Method::Dopri5}) {
    auto integrator = make_integrator(m, top.initial(), {method, 1e-12});
    const std::vector<double> times{0.0, 0.0123, 0.5, 0.5, 1.777, 2.0};
    const auto states = sample_at(*integrator, times);
    ASSERT_EQ(states.size(), times.size());
    for (std::size_t i = 0; i < times.size(); ++i)
      EXPECT_LT((states[i].R - top.R(times[i])).cwiseAbs().maxCoeff(), 2e-9)
          << method_name(method) << " t=" << times[i];
  }
}

TEST(Sampling, RefusesDecreasingTimes) {
  const Model m = testing::cone_model();
  auto integrator = make_integrator(m, SleepingTop{10}.initial(), {});
  const std::vector<double> times{0.5, 0.2};
  EXPECT_THROW(sample_at(*integrator, times), std::invalid_argument);
}

TEST(Sampling, TrajectoryInterpolatesBetweenSamplesToIntegrationAccuracy) {
  const Model m = testing::cone_model(Eigen::Vector3d::UnitY());
  const HorizontalTop top{lagrange_params(m), 2 * std::numbers::pi * 20};
  const Trajectory traj(m, top.initial(), {Method::Adaptive, 1e-12}, 2.0);
  EXPECT_GT(traj.times().size(), 100u);
  double err = 0;
  for (double t = 0; t <= 2.0; t += 0.0013)
    err = std::max(err, (traj.at(t).R - top.R(t)).cwiseAbs().maxCoeff());
  EXPECT_LT(err, 1e-8);
  const State end = traj.at(5.0);  // clamped
  EXPECT_LT((end.R - top.R(2.0)).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(Sampling, FirstRisingEventFindsTheNutationMaximum) {
  const Model m = testing::cone_model();
  const AwakenedTop top{lagrange_params(m), 0.2, 2 * std::numbers::pi * 16};
  auto integrator = make_integrator(m, top.initial(), {Method::Adaptive, 1e-12});
  const auto ev = find_first_rising(
      *integrator, [&](const State& s) { return axis_height_rate(m, s); }, 10.0);
  ASSERT_TRUE(ev.has_value());
  EXPECT_NEAR(ev->t, top.time_to_theta_max(), 1e-8);
  EXPECT_NEAR(std::acos(ev->state.R(2, 2)), top.theta_max(), 1e-9);
  auto none = make_integrator(m, top.initial(), {Method::Adaptive, 1e-12});
  EXPECT_FALSE(find_first_rising(
                   *none, [&](const State& s) { return axis_height_rate(m, s); }, 0.1)
                   .has_value());
}

// The bounds memory is sized by hold over real motions: the fastest |Ω| and |Ω × a| seen on a
// fine trajectory stay below them, and the trajectory takes no more samples than bounded.
static void expect_bounds_hold(const Model& m, const State& initial, double duration,
                               const Eigen::Vector3d& axis, double within, const char* what) {
  const SpeedBound bound = speed_bound(m, initial, axis);
  const Trajectory traj(m, initial, {Method::Adaptive, 1e-11}, duration);
  double omega = 0, axis_speed = 0;
  for (const State& s : traj.states()) {
    omega = std::max(omega, s.omega.norm());
    axis_speed = std::max(axis_speed, s.omega.cross(axis).norm());
  }
  EXPECT_LE(omega, bound.omega) << what;
  EXPECT_LE(axis_speed, bound.axis) << what;
  EXPECT_LE(static_cast<double>(traj.times().size()),
            trajectory_samples_bound(m, initial, duration))
      << what;
  // Not a useless bound: within `within` of what the motion reaches.
  EXPECT_GT(omega * within, bound.omega) << what;
}

TEST(Sampling, SpeedBoundsHoldForTheLagrangeTop) {
  const Model m = testing::cone_model();
  // A fast top's axis nutates slowly: its bound is far below |Ω| (ω3 is constant).
  const AwakenedTop fast{lagrange_params(m), 0.3, 2 * std::numbers::pi * 20};
  expect_bounds_hold(m, fast.initial(), 2.0, Eigen::Vector3d::UnitZ(), 1.05, "fast top");
  EXPECT_LT(speed_bound(m, fast.initial(), Eigen::Vector3d::UnitZ()).axis,
            0.2 * speed_bound(m, fast.initial(), Eigen::Vector3d::UnitZ()).omega);
  const AwakenedTop slow{lagrange_params(m), 0.8, 2 * std::numbers::pi * 1.5};
  expect_bounds_hold(m, slow.initial(), 3.0, Eigen::Vector3d::UnitZ(), 2.0, "slow top");
}

TEST(Sampling, SpeedBoundsHoldForAnAsymmetricBodyOffItsAxis) {
  BodyDef body;
  body.inertia = Eigen::Vector3d(0.8, 1.3, 2.1).asDiagonal();
  body.inertia(0, 1) = body.inertia(1, 0) = 0.1;
  body.mass = 2.0;
  body.com = Eigen::Vector3d(0.2, -0.1, 0.5);
  const Model m = make_model(body, Gravity{});
  State initial;
  initial.omega = Eigen::Vector3d(3.0, -1.0, 5.0);
  expect_bounds_hold(m, initial, 4.0, Eigen::Vector3d(0.3, 0.1, 0.9).normalized(), 2.0,
                     "asymmetric");
}

}  // namespace toptrace::physics
