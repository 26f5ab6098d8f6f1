#include "app/simulate_command.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/sample_writer.hpp"
#include "physics/body.hpp"
#include "physics/integrator.hpp"
#include "physics/invariants.hpp"
#include "physics/sampling.hpp"
#include "scene/scene.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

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

std::string number(double x) {
  return fmt::format("{:.10g}", x);
}

// The run's span and sample interval: the scene's, overridden by --duration and --dt.
void apply_overrides(const SimulateOptions& o, scene::Scene& s, double& dt) {
  if (o.duration_option->count() > 0) {
    require_input(o.duration > 0 && o.duration <= scene::kMaxDuration,
                  "--duration: found " + number(o.duration) +
                      ", expected 0 < duration <= " + number(scene::kMaxDuration) + " s");
    s.simulation.duration = o.duration;
  }
  dt = s.simulation.dt.value_or(scene::kDefaultSampleInterval);
  std::string where = s.simulation.dt ? s.source.string() + ": simulation.dt" : "default dt";
  if (o.dt_option->count() > 0) {
    dt = o.dt;
    where = "--dt";
  }
  const double duration = s.simulation.duration;
  require_input(dt >= scene::kMinSampleInterval && dt <= duration,
                where + ": found " + number(dt) + " s, expected " +
                    number(scene::kMinSampleInterval) + " s <= dt <= duration (" +
                    number(duration) + " s)");
  require_input(duration / dt + 1 <= scene::kMaxSamples,
                where + ": found dt = " + number(dt) + " s, which gives " +
                    number(std::floor(duration / dt) + 1) + " samples, expected at most " +
                    number(scene::kMaxSamples));
}

// t = 0, dt, 2dt, ... ≤ duration; the count forgives rounding in duration / dt.
std::size_t sample_count(double duration, double dt) {
  return static_cast<std::size_t>(std::floor(duration / dt + 1e-9)) + 1;
}

void simulate(const scene::Scene& s, double dt, SampleFormat format, std::ostream& out) {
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
    times.clear();
    for (std::size_t i = begin; i < std::min(n, begin + kChunk); ++i)
      times.push_back(std::min(static_cast<double>(i) * dt, duration));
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
      simulate(s, dt, format, std::cout);
      if (!std::cout) throw RuntimeError("cannot write the samples to stdout");
      return;
    }
    write_file_atomically(
        o.output, [&](std::ostream& out) { simulate(s, dt, format, out); }, "-o");
  } catch (const physics::IntegrationError& e) {  // -o leaves nothing; stdout has what came
    throw RuntimeError(o.scene + ": " + e.what() + " (of " + number(s.simulation.duration) + " s)");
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
