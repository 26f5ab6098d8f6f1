#pragma once
// A scene's motion as a binary glTF 2.0 file (.glb), written by tinygltf: the body as the
// renderer draws it (the cone with its sectors, or the ellipsoid; the traced axis' rod and tip),
// the fixed point, the lab axes and k, the sphere's grid, the trace of the axis [view.trace].axis
// names (each point with its time as the custom attribute _TIME), with [view.trace].bounds the
// circles θ1, θ2 it moves between (a mesh of lines, "bounds"), the scene's camera and labels, and
// the motion as an animation of the body node's rotation R(t) over the animation's span, in
// simulated seconds.
//
// Nodes: "lab frame" (a root turning the camera's up axis to glTF's +Y) holds the lab's parts,
// the camera and "body", whose rotation is R(t) (R(0) at rest) and which holds the body's parts.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "options/view_options.hpp"
#include "util/atomic_file.hpp"

namespace toptrace::physics {
class Trajectory;
}  // namespace toptrace::physics

namespace toptrace::gltf {

inline constexpr const char* kLabNodeName = "lab frame";
inline constexpr const char* kBodyNodeName = "body";
inline constexpr const char* kTraceName = "trace";    // the trace's node and mesh, with _TIME
inline constexpr const char* kBoundsName = "bounds";  // the circles θ1, θ2 ([view.trace].bounds)

struct GlbStats {
  std::size_t keys = 0;            // rotation keys of the body
  double duration = 0;             // s, animated
  double max_omega = 0;            // rad/s, the fastest |Ω|
  double keys_per_revolution = 0;  // the fewest, at the fastest |Ω| (≥ kMinKeysPerRevolution)
  double worst_error_deg = 0;      // slerp against the dense output, at the checks
  double worst_error_t = 0;        // s
  std::size_t trace_points = 0;
  std::size_t bytes = 0;  // of the file
};

struct Glb {
  std::vector<std::uint8_t> bytes;  // the .glb file
  GlbStats stats;
};

// The motion of `trajectory` on [0, duration] as `view` draws it; `title` names the scene,
// `aspect` (width / height) is the camera's.
Glb motion_glb(const physics::Trajectory& trajectory, const options::ViewOptions& view,
               double duration, const std::string& title, double aspect);

// Writes the file whole or not at all (AtomicFile), confined to `root` when given.
void write_glb(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes,
               const OutputRoot& root);

// "1201 rotation keys over 2.5 s (at least 8.0 per revolution at the fastest |Ω| = 20.1 rev/s),
// slerp within 0.083° of R(t) (worst at t = 1.234 s), 4512 trace points, 312 KiB".
std::string describe(const GlbStats& stats);

// Memory motion_glb needs at most besides the trajectory, for `keys` keys and `trace_points`
// points: the points as viz and the file hold them, the keys, the meshes, the file twice.
double glb_memory_bytes(double keys, double trace_points);

}  // namespace toptrace::gltf
