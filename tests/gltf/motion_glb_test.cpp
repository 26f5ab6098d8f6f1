// The .glb of a motion read back by tinygltf's own loader: its node tree, the animation on the
// body node, the body drawn on the renderer's unit meshes with the style's colours (sRGB → linear,
// by the sRGB formula written out here), the cone's sectors each one colour, the trace with its
// times on the unit sphere where R(t) put the axis.
#include "gltf/motion_glb.hpp"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <numbers>
#include <set>

#include "gltf_reading.hpp"
#include "physics/nutation_bounds.hpp"
#include "physics/sampling.hpp"
#include "scene/scene.hpp"
#include "scene/scene_motion.hpp"
#include "temp_dir.hpp"
#include "viz/unit_meshes.hpp"

namespace toptrace::gltf {
namespace {

struct Loaded {
  scene::Scene scene;
  std::unique_ptr<physics::Trajectory> trajectory;
  Glb glb;
  tinygltf::Model model;
};

Loaded load_path(const std::filesystem::path& scene_file) {
  Loaded l;
  l.scene = scene::load_scene(scene_file);
  const double span = scene::animation_span(l.scene);
  l.trajectory =
      std::make_unique<physics::Trajectory>(scene::trajectory_for_pictures(l.scene, span));
  l.glb = motion_glb(*l.trajectory, l.scene.rendering.view, span, l.scene.title, 16.0 / 9);
  std::string err, warn;
  tinygltf::TinyGLTF loader;
  EXPECT_TRUE(loader.LoadBinaryFromMemory(&l.model, &err, &warn, l.glb.bytes.data(),
                                          static_cast<unsigned>(l.glb.bytes.size())))
      << err;
  EXPECT_EQ(warn, "");
  return l;
}

Loaded load(const std::string& scene_file) {
  return load_path(std::string(TOPTRACE_SOURCE_DIR) + "/scenes/" + scene_file);
}

int node_named(const tinygltf::Model& m, const std::string& name) {
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    if (m.nodes[i].name == name) return static_cast<int>(i);
  return -1;
}

using toptrace::testing::read_accessor;

std::vector<std::uint32_t> read_indices(const tinygltf::Model& m, int index) {
  const tinygltf::Accessor& a = m.accessors.at(static_cast<std::size_t>(index));
  if (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
    const std::vector<std::uint16_t> s = read_accessor<std::uint16_t>(m, index);
    return {s.begin(), s.end()};
  }
  return read_accessor<std::uint32_t>(m, index);
}

double srgb_to_linear(double c) {  // IEC 61966-2-1
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

TEST(MotionGlb, BodyNodeUnderTheLabFrameCarriesTheAnimation) {
  const Loaded l = load("awakened_n10.toml");
  const tinygltf::Model& m = l.model;
  ASSERT_EQ(m.scenes.size(), 1u);
  ASSERT_EQ(m.scenes[0].nodes.size(), 1u);
  const int lab = m.scenes[0].nodes[0];
  EXPECT_EQ(m.nodes[static_cast<std::size_t>(lab)].name, kLabNodeName);
  const int body = node_named(m, kBodyNodeName);
  ASSERT_GE(body, 0);
  const auto& children = m.nodes[static_cast<std::size_t>(lab)].children;
  EXPECT_NE(std::find(children.begin(), children.end(), body), children.end());
  // The lab frame turns the camera's up axis (e3) onto glTF's +Y.
  const auto& r = m.nodes[static_cast<std::size_t>(lab)].rotation;
  ASSERT_EQ(r.size(), 4u);
  const Eigen::Vector3d up = Eigen::Quaterniond(r[3], r[0], r[1], r[2]) * Eigen::Vector3d::UnitZ();
  EXPECT_LT((up - Eigen::Vector3d::UnitY()).norm(), 1e-12);

  ASSERT_EQ(m.animations.size(), 1u);
  const tinygltf::Animation& a = m.animations[0];
  ASSERT_EQ(a.channels.size(), 1u);
  EXPECT_EQ(a.channels[0].target_node, body);
  EXPECT_EQ(a.channels[0].target_path, "rotation");
  const tinygltf::AnimationSampler& s = a.samplers[0];
  EXPECT_EQ(s.interpolation, "LINEAR");
  const std::vector<float> times = read_accessor<float>(m, s.input);
  EXPECT_EQ(times.size(), l.glb.stats.keys);
  EXPECT_EQ(times.front(), 0.0f);
  EXPECT_EQ(times.back(), static_cast<float>(scene::animation_span(l.scene)));
  EXPECT_EQ(read_accessor<float>(m, s.output).size(), 4 * times.size());
  // In the scene camera's place: a camera node looking at the target from the eye.
  const int camera = node_named(m, "scene camera");
  ASSERT_GE(camera, 0);
  EXPECT_EQ(m.nodes[static_cast<std::size_t>(camera)].camera, 0);
}

TEST(MotionGlb, ConeIsTheRenderersMeshWithOneColourPerSector) {
  const Loaded l = load("awakened_n10.toml");
  const tinygltf::Model& m = l.model;
  const options::StyleOptions& style = l.scene.rendering.view.style;
  ASSERT_EQ(style.cone_colors.size(), 2u);
  const int cone_node = node_named(m, "cone");
  ASSERT_GE(cone_node, 0);
  const tinygltf::Mesh& cone =
      m.meshes.at(static_cast<std::size_t>(m.nodes[static_cast<std::size_t>(cone_node)].mesh));
  ASSERT_EQ(cone.primitives.size(), style.cone_colors.size());
  const int sectors = style.cone_sectors;
  const int segments = sectors * ((96 + sectors - 1) / sectors);
  const viz::UnitMeshes unit = viz::build_unit_meshes(segments, 24);
  std::size_t triangles = 0;
  for (std::size_t c = 0; c < cone.primitives.size(); ++c) {
    const tinygltf::Primitive& p = cone.primitives[c];
    const std::vector<float> pos = read_accessor<float>(m, p.attributes.at("POSITION"));
    const std::vector<std::uint32_t> idx = read_indices(m, p.indices);
    triangles += idx.size() / 3;
    for (std::size_t i = 0; i < idx.size(); i += 3) {  // every triangle inside a sector of colour c
      double x = 0, y = 0;
      for (int j = 0; j < 3; ++j) x += pos[3 * idx[i + j]], y += pos[3 * idx[i + j] + 1];
      double angle = std::atan2(y, x);
      if (angle < 0) angle += 2 * std::numbers::pi;
      const int sector = static_cast<int>(angle * sectors / (2 * std::numbers::pi));
      EXPECT_EQ(static_cast<std::size_t>(sector) % style.cone_colors.size(), c);
    }
    const auto& factor =
        m.materials.at(static_cast<std::size_t>(p.material)).pbrMetallicRoughness.baseColorFactor;
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(factor[k], srgb_to_linear(style.cone_colors[c][k]), 1e-6) << c << " " << k;
  }
  // All of the renderer's cone and nothing else.
  EXPECT_EQ(triangles, unit.range(viz::Shape::Cone).index_count / 3);
  // Scaled to the view's cone (radius, radius, height) in body axes.
  const auto& t = m.nodes[static_cast<std::size_t>(cone_node)].matrix;
  ASSERT_EQ(t.size(), 16u);
  EXPECT_NEAR(t[0], l.scene.rendering.view.geometry.cone_radius, 1e-12);
  EXPECT_NEAR(t[10], l.scene.rendering.view.geometry.cone_height, 1e-12);
}

TEST(MotionGlb, TracePointsCarryTheirTimesAndLieWhereTheAxisWas) {
  const Loaded l = load("awakened_n10.toml");
  const tinygltf::Model& m = l.model;
  const int trace = node_named(m, "trace");
  ASSERT_GE(trace, 0);
  const tinygltf::Primitive& p =
      m.meshes.at(static_cast<std::size_t>(m.nodes[static_cast<std::size_t>(trace)].mesh))
          .primitives.at(0);
  EXPECT_EQ(p.mode, TINYGLTF_MODE_LINE_STRIP);
  const std::vector<float> pos = read_accessor<float>(m, p.attributes.at("POSITION"));
  const std::vector<float> times = read_accessor<float>(m, p.attributes.at("_TIME"));
  ASSERT_EQ(pos.size(), 3 * times.size());
  EXPECT_EQ(times.size(), l.glb.stats.trace_points);
  EXPECT_EQ(times.front(), 0.0f);
  EXPECT_FLOAT_EQ(times.back(), static_cast<float>(scene::animation_span(l.scene)));
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (i > 0) {
      ASSERT_GE(times[i], times[i - 1]);
    }
    const Eigen::Vector3d axis = l.trajectory->at(times[i]).R.col(2);  // R3 of a Lagrange top
    const Eigen::Vector3d p3(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]);
    EXPECT_LT((p3 - axis).norm(), 2e-6) << "point " << i << " at t = " << times[i];
  }
  EXPECT_TRUE(p.attributes.count("COLOR_0"));  // coloured by time, as [view.trace] says
}

bool child_of(const tinygltf::Model& m, int parent, int node) {
  const auto& c = m.nodes.at(static_cast<std::size_t>(parent)).children;
  return std::find(c.begin(), c.end(), node) != c.end();
}

TEST(MotionGlb, AnyBodyIsDrawnAsTheRendererDrawsIt) {
  // Fig. "Heavy" (a): an asymmetric body drawn as an ellipsoid that turns with the body.
  const Loaded l = load("paper/fig-heavy.toml");
  const tinygltf::Model& m = l.model;
  EXPECT_EQ(node_named(m, "cone"), -1);
  const int ellipsoid = node_named(m, "ellipsoid");
  ASSERT_GE(ellipsoid, 0);
  EXPECT_TRUE(child_of(m, node_named(m, kBodyNodeName), ellipsoid));
  // Its semi-axes along R1, R2, R3 about the centre of mass, as the view gives them.
  const auto& g = l.scene.rendering.view.geometry;
  const auto& t = m.nodes[static_cast<std::size_t>(ellipsoid)].matrix;
  ASSERT_EQ(t.size(), 16u);
  EXPECT_NEAR(t[0], g.ellipsoid_radii.x, 1e-12);
  EXPECT_NEAR(t[5], g.ellipsoid_radii.y, 1e-12);
  EXPECT_NEAR(t[10], g.ellipsoid_radii.z, 1e-12);
  EXPECT_NEAR(t[12], g.center_of_mass.x, 1e-12);
  EXPECT_NEAR(t[14], g.center_of_mass.z, 1e-12);
}

TEST(MotionGlb, AnOffAxisBodyIsDrawnAndTracedAlongItsCentreOfMass) {
  const Loaded l = load("asymmetric_offaxis.toml");
  const tinygltf::Model& m = l.model;
  const int cone = node_named(m, "cone"), body = node_named(m, kBodyNodeName);
  ASSERT_GE(cone, 0);
  EXPECT_TRUE(child_of(m, body, cone));
  // The cone's axis (local z) is z(0), the direction of the centre of mass in the body.
  const auto& t = m.nodes[static_cast<std::size_t>(cone)].matrix;
  const Eigen::Vector3d axis = Eigen::Vector3d(t[8], t[9], t[10]).normalized();
  const Eigen::Vector3d com = l.scene.body.com.normalized();
  EXPECT_LT((axis - com).norm(), 1e-9);
  std::set<std::string> labels;
  for (const tinygltf::Node& n : m.nodes)
    if (n.extras.Has("label")) labels.insert(n.extras.Get("label").Get<std::string>());
  for (const char* text : {"e₁", "e₂", "e₃", "k", "−k", "z"})
    EXPECT_TRUE(labels.count(text)) << text;
  for (const char* name : {"sphere grid", "trace", "fixed point", "scene camera"})
    EXPECT_GE(node_named(m, name), 0) << name;
}

}  // namespace
}  // namespace toptrace::gltf

