// A scene read with keys set by a variant ([figure.vary]): values, whole tables, and refusals
// that point at where the value was written.
#include "scene/scene_variant.hpp"

#include <gtest/gtest.h>

#include "scene/scene.hpp"
#include "util/error.hpp"

namespace toptrace::scene {
namespace {

const std::string kVariantBase =
    "[body]\ncone = { mass = 0.1, height = 0.12, radius = 0.06 }\n"
    "[initial]\nomega = [0, 0, 10]\n[simulation]\nduration = 1.0\n"
    "[figure]\nname = \"x\"\nkind = \"trace-panels\"\n";

TEST(SceneVariant, SetsWholeTablesAndNestedKeys) {
  const Scene s = parse_scene(kVariantBase +
                                  "[figure.vary]\n\"body\" = [{ inertia = [2e-3, 2.5e-3, 1.5e-3], "
                                  "mass = 0.2, com = [0, 0, 0.05] }]\n"
                                  "\"render.size\" = [\"320x240\"]\n",
                              "v.toml");
  ASSERT_TRUE(s.figure);
  ASSERT_EQ(s.figure->variants.size(), 1u);
  EXPECT_EQ(s.figure->variants[0].keys(), (std::vector<std::string>{"body", "render.size"}));
  const Scene v = parse_scene(kVariantBase +
                                  "[figure.vary]\n\"body\" = [{ inertia = [2e-3, 2.5e-3, 1.5e-3], "
                                  "mass = 0.2, com = [0, 0, 0.05] }]\n"
                                  "\"render.size\" = [\"320x240\"]\n",
                              "v.toml", s.figure->variants[0]);
  EXPECT_FALSE(v.cone);  // the cone's [body] was replaced whole
  EXPECT_DOUBLE_EQ(v.body.mass, 0.2);
  EXPECT_EQ(v.rendering.render.width, 320);  // [render] made on the way
}

TEST(SceneVariant, RefusalsPointAtTheVariantsValue) {
  const std::string text =
      kVariantBase +
      "[figure.vary]\n\"body\" = [{ cone = { mass = -1, height = 0.12, radius = 0.06 } }]\n";
  const Scene s = parse_scene(text, "v.toml");
  try {
    parse_scene(text, "v.toml", s.figure->variants[0]);
    FAIL();
  } catch (const InputError& e) {
    // Line 11, column 29: the mass inside the list of [figure.vary], not the scene's own body.
    EXPECT_NE(std::string(e.what()).find("v.toml:11:29: body.cone.mass: found -1"),
              std::string::npos)
        << e.what();
  }
  try {
    parse_scene(kVariantBase + "[figure.vary]\n\"initial.omega.x\" = [1]\n", "w.toml");
    const Scene w =
        parse_scene(kVariantBase + "[figure.vary]\n\"initial.omega.x\" = [1]\n", "w.toml");
    parse_scene(kVariantBase + "[figure.vary]\n\"initial.omega.x\" = [1]\n", "w.toml",
                w.figure->variants[0]);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "\"initial.omega.x\": found a value at 'omega' that is not a table"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace toptrace::scene
