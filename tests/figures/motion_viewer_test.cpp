// The page's 3D view of a motion traced along R2 — a free body with com = [0, 0, 0] (a tennis
// racket spun about its middle axis), with its bounding circles: every view reads the same θ at
// the same t. The viewer's HUD names θ(R₂) and holds, at every frame, the θ the video's HUD prints
// (the text the MP4 and its PNG frames draw), to the digit, and its φ̇, ψ̇ in [view.hud] units;
// simulate's CSV (the registry's ObservableReader, simulate's reader) reads the same θ about R2
// and R3; the glTF's trace is R2's, at the θ of the HUD's computation at each point's time (to
// float32, the file's precision); its bounds mesh lies at the θ1, θ2 that figures.json records for
// the run, which hold every θ the HUD shows.
#include "figures/motion_viewer.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "figures/run_record.hpp"
#include "gltf/motion_glb.hpp"
#include "gltf_reading.hpp"
#include "physics/observable_registry.hpp"
#include "physics/sampling.hpp"
#include "pipeline/render_job.hpp"
#include "scene/scene.hpp"
#include "scene/scene_motion.hpp"
#include "temp_dir.hpp"
#include "util/angles.hpp"
#include "viz/animation_frames.hpp"
#include "viz/hud.hpp"

namespace toptrace::figures {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using toptrace::testing::read_accessor;
using toptrace::testing::TempDir;

const std::string kRacketTracedAlongR2 =
    "title = \"racket\"\n"
    "[body]\ninertia = [1.0e-3, 2.0e-3, 3.0e-3]\nmass = 0.1\ncom = [0, 0, 0]\n"
    "[gravity]\ng = 0\n"
    "[initial]\nomega = [0.001, 10.0, 0.001]\n"
    "[simulation]\nduration = 4.0\ntolerance = 1e-12\n"
    "[render]\nsize = \"160x120\"\n"
    "[animation]\nfps = 5\n"
    "[view.trace]\naxis = \"R2\"\nbounds = true\n"
    "[view.hud]\nunits = \"deg/s\"\n";

json viewer_data(const fs::path& script_file) {
  const std::string script = toptrace::testing::read_file(script_file);
  const std::size_t open = script.find(" = {"), close = script.rfind("};");
  EXPECT_NE(open, std::string::npos);
  return json::parse(script.substr(open + 3, close + 1 - open - 3));
}

// "θ(R₂)  =  34.67°" in a HUD text: the number printed after the symbol.
std::string printed_theta(const std::string& hud, const std::string& symbol) {
  const std::size_t at = hud.find(symbol);
  if (at == std::string::npos) return "no " + symbol + " in: " + hud;
  const std::size_t from = hud.find_first_of("-0123456789", hud.find('=', at));
  return hud.substr(from, hud.find("°", from) - from);
}

// "φ̇      =  -12.3 deg/s" in a HUD text: the number printed after the symbol's '='.
std::string printed_rate(const std::string& hud, const std::string& symbol) {
  const std::size_t at = hud.find(symbol + " ");
  if (at == std::string::npos) return "no " + symbol + " in: " + hud;
  const std::size_t from = hud.find_first_of("-0123456789", hud.find('=', at));
  return hud.substr(from, hud.find(' ', from) - from);
}

const tinygltf::Primitive& primitive_of(const tinygltf::Model& m, const std::string& node) {
  for (const tinygltf::Node& n : m.nodes)
    if (n.name == node) return m.meshes.at(static_cast<std::size_t>(n.mesh)).primitives.at(0);
  ADD_FAILURE() << "no node " << node;
  return m.meshes.at(0).primitives.at(0);
}

TEST(MotionViewer, EveryViewOfAMotionTracedAlongR2ReadsTheSameTheta) {
  const TempDir dir("motion-viewer-r2");
  const scene::Scene s = scene::load_scene(dir.write("racket.toml", kRacketTracedAlongR2));
  const double span = scene::animation_span(s);
  const pipeline::SceneRenderer renderer(s, span);
  const physics::Trajectory& trajectory = renderer.trajectory();
  std::string summary;
  write_motion_view(renderer, "racket", dir.path(), summary);

  // The viewer's HUD against the video's, frame by frame.
  const json hud = viewer_data(dir / "racket.viewer.js").at("hud");
  EXPECT_EQ(hud.at("axis"), "R2");
  EXPECT_EQ(hud.at("theta_symbol"), "θ(R₂)");
  EXPECT_EQ(hud.at("rate_unit"), "deg/s");
  viz::AnimationFrames frames(trajectory, s.rendering.view, s.rendering.animation, span, 160, 120);
  ASSERT_EQ(hud.at("t").size(), static_cast<std::size_t>(frames.count()));
  ASSERT_GT(frames.count(), 10);
  double largest_r3_difference = 0;
  for (std::int64_t k = 0; k < frames.count(); ++k) {
    const auto i = static_cast<std::size_t>(k);
    EXPECT_EQ(hud.at("t")[i].get<double>(), frames.time(k));
    const double theta = hud.at("theta_deg")[i].get<double>();
    EXPECT_EQ(printed_theta(frames.hud(k), "θ(R₂)"), fmt::format("{:.2f}", theta)) << "frame " << k;
    // φ̇ and ψ̇ in [view.hud] units, as the video's HUD prints them; rev/s kept beside.
    for (const char* rate : {"phi_dot", "psi_dot"}) {
      const double shown = hud.at(rate)[i].get<double>();
      EXPECT_EQ(printed_rate(frames.hud(k), rate == std::string("phi_dot") ? "φ̇" : "ψ̇"),
                fmt::format("{:.{}f}", shown, hud.at("rate_decimals").get<int>()))
          << rate << ", frame " << k;
      EXPECT_NEAR(shown, hud.at(std::string(rate) + "_rev_s")[i].get<double>() * 360,
                  1e-9 * (1 + std::abs(shown)));
    }
    const double r3 = viz::hud_values(trajectory.model(), trajectory.at(frames.time(k))).theta_deg;
    largest_r3_difference = std::max(largest_r3_difference, std::abs(theta - r3));
  }
  EXPECT_GT(largest_r3_difference, 10.0);  // R3's θ would be another curve: this one is R2's

  // The CSV: `simulate --columns t,theta` reads θ through the registry's ObservableReader about
  // R3 (its columns, its axis); the same reader about the traced axis R2 reads the viewer's θ,
  // and about R3 the θ an R3-traced scene's HUD shows, at each frame's time.
  const std::size_t theta_column = *physics::find_observable("theta");
  const physics::State& initial = trajectory.states().front();
  physics::ObservableReader csv_r3(trajectory.model(), initial, {theta_column});
  physics::ObservableReader csv_r2(trajectory.model(), initial, {theta_column},
                                   Eigen::Vector3d::UnitY());
  std::vector<double> row;
  double hud_min = 180, hud_max = 0;
  for (std::int64_t k = 0; k < frames.count(); ++k) {
    const auto i = static_cast<std::size_t>(k);
    const double t = frames.time(k);
    const double theta = hud.at("theta_deg")[i].get<double>();
    csv_r2.read(t, trajectory.at(t), row);
    EXPECT_NEAR(row.at(0) * kDegPerRad, theta, 1e-9) << "frame " << k;
    csv_r3.read(t, trajectory.at(t), row);
    EXPECT_NEAR(row.at(0) * kDegPerRad,
                viz::hud_values(trajectory.model(), trajectory.at(t)).theta_deg, 1e-9)
        << "frame " << k;
    hud_min = std::min(hud_min, theta);
    hud_max = std::max(hud_max, theta);
  }

  // The glTF beside it: its trace is R2 at the HUD's θ at each point's time (float32 positions
  // and times: 1e-4°).
  tinygltf::Model m;
  std::string err, warn;
  ASSERT_TRUE(
      tinygltf::TinyGLTF().LoadBinaryFromFile(&m, &err, &warn, (dir / "racket.glb").string()))
      << err;
  const tinygltf::Primitive& trace = primitive_of(m, gltf::kTraceName);
  const std::vector<float> pos = read_accessor<float>(m, trace.attributes.at("POSITION"));
  const std::vector<float> times = read_accessor<float>(m, trace.attributes.at("_TIME"));
  ASSERT_EQ(pos.size(), 3 * times.size());
  const Eigen::Vector3d k = trajectory.model().k.normalized();
  double worst = 0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const Eigen::Vector3d p(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]);
    const double theta = std::acos(std::clamp(p.normalized().dot(k), -1.0, 1.0)) * kDegPerRad;
    const double hud_theta =
        viz::hud_values(trajectory.model(), trajectory.at(times[i]), {0.0, 1.0, 0.0}).theta_deg;
    worst = std::max(worst, std::abs(theta - hud_theta));
  }
  EXPECT_LT(worst, 1e-4);

  // Its bounds mesh at θ1, θ2 as figures.json records them (make_run_record writes its
  // traced_axis and theta_bounds_deg), both circles drawn.
  const RunRecord run = make_run_record(s.title, s, trajectory, span);
  EXPECT_EQ(run.traced_axis, "R2");
  ASSERT_GT(run.theta_bounds_deg[1] - run.theta_bounds_deg[0], 10.0);
  // figures.json's θ1, θ2 (the circles the axis moves between) hold every θ the HUD and the
  // viewer show.
  EXPECT_GE(hud_min, run.theta_bounds_deg[0] - 1e-7);
  EXPECT_LE(hud_max, run.theta_bounds_deg[1] + 1e-7);
  const tinygltf::Primitive& bounds = primitive_of(m, gltf::kBoundsName);
  const std::vector<float> circle = read_accessor<float>(m, bounds.attributes.at("POSITION"));
  int on_min = 0, on_max = 0;
  for (std::size_t i = 0; i < circle.size(); i += 3) {
    const Eigen::Vector3d v(circle[i], circle[i + 1], circle[i + 2]);
    const double theta = std::acos(std::clamp(v.normalized().dot(k), -1.0, 1.0)) * kDegPerRad;
    on_min += std::abs(theta - run.theta_bounds_deg[0]) < 1e-4;
    on_max += std::abs(theta - run.theta_bounds_deg[1]) < 1e-4;
  }
  EXPECT_EQ(static_cast<std::size_t>(on_min + on_max), circle.size() / 3);
  EXPECT_GT(on_min, 0);
  EXPECT_GT(on_max, 0);
}

}  // namespace
}  // namespace toptrace::figures
