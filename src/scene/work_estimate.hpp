#pragma once
// The work a command will do with a scene's motion, estimated before it starts, and the one
// refusal of a motion that is too much for its duration (InputError, exit code 2, nothing
// written), in the same words from every command that integrates or draws: `simulate`,
// `render` (--png, --mp4, --gltf, --frames), `figures` (each kind), `sweep` (each job, all of
// them before the first) and `check`. The memory of a render's pictures is pipeline's
// (pipeline/memory_estimate.hpp); this is what every command shares below it.
//
// Each bound is cheap (closed forms of the initial state, no integration) and honest:
// - integration: at least physics::integration_steps_bound steps; more than the integrator's
//   budget (IntegratorOptions::max_steps, adaptive methods) is refused, since the run would
//   stop there after minutes of work. Fixed-step methods take duration / step steps, which the
//   scene layer bounds (options::kMaxFixedSteps).
// - pictures: about physics::trajectory_samples_expected samples, more than
//   physics::kMaxTrajectorySamples refused (the Trajectory itself would refuse it).
// - a series or phase figure: samples × variants × panels plotted points (its CSV's rows), more
//   than kMaxFigurePoints refused (memory ~ 0.3 kB and CSV ~ 50 bytes a point).
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace toptrace::scene {

// The most points a series or phase figure plots (and rows its CSV holds): 1000 times its
// default (1000 samples), ~300 MB of memory and ~50 MB of CSV.
inline constexpr double kMaxFigurePoints = 1e6;

struct MotionWork {
  double duration = 0;            // s, integrated
  double steps = 0;               // at least this many integrator steps
  double step_budget = 0;         // the integrator's budget (0: none)
  double speed_floor = 0;         // rad/s, |Ω| never below it
  double trajectory_samples = 0;  // about this many for the pictures (0: none drawn)
};

// The work of integrating `scene` over [0, t_end] (clamped to its duration), and with
// `pictures` of drawing it.
MotionWork motion_work(const Scene& scene, double t_end, bool pictures);

// InputError "<scene>: the top is too fast for its duration: ..." naming what was estimated, the
// limit and the keys to change, when motion_work exceeds a limit. `pictures`: the trajectory
// the pictures are drawn from, too (render, figures' 3D panels, videos and run records).
void check_motion_work(const Scene& scene, double t_end, bool pictures);

// Both checks `simulate` and `render` make of a scene as it is (its duration, its [[output]]
// list): what `check` and `sweep` (each job, before the first) refuse.
void check_scene_work(const Scene& scene);

// The plotted points of a series or phase figure of `variants` (load_figure_variants); 0 for
// other kinds.
double figure_points(const Scene& scene, const std::vector<Scene>& variants);

// Everything `toptrace figures` will integrate and draw for this figure scene, checked as
// check_motion_work and kMaxFigurePoints do, before any of it is done.
void check_figure_work(const Scene& scene, const std::vector<Scene>& variants);

}  // namespace toptrace::scene
