#pragma once
// The record of one simulated motion behind a figure (a 3D panel, a video): its integrator and the
// invariants' drift over the trajectory drawn, made in one place for every figure kind.
#include <string>

#include "figures/figure_record.hpp"
#include "scene/scene.hpp"

namespace toptrace::physics {
class Trajectory;
}  // namespace toptrace::physics

namespace toptrace::figures {

// The record of `trajectory`, simulated for `scene`: the scene's integrator and the invariants'
// drift over every state of the trajectory. `duration`: the simulated span the figure shows, s.
RunRecord make_run_record(const std::string& title, const scene::Scene& scene,
                          const physics::Trajectory& trajectory, double duration);

}  // namespace toptrace::figures
