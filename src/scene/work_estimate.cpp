#include "scene/work_estimate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "physics/body.hpp"
#include "physics/integrator.hpp"
#include "physics/sampling.hpp"
#include "scene/scene_motion.hpp"
#include "util/error.hpp"

namespace toptrace::scene {
namespace {

// What each refusal says after the numbers: the keys that change the estimate.
constexpr const char* kTooFastAdvice = "shorten [simulation].duration or slow the top ([initial])";

std::string too_fast_prefix(const Scene& s) {
  return s.source.string() + ": the top is too fast for its duration: ";
}

// The samples a series or phase figure reads of one variant (figures/observable_figure.cpp:
// every dt from 0 to the duration, 1000 intervals without a dt).
double figure_samples(const Scene& v) {
  const double dt = v.simulation.dt.value_or(v.simulation.duration / 1000);
  return dt > 0 ? std::floor(v.simulation.duration / dt * (1 + 1e-12)) + 1 : 1;
}

bool observable_kind(FigureKind kind) {
  return kind == FigureKind::Series || kind == FigureKind::Phase;
}

}  // namespace

MotionWork motion_work(const Scene& s, double t_end, bool pictures) {
  MotionWork w;
  w.duration = std::clamp(t_end, 0.0, s.simulation.duration);
  const physics::Model model = physics::make_model(s.body, s.gravity);
  const physics::IntegratorOptions& o = s.simulation.integrator;
  w.steps = physics::integration_steps_bound(model, s.initial, o, w.duration);
  w.step_budget = physics::is_fixed_step(o.method) ? 0.0 : static_cast<double>(o.max_steps);
  w.speed_floor = physics::speed_floor(model, s.initial);
  if (pictures) w.trajectory_samples = physics::trajectory_samples_expected(s.initial, w.duration);
  return w;
}

void check_motion_work(const Scene& s, double t_end, bool pictures) {
  const MotionWork w = motion_work(s, t_end, pictures);
  if (w.step_budget > 0 && w.steps > w.step_budget)
    throw InputError(fmt::format(
        "{}integrating {:.4g} s needs at least {:.2g} integrator steps (|Omega| stays above "
        "{:.4g} rad/s, and one {} step turns the body at most {:.4g} rad), more than its budget "
        "of {:.2g} steps; {}",
        too_fast_prefix(s), w.duration, w.steps, w.speed_floor,
        physics::method_name(s.simulation.integrator.method), physics::kMaxAdaptiveStepAngle,
        w.step_budget, kTooFastAdvice));
  if (pictures && w.trajectory_samples > static_cast<double>(physics::kMaxTrajectorySamples))
    throw InputError(fmt::format("{}{}; {}", too_fast_prefix(s),
                                 physics::too_fast_to_draw(w.trajectory_samples, w.duration),
                                 kTooFastAdvice));
}

void check_scene_work(const Scene& s) {
  check_motion_work(s, s.simulation.duration, false);
  check_motion_work(s, latest_output_time(s), true);
}

double figure_points(const Scene& scene, const std::vector<Scene>& variants) {
  if (!scene.figure || !observable_kind(scene.figure->kind)) return 0;
  const double panels =
      scene.figure->kind == FigureKind::Phase ? 1.0 : static_cast<double>(scene.figure->y.size());
  double points = 0;
  for (const Scene& v : variants) points += figure_samples(v) * panels;
  return points;
}

void check_figure_work(const Scene& scene, const std::vector<Scene>& variants) {
  if (!scene.figure) return;
  const FigureDef& def = *scene.figure;
  for (const Scene& v : variants) {
    switch (def.kind) {
      case FigureKind::BodyDiagram:
      case FigureKind::TracePanels:  // a 3D still at `at` and its run record
        check_motion_work(v, def.at.value_or(v.simulation.duration), true);
        break;
      case FigureKind::Video:  // the animation and its run record
        check_motion_work(v, animation_span(v), true);
        break;
      case FigureKind::Series:
      case FigureKind::Phase:  // the samples, then the run record's trajectory
        check_motion_work(v, v.simulation.duration, true);
        break;
      case FigureKind::Equivalence:
        check_motion_work(v, v.simulation.duration, false);
        break;
      case FigureKind::Potential:
      case FigureKind::Frequency:  // closed forms on fixed grids: nothing integrated
        break;
    }
  }
  const double points = figure_points(scene, variants);
  if (points > kMaxFigurePoints)
    throw InputError(fmt::format(
        "{}: figure '{}': {} would plot {:.3g} points ({} variants of duration / dt + 1 samples, "
        "{} panels), more than {:.2g}; make [simulation].dt larger or [simulation].duration "
        "shorter, or draw fewer variants or observables",
        scene.source.string(), def.name, figure_kind_name(def.kind), points, variants.size(),
        def.kind == FigureKind::Phase ? std::size_t{1} : def.y.size(), kMaxFigurePoints));
}

}  // namespace toptrace::scene
