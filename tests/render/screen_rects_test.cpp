// mesh_rects: every mesh's projected points lie inside the rectangle that owns it; rectangles
// are disjoint; a mesh behind the camera takes the whole image.
#include "render/screen_rects.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "viz/build_frame.hpp"
#include "viz/shape_transforms.hpp"
#include "viz/unit_meshes.hpp"

namespace toptrace::render {
namespace {

TEST(ScreenRects, OwnersContainTheirMeshesAndRectanglesAreDisjoint) {
  const viz::FrameScene f = viz::build_frame(glm::dmat3(1.0), {0, 0, 1}, {}, {});
  std::vector<viz::MeshInstance> meshes = f.meshes;
  for (const auto& a : f.arrows)
    for (const auto& m : viz::arrow_meshes(a)) meshes.push_back(m);
  const int w = 1280, h = 720;
  const glm::dmat4 vp = f.camera.view_projection(w, h);
  const auto [rects, owner] = mesh_rects(meshes, vp, w, h);
  ASSERT_EQ(owner.size(), meshes.size());
  ASSERT_GT(rects.size(), 1u);  // the default figure's meshes are scattered, not one blob
  const viz::UnitMeshes unit = viz::build_unit_meshes();
  for (std::size_t k = 0; k < meshes.size(); ++k) {
    ASSERT_GE(owner[k], 0);
    const PixelRect& r = rects[static_cast<std::size_t>(owner[k])];
    const viz::MeshRange& range = unit.range(meshes[k].shape);
    for (std::uint32_t i = 0; i < range.index_count; ++i) {
      const glm::vec3 p = unit.vertices[unit.indices[range.first_index + i]].position;
      const glm::dvec4 c = vp * meshes[k].transform * glm::dvec4(glm::dvec3(p), 1.0);
      const double x = (0.5 * c.x / c.w + 0.5) * w, y = (0.5 * c.y / c.w + 0.5) * h;
      ASSERT_TRUE(x >= r.x0 && x <= r.x1 && y >= r.y0 && y <= r.y1) << "mesh " << k;
    }
  }
  long total = 0;
  for (std::size_t i = 0; i < rects.size(); ++i) {
    total += rects[i].area();
    for (std::size_t j = i + 1; j < rects.size(); ++j) {
      const auto &a = rects[i], &b = rects[j];
      EXPECT_FALSE(a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1) << i << " " << j;
    }
  }
  EXPECT_LT(total, w * h / 5) << "multisampled area should be a small part of the image";
}

TEST(ScreenRects, MeshBehindTheCameraTakesTheWholeImage) {
  viz::MeshInstance m;
  m.shape = viz::Shape::Sphere;
  const glm::dmat4 view = glm::lookAt(glm::dvec3(0, 0, 0.5), glm::dvec3(0, 0, -1), {0, 1, 0});
  const glm::dmat4 vp = glm::perspective(1.0, 1.0, 0.1, 10.0) * view;
  const auto [rects, owner] = mesh_rects(std::span(&m, 1), vp, 64, 64);
  ASSERT_EQ(rects.size(), 1u);
  EXPECT_EQ(rects[0].area(), 64 * 64);
  EXPECT_EQ(owner[0], 0);
}

}  // namespace
}  // namespace toptrace::render
