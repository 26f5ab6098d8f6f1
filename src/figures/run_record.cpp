#include "figures/figure_record.hpp"

#include <utility>

#include "physics/integrator.hpp"
#include "physics/sampling.hpp"

namespace toptrace::figures {

RunRecord run_record(std::string title, const scene::Scene& scene,
                     const physics::Trajectory& trajectory, double duration) {
  physics::InvariantTracker tracker(trajectory.model(), trajectory.states().front());
  for (const physics::State& s : trajectory.states()) tracker.add(s);
  return {std::move(title), std::string(physics::method_name(scene.simulation.integrator.method)),
          duration, tracker.drift()};
}

}  // namespace toptrace::figures
