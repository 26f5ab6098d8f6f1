#pragma once
// Triangle meshes of viz::Shape's unit shapes, built once per renderer (CPU side, no GL).
#include <array>
#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "viz/frame_scene.hpp"

namespace toptrace::render {

struct MeshVertex {
  glm::vec3 position;  // local
  glm::vec3 normal;    // local, unit, outward
};

struct MeshRange {
  std::uint32_t first_index = 0;  // into the shared index buffer
  std::uint32_t index_count = 0;
};

struct UnitMeshes {
  std::vector<MeshVertex> vertices;
  std::vector<std::uint32_t> indices;  // triangles, counter-clockwise seen from outside
  std::array<MeshRange, 4> ranges;     // by viz::Shape
  const MeshRange& range(viz::Shape s) const { return ranges[static_cast<std::size_t>(s)]; }
};

// `segments` around each axis of revolution (the sphere gets segments/2 rings).
UnitMeshes build_unit_meshes(int segments = 96);

}  // namespace toptrace::render
