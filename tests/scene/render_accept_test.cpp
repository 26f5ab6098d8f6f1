// Every accepted form of the rendering sections, with the values they must produce; keys not
// written keep the viz/render defaults, and a cone is drawn with its real proportions.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "options/animation_options.hpp"
#include "scene/scene.hpp"

namespace toptrace::scene {
namespace {

constexpr double kDeg = 180 / std::numbers::pi;
const std::string kRenderCone = "[body]\ncone = { mass = 0.1, height = 0.12, radius = 0.06 }\n";
const std::string kRest = "[initial]\nomega = [0.2, 0.0, 66.76]\n[simulation]\nduration = 2.0\n";

Scene parse_render(const std::string& sections, const std::string& body = kRenderCone) {
  return parse_scene(body + kRest + sections, "test.toml");
}

void expect_color(const Color& c, float r, float g, float b, float a) {
  EXPECT_FLOAT_EQ(c.r, r);
  EXPECT_FLOAT_EQ(c.g, g);
  EXPECT_FLOAT_EQ(c.b, b);
  EXPECT_FLOAT_EQ(c.a, a);
}

TEST(RenderAccept, NoSectionsGiveTheDefaults) {
  const Scene s = parse_render("");
  const options::ViewOptions defaults;
  const RenderSettings& r = s.rendering;
  EXPECT_EQ(r.view.camera.azimuth_deg, defaults.camera.azimuth_deg);
  EXPECT_EQ(r.view.camera.position, std::nullopt);
  EXPECT_EQ(r.view.light.direction, defaults.light.direction);
  EXPECT_EQ(r.view.style.background, defaults.style.background);
  EXPECT_EQ(r.view.style.cone_colors, defaults.style.cone_colors);
  EXPECT_EQ(r.view.show.sphere, options::SphereStyle::Grid);
  EXPECT_EQ(r.view.trace.coloring, options::TraceColoring::ByTime);
  EXPECT_EQ(r.view.geometry.k_length, defaults.geometry.k_length);
  EXPECT_EQ(r.render.width, 1280);
  EXPECT_EQ(r.render.height, 720);
  EXPECT_EQ(r.render.msaa, 4);
  EXPECT_EQ(r.render.backend, options::Backend::OSMesa);
  EXPECT_EQ(r.animation.fps, 30);
  EXPECT_EQ(r.animation.speed, 1);
  EXPECT_EQ(r.animation.duration, std::nullopt);
  EXPECT_EQ(r.animation.preset, "veryfast");
  EXPECT_TRUE(r.outputs.empty());
}

// The cone of (an17) is twice as high as wide: 0.8 high, 0.4 wide in world units.
TEST(RenderAccept, ConeIsDrawnWithItsProportions) {
  const Scene s = parse_render("");
  ASSERT_TRUE(s.cone.has_value());
  EXPECT_DOUBLE_EQ(s.cone->mass, 0.1);
  EXPECT_DOUBLE_EQ(s.cone->height, 0.12);
  EXPECT_DOUBLE_EQ(s.cone->radius, 0.06);
  EXPECT_DOUBLE_EQ(s.rendering.view.geometry.cone_height, 0.8);
  EXPECT_DOUBLE_EQ(s.rendering.view.geometry.cone_radius, 0.4);
}

// The low top of cases A and D (h = 2 cm, r = 8 cm) is drawn low: 0.2 high, 0.8 wide.
TEST(RenderAccept, LowConeLooksLow) {
  const Scene s =
      parse_render("", "[body.cone]\nmass = 0.1\nheight = \"2 cm\"\nradius = \"8 cm\"\n");
  EXPECT_DOUBLE_EQ(s.rendering.view.geometry.cone_height, 0.8 * 0.02 / 0.08);
  EXPECT_DOUBLE_EQ(s.rendering.view.geometry.cone_radius, 0.8);
}

TEST(RenderAccept, GeometryOverridesProportionsKeyByKey) {
  const Scene s = parse_render("[view.geometry]\ncone_height = 0.5\n");
  EXPECT_DOUBLE_EQ(s.rendering.view.geometry.cone_height, 0.5);
  EXPECT_DOUBLE_EQ(s.rendering.view.geometry.cone_radius, 0.4);  // still from the proportions
}

TEST(RenderAccept, GeneralBodyKeepsVizGeometry) {
  const Scene s =
      parse_render("", "[body]\ninertia = [2e-3, 3e-3, 4e-3]\nmass = 0.1\ncom = [0.01, 0, 0.05]\n");
  EXPECT_FALSE(s.cone.has_value());
  EXPECT_EQ(s.rendering.view.geometry.cone_height, options::GeometryOptions{}.cone_height);
  EXPECT_EQ(s.rendering.view.geometry.cone_radius, options::GeometryOptions{}.cone_radius);
}

TEST(RenderAccept, CameraOrbit) {
  const Scene s = parse_render(
      "[view.camera]\nazimuth = \"120 deg\"\nelevation = \"-10 deg\"\ndistance = 7\n"
      "target = [0.1, 0, 0]\nup = [0, 1, 0]\nfov = \"40 deg\"\northographic = true\n"
      "ortho_half_height = 2\n");
  const options::CameraOptions& c = s.rendering.view.camera;
  EXPECT_NEAR(c.azimuth_deg, 120, 1e-12);
  EXPECT_NEAR(c.elevation_deg, -10, 1e-12);
  EXPECT_EQ(c.distance, 7);
  EXPECT_EQ(c.target, glm::dvec3(0.1, 0, 0));
  EXPECT_EQ(c.up, glm::dvec3(0, 1, 0));
  EXPECT_NEAR(c.fov_deg, 40, 1e-12);
  EXPECT_TRUE(c.orthographic);
  EXPECT_EQ(c.ortho_half_height, 2);
  EXPECT_FALSE(c.position.has_value());
}

TEST(RenderAccept, CameraAnglesInRadiansAndInlineTable) {
  // An inline table must come before the first [header].
  const Scene s = parse_scene(
      "view = { camera = { azimuth = 1.0, elevation = \"0.5 rad\" } }\n" + kRenderCone + kRest,
      "test.toml");
  EXPECT_NEAR(s.rendering.view.camera.azimuth_deg, kDeg, 1e-12);
  EXPECT_NEAR(s.rendering.view.camera.elevation_deg, 0.5 * kDeg, 1e-12);
}

TEST(RenderAccept, CameraExplicitPosition) {
  const Scene s = parse_render("[view.camera]\nposition = [4, -2, 1.5]\n");
  ASSERT_TRUE(s.rendering.view.camera.position.has_value());
  EXPECT_EQ(*s.rendering.view.camera.position, glm::dvec3(4, -2, 1.5));
}

TEST(RenderAccept, Light) {
  const Scene s = parse_render(
      "[view.light]\ndirection = [0, 1, 1]\nambient = 0\ndiffuse = 1\nspecular = 0.5\n"
      "shininess = 8\n");
  const options::LightOptions& l = s.rendering.view.light;
  EXPECT_EQ(l.direction, glm::dvec3(0, 1, 1));
  EXPECT_EQ(l.ambient, 0);
  EXPECT_EQ(l.diffuse, 1);
  EXPECT_EQ(l.specular, 0.5);
  EXPECT_EQ(l.shininess, 8);
}

TEST(RenderAccept, StyleColoursInEveryForm) {
  const Scene s = parse_render(
      "[view.style]\nbackground = \"#000000\"\nlab_axes = \"#FF8000\"\nk_vector = \"#ff800080\"\n"
      "gravity = [1, 0.5, 0]\nbody_axes = [0, 0, 1, 0.25]\nfixed_point = \"#102030\"\n"
      "trace = \"#112233\"\ntrace_old = \"#445566\"\nsphere_grid = \"#778899aa\"\n"
      "sphere_equator = [0.1, 0.2, 0.3]\nsphere_shell = [0, 0, 0, 0]\nground = \"#ffffff\"\n"
      "label = [1, 1, 1]\n");
  const options::StyleOptions& st = s.rendering.view.style;
  expect_color(st.background, 0, 0, 0, 1);
  expect_color(st.lab_axes, 1, 128 / 255.f, 0, 1);
  expect_color(st.k_vector, 1, 128 / 255.f, 0, 128 / 255.f);
  expect_color(st.gravity, 1, 0.5f, 0, 1);
  expect_color(st.body_axes, 0, 0, 1, 0.25f);
  expect_color(st.fixed_point, 0x10 / 255.f, 0x20 / 255.f, 0x30 / 255.f, 1);
  expect_color(st.trace, 0x11 / 255.f, 0x22 / 255.f, 0x33 / 255.f, 1);
  expect_color(st.trace_old, 0x44 / 255.f, 0x55 / 255.f, 0x66 / 255.f, 1);
  expect_color(st.sphere_grid, 0x77 / 255.f, 0x88 / 255.f, 0x99 / 255.f, 0xaa / 255.f);
  expect_color(st.sphere_equator, 0.1f, 0.2f, 0.3f, 1);
  expect_color(st.sphere_shell, 0, 0, 0, 0);
  expect_color(st.ground, 1, 1, 1, 1);
  expect_color(st.label, 1, 1, 1, 1);
}

TEST(RenderAccept, StyleConeColoursWidthsAndFont) {
  const Scene s = parse_render(
      "[view.style]\ncone_colors = [\"#ff0000\", [0, 1, 0], \"#0000ff80\"]\ncone_sectors = 0\n"
      "trace_width = 4.5\ngrid_width = 1\narrow_width = 0\nlabel_size = 200\n"
      "font = \"DejaVu Serif\"\n");
  const options::StyleOptions& st = s.rendering.view.style;
  ASSERT_EQ(st.cone_colors.size(), 3u);
  expect_color(st.cone_colors[0], 1, 0, 0, 1);
  expect_color(st.cone_colors[1], 0, 1, 0, 1);
  expect_color(st.cone_colors[2], 0, 0, 1, 128 / 255.f);
  EXPECT_EQ(st.cone_sectors, 0);
  EXPECT_FLOAT_EQ(st.trace_width_px, 4.5f);
  EXPECT_FLOAT_EQ(st.grid_width_px, 1.0f);
  EXPECT_FLOAT_EQ(st.arrow_width_px, 0.0f);
  EXPECT_FLOAT_EQ(st.label_size_px, 200.0f);
  EXPECT_EQ(st.font_family, "DejaVu Serif");
}

TEST(RenderAccept, ShowSwitchesAndSphereStyles) {
  const Scene s = parse_render(
      "[view.show]\ncone = false\nfixed_point = false\nground = true\nlab_axes = false\n"
      "k_vector = false\ngravity_vector = false\nbody_axes = true\nr3_axis = false\n"
      "trace = false\nlabels = false\nsphere = \"shell\"\n");
  const options::ShowOptions& sh = s.rendering.view.show;
  EXPECT_FALSE(sh.cone);
  EXPECT_FALSE(sh.fixed_point);
  EXPECT_TRUE(sh.ground);
  EXPECT_FALSE(sh.lab_axes);
  EXPECT_FALSE(sh.k_vector);
  EXPECT_FALSE(sh.gravity_vector);
  EXPECT_TRUE(sh.body_axes);
  EXPECT_FALSE(sh.r3_axis);
  EXPECT_FALSE(sh.trace);
  EXPECT_FALSE(sh.labels);
  EXPECT_EQ(sh.sphere, options::SphereStyle::Shell);
  EXPECT_EQ(parse_render("[view.show]\nsphere = \"none\"\n").rendering.view.show.sphere,
            options::SphereStyle::None);
  EXPECT_EQ(parse_render("[view.show]\nsphere = \"grid\"\n").rendering.view.show.sphere,
            options::SphereStyle::Grid);
}

TEST(RenderAccept, Trace) {
  const Scene s = parse_render(
      "[view.trace]\ncoloring = \"fade\"\ntail = \"500 ms\"\nfade_min_alpha = 0\n"
      "back_alpha = 1\ndim_back = false\n");
  const options::TraceOptions& tr = s.rendering.view.trace;
  EXPECT_EQ(tr.coloring, options::TraceColoring::Fade);
  EXPECT_DOUBLE_EQ(tr.tail_seconds, 0.5);
  EXPECT_EQ(tr.fade_min_alpha, 0.0f);
  EXPECT_EQ(tr.back_alpha, 1.0f);
  EXPECT_FALSE(tr.dim_back);
  EXPECT_EQ(parse_render("[view.trace]\ncoloring = \"solid\"\n").rendering.view.trace.coloring,
            options::TraceColoring::Solid);
}

TEST(RenderAccept, EveryGeometryKey) {
  const Scene s = parse_render(
      "[view.geometry]\ncone_height = 0.7\ncone_radius = 0.2\nlab_axis_length = 1.1\n"
      "k_length = 1.4\ngravity_length = 0.4\ngravity_anchor = [1.2, 0, -0.5]\n"
      "body_axis_length = 0.5\nshaft_radius = 0.01\nhead_length = 0.08\nhead_radius = 0.02\n"
      "tip_radius = 0.03\ngrid_step = \"15 deg\"\nground_radius = 2\n");
  const options::GeometryOptions& g = s.rendering.view.geometry;
  EXPECT_EQ(g.cone_height, 0.7);
  EXPECT_EQ(g.cone_radius, 0.2);
  EXPECT_EQ(g.lab_axis_length, 1.1);
  EXPECT_EQ(g.k_length, 1.4);
  EXPECT_EQ(g.gravity_length, 0.4);
  EXPECT_EQ(g.gravity_anchor, glm::dvec3(1.2, 0, -0.5));
  EXPECT_EQ(g.body_axis_length, 0.5);
  EXPECT_EQ(g.shaft_radius, 0.01);
  EXPECT_EQ(g.head_length, 0.08);
  EXPECT_EQ(g.head_radius, 0.02);
  EXPECT_EQ(g.tip_radius, 0.03);
  EXPECT_NEAR(g.grid_step_deg, 15, 1e-12);
  EXPECT_EQ(g.ground_radius, 2);
}

TEST(RenderAccept, RenderSection) {
  const Scene s = parse_render(
      "[render]\nsize = \"1920x1080\"\nmsaa = 8\nbackend = \"egl\"\ntransparent = true\n"
      "labels = false\n");
  const options::RenderOptions& r = s.rendering.render;
  EXPECT_EQ(r.width, 1920);
  EXPECT_EQ(r.height, 1080);
  EXPECT_EQ(r.msaa, 8);
  EXPECT_EQ(r.backend, options::Backend::EGL);
  EXPECT_TRUE(r.transparent);
  EXPECT_FALSE(r.labels);
  const Scene t = parse_render("[render]\nsize = [640, 2]\nmsaa = 1\nbackend = \"osmesa\"\n");
  EXPECT_EQ(t.rendering.render.width, 640);
  EXPECT_EQ(t.rendering.render.height, 2);
  EXPECT_EQ(t.rendering.render.msaa, 1);
  EXPECT_EQ(t.rendering.render.backend, options::Backend::OSMesa);
  // The x of either case, as --size takes it.
  const Scene u = parse_render("[render]\nsize = \"1280X720\"\n");
  EXPECT_EQ(u.rendering.render.width, 1280);
  EXPECT_EQ(u.rendering.render.height, 720);
}

TEST(RenderAccept, Animation) {
  const Scene s = parse_render(
      "[animation]\nfps = 24\nspeed = 0.25\nduration = \"1.5 s\"\norbit = \"10 deg/s\"\n"
      "hud = false\ncrf = 0\npreset = \"placebo\"\n");
  const options::AnimationOptions& a = s.rendering.animation;
  EXPECT_EQ(a.fps, 24);
  EXPECT_EQ(a.speed, 0.25);
  EXPECT_EQ(a.duration, 1.5);
  EXPECT_NEAR(a.orbit_deg_per_s, 10, 1e-12);
  EXPECT_FALSE(a.hud);
  EXPECT_EQ(a.crf, 0);
  EXPECT_EQ(a.preset, "placebo");
  // The whole simulation, a plain orbit in rad/s, the largest crf and fps.
  const Scene t = parse_render("[animation]\nduration = 2\norbit = -0.1\ncrf = 51\nfps = 240\n");
  EXPECT_EQ(t.rendering.animation.duration, 2.0);
  EXPECT_NEAR(t.rendering.animation.orbit_deg_per_s, -0.1 * kDeg, 1e-12);
  EXPECT_EQ(t.rendering.animation.crf, 51);
  EXPECT_EQ(t.rendering.animation.fps, 240);
}

// length: exactly fps · length frames over the shown duration (speed derived), or with a speed
// written, the duration derived from it.
TEST(RenderAccept, AnimationLength) {
  const options::AnimationOptions a =
      parse_render("[animation]\nlength = \"6 s\"\n").rendering.animation;
  EXPECT_EQ(a.length, 6.0);
  EXPECT_FALSE(a.speed_written);
  EXPECT_DOUBLE_EQ(a.speed, 2.0 * 30 / 179);  // the 2 s simulation in 180 frames
  EXPECT_EQ(options::frame_count(2.0, a.fps, a.speed), 180);
  const options::AnimationOptions b =
      parse_render("[animation]\nfps = 10\nspeed = 0.5\nlength = 3\n").rendering.animation;
  EXPECT_TRUE(b.speed_written);
  EXPECT_EQ(b.speed, 0.5);
  ASSERT_TRUE(b.duration);
  EXPECT_DOUBLE_EQ(*b.duration, 29 * 0.5 / 10);
  EXPECT_EQ(options::frame_count(*b.duration, b.fps, b.speed), 30);
  // No length: as before, N = round(fps · duration / speed) + 1.
  const options::AnimationOptions c = parse_render("[animation]\nfps = 10\n").rendering.animation;
  EXPECT_FALSE(c.length);
  EXPECT_EQ(c.speed, 1);
  EXPECT_EQ(options::frame_count(2.0, c.fps, c.speed), 21);
}

// com = [0, 0, 0]: the body is drawn about the fixed point (elsewhere 0.55 along z(0)).
TEST(RenderAccept, ABodyWhoseCentreOfMassIsTheFixedPointIsDrawnAboutIt) {
  const Scene s =
      parse_render("", "[body]\ninertia = [1e-3, 2e-3, 3e-3]\nmass = 0.1\ncom = [0, 0, 0]\n");
  EXPECT_EQ(s.rendering.view.geometry.center_of_mass, glm::dvec3(0.0));
  const Scene t =
      parse_render("", "[body]\ninertia = [2e-3, 3e-3, 4e-3]\nmass = 0.1\ncom = [0, 0, 0.02]\n");
  EXPECT_EQ(t.rendering.view.geometry.center_of_mass, glm::dvec3(0.0, 0.0, 0.55));
}

TEST(RenderAccept, OutputsInOrder) {
  const Scene s = parse_render(
      "[[output]]\nkind = \"png\"\npath = \"stills/first.png\"\nat = \"600 ms\"\n"
      "[[output]]\nkind = \"png\"\npath = \"./last.png\"\nsize = \"640x360\"\n"
      "[[output]]\nkind = \"mp4\"\npath = \"movie.mp4\"\nsize = [1920, 1080]\n"
      "[[output]]\nkind = \"frames\"\npath = \"frames/\"\n"
      "[[output]]\nkind = \"gltf\"\npath = \"3d/./top.glb\"\n");
  const std::vector<OutputDef>& o = s.rendering.outputs;
  ASSERT_EQ(o.size(), 5u);
  EXPECT_EQ(o[0].kind, OutputDef::Kind::Png);
  EXPECT_EQ(o[0].path, std::filesystem::path("stills/first.png"));
  EXPECT_DOUBLE_EQ(o[0].at, 0.6);
  EXPECT_FALSE(o[0].width.has_value());
  EXPECT_EQ(o[1].path, std::filesystem::path("last.png"));  // normalised
  EXPECT_DOUBLE_EQ(o[1].at, 2.0);                           // default: the whole simulation
  EXPECT_EQ(o[1].width, 640);
  EXPECT_EQ(o[1].height, 360);
  EXPECT_EQ(o[2].kind, OutputDef::Kind::Mp4);
  EXPECT_EQ(o[2].path, std::filesystem::path("movie.mp4"));
  EXPECT_EQ(o[2].width, 1920);
  EXPECT_EQ(o[2].height, 1080);
  EXPECT_EQ(o[3].kind, OutputDef::Kind::Frames);
  EXPECT_EQ(o[3].path, std::filesystem::path("frames/"));
  EXPECT_EQ(o[4].kind, OutputDef::Kind::Gltf);
  EXPECT_EQ(o[4].path, std::filesystem::path("3d/top.glb"));
  EXPECT_FALSE(o[4].width.has_value());
}

TEST(RenderAccept, StillAtBothEndsOfTheSimulation) {
  const Scene s = parse_render(
      "[[output]]\nkind = \"png\"\npath = \"a.png\"\nat = 0\n"
      "[[output]]\nkind = \"png\"\npath = \"b.png\"\nat = \"2 s\"\n");
  EXPECT_EQ(s.rendering.outputs[0].at, 0.0);
  EXPECT_EQ(s.rendering.outputs[1].at, 2.0);
}

}  // namespace
}  // namespace toptrace::scene