namespace toptrace::gltf {
namespace {

// The free body of scenes/tumbling_free.toml (com = [0, 0, 0], drawn about the fixed point),
// traced along `axis` with its bounding circles.
Loaded traced_racket(const toptrace::testing::TempDir& dir, const std::string& axis,
                     const std::string& more = "") {
  return load_path(dir.write("racket.toml",
                             "title = \"racket\"\n"
                             "[body]\ninertia = [1.0e-3, 2.0e-3, 3.0e-3]\nmass = 0.1\n"
                             "com = [0, 0, 0]\n[gravity]\ng = 0\n"
                             "[initial]\nomega = [0.001, 10.0, 0.001]\n"
                             "[simulation]\nduration = 3.0\ntolerance = 1e-12\n"
                             "[view.trace]\naxis = \"" +
                                 axis + "\"\nbounds = true\n" + more));
}

const tinygltf::Primitive& only_primitive(const tinygltf::Model& m, const std::string& node) {
  const int n = node_named(m, node);
  EXPECT_GE(n, 0) << node;
  return m.meshes.at(static_cast<std::size_t>(m.nodes.at(static_cast<std::size_t>(n)).mesh))
      .primitives.at(0);
}

class TracedAxisOfTheView : public ::testing::TestWithParam<int> {};

// [view.trace].axis = "R1" / "R2": the trace is that column of R(t) at each point's _TIME (to
// the float32 precision the file stores: positions within 2e-6 of the unit vector, as for R3
// above), its tip is named, and the circles θ1, θ2 of that axis are the mesh "bounds".
TEST_P(TracedAxisOfTheView, TraceAndBoundsAreThoseOfTheAxisTheSceneNames) {
  const int column = GetParam();
  const toptrace::testing::TempDir dir("glb-traced-axis");
  const Loaded l = traced_racket(dir, column == 0 ? "R1" : "R2");
  const tinygltf::Model& m = l.model;
  const tinygltf::Primitive& trace = only_primitive(m, kTraceName);
  const std::vector<float> pos = read_accessor<float>(m, trace.attributes.at("POSITION"));
  const std::vector<float> times = read_accessor<float>(m, trace.attributes.at("_TIME"));
  ASSERT_EQ(pos.size(), 3 * times.size());
  ASSERT_GT(times.size(), 100u);
  double worst = 0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const Eigen::Vector3d axis = l.trajectory->at(times[i]).R.col(column);
    const Eigen::Vector3d p(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]);
    worst = std::max(worst, (p - axis).norm());
  }
  EXPECT_LT(worst, 2e-6);
  // The traced axis' tip carries its name, as in the video.
  const std::string name = column == 0 ? "R₁" : "R₂";
  EXPECT_GE(node_named(m, "label " + name), 0) << name;

