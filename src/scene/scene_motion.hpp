#pragma once
// What a scene's pictures need of its motion: how far to simulate and the trajectory they are
// drawn from. `toptrace render` and the golden tests both start here, so they draw the same.
#include "physics/sampling.hpp"
#include "scene/scene.hpp"

namespace toptrace::scene {

// The simulated span the scene's animation shows: [animation].duration, else the simulation's.
double animation_span(const Scene& scene);

// The latest simulated time the scene's [[output]] list shows (a still's `at`, the animation's
// span), or the duration when it lists none: how far `toptrace render SCENE` simulates.
double latest_output_time(const Scene& scene);

// The scene's motion on [0, min(t_end, duration)], dense enough to draw at any time in it.
physics::Trajectory trajectory_for_pictures(const Scene& scene, double t_end);

}  // namespace toptrace::scene
