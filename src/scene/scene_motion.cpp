#include "scene/scene_motion.hpp"

#include <algorithm>

#include "scene/output_kinds.hpp"
#include "scene/work_estimate.hpp"

namespace toptrace::scene {

double animation_span(const Scene& scene) {
  return options::shown_duration(scene.rendering.animation, scene.simulation.duration);
}

double latest_output_time(const Scene& scene) {
  const std::vector<OutputDef>& outputs = scene.rendering.outputs;
  if (outputs.empty()) return scene.simulation.duration;
  double t = 0;
  for (const OutputDef& o : outputs) t = std::max(t, output_end_time(scene, o));
  return t;
}

physics::Trajectory trajectory_for_pictures(const Scene& scene, double t_end) {
  // Refused as bad input before any work (a caller that estimated first never gets here).
  check_motion_work(scene, t_end, true);
  const physics::Model model = physics::make_model(scene.body, scene.gravity);
  return physics::Trajectory(model, scene.initial, scene.simulation.integrator,
                             std::clamp(t_end, 0.0, scene.simulation.duration));
}

}  // namespace toptrace::scene
