#include "viz/unit_meshes.hpp"

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <utility>

namespace toptrace::viz {

namespace {

class UnitMeshBuilder {
 public:
  explicit UnitMeshBuilder(UnitMeshes& m) : m_(m) {}
  std::uint32_t vertex(glm::vec3 p, glm::vec3 n) {
    m_.vertices.push_back({p, glm::normalize(n)});
    return static_cast<std::uint32_t>(m_.vertices.size() - 1);
  }
  // Orders the triangle so its face normal agrees with its vertex normals (outside = CCW).
  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    const auto& v = m_.vertices;
    const glm::vec3 face = glm::cross(v[b].position - v[a].position, v[c].position - v[a].position);
    const glm::vec3 n = v[a].normal + v[b].normal + v[c].normal;
    if (glm::dot(face, n) < 0.0f) std::swap(b, c);
    m_.indices.insert(m_.indices.end(), {a, b, c});
  }
  void begin(Shape s, Detail d) {
    current_ = &m_.ranges[static_cast<std::size_t>(d)][static_cast<std::size_t>(s)];
    current_->first_index = static_cast<std::uint32_t>(m_.indices.size());
  }
  void end() {
    current_->index_count = static_cast<std::uint32_t>(m_.indices.size()) - current_->first_index;
  }

 private:
  UnitMeshes& m_;
  MeshRange* current_ = nullptr;
};

glm::vec3 ring_point(float angle, float radius, float z) {
  return {radius * std::cos(angle), radius * std::sin(angle), z};
}

// A flat disk of radius 1 at height z facing `up` (+1 or −1).
void add_unit_disk(UnitMeshBuilder& b, int n, float z, float up) {
  const auto centre = b.vertex({0, 0, z}, {0, 0, up});
  for (int i = 0; i <= n; ++i) {
    const float a = 2.0f * std::numbers::pi_v<float> * static_cast<float>(i) / n;
    const auto v = b.vertex(ring_point(a, 1.0f, z), {0, 0, up});
    if (i > 0) b.triangle(centre, v - 1, v);
  }
}

void add_unit_cone(UnitMeshBuilder& b, int n) {
  // Surface r = z, 0 ≤ z ≤ 1: outward normal ∝ (cos a, sin a, −1). The vertex is split per
  // segment so each gets the normal of its own wedge.
  for (int i = 0; i < n; ++i) {
    const float a0 = 2.0f * std::numbers::pi_v<float> * static_cast<float>(i) / n;
    const float a1 = 2.0f * std::numbers::pi_v<float> * static_cast<float>(i + 1) / n;
    const float am = 0.5f * (a0 + a1);
    const auto apex = b.vertex({0, 0, 0}, {std::cos(am), std::sin(am), -1});
    const auto r0 = b.vertex(ring_point(a0, 1, 1), {std::cos(a0), std::sin(a0), -1});
    const auto r1 = b.vertex(ring_point(a1, 1, 1), {std::cos(a1), std::sin(a1), -1});
    b.triangle(apex, r0, r1);
  }
  add_unit_disk(b, n, 1.0f, 1.0f);
}

void add_unit_cylinder(UnitMeshBuilder& b, int n) {
  std::uint32_t prev_bottom = 0, prev_top = 0;
  for (int i = 0; i <= n; ++i) {
    const float a = 2.0f * std::numbers::pi_v<float> * static_cast<float>(i) / n;
    const glm::vec3 normal{std::cos(a), std::sin(a), 0};
    const auto bottom = b.vertex(ring_point(a, 1, 0), normal);
    const auto top = b.vertex(ring_point(a, 1, 1), normal);
    if (i > 0) {
      b.triangle(prev_bottom, bottom, top);
      b.triangle(prev_bottom, top, prev_top);
    }
    prev_bottom = bottom;
    prev_top = top;
  }
  add_unit_disk(b, n, 0.0f, -1.0f);
  add_unit_disk(b, n, 1.0f, 1.0f);
}

void add_unit_sphere(UnitMeshBuilder& b, int n) {
  const int rings = n / 2;
  std::vector<std::uint32_t> previous, current;
  for (int j = 0; j <= rings; ++j) {
    const float theta = std::numbers::pi_v<float> * static_cast<float>(j) / rings;
    current.clear();
    for (int i = 0; i <= n; ++i) {
      const float a = 2.0f * std::numbers::pi_v<float> * static_cast<float>(i) / n;
      const glm::vec3 p{std::sin(theta) * std::cos(a), std::sin(theta) * std::sin(a),
                        std::cos(theta)};
      current.push_back(b.vertex(p, p));
    }
    if (j > 0) {
      for (int i = 0; i < n; ++i) {
        if (j > 1) b.triangle(previous[i], previous[i + 1], current[i + 1]);
        if (j < rings) b.triangle(previous[i], current[i + 1], current[i]);
      }
    }
    std::swap(previous, current);
  }
}

}  // namespace

UnitMeshes build_unit_meshes(int fine, int coarse) {
  UnitMeshes m;
  UnitMeshBuilder b(m);
  for (const auto& [detail, n] :
       {std::pair{Detail::Fine, fine}, std::pair{Detail::Coarse, coarse}}) {
    b.begin(Shape::Cone, detail);
    add_unit_cone(b, n);
    b.end();
    b.begin(Shape::Cylinder, detail);
    add_unit_cylinder(b, n / 2);
    b.end();
    b.begin(Shape::Sphere, detail);
    add_unit_sphere(b, n / 2);
    b.end();
    b.begin(Shape::Disk, detail);
    add_unit_disk(b, n, 0.0f, 1.0f);
    b.end();
  }
  return m;
}

}  // namespace toptrace::viz
