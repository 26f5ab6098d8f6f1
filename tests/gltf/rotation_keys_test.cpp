// The body's rotation keys against the dense output they are made from: at least 8 keys per
// revolution of the fastest rotation, and glTF's slerp between them within 0.1° of R(t),
// re-measured here on a grid 9× finer than the keys' own checks, with slerp written out as
// the glTF specification defines it (gltf_reading.hpp, not Eigen's).
#include "gltf/rotation_keys.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "gltf_reading.hpp"
#include "physics/sampling.hpp"
#include "scene/scene.hpp"
#include "scene/scene_motion.hpp"

namespace toptrace::gltf {
namespace {

using Quat = Eigen::Quaterniond;
constexpr double kDeg = 180 / std::numbers::pi;

Quat key(const RotationKeys& k, std::size_t i) {
  const auto& q = k.rotations[i];
  return Quat(q[3], q[0], q[1], q[2]);
}

struct Measured {
  double worst_deg = 0;
  double fewest_per_revolution = 1e300;
};

// The slerp of the keys against the trajectory at 64 points inside every key interval.
Measured measure(const RotationKeys& k, const physics::Trajectory& trajectory) {
  Measured m;
  for (std::size_t i = 1; i < k.times.size(); ++i) {
    const double a = k.times[i - 1], b = k.times[i];
    if (k.max_omega > 0)
      m.fewest_per_revolution =
          std::min(m.fewest_per_revolution, 2 * std::numbers::pi / (k.max_omega * (b - a)));
    for (int j = 1; j < 64; ++j) {
      const double s = j / 64.0;
      const Quat q =
          toptrace::testing::spec_slerp(key(k, i - 1).normalized(), key(k, i).normalized(), s);
      m.worst_deg = std::max(
          m.worst_deg, toptrace::testing::rotation_angle_deg(q.normalized().toRotationMatrix(),
                                                             trajectory.at(a + s * (b - a)).R));
    }
  }
  return m;
}

void expect_well_formed(const RotationKeys& k, double duration) {
  ASSERT_GE(k.times.size(), 2u);
  ASSERT_EQ(k.times.size(), k.rotations.size());
  EXPECT_EQ(k.times.front(), 0.0f);
  EXPECT_EQ(k.times.back(), static_cast<float>(duration));
  for (std::size_t i = 0; i < k.times.size(); ++i) {
    EXPECT_NEAR(key(k, i).norm(), 1.0, 1e-6) << i;  // float32 rounding of a unit quaternion
    if (i == 0) continue;
    ASSERT_GT(k.times[i], k.times[i - 1]) << i;
    // Within 45° of turn: the quaternions within 22.5°, never on opposite sides.
    EXPECT_GT(key(k, i).dot(key(k, i - 1)), std::cos(22.5 / kDeg) - 1e-5) << i;
  }
}

physics::Trajectory trajectory_of(const std::string& scene_file, scene::Scene& s) {
  s = scene::load_scene(std::string(TOPTRACE_SOURCE_DIR) + "/scenes/" + scene_file);
  return scene::trajectory_for_pictures(s, scene::animation_span(s));
}

TEST(RotationKeys, SpinAboutAFixedAxisTakesEightKeysPerRevolutionAndNoMore) {
  // The sleeping top turns about k at a constant rate (an4): slerp is exact, so no interval is
  // halved and the keys are the fewest the aliasing rule allows.
  scene::Scene s;
  const physics::Trajectory trajectory = trajectory_of("sleeping.toml", s);
  const double span = scene::animation_span(s);
  const RotationKeys k = rotation_keys(trajectory, span);
  expect_well_formed(k, span);
  const double turns = span * k.max_omega / (2 * std::numbers::pi);
  ASSERT_GT(turns, 1.0);
  EXPECT_GE(static_cast<double>(k.times.size()), 8 * turns + 1);
  EXPECT_LE(static_cast<double>(k.times.size()),
            std::ceil(8 * turns) + 2);  // one to spare: rounding
  const Measured m = measure(k, trajectory);
  EXPECT_GE(m.fewest_per_revolution, 8.0);
  EXPECT_LT(m.worst_deg, 1e-3);  // float32 keys: ~1e-5°
  EXPECT_LT(k.worst_error_deg, 1e-3);
}

class NutatingTop : public ::testing::TestWithParam<const char*> {};

TEST_P(NutatingTop, SlerpStaysWithinATenthOfADegreeOfTheDenseOutput) {
  scene::Scene s;
  const physics::Trajectory trajectory = trajectory_of(GetParam(), s);
  const double span = scene::animation_span(s);
  const RotationKeys k = rotation_keys(trajectory, span);
  expect_well_formed(k, span);
  const Measured m = measure(k, trajectory);
  EXPECT_GE(m.fewest_per_revolution, 8.0);
  // 7 checks per interval find the peak of the (smooth, single-humped) error to a few per cent;
  // 64 points per interval here see it whole.
  EXPECT_LE(m.worst_deg, kMaxSlerpErrorDeg * 1.05);
  EXPECT_LE(k.worst_error_deg, m.worst_deg + 1e-9);  // it reports what is there, not less
  EXPECT_GT(k.worst_error_deg, 0.5 * m.worst_deg);
  // The aliasing rule alone would leave these motions off by more: the error rule added keys.
  const double turns = span * k.max_omega / (2 * std::numbers::pi);
  EXPECT_GT(static_cast<double>(k.times.size()), 8 * turns + 1) << "no interval was halved";
  RecordProperty("keys", static_cast<int>(k.times.size()));
  RecordProperty("worst_deg", std::to_string(m.worst_deg));
}

INSTANTIATE_TEST_SUITE_P(Scenes, NutatingTop,
                         ::testing::Values("awakened_n10.toml", "awakened_n26.toml",
                                           "asymmetric_offaxis.toml", "tumbling_free.toml",
                                           "fast_top.toml"));

TEST(RotationKeys, TheFirstKeyIsROfZeroWhateverItIs) {
  // A start turned away from the lab axes: the keys are R(t) as the trajectory has it.
  scene::Scene s =
      scene::load_scene(std::string(TOPTRACE_SOURCE_DIR) + "/scenes/awakened_n10.toml");
  physics::State start = s.initial;
  start.R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const physics::Trajectory trajectory(physics::make_model(s.body, s.gravity), start,
                                       s.simulation.integrator, 1.0);
  const RotationKeys k = rotation_keys(trajectory, 1.0);
  expect_well_formed(k, 1.0);
  EXPECT_LT(toptrace::testing::rotation_angle_deg(key(k, 0).toRotationMatrix(), start.R), 1e-4);
  EXPECT_LE(measure(k, trajectory).worst_deg, kMaxSlerpErrorDeg * 1.05);
}

TEST(RotationKeys, BoundCoversTheKeysMade) {
  scene::Scene s;
  const physics::Trajectory trajectory = trajectory_of("awakened_n26.toml", s);
  const double span = scene::animation_span(s);
  const RotationKeys k = rotation_keys(trajectory, span);
  EXPECT_GE(rotation_keys_bound(span, k.max_omega), static_cast<double>(k.times.size()));
  EXPECT_EQ(rotation_keys_bound(2.0, 0.0), 2.0);  // a body at rest: the two ends
}

}  // namespace
}  // namespace toptrace::gltf
