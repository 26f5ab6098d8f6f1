// Edit distance and the nearest-name suggestion behind "did you mean ...?".
#include "scene/edit_distance.hpp"

#include <gtest/gtest.h>

#include <array>

namespace toptrace::scene {
namespace {

TEST(EditDistance, ClassicCases) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("mass", "mass"), 0u);
  EXPECT_EQ(edit_distance("mas", "mass"), 1u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("flaw", "lawn"), 2u);
}

TEST(EditDistance, NearestNameOnlyWhenPlausible) {
  constexpr std::array<std::string_view, 3> keys = {"mass", "height", "radius"};
  EXPECT_EQ(nearest_name("mas", keys), "mass");
  EXPECT_EQ(nearest_name("hieght", keys), "height");
  EXPECT_EQ(nearest_name("radious", keys), "radius");
  EXPECT_EQ(nearest_name("colour", keys), "");
  EXPECT_EQ(nearest_name("rad", keys), "radius");  // a prefix
  EXPECT_EQ(nearest_name("xy", keys), "");
}

}  // namespace
}  // namespace toptrace::scene
