// Scenes the physics cannot take as written: a gravity-driven preset without gravity's torque
// (b = a μ L = 0), and an inclination of exactly 90°, which is the horizontal case.
#include <gtest/gtest.h>

#include <string>

#include "physics/closed_forms.hpp"
#include "refusal_case.hpp"
#include "scene/scene.hpp"

namespace toptrace::scene {
namespace {

constexpr const char* kLimitsCone = "[body]\ncone = { mass = 0.1, height = 0.12, radius = 0.06 }\n";
constexpr const char* kLimitsSim = "[simulation]\nduration = 2.0\n";
// A Lagrange top given by its moments, with the centre of mass at the fixed point.
constexpr const char* kCentred =
    "[body]\ninertia = [9.18e-4, 9.18e-4, 1.08e-4]\nmass = 0.1\ncom = [0, 0, 0]\n";

TEST(ScenePhysicsLimits, GravityDrivenPresetsRefuseGZeroAtTheKey) {
  const std::string presets[] = {
      "motion = \"awakened\"\npsi_dot = \"10 rev/s\"\ntheta_dot = 0.2\n",
      "motion = \"horizontal\"\npsi_dot = \"10 rev/s\"\n",
      "motion = \"inclined\"\ngamma = 2.0\ninclination = \"30 deg\"\n",
  };
  for (const std::string& preset : presets) {
    const std::string text =
        std::string(kLimitsCone) + "[gravity]\ng = 0\n[initial]\n" + preset + kLimitsSim;
    expect_refused({"g = 0 with " + preset,
                    text,
                    "g = 0",
                    "gravity.g",
                    {"found 0", "needs gravity's torque, b = a mu L > 0", "expected 0 < g"}});
  }
}

TEST(ScenePhysicsLimits, GravityDrivenPresetsRefuseACentredBodyAtCom) {
  const std::string text = std::string(kCentred) +
                           "[initial]\nmotion = \"awakened\"\npsi_dot = 60\ntheta_dot = 0.2\n" +
                           kLimitsSim;
  expect_refused({"com at the fixed point",
                  text,
                  "com = [0, 0, 0]",
                  "body.com",
                  {"(L = 0)", "(an19) divides by b", "expected com = [0, 0, L] with L > 0"}});
}

TEST(ScenePhysicsLimits, NegativeGIsRefusedAtTheKey) {
  const std::string text = std::string(kLimitsCone) +
                           "[gravity]\ng = -9.8\n[initial]\nomega = [0, 0, 60]\n" + kLimitsSim;
  expect_refused({"g < 0", text, "g = -9.8", "gravity.g", {"found -9.8", "expected 0 <= g"}});
}

TEST(ScenePhysicsLimits, FreeBodiesAndTheSleepingTopMayHaveNoGravity) {
  // A free body (custom Ω) and a sleeping top (an4) need no torque: their formulas never divide
  // by b, and the shipped tumbling_free.toml is one.
  const Scene custom = parse_scene(
      std::string(kLimitsCone) + "[gravity]\ng = 0\n[initial]\nomega = [1, 2, 3]\n" + kLimitsSim,
      "free.toml");
  EXPECT_EQ(custom.gravity.a, 0.0);
  const Scene sleeping = parse_scene(
      std::string(kLimitsCone) +
          "[gravity]\ng = 0\n[initial]\nmotion = \"sleeping\"\nomega3 = 30\n" + kLimitsSim,
      "sleeping.toml");
  EXPECT_EQ(sleeping.gravity.a, 0.0);
  EXPECT_EQ(sleeping.initial.omega, Eigen::Vector3d(0, 0, 30));
}

TEST(ScenePhysicsLimits, InclinationOf90DegreesIsExactlyHorizontal) {
  for (const std::string inclination :
       {"inclination = \"90 deg\"\n", "inclination = 1.5707963267948966\n"}) {
    const Scene s =
        parse_scene(std::string(kLimitsCone) + "[initial]\nmotion = \"inclined\"\ngamma = 2.0\n" +
                        inclination + kLimitsSim,
                    "ninety.toml");
    EXPECT_EQ(s.gravity.k, Eigen::Vector3d(0, 1, 0)) << inclination;
    const auto& top = std::get<physics::InclinedTop>(s.closed_form);
    EXPECT_EQ(top.k3, 0.0);
    EXPECT_EQ(top.k2, 1.0);
    EXPECT_EQ(physics::analyse_inclined(top.p, top.k3).case_letter, 'H');
  }
  // Given as k with the cosine's round-off, the same.
  const Scene s =
      parse_scene(std::string(kLimitsCone) + "[gravity]\nk = [0, 1, 6.123233995736766e-17]\n" +
                      "[initial]\nmotion = \"inclined\"\ngamma = 2.0\n" + kLimitsSim,
                  "k.toml");
  EXPECT_EQ(s.gravity.k, Eigen::Vector3d(0, 1, 0));
  // 91° stays inclined (below the horizon: k3 < 0).
  const Scene below = parse_scene(std::string(kLimitsCone) +
                                      "[initial]\nmotion = \"inclined\"\ngamma = 2.0\n"
                                      "inclination = \"91 deg\"\n" +
                                      kLimitsSim,
                                  "below.toml");
  EXPECT_NEAR(below.gravity.k.z(), -0.0174524064, 1e-9);
}

}  // namespace
}  // namespace toptrace::scene
