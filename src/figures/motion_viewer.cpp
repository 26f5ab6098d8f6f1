#include "figures/motion_viewer.hpp"

#include <openssl/evp.h>

#include <array>
#include <iterator>
#include <nlohmann/json.hpp>

#include "figures/viewer_script.hpp"
#include "gltf/motion_glb.hpp"
#include "options/animation_options.hpp"
#include "physics/observable_registry.hpp"
#include "physics/sampling.hpp"
#include "pipeline/render_job.hpp"
#include "scene/scene_motion.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/input_file.hpp"
#include "viz/camera.hpp"
#include "viz/hud.hpp"
#include "viz/traced_axis.hpp"

namespace toptrace::figures {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

// Debian's libjs-three (r111): the classic-script builds, which run from file://.
struct LibraryFile {
  const char* installed;
  const char* copy;  // in the set's three/
};
constexpr std::array kThreeFiles = {
    LibraryFile{"/usr/share/javascript/three/three.min.js", "three.min.js"},
    LibraryFile{"/usr/share/javascript/three/examples/js/loaders/GLTFLoader.js", "GLTFLoader.js"},
    LibraryFile{"/usr/share/javascript/three/examples/js/controls/OrbitControls.js",
                "OrbitControls.js"},
    LibraryFile{"/usr/share/doc/libjs-three/copyright", "LICENSE"},  // MIT, with authors
};
constexpr const char* kViewerScriptFile = "viewer.js";

std::string base64(const std::vector<std::uint8_t>& bytes) {
  std::string text(4 * ((bytes.size() + 2) / 3) + 1, '\0');
  const int n = EVP_EncodeBlock(reinterpret_cast<unsigned char*>(text.data()), bytes.data(),
                                static_cast<int>(bytes.size()));
  text.resize(static_cast<std::size_t>(n));
  return text;
}

json vec(const glm::dvec3& v) {
  return json::array({v.x, v.y, v.z});
}

std::string hex(const Color& c) {
  const auto byte = [](float x) {
    return static_cast<int>(std::lround(std::clamp(x, 0.0f, 1.0f) * 255));
  };
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  return text;
}

// θ, φ̇, ψ̇ of the traced axis ([view.trace].axis) at each frame of the scene's video, as its HUD
// shows them: φ̇ and ψ̇ in [view.hud] units (phi_dot, psi_dot, rate_unit, rate_decimals) and, as
// every version wrote them, in rev/s (phi_dot_rev_s, psi_dot_rev_s).
json hud_samples(const scene::Scene& s, const physics::Trajectory& trajectory,
                 const viz::TracedAxis& traced) {
  const options::AnimationOptions& a = s.rendering.animation;
  const double span = scene::animation_span(s);
  const glm::dvec3 axis = traced.body;
  const physics::ObservableKind rate = physics::observable("phi_dot").kind;
  const physics::UnitChoice unit = physics::shown_unit(rate, s.rendering.view.hud.rate_unit);
  const double per_rev_s =
      unit.per_si / physics::find_unit(rate, physics::kDefaultHudRateUnit)->per_si;
  json t = json::array(), theta = t, phi_dot = t, psi_dot = t, phi_dot_shown = t, psi_dot_shown = t;
  const std::int64_t frames = options::frame_count(span, a.fps, a.speed);
  for (std::int64_t k = 0; k < frames; ++k) {
    const double time = options::frame_time(k, span, a.fps, a.speed);
    const viz::HudValues v = viz::hud_values(trajectory.model(), trajectory.at(time), axis);
    t.push_back(time);
    theta.push_back(v.theta_deg);
    phi_dot.push_back(v.phi_dot_rev_s);
    psi_dot.push_back(v.psi_dot_rev_s);
    phi_dot_shown.push_back(v.phi_dot_rev_s * per_rev_s);
    psi_dot_shown.push_back(v.psi_dot_rev_s * per_rev_s);
  }
  return {{"axis", traced.key},
          {"theta_symbol", viz::theta_symbol(traced)},
          {"t", t},
          {"theta_deg", theta},
          {"phi_dot_rev_s", phi_dot},
          {"psi_dot_rev_s", psi_dot},
          {"rate_unit", std::string(unit.name)},
          {"rate_decimals", unit.decimals},
          {"phi_dot", phi_dot_shown},
          {"psi_dot", psi_dot_shown}};
}

json view_data(const scene::Scene& s, const physics::Trajectory& trajectory,
               const std::vector<std::uint8_t>& glb) {
  const options::ViewOptions& view = s.rendering.view;
  const viz::Camera camera = viz::Camera::from_options(view.camera);
  const Eigen::Vector3d& k = trajectory.model().k;
  // The axis the glTF traces and the video's HUD describes (one definition, viz::traced_axis).
  const viz::TracedAxis axis = viz::traced_axis(trajectory.model(), view.trace.axis);
  return {{"glb", base64(glb)},
          {"lab_node", gltf::kLabNodeName},
          {"body_node", gltf::kBodyNodeName},
          {"trace_node", gltf::kTraceName},
          {"duration", scene::animation_span(s)},
          {"speed", s.rendering.animation.speed},
          {"tail", view.trace.tail_seconds},
          {"camera",
           {{"eye", vec(camera.eye)},
            {"target", vec(camera.target)},
            {"up", vec(camera.up)},
            {"fov_deg", camera.fov_deg},
            {"orthographic", camera.orthographic},
            {"ortho_half_height", camera.ortho_half_height},
            {"near", camera.near_plane},
            {"far", camera.far_plane}}},
          {"k", json::array({k.x(), k.y(), k.z()})},
          {"light",
           {{"direction", vec(view.light.direction)},
            {"ambient", view.light.ambient},
            {"diffuse", view.light.diffuse}}},
          {"background", hex(view.style.background)},
          {"hud", hud_samples(s, trajectory, axis)}};
}

std::string read_installed(const char* path) {
  try {  // an installed file, not the user's: a failure is exit 1
    return read_input_file(path, std::size_t{64} << 20, "three.js file");
  } catch (const InputError& e) {
    throw RuntimeError(std::string(e.what()) +
                       " (the page's 3D view needs three.js: install the Debian package "
                       "libjs-three)");
  }
}

}  // namespace

