#include "figures/run_record.hpp"

#include "physics/integrator.hpp"
#include "physics/invariants.hpp"
#include "physics/sampling.hpp"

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
  return run;
}

}  // namespace toptrace::figures
