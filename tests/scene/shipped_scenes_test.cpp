// Every scene in scenes/ parses, says what it shows, and the paper's motions are all there.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "scene/scene.hpp"

namespace toptrace::scene {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(TOPTRACE_SOURCE_DIR) / "scenes";

TEST(ShippedScenes, EachParsesAndOpensWithAComment) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kScenes)) {
    if (entry.path().extension() != ".toml") continue;
    ++count;
    SCOPED_TRACE(entry.path().string());
    EXPECT_NO_THROW(load_scene(entry.path()));
    std::ifstream in(entry.path());
    std::string first;
    std::getline(in, first);
    EXPECT_EQ(first.rfind("# ", 0), 0u) << "first line should say what the scene shows";
  }
  EXPECT_GE(count, 18);
}

TEST(ShippedScenes, PaperMotionsPresent) {
  const std::set<std::pair<std::string, Motion>> wanted = {
      {"sleeping", Motion::Sleeping},     {"awakened_n1", Motion::Awakened},
      {"awakened_n10", Motion::Awakened}, {"awakened_n13", Motion::Awakened},
      {"awakened_n16", Motion::Awakened}, {"awakened_n20", Motion::Awakened},
      {"awakened_n23", Motion::Awakened}, {"awakened_n25", Motion::Awakened},
      {"awakened_n26", Motion::Awakened}, {"horizontal", Motion::Horizontal},
      {"inclined_A", Motion::Inclined},   {"inclined_B", Motion::Inclined},
      {"inclined_C", Motion::Inclined},   {"inclined_D", Motion::Inclined},
      {"inclined_E", Motion::Inclined},
  };
  for (const auto& [stem, motion] : wanted) {
    SCOPED_TRACE(stem);
    const Scene s = load_scene(kScenes / (stem + ".toml"));
    EXPECT_EQ(s.motion, motion);
  }
}

// Table 1 scenes use the cone of (an17), θ̇0 = 0.2 rad/s and ψ̇0 = n rev/s.
TEST(ShippedScenes, AwakenedScenesMatchTable1) {
  for (int n : {1, 10, 13, 16, 20, 23, 25, 26}) {
    SCOPED_TRACE(n);
    const Scene s = load_scene(kScenes / ("awakened_n" + std::to_string(n) + ".toml"));
    const auto& top = std::get<physics::AwakenedTop>(s.closed_form);
    EXPECT_NEAR(top.psi_dot0, 2 * 3.14159265358979323846 * n, 1e-12);
    EXPECT_NEAR(top.theta_dot0, 0.2, 1e-15);
    EXPECT_NEAR(top.p.I2, 918e-6, 1e-15);
    EXPECT_NEAR(top.p.I3, 108e-6, 1e-15);
    EXPECT_NEAR(top.p.b, 0.0882, 1e-15);
  }
}

// Each inclined_X scene is in the paper's case X (an34)-(an39), and says what its comment says.
TEST(ShippedScenes, InclinedScenesAreInTheirCases) {
  const auto top = [](const std::string& stem) {
    return std::get<physics::InclinedTop>(load_scene(kScenes / (stem + ".toml")).closed_form);
  };
  for (const char letter : {'A', 'B', 'C', 'D', 'E'}) {
    SCOPED_TRACE(letter);
    const physics::InclinedTop t = top(std::string("inclined_") + letter);
    EXPECT_EQ(physics::analyse_inclined(t.p, t.k3).case_letter, letter);
  }
  // A2: precession at γcrit, no rotation about the axis (α = 0), to the 12 digits written.
  const physics::InclinedTop a = top("inclined_A");
  EXPECT_NEAR(a.alpha(), 0.0, 1e-9 * a.A() / a.gamma);
  // C3: the slow and fast scenes share one α above αcrit, with the two roots of (an37).
  const physics::InclinedTop slow = top("inclined_C"), fast = top("inclined_C_fast");
  EXPECT_NEAR(slow.alpha(), fast.alpha(), 1e-8 * slow.alpha());
  EXPECT_GT(slow.alpha(), *physics::analyse_inclined(slow.p, slow.k3).alpha_crit);
  const physics::GammaRoots roots = physics::gammas_for_alpha(slow.p, slow.k3, slow.alpha());
  ASSERT_EQ(roots.count, 2);
  EXPECT_NEAR(roots.minus, slow.gamma, 1e-9 * slow.gamma);
  EXPECT_NEAR(roots.plus, fast.gamma, 1e-9 * fast.gamma);
}

