#include "gltf/frame_nodes.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <vector>

#include "gltf/motion_glb.hpp"
#include "viz/shape_transforms.hpp"

namespace toptrace::gltf {
namespace {

constexpr int kFineSegments = 96;  // viz::build_unit_meshes' tessellation, as drawn
constexpr int kCoarseSegments = 24;
constexpr double kCoarseBelow = 0.1;  // world units: smaller shapes (balls, heads) take the coarse

// Tessellation for a cone of `sectors` sectors: a multiple of them, so no triangle straddles a
// sector boundary and each sector is a whole set of triangles.
int segments_for(const viz::MeshInstance& m) {
  if (m.shape != viz::Shape::Cone || m.sectors <= 0 || m.sector_colors.empty())
    return kFineSegments;
  return m.sectors * ((kFineSegments + m.sectors - 1) / m.sectors);
}

double largest_axis(const glm::dmat4& t) {
  return std::max({glm::length(glm::dvec3(t[0])), glm::length(glm::dvec3(t[1])),
                   glm::length(glm::dvec3(t[2]))});
}

std::vector<double> matrix_of(const glm::dmat4& t) {
  std::vector<double> m;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) m.push_back(t[c][r]);
  return m;
}

std::vector<float> floats_of(std::span<const glm::vec3> points) {
  std::vector<float> out;
  out.reserve(3 * points.size());
  for (const glm::vec3& p : points) out.insert(out.end(), {p.x, p.y, p.z});
  return out;
}

std::uint8_t byte_of(float c) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0f, 1.0f) * 255));
}

std::string shape_name(const viz::MeshInstance& m) {
  const double size = largest_axis(m.transform);
  switch (m.shape) {
    case viz::Shape::Cone:
      return "cone";
    case viz::Shape::Cylinder:
      return "rod";
    case viz::Shape::Disk:
      return "ground";
    case viz::Shape::Sphere:
      if (size < kCoarseBelow)
        return glm::length(glm::dvec3(m.transform[3])) < 1e-12 ? "fixed point" : "ball";
      return m.rim ? "sphere shell" : "ellipsoid";
  }
  return "mesh";
}

tinygltf::Value label_extras(const viz::Label& label) {
  tinygltf::Value::Object o;
  o["label"] = tinygltf::Value(label.text);
  o["offset_px"] = tinygltf::Value(tinygltf::Value::Array{tinygltf::Value(label.offset_px.x),
                                                          tinygltf::Value(label.offset_px.y)});
  return tinygltf::Value(std::move(o));
}

// The label at an arrow's tip (build_frame puts it just beyond, along the arrow), or none.
const viz::Label* label_of(const viz::Arrow& arrow, std::span<const viz::Label> labels) {
  const glm::dvec3 tip = arrow.origin + arrow.vector;
  const glm::dvec3 dir = glm::normalize(arrow.vector);
  const viz::Label* best = nullptr;
  double best_gap = 0.25;  // world units: farther is another arrow's
  for (const viz::Label& l : labels) {
    const glm::dvec3 d = l.anchor - tip;
    const double along = glm::dot(d, dir);
    const double gap = glm::length(d - along * dir);
    if (along > 0 && along < 0.25 && gap < best_gap) best = &l, best_gap = gap;
  }
  return best;
}

}  // namespace

const viz::UnitMeshes& FrameNodes::meshes(int segments) {
  auto it = meshes_.find(segments);
  if (it == meshes_.end())
    it = meshes_.emplace(segments, viz::build_unit_meshes(segments, kCoarseSegments)).first;
  return it->second;
}

const FrameNodes::Geometry& FrameNodes::geometry(viz::Shape shape, viz::Detail detail,
                                                 int segments) {
  const auto key = std::tuple(static_cast<int>(shape), static_cast<int>(detail), segments);
  if (const auto it = geometry_.find(key); it != geometry_.end()) return it->second;
  const viz::UnitMeshes& unit = meshes(segments);
  const viz::MeshRange& range = unit.range(shape, detail);
  const auto first = unit.indices.begin() + range.first_index;
  const std::span<const std::uint32_t> indices(&*first, range.index_count);
  Geometry g;
  g.first_vertex = *std::min_element(indices.begin(), indices.end());
  g.vertex_count = *std::max_element(indices.begin(), indices.end()) - g.first_vertex + 1;
  std::vector<float> positions, normals;
  for (std::uint32_t v = g.first_vertex; v < g.first_vertex + g.vertex_count; ++v) {
    const viz::MeshVertex& mv = unit.vertices[v];
    positions.insert(positions.end(), {mv.position.x, mv.position.y, mv.position.z});
    normals.insert(normals.end(), {mv.normal.x, mv.normal.y, mv.normal.z});
  }
  g.position = doc_.add_floats(positions, 3, TINYGLTF_TARGET_ARRAY_BUFFER, true);
  g.normal = doc_.add_floats(normals, 3, TINYGLTF_TARGET_ARRAY_BUFFER, false);
  return geometry_[key] = g;
}

