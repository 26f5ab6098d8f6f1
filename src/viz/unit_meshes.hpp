#pragma once
// Triangle meshes of Shape's unit shapes (CPU side, no GL): what the renderer uploads once and
// the glTF export writes, so both draw the same triangles.
#include <array>
#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "viz/frame_scene.hpp"

namespace toptrace::viz {

struct MeshVertex {
  glm::vec3 position;  // local
  glm::vec3 normal;    // local, unit, outward
};

struct MeshRange {
  std::uint32_t first_index = 0;  // into the shared index buffer
  std::uint32_t index_count = 0;
};

// Two levels of detail: fine for shapes large on screen, coarse for small ones (arrow heads,
// balls), since llvmpipe's cost for small meshes is per triangle, not per pixel.
enum class Detail { Fine = 0, Coarse = 1 };

struct UnitMeshes {
  std::vector<MeshVertex> vertices;
  std::vector<std::uint32_t> indices;              // triangles, counter-clockwise seen from outside
  std::array<std::array<MeshRange, 4>, 2> ranges;  // [detail][Shape]
  const MeshRange& range(Shape s, Detail d = Detail::Fine) const {
    return ranges[static_cast<std::size_t>(d)][static_cast<std::size_t>(s)];
  }
};

// `fine` and `coarse` segments around each axis of revolution (spheres get half as many rings).
UnitMeshes build_unit_meshes(int fine = 96, int coarse = 24);

}  // namespace toptrace::viz
