// The frames of an animation as viz composes them: times, the HUD's numbers and size, the orbit
// and the trace grown frame by frame.
#include "viz/animation_frames.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "physics/closed_forms.hpp"
#include "physics/sampling.hpp"
#include "viz/hud.hpp"

namespace toptrace::viz {
namespace {

// The awakened cone of (an17) at 10 rev/s, simulated for 1 s.
struct AwakenedScene {
  physics::Model model = physics::make_model(physics::cone_body(0.1, 0.12, 0.06), {});
  physics::AwakenedTop top{physics::lagrange_params(model), 0.2, 2 * std::numbers::pi * 10};
  physics::Trajectory trajectory{model, top.initial(), physics::IntegratorOptions{}, 1.0};
  options::ViewOptions view;
  options::AnimationOptions animation = [] {
    options::AnimationOptions a;
    a.fps = 12;
    a.speed = 0.5;
    a.duration = 0.5;
    a.orbit_deg_per_s = 40;
    return a;
  }();
};

TEST(AnimationFrames, TimesCoverTheDurationAtTheGivenSpeed) {
  const AwakenedScene s;
  const AnimationFrames frames(s.trajectory, s.view, s.animation, 0.5, 160, 120);
  // round(0.5 · 12 / 0.5) + 1 = 13 frames, t_k = k · 0.5 / 12, the last at 0.5 s.
  EXPECT_EQ(frames.count(), 13);
  EXPECT_DOUBLE_EQ(frames.time(1), 0.5 / 12);
  EXPECT_DOUBLE_EQ(frames.time(12), 0.5);
  EXPECT_DOUBLE_EQ(frames.time(99), 0.5);  // never past the end
}

// At t = 0 the awakened top of (an10) has θ = 0, φ̇0 = n/16 rev/s and ψ̇0 = n rev/s.
TEST(AnimationFrames, HudShowsTheAwakenedTopsInitialRates) {
  const AwakenedScene s;
  const std::string text = hud_text(s.model, s.top.initial(), 0.0, 0.0);
  EXPECT_NE(text.find("t      =   0.000 s"), std::string::npos) << text;
  EXPECT_NE(text.find("=   0.00°"), std::string::npos) << text;
  EXPECT_NE(text.find("=   0.625 rev/s"), std::string::npos) << text;
  EXPECT_NE(text.find("=  10.000 rev/s"), std::string::npos) << text;
  EXPECT_NE(text.find("|E − E₀|/|E₀| = 0.0e+00"), std::string::npos) << text;
}

// [animation].orbit turns an explicit camera position about the camera's up axis too, keeping
// its distance to the target: after 0.25 video seconds at 40 deg/s it has turned 10 deg.
TEST(AnimationFrames, OrbitTurnsAnExplicitCameraPositionAboutUp) {
  AwakenedScene s;
  s.view.camera.position = glm::dvec3(4.0, 1.0, 2.0);
  s.view.camera.target = glm::dvec3(0.0, 0.0, 0.2);
  AnimationFrames frames(s.trajectory, s.view, s.animation, 0.5, 160, 120);
  const glm::dvec3 target = s.view.camera.target;
  const glm::dvec3 e0 = frames.frame(0).camera.eye - target;
  const glm::dvec3 e3 = frames.frame(3).camera.eye - target;  // k = 3 at 12 fps: 0.25 s
  EXPECT_NEAR(glm::length(e3), glm::length(e0), 1e-12);
  EXPECT_NEAR(e3.z, e0.z, 1e-12);  // up = e3: the height above the target is kept
  const double turned =
      std::atan2(e0.x * e3.y - e0.y * e3.x, e0.x * e3.x + e0.y * e3.y) * 180 / std::numbers::pi;
  EXPECT_NEAR(turned, 10.0, 1e-9);
}

// The HUD is sized for 720 px and follows the image height (never below 9 px); off without hud.
TEST(AnimationFrames, HudSizeFollowsTheImageHeight) {
  AwakenedScene s;
  const float base = s.view.style.hud_size_px;
  for (const auto& [height, size] :
       {std::pair{1440, 2 * base}, std::pair{720, base}, std::pair{120, 9.0f}}) {
    AnimationFrames frames(s.trajectory, s.view, s.animation, 0.5, height * 16 / 9, height);
    const FrameScene f = frames.frame(0);
    ASSERT_EQ(f.screen_texts.size(), 1u);
    EXPECT_FLOAT_EQ(f.screen_texts[0].size_px, size) << height;
  }
  s.animation.hud = false;
  AnimationFrames plain(s.trajectory, s.view, s.animation, 0.5, 1280, 720);
  EXPECT_TRUE(plain.frame(0).screen_texts.empty());
}

// The trace grows with the frames, and frame k is the same however it is reached (in order, or
// jumping back and forth).
TEST(AnimationFrames, TraceGrowsAndFrameKIsTheSameInAnyOrder) {
  const AwakenedScene s;
  AnimationFrames in_order(s.trajectory, s.view, s.animation, 0.5, 160, 120);
  std::vector<FrameScene> frames;
  for (std::int64_t k = 0; k < in_order.count(); ++k) frames.push_back(in_order.frame(k));
  AnimationFrames jumping(s.trajectory, s.view, s.animation, 0.5, 160, 120);
  for (std::int64_t k : {12, 3, 7, 0, 12}) {
    const FrameScene a = jumping.frame(k);
    const FrameScene& b = frames[static_cast<std::size_t>(k)];
    ASSERT_EQ(a.lines.size(), b.lines.size()) << k;
    for (std::size_t i = 0; i < a.lines.size(); ++i)
      EXPECT_EQ(a.lines[i].points, b.lines[i].points) << "frame " << k << " line " << i;
  }
  auto line_points = [](const FrameScene& f) {
    std::size_t n = 0;
    for (const Polyline& l : f.lines) n += l.points.size();
    return n;
  };
  EXPECT_GT(line_points(frames.back()), line_points(frames.front()) + 10);
  for (std::size_t k = 1; k < frames.size(); ++k)
    EXPECT_GE(line_points(frames[k]), line_points(frames[k - 1])) << k;
}

}  // namespace
}  // namespace toptrace::viz