int FrameNodes::indices_of(viz::Shape shape, viz::Detail detail, int segments) {
  Geometry& g =
      geometry_.at(std::tuple(static_cast<int>(shape), static_cast<int>(detail), segments));
  if (g.indices < 0) {  // made on first use: a sectored cone has its own, per colour
    const viz::UnitMeshes& unit = meshes(segments);
    const viz::MeshRange& range = unit.range(shape, detail);
    std::vector<std::uint32_t> local(unit.indices.begin() + range.first_index,
                                     unit.indices.begin() + range.first_index + range.index_count);
    for (std::uint32_t& i : local) i -= g.first_vertex;
    g.indices = doc_.add_indices(local);
  }
  return g.indices;
}

int FrameNodes::mesh_of(const viz::MeshInstance& m, viz::Detail detail) {
  const Shading shading = m.lit ? Shading::Lit : Shading::Unlit;
  const bool sectored = m.shape == viz::Shape::Cone && m.sectors > 0 && !m.sector_colors.empty();
  const int segments = segments_for(m);
  const Geometry& g = geometry(m.shape, detail, segments);
  tinygltf::Primitive base;
  base.attributes = {{"POSITION", g.position}, {"NORMAL", g.normal}};
  base.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh mesh;
  mesh.name = shape_name(m);
  if (!sectored) {
    const int material = doc_.material(m.color, shading);
    const auto key = std::tuple(static_cast<int>(m.shape), static_cast<int>(detail), material);
    if (const auto it = mesh_cache_.find(key); it != mesh_cache_.end()) return it->second;
    base.indices = indices_of(m.shape, detail, segments);
    base.material = material;
    mesh.primitives.push_back(base);
    return mesh_cache_[key] = doc_.add_mesh(std::move(mesh));
  }
  // The sectors as the shader colours them: sector i covers the local angles atan2(y, x) in
  // [i, i + 1) · 2π / sectors and takes colour i mod (number of colours).
  const viz::UnitMeshes& unit = meshes(segments);
  const viz::MeshRange& range = unit.range(m.shape, detail);
  const std::size_t colours = m.sector_colors.size();
  std::vector<std::vector<std::uint32_t>> by_colour(colours);
  for (std::uint32_t i = 0; i < range.index_count; i += 3) {
    glm::vec3 centre(0.0f);
    for (std::uint32_t j = 0; j < 3; ++j)
      centre += unit.vertices[unit.indices[range.first_index + i + j]].position;
    double angle = std::atan2(static_cast<double>(centre.y), static_cast<double>(centre.x));
    if (angle < 0) angle += 2 * std::numbers::pi;
    const auto sector = static_cast<std::size_t>(angle * m.sectors / (2 * std::numbers::pi));
    for (std::uint32_t j = 0; j < 3; ++j)
      by_colour[sector % colours].push_back(unit.indices[range.first_index + i + j] -
                                            g.first_vertex);
  }
  for (std::size_t c = 0; c < colours; ++c) {
    if (by_colour[c].empty()) continue;
    tinygltf::Primitive p = base;
    p.indices = doc_.add_indices(by_colour[c]);
    p.material = doc_.material(m.sector_colors[c], shading);
    mesh.primitives.push_back(std::move(p));
  }
  return doc_.add_mesh(std::move(mesh));
}

void FrameNodes::add_instance(const viz::MeshInstance& m, int parent, const std::string& name) {
  const viz::Detail detail =
      largest_axis(m.transform) < kCoarseBelow ? viz::Detail::Coarse : viz::Detail::Fine;
  tinygltf::Node node;
  node.name = name.empty() ? shape_name(m) : name;
  node.mesh = mesh_of(m, detail);
  node.matrix = matrix_of(m.transform);
  doc_.add_node(std::move(node), parent);
}

void FrameNodes::add_grid(std::span<const viz::Polyline* const> circles, int parent) {
  tinygltf::Mesh mesh;
  mesh.name = "sphere grid";
  for (const viz::Polyline* circle : circles) {
    tinygltf::Primitive p;
    p.mode = TINYGLTF_MODE_LINE_LOOP;
    p.attributes["POSITION"] =
        doc_.add_floats(floats_of(circle->points), 3, TINYGLTF_TARGET_ARRAY_BUFFER, true);
    p.material = doc_.material(circle->colors.front(), Shading::Unlit);
    mesh.primitives.push_back(std::move(p));
  }
  tinygltf::Node node;
  node.name = "sphere grid";
  node.mesh = doc_.add_mesh(std::move(mesh));
  doc_.add_node(std::move(node), parent);
}

