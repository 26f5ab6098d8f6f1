#pragma once
// A viz::FrameScene as glTF nodes: each mesh instance on the renderer's own unit meshes
// (viz/unit_meshes.hpp) with its transform and colour, the cone's sectors as one primitive per
// colour, arrows as the renderer's head and shaft shapes, polylines as line primitives, labels as
// named empty nodes. Internal to the gltf layer.
#include <map>
#include <span>
#include <utility>

#include "gltf/document.hpp"
#include "viz/frame_scene.hpp"
#include "viz/unit_meshes.hpp"

namespace toptrace::gltf {

class FrameNodes {
 public:
  explicit FrameNodes(Document& document) : doc_(document) {}

  // The frame's meshes, arrows and labels under `parent`, and its polylines: closed ones as the
  // sphere's grid, the dashes of the circles θ1, θ2 as "bounds", an open one as the trace with
  // `trace_times` (s, one per point) as _TIME.
  void add(const viz::FrameScene& frame, int parent, std::span<const double> trace_times = {});

 private:
  struct Geometry {
    int position = -1;  // accessors
    int normal = -1;
    int indices = -1;                // made on first use
    std::uint32_t first_vertex = 0;  // of the shape's vertices in the unit meshes
    std::uint32_t vertex_count = 0;
  };

  const viz::UnitMeshes& meshes(int segments);
  const Geometry& geometry(viz::Shape shape, viz::Detail detail, int segments);
  int indices_of(viz::Shape shape, viz::Detail detail, int segments);
  int mesh_of(const viz::MeshInstance& m, viz::Detail detail);
  void add_instance(const viz::MeshInstance& m, int parent, const std::string& name);
  void add_grid(std::span<const viz::Polyline* const> circles, int parent);
  void add_bounds(std::span<const viz::Polyline* const> dashes, int parent);
  void add_trace(const viz::Polyline& line, std::span<const double> times, int parent);

  Document& doc_;
  std::map<int, viz::UnitMeshes> meshes_;                   // by fine segment count
  std::map<std::tuple<int, int, int>, Geometry> geometry_;  // by shape, detail, segments
  std::map<std::tuple<int, int, int>, int> mesh_cache_;     // by shape, detail, material
};

}  // namespace toptrace::gltf
