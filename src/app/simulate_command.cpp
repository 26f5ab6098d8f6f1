#include "app/simulate_command.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/sample_writer.hpp"
#include "options/checks.hpp"
#include "physics/body.hpp"
#include "physics/integrator.hpp"
#include "physics/invariants.hpp"
#include "physics/sampling.hpp"
#include "scene/scene.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/interrupt.hpp"
#include "util/same_file.hpp"
#include "util/sample_grid.hpp"

namespace toptrace::app {
namespace {

struct SimulateOptions {
  std::string scene;
  double dt = 0;        // s; used when --dt was given
  double duration = 0;  // s; used when --duration was given
  std::string format = "csv";
  std::string output;  // empty: stdout
  CLI::Option* dt_option = nullptr;
  CLI::Option* duration_option = nullptr;
};

constexpr std::size_t kChunk = 4096;  // samples integrated and written at a time

// The run's span and sample interval: the scene's, overridden by --duration and --dt, each
// through the validator its scene key passes ([simulation].duration, .dt, the step count).
void apply_overrides(const SimulateOptions& o, scene::Scene& s, double& dt) {
  const auto refuse = [](const std::string& where, const options::Problem& problem) {
    if (problem) throw InputError(where + ": " + *problem);
  };
  if (o.duration_option->count() > 0) {
    refuse("--duration", options::check_range("duration", o.duration, options::kDuration));
    s.simulation.duration = o.duration;
    if (physics::is_fixed_step(s.simulation.integrator.method))
      refuse("--duration",
             options::check_fixed_steps(s.simulation.duration, s.simulation.integrator.step));
  }
  dt = s.simulation.dt.value_or(options::kDefaultSampleInterval);
  std::string where = s.simulation.dt ? s.source.string() + ": simulation.dt" : "default dt";
  if (o.dt_option->count() > 0) {
    dt = o.dt;
    where = "--dt";
  }
  refuse(where, options::check_sample_interval(dt, s.simulation.duration));
}

void simulate(const scene::Scene& s, double dt, SampleFormat format, std::ostream& out,
              const std::string& kept) {
  const physics::Model model = physics::make_model(s.body, s.gravity);
  const std::unique_ptr<physics::Integrator> integrator =
      physics::make_integrator(model, s.initial, s.simulation.integrator);
  physics::InvariantTracker tracker(model, s.initial);

  const double duration = s.simulation.duration;
  const SampleRunInfo info{s.source.string(),
                           s.title,
                           std::string(scene::motion_name(s.motion)),
                           std::string(physics::method_name(s.simulation.integrator.method)),
                           dt,
                           duration};
  SampleWriter writer(out, format, info);
  const std::size_t n = sample_count(duration, dt);
  std::vector<double> times;
  times.reserve(kChunk);
  for (std::size_t begin = 0; begin < n; begin += kChunk) {
    throw_if_interrupted(kept);
    times.clear();
    for (std::size_t i = begin; i < std::min(n, begin + kChunk); ++i)
      times.push_back(sample_time(i, dt, duration));
    const std::vector<physics::State> states = physics::sample_at(*integrator, times);
    for (std::size_t i = 0; i < states.size(); ++i) {
      tracker.add(states[i]);
      writer.add(times[i], states[i], physics::invariants(model, states[i]));
    }
  }
  writer.finish(tracker.drift());
  std::cerr << "invariant drift over " << n << " samples (" << info.integrator << "):\n"
            << tracker.summary();
  if (!tracker.summary().empty() && tracker.summary().back() != '\n') std::cerr << "\n";
}

void run_simulate(const SimulateOptions& o) {
  scene::Scene s = scene::load_scene(o.scene);
  double dt = 0;
  apply_overrides(o, s, dt);
  const SampleFormat format = o.format == "json" ? SampleFormat::Json : SampleFormat::Csv;
  try {
    if (o.output.empty()) {
      simulate(s, dt, format, std::cout, "the samples so far went to stdout");
      if (!std::cout) throw RuntimeError("cannot write the samples to stdout");
      return;
    }
    refuse_output_among_inputs(o.output, {o.scene}, "-o");
    write_file_atomically(
        o.output,
        [&](std::ostream& out) {
          simulate(s, dt, format, out, "nothing was written to " + o.output);
        },
        "-o");
  } catch (const physics::IntegrationError& e) {  // -o leaves nothing; stdout has what came
    throw RuntimeError(o.scene + ": " + e.what() +
                       fmt::format(" (of {:g} s)", s.simulation.duration));
  }
}

}  // namespace

void add_simulate_command(CLI::App& root) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* cmd = root.add_subcommand(
      "simulate", "Integrate a scene and write samples of R, Omega, energy and (k, m)");
  cmd->add_option("scene", o->scene, "Scene file (TOML, see docs/scenes.md)")->required();
  o->dt_option =
      cmd->add_option("--dt", o->dt, "Sample interval, s (default: the scene's dt, else 0.01)");
  o->duration_option =
      cmd->add_option("--duration", o->duration, "Simulated time, s (default: the scene's)");
  cmd->add_option("--format", o->format, "Output format")
      ->check(CLI::IsMember({"csv", "json"}))
      ->capture_default_str();
  cmd->add_option("-o,--output", o->output, "Write to FILE (atomically) instead of stdout");
  cmd->footer(
      "Samples at t = 0, dt, 2dt, ... <= duration from the integrator's dense output. CSV header:\n"
      "  t,R11,R12,R13,R21,R22,R23,R31,R32,R33,Omega1,Omega2,Omega3,energy,k_dot_m\n"
      "The drift of the invariants (energy, (k, m), |K|, R^T R - 1, Omega3) goes to stderr.\n"
      "Examples:\n"
      "  toptrace simulate scenes/sleeping.toml --dt 0.1 --duration 2\n"
      "  toptrace simulate scenes/awakened_n10.toml --format json -o awakened_n10.json\n");
  cmd->callback([o] { run_simulate(*o); });
}

}  // namespace toptrace::app