void FrameNodes::add_bounds(std::span<const viz::Polyline* const> dashes, int parent) {
  // The dashes as they are drawn, each point to the next a segment (mode LINES), in one
  // primitive: every vertex lies on the circle θ1 or θ2 about k.
  std::vector<float> segments;
  for (const viz::Polyline* dash : dashes)
    for (std::size_t i = 1; i < dash->points.size(); ++i)
      for (const glm::vec3& p : {dash->points[i - 1], dash->points[i]})
        segments.insert(segments.end(), {p.x, p.y, p.z});
  tinygltf::Primitive p;
  p.mode = TINYGLTF_MODE_LINE;
  p.attributes["POSITION"] = doc_.add_floats(segments, 3, TINYGLTF_TARGET_ARRAY_BUFFER, true);
  p.material = doc_.material(dashes.front()->colors.front(), Shading::Unlit);
  tinygltf::Mesh mesh;
  mesh.name = kBoundsName;
  mesh.primitives.push_back(std::move(p));
  tinygltf::Node node;
  node.name = kBoundsName;
  node.mesh = doc_.add_mesh(std::move(mesh));
  doc_.add_node(std::move(node), parent);
}

void FrameNodes::add_trace(const viz::Polyline& line, std::span<const double> times, int parent) {
  tinygltf::Primitive p;
  p.mode = TINYGLTF_MODE_LINE_STRIP;
  p.attributes["POSITION"] =
      doc_.add_floats(floats_of(line.points), 3, TINYGLTF_TARGET_ARRAY_BUFFER, true);
  if (line.colors.size() == line.points.size()) {
    std::vector<std::uint8_t> rgba;
    rgba.reserve(4 * line.colors.size());
    bool translucent = false;
    for (const Color& c : line.colors) {
      const Color l = linear_from_srgb(c);
      rgba.insert(rgba.end(), {byte_of(l.r), byte_of(l.g), byte_of(l.b), byte_of(l.a)});
      translucent = translucent || c.a < 1.0f;
    }
    p.attributes["COLOR_0"] = doc_.add_colors(rgba);
    p.material = doc_.material(Color(1.0f), Shading::Unlit, translucent);
  } else {
    p.material = doc_.material(line.colors.front(), Shading::Unlit);
  }
  // Each point's simulated time, so a viewer can grow the trace with the animation (a custom
  // attribute: glTF viewers that do not know it draw the whole trace).
  if (times.size() == line.points.size()) {
    const std::vector<float> t(times.begin(), times.end());
    p.attributes["_TIME"] = doc_.add_floats(t, 1, TINYGLTF_TARGET_ARRAY_BUFFER, true);
  }
  tinygltf::Mesh mesh;
  mesh.name = kTraceName;
  mesh.primitives.push_back(std::move(p));
  tinygltf::Node node;
  node.name = kTraceName;
  node.mesh = doc_.add_mesh(std::move(mesh));
  doc_.add_node(std::move(node), parent);
}

void FrameNodes::add(const viz::FrameScene& frame, int parent, std::span<const double> times) {
  for (const viz::MeshInstance& m : frame.meshes) add_instance(m, parent, "");
  for (const viz::Arrow& a : frame.arrows) {
    viz::Arrow solid = a;
    solid.shaft_width_px = 0;  // lines have no width in glTF: the shaft as a lit cylinder
    const std::vector<viz::MeshInstance> parts = viz::arrow_meshes(solid);
    if (parts.empty()) continue;
    const viz::Label* label = label_of(a, frame.labels);
    tinygltf::Node node;
    node.name = label ? label->text : "arrow";
    const int arrow = doc_.add_node(std::move(node), parent);
    for (const viz::MeshInstance& m : parts)
      add_instance(m, arrow, m.shape == viz::Shape::Cone ? "head" : "shaft");
  }
  std::vector<const viz::Polyline*> circles, dashes;
  for (const viz::Polyline& line : frame.lines) {
    if (line.points.size() < 2) continue;
    if (line.bound)
      dashes.push_back(&line);
    else if (line.closed)
      circles.push_back(&line);
    else
      add_trace(line, times, parent);
  }
  if (!circles.empty()) add_grid(circles, parent);
  if (!dashes.empty()) add_bounds(dashes, parent);
  for (const viz::Label& label : frame.labels) {
    tinygltf::Node node;
    node.name = "label " + label.text;
    node.translation = {label.anchor.x, label.anchor.y, label.anchor.z};
    node.extras = label_extras(label);
    doc_.add_node(std::move(node), parent);
  }
}

}  // namespace toptrace::gltf
