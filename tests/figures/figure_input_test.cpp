// A figure's scene and its variants ([figure.vary]): each panel read like a scene of its own.
#include "figures/figure_input.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "physics/closed_forms.hpp"
#include "temp_dir.hpp"
#include "util/error.hpp"

namespace toptrace::figures {
namespace {

constexpr const char* kInputHead = "# Fig. \"Awak_1\": \"Trajectory.\"\n# Shows: the trace.\n";
constexpr const char* kScene =
    "[body]\ncone = { mass = 0.1, height = 0.12, radius = 0.06 }\n"
    "[initial]\nmotion = \"awakened\"\npsi_dot = \"10 rev/s\"\ntheta_dot = 0.2\n"
    "[simulation]\nduration = 1.5\n"
    "[figure]\nname = \"fig-a\"\nkind = \"trace-panels\"\n";

TEST(FigureInput, EachVariantIsTheSceneWithItsValues) {
  const toptrace::testing::TempDir dir("figure-input");
  const auto file =
      dir.write("a.toml", std::string(kInputHead) + kScene +
                              "[figure.vary]\n\"initial.psi_dot\" = [\"1 rev/s\", \"26 rev/s\"]\n"
                              "\"view.camera.elevation\" = [\"10 deg\", \"40 deg\"]\n");
  const FigureInput in = read_figure_input(file, "a.toml");
  ASSERT_EQ(in.variants.size(), 2u);
  EXPECT_EQ(in.caption.label, "Awak_1");
  const auto& a = std::get<physics::AwakenedTop>(in.variants[0].closed_form);
  const auto& b = std::get<physics::AwakenedTop>(in.variants[1].closed_form);
  EXPECT_DOUBLE_EQ(a.psi_dot0, 2 * std::numbers::pi);
  EXPECT_DOUBLE_EQ(b.psi_dot0, 2 * std::numbers::pi * 26);
  EXPECT_DOUBLE_EQ(in.variants[1].rendering.view.camera.elevation_deg, 40.0);
  EXPECT_EQ(in.def().variants[0].describe(),
            "initial.psi_dot = \"1 rev/s\", view.camera.elevation = \"10 deg\"");
}

// A bad value in [figure.vary] is refused where it was written, with the scene key it sets.
TEST(FigureInput, ABadVariantValueNamesItsLineAndKey) {
  const toptrace::testing::TempDir dir("figure-input");
  const auto file = dir.write("b.toml", std::string(kInputHead) + kScene +
                                            "[figure.vary]\n\"initial.psi_dot\" = [\"1 rev/s\",\n"
                                            "  \"26 furlongs\"]\n");
  try {
    read_figure_input(file, "b.toml");
    FAIL();
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("b.toml:16:3: initial.psi_dot: found the string \"26 furlongs\""),
              std::string::npos)
        << what;
  }
}

TEST(FigureInput, RefusesMixedLengthsAndUnknownKeysAndNoFigure) {
  const toptrace::testing::TempDir dir("figure-input");
  auto refused = [&](const std::string& name, const std::string& text, const std::string& piece) {
    try {
      read_figure_input(dir.write(name, text), name);
      ADD_FAILURE() << name << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(piece), std::string::npos) << e.what();
    }
  };
  refused("mixed.toml",
          std::string(kInputHead) + kScene +
              "[figure.vary]\n\"initial.psi_dot\" = [\"1 rev/s\", \"2 rev/s\"]\n"
              "\"initial.theta_dot\" = [0.1]\n",
          "found 1 values, expected 2 like \"initial.psi_dot\"");
  refused(
      "unknown.toml",
      std::string(kInputHead) + kScene + "[figure.vary]\n\"initial.psi_dott\" = [\"1 rev/s\"]\n",
      "unknown key 'psi_dott' (did you mean 'psi_dot'?)");
  refused("plain.toml",
          std::string(kInputHead) +
              "[body]\ncone = { mass = 0.1, height = 0.1, radius = 0.05 }\n"
              "[initial]\nomega = [0, 0, 1]\n[simulation]\nduration = 1\n",
          "expected a [figure] table");
  refused("name.toml", std::string(kInputHead) + kScene + "name2 = 1\n", "unknown key 'name2'");
}

}  // namespace
}  // namespace toptrace::figures
