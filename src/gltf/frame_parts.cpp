#include "gltf/frame_parts.hpp"

#include "physics/sampling.hpp"
#include "viz/animation_frames.hpp"
#include "viz/build_frame.hpp"
#include "viz/traced_axis.hpp"

namespace toptrace::gltf {
namespace {

// The switches of the parts fixed in the body; the others show what is fixed in the lab.
options::ShowOptions body_only(options::ShowOptions s) {
  s.fixed_point = s.ground = s.lab_axes = s.k_vector = s.gravity_vector = s.trace = false;
  s.sphere = options::SphereStyle::None;
  return s;
}

options::ShowOptions lab_only(options::ShowOptions s) {
  s.cone = s.center_of_mass = s.r3_axis = s.body_axes = false;
  return s;
}

}  // namespace

FrameParts frame_parts(const physics::Trajectory& trajectory, const options::ViewOptions& view,
                       double duration) {
  // The axis [view.trace].axis names, drawn and traced as the still and the video draw it (one
  // definition: viz::traced_axis_view), the body at rest (no sweep of the sectors).
  const viz::TracedAxis axis = viz::traced_axis(trajectory.model(), view.trace.axis);
  const viz::AxisView body_axis = viz::traced_axis_view(axis);
  const viz::AxisView lab_axis =
      viz::traced_axis_view(axis, 0, viz::bound_angles(trajectory, axis, view.trace));
  const Eigen::Vector3d& k = trajectory.model().k;
  const glm::dvec3 k_lab(k.x(), k.y(), k.z());
  // R = 1: the body's parts come out in body axes, the lab's as they are.
  const glm::dmat3 identity(1.0);

  FrameParts parts;
  options::ViewOptions body = view;
  body.show = body_only(view.show);
  parts.body = viz::build_frame(identity, k_lab, {}, body, {}, body_axis);

  options::ViewOptions lab = view;
  lab.show = lab_only(view.show);
  lab.trace.tail_seconds = 0;  // a plain viewer shows the whole trace
  if (view.show.trace) parts.trace = viz::trace_points(trajectory, 0, duration, 0.5, axis.body);
  parts.lab =
      viz::build_frame(identity, k_lab, parts.trace.points, lab, parts.trace.times, lab_axis);
  return parts;
}

}  // namespace toptrace::gltf
