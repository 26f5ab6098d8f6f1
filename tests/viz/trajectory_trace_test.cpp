// trace_points: the trace of R3 from a real physics::Trajectory, sampled by angle.
#include "viz/trajectory_trace.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "physics/body.hpp"
#include "physics/sampling.hpp"
#include "viz/build_frame.hpp"

namespace toptrace::viz {
namespace {

physics::Trajectory nutating_top(double duration) {
  const physics::Model model = physics::make_model(physics::cone_body(1.0, 0.1, 0.03), {});
  physics::State s;
  const double tilt = 0.5;  // rad about e1
  s.R << 1, 0, 0, 0, std::cos(tilt), -std::sin(tilt), 0, std::sin(tilt), std::cos(tilt);
  s.omega << 2.0, 0.0, 60.0;  // a sideways kick on a fast spin: precession with nutation
  return physics::Trajectory(model, s, physics::IntegratorOptions{}, duration);
}

TEST(TracePoints, StepsAreAtMostTheAngleAndPointsAreOnTheTrajectory) {
  const physics::Trajectory trajectory = nutating_top(2.0);
  const TracePoints trace = trace_points(trajectory, 0.3, 1.7, 0.5);
  ASSERT_GT(trace.points.size(), 10u);
  ASSERT_EQ(trace.points.size(), trace.times.size());
  EXPECT_DOUBLE_EQ(trace.times.front(), 0.3);
  EXPECT_DOUBLE_EQ(trace.times.back(), 1.7);
  double total = 0.0;
  for (std::size_t i = 0; i < trace.points.size(); ++i) {
    const auto& s = trajectory.at(trace.times[i]);
    const glm::dvec3 axis(s.R(0, 2), s.R(1, 2), s.R(2, 2));
    ASSERT_NEAR(glm::length(trace.points[i] - axis), 0.0, 1e-12) << i;
    if (i == 0) continue;
    ASSERT_GT(trace.times[i], trace.times[i - 1]);
    const double step =
        std::acos(std::clamp(glm::dot(trace.points[i], trace.points[i - 1]), -1.0, 1.0));
    ASSERT_LE(glm::degrees(step), 0.5 + 1e-9) << "step " << i;
    total += step;
  }
  // Not wastefully dense either: on average more than half the allowed step.
  EXPECT_GT(glm::degrees(total) / static_cast<double>(trace.points.size() - 1), 0.25);
}

TEST(BuildFrame, FromStateTakesRAndK) {
  const physics::Trajectory trajectory = nutating_top(0.2);
  const physics::State s = trajectory.at(0.2);
  const options::ViewOptions o;
  const FrameScene f = build_frame(s, glm::dvec3(0.6, 0.0, 0.8), {}, o);
  ASSERT_GE(f.arrows.size(), 4u);
  const glm::dvec3 k = f.arrows[3].vector / o.geometry.k_length;  // e1, e2, e3, then k
  EXPECT_NEAR(glm::length(k - glm::dvec3(0.6, 0.0, 0.8)), 0.0, 1e-12);
  const glm::dmat3 R = rotation_of(s);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) EXPECT_DOUBLE_EQ(R[c][r], s.R(r, c));
}

TEST(TracePoints, ClampsToTheTrajectoryAndEmptyForAReversedRange) {
  const physics::Trajectory trajectory = nutating_top(0.5);
  const TracePoints all = trace_points(trajectory, -1.0, 9.0);
  EXPECT_DOUBLE_EQ(all.times.front(), 0.0);
  EXPECT_DOUBLE_EQ(all.times.back(), 0.5);
  EXPECT_TRUE(trace_points(trajectory, 0.4, 0.2).points.empty());
  // A part ends exactly at its end time, as an animation frame's trace does.
  const TracePoints half = trace_points(trajectory, 0.0, 0.25);
  EXPECT_DOUBLE_EQ(half.times.back(), 0.25);
  EXPECT_LT(half.points.size(), all.points.size());
}

}  // namespace
}  // namespace toptrace::viz