  // The bounds: every vertex on the circle θ1 or θ2 of the traced axis about k, both circles
  // there (float32 positions: 1e-6 rad).
  const physics::NutationBounds b =
      physics::nutation_bounds(*l.trajectory, Eigen::Matrix3d::Identity().col(column));
  ASSERT_GT(b.range.max - b.range.min, 0.1);
  const tinygltf::Primitive& bounds = only_primitive(m, kBoundsName);
  EXPECT_EQ(bounds.mode, TINYGLTF_MODE_LINE);
  const std::vector<float> circle = read_accessor<float>(m, bounds.attributes.at("POSITION"));
  ASSERT_GT(circle.size(), 6u);
  const Eigen::Vector3d k = l.trajectory->model().k.normalized();
  std::size_t near_min = 0, near_max = 0;
  for (std::size_t i = 0; i < circle.size(); i += 3) {
    const Eigen::Vector3d v(circle[i], circle[i + 1], circle[i + 2]);
    const double theta = std::acos(std::clamp(v.normalized().dot(k), -1.0, 1.0));
    const bool at_min = std::abs(theta - b.range.min) < 1e-6;
    const bool at_max = std::abs(theta - b.range.max) < 1e-6;
    EXPECT_TRUE(at_min || at_max) << "vertex " << i / 3 << " at " << theta;
    near_min += at_min;
    near_max += at_max;
  }
  EXPECT_GT(near_min, 0u);
  EXPECT_GT(near_max, 0u);
}

