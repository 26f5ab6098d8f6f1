// Every scene in scenes/ parses, says what it shows, and the paper's motions are all there.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace toptrace::scene