std::vector<std::string> motion_view_files(const std::string& name) {
  return {name + ".glb", name + ".viewer.js"};
}

std::vector<std::string> write_motion_view(const pipeline::SceneRenderer& renderer,
                                           const std::string& name, const fs::path& dir,
                                           std::string& summary) {
  const std::vector<std::string> files = motion_view_files(name);
  const gltf::Glb glb = renderer.gltf({dir / files[0], dir});
  summary = gltf::describe(glb.stats);
  write_viewer_data(renderer, name, dir, glb.bytes);
  return files;
}

void write_viewer_data(const pipeline::SceneRenderer& renderer, const std::string& name,
                       const fs::path& dir, const std::vector<std::uint8_t>& glb) {
  const std::vector<std::string> files = motion_view_files(name);
  const std::string &glb_file = files[0], &script_file = files[1];
  const json data = view_data(renderer.scene(), renderer.trajectory(), glb);
  write_bytes_atomically(dir / script_file,
                         "// The 3D view of " + name + " (toptrace figures): " + glb_file +
                             " in base64 and the numbers the page shows.\n"
                             "window.toptraceModels = window.toptraceModels || {};\n"
                             "window.toptraceModels[" +
                             json(name).dump() + "] = " + data.dump() + ";\n",
                         dir);
}

void check_viewer_library() {
  for (const LibraryFile& f : kThreeFiles)
    if (!fs::is_regular_file(f.installed))
      throw RuntimeError(std::string(f.installed) +
                         ": not found; the page's 3D view of each video needs three.js r111: "
                         "install the Debian package libjs-three");
}

std::vector<std::string> viewer_script_files() {
  std::vector<std::string> files;
  for (const LibraryFile& f : kThreeFiles)
    files.push_back(std::string(kViewerLibraryFolder) + "/" + f.copy);
  files.push_back(kViewerScriptFile);
  return files;
}

std::vector<std::string> write_viewer_scripts(const fs::path& dir, const fs::path& library_dir) {
  for (const LibraryFile& f : kThreeFiles)
    write_bytes_atomically(library_dir / f.copy, read_installed(f.installed), library_dir);
  write_bytes_atomically(dir / kViewerScriptFile, viewer_script(), dir);
  return viewer_script_files();
}

}  // namespace toptrace::figures
