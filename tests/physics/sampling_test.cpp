// Dense output: samples at exact times, events, and the fine trajectory used by pictures.
#include <gtest/gtest.h>

#include <numbers>

#include "physics_test_util.hpp"

namespace toptrace::physics {
namespace {
constexpr double kPi = std::numbers::pi;
}

TEST(Sampling, SamplesAtExactTimesFromDenseOutput) {
  const Model m = testing::cone_model(Eigen::Vector3d::UnitY());
  const HorizontalTop top{lagrange_params(m), 2 * kPi * 10};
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
  const HorizontalTop top{lagrange_params(m), 2 * kPi * 20};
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
  const AwakenedTop top{lagrange_params(m), 0.2, 2 * kPi * 16};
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

}  // namespace toptrace::physics
