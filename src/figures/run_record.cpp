#include "figures/run_record.hpp"

#include "physics/integrator.hpp"
#include "physics/invariants.hpp"
#include "physics/nutation_bounds.hpp"
#include "physics/sampling.hpp"
#include "util/angles.hpp"
#include "viz/traced_axis.hpp"

namespace toptrace::figures {

RunRecord make_run_record(const std::string& title, const scene::Scene& scene,
                          const physics::Trajectory& trajectory, double duration) {
  RunRecord run;
  run.title = title;
  run.integrator = std::string(physics::method_name(scene.simulation.integrator.method));
  run.duration = duration;
  physics::InvariantTracker tracker(trajectory.model(), trajectory.states().front());
  for (const physics::State& s : trajectory.states()) tracker.add(s);
  run.drift = tracker.drift();
  // The axis and circles the picture draws (viz::still_frame, viz::AnimationFrames).
  const viz::TracedAxis axis =
      viz::traced_axis(trajectory.model(), scene.rendering.view.trace.axis);
  run.traced_axis = axis.key;
  const physics::NutationBounds bounds =
      physics::nutation_bounds(trajectory, Eigen::Vector3d(axis.body.x, axis.body.y, axis.body.z));
  run.theta_bounds_deg = {bounds.range.min * kDegPerRad, bounds.range.max * kDegPerRad};
  run.bounds_from_cubic = bounds.from_cubic;
  return run;
}

}  // namespace toptrace::figures