INSTANTIATE_TEST_SUITE_P(R1AndR2, TracedAxisOfTheView, ::testing::Values(0, 1));

TEST(MotionGlb, NoBoundsMeshWithoutViewTraceBounds) {
  const Loaded l = load("awakened_n10.toml");
  EXPECT_FALSE(l.scene.rendering.view.trace.bounds);
  EXPECT_EQ(node_named(l.model, kBoundsName), -1);
  EXPECT_GE(node_named(l.model, kTraceName), 0);
}

// com = [0, 0, 0]: the ellipsoid is drawn about the fixed point, not 0.55 along R3.
TEST(MotionGlb, ABodyWhoseCentreOfMassIsTheFixedPointIsDrawnAboutIt) {
  const toptrace::testing::TempDir dir("glb-com-zero");
  const Loaded l = traced_racket(dir, "R2", "[view.geometry]\nbody = \"ellipsoid\"\n");
  const int ellipsoid = node_named(l.model, "ellipsoid");
  ASSERT_GE(ellipsoid, 0);
  const auto& t = l.model.nodes.at(static_cast<std::size_t>(ellipsoid)).matrix;
  ASSERT_EQ(t.size(), 16u);
  EXPECT_EQ(t[12], 0.0);
  EXPECT_EQ(t[13], 0.0);
  EXPECT_EQ(t[14], 0.0);
}

}  // namespace
}  // namespace toptrace::gltf
