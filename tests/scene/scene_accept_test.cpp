// Every accepted form of a scene file, with the values it must produce (SI, closed forms).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "scene/scene.hpp"
#include "util/error.hpp"

namespace toptrace::scene {
namespace {

// The cone of (an17): I1 = I2 = 3/5 μ (r²/4 + h²), I3 = 3/10 μ r², L = 3h/4.
constexpr double kI2 = 0.6 * 0.1 * (0.06 * 0.06 / 4 + 0.12 * 0.12);
constexpr double kI3 = 0.3 * 0.1 * 0.06 * 0.06;
constexpr double kB = 9.8 * 0.1 * 0.09;
constexpr const char* kAcceptCone = "[body]\ncone = { mass = 0.1, height = 0.12, radius = 0.06 }\n";
constexpr const char* kAcceptSim = "[simulation]\nduration = 5.0\n";

Scene parse_text(const std::string& text) {
  return parse_scene(text, "test.toml");
}

TEST(SceneAccept, IssueExampleWithDefaults) {
  const Scene s =
      parse_text(std::string(kAcceptCone) + "[initial]\nomega = [0.2, 0.0, 66.76]\n" + kAcceptSim);
  EXPECT_EQ(s.title, "test");
  EXPECT_EQ(s.source, std::filesystem::path("test.toml"));
  EXPECT_NEAR(s.body.inertia(0, 0), 918e-6, 1e-15);
  EXPECT_NEAR(s.body.inertia(1, 1), 918e-6, 1e-15);
  EXPECT_NEAR(s.body.inertia(2, 2), 108e-6, 1e-15);
  EXPECT_DOUBLE_EQ(s.body.mass, 0.1);
  EXPECT_NEAR(s.body.com.z(), 0.09, 1e-15);
  EXPECT_DOUBLE_EQ(s.gravity.a, 9.8);
  EXPECT_EQ(s.gravity.k, Eigen::Vector3d::UnitZ());
  EXPECT_EQ(s.initial.R, Eigen::Matrix3d::Identity());
  EXPECT_EQ(s.initial.omega, Eigen::Vector3d(0.2, 0.0, 66.76));
  EXPECT_EQ(s.motion, Motion::Custom);
  EXPECT_TRUE(std::holds_alternative<std::monostate>(s.closed_form));
  EXPECT_DOUBLE_EQ(s.simulation.duration, 5.0);
  EXPECT_EQ(s.simulation.integrator.method, physics::Method::Adaptive);
  EXPECT_DOUBLE_EQ(s.simulation.integrator.tolerance, 1e-10);
  EXPECT_FALSE(s.simulation.dt.has_value());
}

TEST(SceneAccept, ConeAsHeaderTableAndUnits) {
  const Scene s = parse_text(
      "title = \"units\"\n[body.cone]\nmass = \"100 g\"\nheight = \"12 cm\"\nradius = \"60 mm\"\n"
      "[gravity]\ng = \"9.8 m/s^2\"\n[initial]\nomega = [\"11 deg/s\", 0, \"600 rpm\"]\n"
      "[simulation]\nduration = \"120 ms\"\ndt = \"10 ms\"\n");
  EXPECT_EQ(s.title, "units");
  EXPECT_NEAR(s.body.inertia(0, 0), kI2, 1e-18);
  EXPECT_NEAR(s.body.inertia(2, 2), kI3, 1e-18);
  EXPECT_NEAR(s.initial.omega.x(), 11 * std::numbers::pi / 180, 1e-15);
  EXPECT_NEAR(s.initial.omega.z(), 20 * std::numbers::pi, 1e-12);
  EXPECT_DOUBLE_EQ(s.simulation.duration, 0.12);
  EXPECT_DOUBLE_EQ(*s.simulation.dt, 0.01);
}

TEST(SceneAccept, PrincipalInertiaWithMassAndCom) {
  const Scene s = parse_text(
      "[body]\ninertia = [9.18e-4, 9.18e-4, 1.08e-4]\nmass = 0.1\ncom = [0.0, 0.0, 0.09]\n"
      "[initial]\nomega = [0, 0, 1]\n" +
      std::string(kAcceptSim));
  EXPECT_EQ(s.body.inertia,
            Eigen::Vector3d(9.18e-4, 9.18e-4, 1.08e-4).asDiagonal().toDenseMatrix());
  EXPECT_EQ(s.body.com, Eigen::Vector3d(0, 0, 0.09));
}

TEST(SceneAccept, FullTensorWithOffAxisCom) {
  const Scene s = parse_text(
      "[body]\ninertia_tensor = [[2e-3, 1e-4, 0], [1e-4, 3e-3, -2e-4], [0, -2e-4, 2.5e-3]]\n"
      "mass = 0.2\ncom = [0.01, -0.02, 0.05]\n[gravity]\nk = [0, 0.6, 0.8]\n"
      "[initial]\nomega = [1, 2, 30]\n" +
      std::string(kAcceptSim));
  EXPECT_DOUBLE_EQ(s.body.inertia(0, 1), 1e-4);
  EXPECT_DOUBLE_EQ(s.body.inertia(2, 1), -2e-4);
  EXPECT_EQ(s.body.com, Eigen::Vector3d(0.01, -0.02, 0.05));
  EXPECT_NEAR((s.gravity.k - Eigen::Vector3d(0, 0.6, 0.8)).norm(), 0, 1e-16);
}

TEST(SceneAccept, NearlyUnitKIsNormalised) {
  const Scene s =
      parse_text(std::string(kAcceptCone) +
                 "[gravity]\nk = [0, 0, 1.0000005]\n[initial]\nomega = [0, 0, 1]\n" + kAcceptSim);
  EXPECT_NEAR(s.gravity.k.norm(), 1.0, 1e-15);
  EXPECT_EQ(s.gravity.k.z(), 1.0);
}

TEST(SceneAccept, SleepingPreset) {
  const Scene s =
      parse_text(std::string(kAcceptCone) +
                 "[initial]\nmotion = \"sleeping\"\nomega3 = \"30 rev/s\"\n" + kAcceptSim);
  EXPECT_EQ(s.motion, Motion::Sleeping);
  EXPECT_EQ(motion_name(s.motion), "sleeping");
  ASSERT_TRUE(std::holds_alternative<physics::SleepingTop>(s.closed_form));
  EXPECT_NEAR(std::get<physics::SleepingTop>(s.closed_form).omega0, 60 * std::numbers::pi, 1e-12);
  EXPECT_NEAR((s.initial.omega - Eigen::Vector3d(0, 0, 60 * std::numbers::pi)).norm(), 0,
              1e-12);  // (an1)
  EXPECT_EQ(s.gravity.k, Eigen::Vector3d::UnitZ());
}

TEST(SceneAccept, AwakenedPresetFollowsAn10) {
  const Scene s = parse_text(std::string(kAcceptCone) +
                             "[initial]\nmotion = \"awakened\"\npsi_dot = \"10 rev/s\"\n"
                             "theta_dot = \"0.2 rad/s\"\n" +
                             kAcceptSim);
  const double psi_dot = 20 * std::numbers::pi;
  const double phi_dot = kI3 / (2 * kI2 - kI3) * psi_dot;  // (an10)
  EXPECT_EQ(s.motion, Motion::Awakened);
  ASSERT_TRUE(std::holds_alternative<physics::AwakenedTop>(s.closed_form));
  const auto& top = std::get<physics::AwakenedTop>(s.closed_form);
  EXPECT_NEAR(top.psi_dot0, psi_dot, 1e-12);
  EXPECT_NEAR(top.theta_dot0, 0.2, 1e-15);
  EXPECT_NEAR(top.p.b, kB, 1e-15);
  // At θ = 0, (6.3) gives Ω(0) = (θ̇0, 0, ψ̇0 + φ̇0).
  EXPECT_NEAR(s.initial.omega.x(), 0.2, 1e-12);
  EXPECT_NEAR(s.initial.omega.y(), 0.0, 1e-12);
  EXPECT_NEAR(s.initial.omega.z(), psi_dot + phi_dot, 1e-10);
}

TEST(SceneAccept, HorizontalPresetSetsKToE2) {
  const Scene s =
      parse_text(std::string(kAcceptCone) +
                 "[initial]\nmotion = \"horizontal\"\npsi_dot = \"20 rev/s\"\n" + kAcceptSim);
  const double psi_dot = 40 * std::numbers::pi;
  EXPECT_EQ(s.gravity.k, Eigen::Vector3d::UnitY());  // (an20)
  EXPECT_NEAR(s.initial.omega.x(), 0, 1e-12);
  EXPECT_NEAR(s.initial.omega.y(), kB / (kI3 * psi_dot), 1e-10);  // (an24)
  EXPECT_NEAR(s.initial.omega.z(), psi_dot, 1e-10);
}

TEST(SceneAccept, InclinedPresetFromInclination) {
  const Scene s = parse_text(
      std::string(kAcceptCone) +
      "[initial]\nmotion = \"inclined\"\ngamma = 2.0\ninclination = \"30 deg\"\n" + kAcceptSim);
  const double k2 = 0.5, k3 = std::sqrt(3.0) / 2, gamma = 2.0;
  EXPECT_NEAR((s.gravity.k - Eigen::Vector3d(0, k2, k3)).norm(), 0, 1e-15);
  ASSERT_TRUE(std::holds_alternative<physics::InclinedTop>(s.closed_form));
  EXPECT_NEAR(std::get<physics::InclinedTop>(s.closed_form).gamma, 2.0, 0);
  // (an31, an32): Ω(0) = (0, k2 γ, b/(I3 γ) + I2 k3 γ / I3).
  EXPECT_NEAR(s.initial.omega.x(), 0, 1e-12);
  EXPECT_NEAR(s.initial.omega.y(), k2 * gamma, 1e-12);
  EXPECT_NEAR(s.initial.omega.z(), kB / (kI3 * gamma) + kI2 * k3 * gamma / kI3, 1e-9);
}

TEST(SceneAccept, InclinedPresetFromGravityK) {
  const Scene s =
      parse_text(std::string(kAcceptCone) + "[gravity]\nk = [0, -0.6, 0.8]\n" +
                 "[initial]\nmotion = \"inclined\"\ngamma = \"1 rev/s\"\n" + kAcceptSim);
  const auto& top = std::get<physics::InclinedTop>(s.closed_form);
  EXPECT_NEAR(top.k2, -0.6, 1e-15);
  EXPECT_NEAR(top.k3, 0.8, 1e-15);
  EXPECT_NEAR(top.gamma, 2 * std::numbers::pi, 1e-15);
}

TEST(SceneAccept, PresetAcceptsMatchingK) {
  const Scene s = parse_text(std::string(kAcceptCone) + "[gravity]\nk = [0, 0, 1]\n" +
                             "[initial]\nmotion = \"sleeping\"\nomega3 = 100\n" + kAcceptSim);
  EXPECT_EQ(s.motion, Motion::Sleeping);
}

TEST(SceneAccept, SimulationOptions) {
  const Scene s =
      parse_text(std::string(kAcceptCone) + "[initial]\nomega = [0, 0, 1]\n" +
                 "[simulation]\nduration = 2\nintegrator = \"geometric\"\nstep = \"1 ms\"\n"
                 "order = 4\nmax_step = 0.01\ntolerance = 1e-12\ndt = \"50 ms\"\n");
  EXPECT_EQ(s.simulation.integrator.method, physics::Method::Geometric);
  EXPECT_DOUBLE_EQ(s.simulation.integrator.step, 1e-3);
  EXPECT_EQ(s.simulation.integrator.order, 4);
  EXPECT_DOUBLE_EQ(s.simulation.integrator.max_step, 0.01);
  EXPECT_DOUBLE_EQ(s.simulation.integrator.tolerance, 1e-12);
  EXPECT_DOUBLE_EQ(*s.simulation.dt, 0.05);
  for (const char* name : {"adaptive", "dopri5", "rk4"}) {
    const Scene t = parse_text(std::string(kAcceptCone) + "[initial]\nomega = [0, 0, 1]\n" +
                               "[simulation]\nduration = 2\nintegrator = \"" + name + "\"\n");
    EXPECT_EQ(physics::method_name(t.simulation.integrator.method), name);
  }
}

TEST(SceneAccept, GravityFreeAndFreeBodyAllowed) {
  const Scene s = parse_text(
      "[body]\ninertia = [1e-3, 2e-3, 2.5e-3]\nmass = 0.1\ncom = [0, 0, 0]\n[gravity]\ng = 0\n"
      "[initial]\nomega = [0, 10, 0.01]\n" +
      std::string(kAcceptSim));
  EXPECT_EQ(s.gravity.a, 0.0);
  EXPECT_EQ(s.body.com, Eigen::Vector3d::Zero());
}

TEST(SceneAccept, LoadSceneReadsFileAndNamesItInErrors) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "toptrace_scene_test";
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "good_top.toml";
  {
    std::FILE* f = std::fopen(file.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs((std::string(kAcceptCone) + "[initial]\nomega = [0, 0, 1]\n" + kAcceptSim).c_str(),
               f);
    std::fclose(f);
  }
  const Scene s = load_scene(file);
  EXPECT_EQ(s.title, "good_top");
  EXPECT_EQ(s.source, file);
  try {
    load_scene(dir / "missing.toml");
    ADD_FAILURE() << "no error for a missing file";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.toml: cannot read the scene file (No such file or directory)"), std::string::npos);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace toptrace::scene
