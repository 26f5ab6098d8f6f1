#pragma once
// The record of one simulated motion behind a figure: its integrator and drift over the
// trajectory drawn, the axis it traces and the circles θ1, θ2 that axis moves between.
#include <string>

#include "figures/figure_record.hpp"
#include "scene/scene.hpp"

namespace toptrace::physics {
class Trajectory;
}

namespace toptrace::figures {

// `duration`: the simulated span the figure shows, s.
RunRecord make_run_record(const std::string& title, const scene::Scene& scene,
                          const physics::Trajectory& trajectory, double duration);

}  // namespace toptrace::figures
