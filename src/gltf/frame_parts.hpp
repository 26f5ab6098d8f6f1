#pragma once
// What the glTF file shows, as viz builds it for a frame (so it is drawn as the renderer draws
// it), split by what moves: the body's parts in body axes, for the node the animation turns by
// R(t), and the rest in lab axes, with the whole trace of the animation.
#include "options/view_options.hpp"
#include "viz/frame_scene.hpp"
#include "viz/trajectory_trace.hpp"

namespace toptrace::physics {
class Trajectory;
}  // namespace toptrace::physics

namespace toptrace::gltf {

struct FrameParts {
  viz::FrameScene body;    // body axes: the cone or ellipsoid, the traced axis' rod and tip, the
                           // centre of mass, R1 R2 R3, with their labels
  viz::FrameScene lab;     // lab axes: the fixed point, e1 e2 e3, k, −k, the sphere's grid or
                           // shell, the ground, the circles θ1, θ2 ([view.trace].bounds), the
                           // trace (one polyline, the last of lab.lines)
  viz::TracePoints trace;  // the trace's points and times, one per point of that polyline
};

// The parts of `view` (its [view.show] switches kept) for the motion on [0, duration]; the trace
// is whole (no tail), coloured by time over the animation, of the axis [view.trace].axis names.
FrameParts frame_parts(const physics::Trajectory& trajectory, const options::ViewOptions& view,
                       double duration);

}  // namespace toptrace::gltf