// Every scene writes a still named after itself, inside its simulated time.
TEST(ShippedScenes, EachHasAStillNamedAfterIt) {
  for (const auto& entry : std::filesystem::directory_iterator(kScenes)) {
    if (entry.path().extension() != ".toml") continue;
    SCOPED_TRACE(entry.path().string());
    const Scene s = load_scene(entry.path());
    ASSERT_FALSE(s.rendering.outputs.empty());
    const OutputDef& still = s.rendering.outputs.front();
    EXPECT_EQ(still.kind, OutputDef::Kind::Png);
    EXPECT_EQ(still.path, std::filesystem::path(entry.path().stem().string() + ".png"));
    EXPECT_GT(still.at, 0);
    EXPECT_LE(still.at, s.simulation.duration);
  }
}

// Awakened stills are at the first maximum of θ: Table 1's t(θmax) (an16), written to 4 digits.
TEST(ShippedScenes, AwakenedStillsAtTheFirstMaximum) {
  for (int n : {1, 10, 13, 16, 20, 23, 25, 26}) {
    SCOPED_TRACE(n);
    const Scene s = load_scene(kScenes / ("awakened_n" + std::to_string(n) + ".toml"));
    const auto& top = std::get<physics::AwakenedTop>(s.closed_form);
    EXPECT_NEAR(s.rendering.outputs.front().at, top.time_to_theta_max(), 0.5e-4);
  }
}

// Precession stills show between half a turn and one turn of the axis about k.
TEST(ShippedScenes, PrecessionStillsShowMostOfATurn) {
  constexpr double kTwoPi = 2 * 3.14159265358979323846;
  for (const char* stem :
       {"inclined_A", "inclined_B", "inclined_C", "inclined_C_fast", "inclined_D", "inclined_E"}) {
    SCOPED_TRACE(stem);
    const Scene s = load_scene(kScenes / (std::string(stem) + ".toml"));
    const double turns = s.rendering.outputs.front().at *
                         std::abs(std::get<physics::InclinedTop>(s.closed_form).gamma) / kTwoPi;
    EXPECT_GE(turns, 0.5);
    EXPECT_LE(turns, 1.0);
  }
  const Scene h = load_scene(kScenes / "horizontal.toml");
  const double turns = h.rendering.outputs.front().at *
                       std::get<physics::HorizontalTop>(h.closed_form).theta_dot0() / kTwoPi;
  EXPECT_GE(turns, 0.5);
  EXPECT_LE(turns, 1.0);
}

// The four animated scenes: one mp4 each, 2 to 4 s of video, in slow motion.
TEST(ShippedScenes, AnimatedScenesHaveShortSlowMotionVideos) {
  for (const char* stem : {"awakened_n10", "horizontal", "inclined_C", "fast_top"}) {
    SCOPED_TRACE(stem);
    const Scene s = load_scene(kScenes / (std::string(stem) + ".toml"));
    ASSERT_EQ(s.rendering.outputs.size(), 2u);
    EXPECT_EQ(s.rendering.outputs[1].kind, OutputDef::Kind::Mp4);
    EXPECT_EQ(s.rendering.outputs[1].path, std::filesystem::path(std::string(stem) + ".mp4"));
    const options::AnimationOptions& a = s.rendering.animation;
    ASSERT_TRUE(a.duration.has_value());
    const double video_seconds = *a.duration / a.speed;
    EXPECT_GE(video_seconds, 2.0);
    EXPECT_LE(video_seconds, 4.0);
    EXPECT_LT(a.speed, 1.0);
  }
  // The awakened video shows one whole nutation: down to θmax and back up.
  const Scene s = load_scene(kScenes / "awakened_n10.toml");
  EXPECT_GE(*s.rendering.animation.duration,
            2 * std::get<physics::AwakenedTop>(s.closed_form).time_to_theta_max());
}

// Scenes whose k is not e3 look with k up on screen, so that gravity points down.
TEST(ShippedScenes, TiltedGravityScenesShowKUp) {
  for (const char* stem : {"horizontal", "inclined_A", "inclined_B", "inclined_C",
                           "inclined_C_fast", "inclined_D", "inclined_E", "fast_top", "slow_top"}) {
    SCOPED_TRACE(stem);
    const Scene s = load_scene(kScenes / (std::string(stem) + ".toml"));
    const glm::dvec3 up = s.rendering.view.camera.up;
    EXPECT_NEAR(up.x, s.gravity.k.x(), 1e-6);
    EXPECT_NEAR(up.y, s.gravity.k.y(), 1e-6);
    EXPECT_NEAR(up.z, s.gravity.k.z(), 1e-6);
  }
}

TEST(ShippedScenes, HorizontalSceneUsesE2) {
  const Scene s = load_scene(kScenes / "horizontal.toml");
  EXPECT_EQ(s.gravity.k, Eigen::Vector3d::UnitY());  // (an20)
}

}  // namespace
}  // namespace toptrace::scene
