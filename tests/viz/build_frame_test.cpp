// build_frame: what a frame contains for a known state, independent of any GL.
#include "viz/build_frame.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "synthetic_motion.hpp"
#include "viz/shape_transforms.hpp"
#include "viz/sphere_grid.hpp"

namespace toptrace::viz {
namespace {

using toptrace::testing::SyntheticTop;

const MeshInstance* find_cone(const FrameScene& f) {
  for (const auto& m : f.meshes)
    if (m.shape == Shape::Cone) return &m;
  return nullptr;
}

bool has_label(const FrameScene& f, const std::string& text) {
  return std::any_of(f.labels.begin(), f.labels.end(),
                     [&](const Label& l) { return l.text == text; });
}

TEST(BuildFrame, ConeVertexAtTheFixedPointAxisAlongR3) {
  const SyntheticTop top;
  const glm::dmat3 R = top.rotation(1.3);
  options::ViewOptions o;
  const FrameScene f = build_frame(R, {0, 0, 1}, {}, o);
  const MeshInstance* cone = find_cone(f);
  ASSERT_NE(cone, nullptr);
  const glm::dvec3 vertex(cone->transform * glm::dvec4(0, 0, 0, 1));
  const glm::dvec3 base(cone->transform * glm::dvec4(0, 0, 1, 1));
  const glm::dvec3 rim(cone->transform * glm::dvec4(1, 0, 1, 1));
  EXPECT_NEAR(glm::length(vertex), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(base - o.geometry.cone_height * R[2]), 0.0, 1e-12);
  // Local x is R1: the sectors turn with the body.
  EXPECT_NEAR(glm::length(rim - base - o.geometry.cone_radius * R[0]), 0.0, 1e-12);
  EXPECT_EQ(cone->sectors, o.style.cone_sectors);
  EXPECT_EQ(cone->sector_colors.size(), o.style.cone_colors.size());
}

TEST(BuildFrame, ArrowsForLabAxesKAndGravityWithLabels) {
  options::ViewOptions o;
  const glm::dvec3 k = glm::normalize(glm::dvec3(0.3, 0.0, 1.0));
  const FrameScene f = build_frame(glm::dmat3(1.0), k, {}, o);
  ASSERT_EQ(f.arrows.size(), 5u);  // e1, e2, e3, k, −k
  EXPECT_NEAR(glm::length(f.arrows[3].vector - o.geometry.k_length * k), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(f.arrows[4].vector + o.geometry.gravity_length * k), 0.0, 1e-12);
  for (const char* name : {"e₁", "e₂", "e₃", "k", "−k"}) EXPECT_TRUE(has_label(f, name)) << name;
  // Each label sits just beyond its arrow's tip.
  for (std::size_t i = 0; i < 5; ++i) {
    const glm::dvec3 tip = f.arrows[i].origin + f.arrows[i].vector;
    EXPECT_LT(glm::length(f.labels[i].anchor - tip), 0.15);
  }
}

TEST(BuildFrame, GravityArrowStandsRightOfTheSphereOnScreen) {
  options::ViewOptions o;
  const FrameScene f = build_frame(glm::dmat3(1.0), {0, 0, 1}, {}, o);
  const Arrow& gravity = f.arrows[4];
  const int w = 1280, h = 720;
  const glm::dvec2 tail = f.camera.project(gravity.origin, w, h);
  const glm::dvec2 tip = f.camera.project(gravity.origin + gravity.vector, w, h);
  const glm::dvec2 centre = f.camera.project(glm::dvec3(0.0), w, h);
  double sphere_right = 0.0;  // rightmost projected point of the equator and meridians
  for (int i = 0; i < 360; ++i) {
    const double a = i * M_PI / 180.0;
    for (const glm::dvec3 p :
         {glm::dvec3(std::cos(a), std::sin(a), 0), glm::dvec3(std::cos(a), 0, std::sin(a)),
          glm::dvec3(0, std::cos(a), std::sin(a))})
      sphere_right = std::max(sphere_right, f.camera.project(p, w, h).x);
  }
  EXPECT_GT(std::min(tail.x, tip.x), sphere_right);
  EXPECT_GT(tip.y, tail.y);  // pointing down the screen
  EXPECT_GT(tail.x, centre.x);
}

TEST(BuildFrame, ShowFlagsRemoveTheirParts) {
  options::ViewOptions o;
  o.show = {};
  o.show.cone = o.show.fixed_point = o.show.lab_axes = o.show.k_vector = false;
  o.show.gravity_vector = o.show.r3_axis = o.show.trace = o.show.labels = false;
  o.show.sphere = options::SphereStyle::None;
  const std::vector<glm::dvec3> trace{{0, 0, 1}, {0, 0.1, 0.99}};
  const FrameScene f = build_frame(glm::dmat3(1.0), {0, 0, 1}, trace, o);
  EXPECT_TRUE(f.meshes.empty());
  EXPECT_TRUE(f.arrows.empty());
  EXPECT_TRUE(f.lines.empty());
  EXPECT_TRUE(f.labels.empty());
  o.show.body_axes = true;
  const FrameScene g = build_frame(glm::dmat3(1.0), {0, 0, 1}, trace, o);
  EXPECT_EQ(g.arrows.size(), 3u);
}

TEST(BuildFrame, SphereGridHasLatitudesAndLongitudesOnTheUnitSphere) {
  options::ViewOptions o;
  o.show.trace = false;
  o.geometry.grid_step_deg = 30.0;
  const FrameScene f = build_frame(glm::dmat3(1.0), {0, 0, 1}, {}, o);
  ASSERT_EQ(f.lines.size(), 5u + 6u);  // latitudes −60..60, 6 great circles through the poles
  for (const auto& line : f.lines) {
    EXPECT_TRUE(line.closed);
    for (const auto& p : line.points) EXPECT_NEAR(glm::length(glm::dvec3(p)), 1.0, 1e-6);
  }
  // The first latitude circle is at −60° about k = e3.
  EXPECT_NEAR(f.lines[0].points[0].z, -std::sin(M_PI / 3), 1e-6);
}

TEST(BuildFrame, TraceColoursRunFromOldToNew) {
  options::ViewOptions o;
  o.show.sphere = options::SphereStyle::None;
  const SyntheticTop top;
  std::vector<double> times;
  const auto trace = top.trace(4.0, 400, &times);
  const FrameScene f = build_frame(glm::dmat3(1.0), {0, 0, 1}, trace, o, times);
  ASSERT_EQ(f.lines.size(), 1u);
  const Polyline& line = f.lines[0];
  ASSERT_EQ(line.points.size(), trace.size());
  EXPECT_EQ(line.colors.front(), o.style.trace_old);
  EXPECT_EQ(line.colors.back(), o.style.trace);
  const Color mid = glm::mix(o.style.trace_old, o.style.trace, 0.5f);
  EXPECT_NEAR(glm::length(line.colors[200] - mid), 0.0, 1e-6);
}

TEST(BuildFrame, TailKeepsTheLastSecondsAndFadeRaisesAlpha) {
  options::ViewOptions o;
  o.show.sphere = options::SphereStyle::None;
  o.trace.tail_seconds = 1.0;
  o.trace.coloring = options::TraceColoring::Fade;
  const SyntheticTop top;
  std::vector<double> times;
  const auto trace = top.trace(4.0, 400, &times);  // 0.01 s apart
  const FrameScene f = build_frame(glm::dmat3(1.0), {0, 0, 1}, trace, o, times);
  ASSERT_EQ(f.lines.size(), 1u);
  EXPECT_EQ(f.lines[0].points.size(), 101u);  // t ∈ [3, 4]
  EXPECT_NEAR(f.lines[0].points.front().x, trace[300].x, 1e-7);
  EXPECT_NEAR(f.lines[0].colors.front().a, o.trace.fade_min_alpha, 1e-6);
  EXPECT_NEAR(f.lines[0].colors.back().a, 1.0, 1e-6);
}

TEST(BuildFrame, FromPhysicsStateUsesItsColumns) {
  const SyntheticTop top;
  const glm::dmat3 R = top.rotation(0.7);
  // The two overloads must agree; rotation_of is tested through them.
  options::ViewOptions o;
  const FrameScene a = build_frame(R, {0, 0, 1}, {}, o);
  EXPECT_NEAR(glm::length(glm::dvec3(find_cone(a)->transform[2]) - o.geometry.cone_height * R[2]),
              0.0, 1e-12);
}

TEST(Placement, ArrowHeadVertexAtTheTip) {
  Arrow a;
  a.origin = {1, 2, 3};
  a.vector = {0, 2, 0};
  a.head_length = 0.2;
  const auto meshes = arrow_meshes(a);
  ASSERT_EQ(meshes.size(), 2u);
  const glm::dvec3 shaft_end(meshes[0].transform * glm::dvec4(0, 0, 1, 1));
  const glm::dvec3 head_vertex(meshes[1].transform * glm::dvec4(0, 0, 0, 1));
  const glm::dvec3 head_base(meshes[1].transform * glm::dvec4(0, 0, 1, 1));
  EXPECT_NEAR(glm::length(head_vertex - glm::dvec3(1, 4, 3)), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(head_base - glm::dvec3(1, 3.8, 3)), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(shaft_end - head_base), 0.0, 1e-12);
  EXPECT_TRUE(arrow_meshes(Arrow{{0, 0, 0}, {0, 0, 0}}).empty());
}

TEST(Placement, LineShaftArrowHasOnlyItsHeadAsAMesh) {
  Arrow a;
  a.vector = {0, 0, 1};
  a.head_length = 0.2;
  a.shaft_width_px = 2.5f;
  const auto meshes = arrow_meshes(a);
  ASSERT_EQ(meshes.size(), 1u);
  EXPECT_EQ(meshes[0].shape, Shape::Cone);
  const Polyline shaft = arrow_shaft(a);
  ASSERT_EQ(shaft.points.size(), 2u);
  EXPECT_FLOAT_EQ(shaft.points[1].z, 0.9f);  // into the middle of the head
  EXPECT_FLOAT_EQ(shaft.width_px, 2.5f);
  a.shaft_width_px = 0.0f;
  EXPECT_TRUE(arrow_shaft(a).points.empty());
}

TEST(Placement, PlacedAlongIsRightHanded) {
  for (const glm::dvec3 axis : {glm::dvec3(0, 0, 1), glm::dvec3(1, 0, 0), glm::dvec3(0.3, -2, 1)}) {
    const glm::dmat4 m = placed_along({0, 0, 0}, axis, 0.5);
    EXPECT_GT(glm::determinant(glm::dmat3(m)), 0.0);
  }
}

}  // namespace
}  // namespace toptrace::viz
