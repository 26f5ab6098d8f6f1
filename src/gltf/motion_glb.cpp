#include "gltf/motion_glb.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <glm/geometric.hpp>
#include <numbers>

#include "gltf/document.hpp"
#include "gltf/frame_nodes.hpp"
#include "gltf/frame_parts.hpp"
#include "gltf/rotation_keys.hpp"
#include "options/byte_size.hpp"
#include "physics/sampling.hpp"
#include "toptrace/version.hpp"
#include "util/error.hpp"
#include "viz/camera.hpp"
#include "viz/trajectory_trace.hpp"

namespace toptrace::gltf {
namespace {

// glTF's +Y is up; the root turns the camera's up axis onto it (so k = e3 stands upright in any
// viewer, and Blender, which turns +Y back to its +Z, gets the lab axes exactly).
std::vector<double> up_onto_y(const glm::dvec3& up) {
  const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(
      Eigen::Vector3d(up.x, up.y, up.z).normalized(), Eigen::Vector3d::UnitY());
  return {q.x(), q.y(), q.z(), q.w()};
}

// A glTF camera looks along its node's −Z with +Y up.
int add_camera(Document& doc, const viz::Camera& c, double aspect, int parent) {
  tinygltf::Camera camera;
  camera.name = "scene camera";
  if (c.orthographic) {
    camera.type = "orthographic";
    camera.orthographic.ymag = c.ortho_half_height;
    camera.orthographic.xmag = c.ortho_half_height * aspect;
    camera.orthographic.znear = c.near_plane;
    camera.orthographic.zfar = c.far_plane;
  } else {
    camera.type = "perspective";
    camera.perspective.yfov = c.fov_deg * std::numbers::pi / 180;
    camera.perspective.aspectRatio = aspect;
    camera.perspective.znear = c.near_plane;
    camera.perspective.zfar = c.far_plane;
  }
  doc.model().cameras.push_back(std::move(camera));
  const glm::dvec3 back = glm::normalize(c.eye - c.target);
  const glm::dvec3 right = glm::normalize(glm::cross(c.up, back));
  const glm::dvec3 up = glm::cross(back, right);
  tinygltf::Node node;
  node.name = "scene camera";
  node.camera = static_cast<int>(doc.model().cameras.size() - 1);
  node.matrix = {right.x, right.y, right.z, 0, up.x,    up.y,    up.z,    0,
                 back.x,  back.y,  back.z,  0, c.eye.x, c.eye.y, c.eye.z, 1};
  return doc.add_node(std::move(node), parent);
}

void add_motion(Document& doc, const RotationKeys& keys, int body) {
  std::vector<float> quaternions;
  quaternions.reserve(4 * keys.rotations.size());
  for (const auto& q : keys.rotations) quaternions.insert(quaternions.end(), q.begin(), q.end());
  tinygltf::AnimationSampler sampler;
  sampler.input = doc.add_floats(keys.times, 1, 0, true);  // glTF requires the times' bounds
  sampler.output = doc.add_floats(quaternions, 4, 0, false);
  sampler.interpolation = "LINEAR";  // slerp, for rotations
  tinygltf::AnimationChannel channel;
  channel.sampler = 0;
  channel.target_node = body;
  channel.target_path = "rotation";
  tinygltf::Animation animation;
  animation.name = "motion";
  animation.samplers.push_back(std::move(sampler));
  animation.channels.push_back(std::move(channel));
  doc.model().animations.push_back(std::move(animation));
}

// The fewest keys per revolution at the fastest rotation: at the longest key interval.
double keys_per_revolution(const RotationKeys& keys) {
  double longest = 0;
  for (std::size_t i = 1; i < keys.times.size(); ++i)
    longest = std::max(longest, static_cast<double>(keys.times[i] - keys.times[i - 1]));
  return keys.max_omega > 0 && longest > 0 ? 2 * std::numbers::pi / (keys.max_omega * longest) : 0;
}

}  // namespace

Glb motion_glb(const physics::Trajectory& trajectory, const options::ViewOptions& view,
               double duration, const std::string& title, double aspect) {
  const FrameParts parts = frame_parts(trajectory, view, duration);
  const RotationKeys keys = rotation_keys(trajectory, duration);
  Document doc(std::string("toptrace ") + kVersion);
  doc.model().scenes.front().name = title;

  tinygltf::Node lab;
  lab.name = kLabNodeName;
  lab.rotation = up_onto_y(parts.lab.camera.up);
  const int lab_node = doc.add_node(std::move(lab), -1);
  FrameNodes nodes(doc);
  nodes.add(parts.lab, lab_node, parts.trace.times);
  tinygltf::Node body;
  body.name = kBodyNodeName;
  const auto& q0 = keys.rotations.front();
  body.rotation = {q0[0], q0[1], q0[2], q0[3]};  // R(0), for viewers that do not animate
  const int body_node = doc.add_node(std::move(body), lab_node);
  nodes.add(parts.body, body_node);
  add_camera(doc, parts.lab.camera, aspect, lab_node);
  add_motion(doc, keys, body_node);

  Glb out;
  out.bytes = doc.glb();
  GlbStats& s = out.stats;
  s.keys = keys.times.size();
  s.duration = static_cast<double>(keys.times.back());
  s.max_omega = keys.max_omega;
  s.keys_per_revolution = keys_per_revolution(keys);
  s.worst_error_deg = keys.worst_error_deg;
  s.worst_error_t = keys.worst_error_t;
  s.trace_points = parts.trace.points.size();
  s.bytes = out.bytes.size();
  return out;
}

void write_glb(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes,
               const OutputRoot& root) {
  write_bytes_atomically(
      path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), root);
}

std::string describe(const GlbStats& s) {
  const std::string per_revolution =
      s.max_omega > 0 ? fmt::format(
                            "at least {:.1f} per revolution at the fastest |Ω| = {:.4g} "
                            "rev/s",
                            s.keys_per_revolution, s.max_omega / (2 * std::numbers::pi))
                      : "the body does not turn";
  return fmt::format(
      "{} rotation keys over {:.4g} s ({}), slerp within {:.4g}° of R(t) (worst at t = {:.4g} s; "
      "checked at {} points between every two keys), {} trace points, {}",
      s.keys, s.duration, per_revolution, s.worst_error_deg, s.worst_error_t,
      kErrorChecksPerInterval, s.trace_points,
      options::format_bytes(static_cast<std::uint64_t>(s.bytes)));
}

double glb_memory_bytes(double keys, double trace_points) {
  // Per trace point: viz's point and time and polyline (kTracePointBytes), and 20 bytes in the
  // buffer, the GLB string and the returned bytes each. Per key: its 20 bytes four times over
  // (our keys, the buffer, the string, the bytes). The unit meshes and their copies: < 8 MB.
  return 8e6 + trace_points * (viz::kTracePointBytes + 3 * 20) + keys * 4 * 20;
}

}  // namespace toptrace::gltf
