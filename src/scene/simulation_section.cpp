// [simulation]: how long, which integrator and its accuracy, how often to sample.
#include <array>
#include <cmath>
#include <string>

#include "scene/edit_distance.hpp"
#include "scene/sections.hpp"

namespace toptrace::scene {
namespace {

constexpr std::array<std::string_view, 7> kSimulationKeys = {
    "duration", "integrator", "tolerance", "step", "max_step", "order", "dt"};

// Documented limits (docs/scenes.md).
constexpr double kMinTolerance = 1e-14, kMaxTolerance = 1e-3;
constexpr double kMinStep = 1e-7, kMaxStep = 1.0;         // s
constexpr double kMaxFixedSteps = 1e9;                    // duration / step
constexpr double kMinMaxStep = 1e-6, kMaxMaxStep = 10.0;  // s

double in_range(const TableReader& t, std::string_view key, Quantity q, double lo, double hi,
                std::string_view unit) {
  const double x = *t.optional_number(key, q);
  if (!(x >= lo && x <= hi))
    t.fail(key, "found " + format_number(x) + ", expected " + format_number(lo) +
                    " <= " + std::string(key) + " <= " + format_number(hi) + std::string(unit));
  return x;
}

physics::Method read_method(const TableReader& t) {
  const std::string name = *t.optional_string("integrator");
  std::array<std::string_view, std::size(physics::kAllMethods)> names{};
  for (std::size_t i = 0; i < names.size(); ++i) {
    names[i] = physics::method_name(physics::kAllMethods[i]);
    if (names[i] == name) return physics::kAllMethods[i];
  }
  std::string message = "found \"" + name + "\", expected one of: adaptive, dopri5, geometric, rk4";
  const std::string_view near = nearest_name(name, names);
  if (!near.empty()) message += " (did you mean \"" + std::string(near) + "\"?)";
  t.fail("integrator", message);
}

}  // namespace

void read_simulation(const TableReader& root, Scene& scene) {
  const TableReader t = root.required_table("simulation", "duration and integrator options");
  t.refuse_unknown_keys(kSimulationKeys);
  Simulation& sim = scene.simulation;

  sim.duration = t.required_number("duration", Quantity::Time);
  if (!(sim.duration > 0 && sim.duration <= kMaxDuration))
    t.fail("duration", "found " + format_number(sim.duration) +
                           " s, expected 0 < duration <= " + format_number(kMaxDuration) + " s");

  physics::IntegratorOptions& opt = sim.integrator;
  if (t.has("integrator")) opt.method = read_method(t);
  if (t.has("tolerance"))
    opt.tolerance =
        in_range(t, "tolerance", Quantity::Dimensionless, kMinTolerance, kMaxTolerance, "");
  if (t.has("step")) opt.step = in_range(t, "step", Quantity::Time, kMinStep, kMaxStep, " s");
  const bool fixed_step =
      opt.method == physics::Method::Geometric || opt.method == physics::Method::RK4;
  if (fixed_step && sim.duration / opt.step > kMaxFixedSteps)
    t.fail(t.has("step") ? "step" : "duration",
           "found duration / step = " + format_number(sim.duration / opt.step) +
               " steps, expected at most " + format_number(kMaxFixedSteps) +
               " for a fixed-step integrator");
  if (t.has("max_step"))
    opt.max_step = in_range(t, "max_step", Quantity::Time, kMinMaxStep, kMaxMaxStep, " s");
  if (const std::optional<std::int64_t> order = t.optional_integer("order")) {
    if (*order != 2 && *order != 4)
      t.fail("order", "found " + std::to_string(*order) +
                          ", expected 2 (Strang splitting) or 4 (Yoshida triple jump)");
    opt.order = static_cast<int>(*order);
  }

  if (t.has("dt")) {
    const double dt = *t.optional_number("dt", Quantity::Time);
    if (!(dt >= kMinSampleInterval && dt <= sim.duration))
      t.fail("dt", "found " + format_number(dt) + " s, expected " +
                       format_number(kMinSampleInterval) + " s <= dt <= duration (" +
                       format_number(sim.duration) + " s)");
    if (sim.duration / dt + 1 > kMaxSamples)
      t.fail("dt", "found dt = " + format_number(dt) + " s, which gives " +
                       format_number(std::floor(sim.duration / dt) + 1) +
                       " samples, expected at most " + format_number(kMaxSamples));
    sim.dt = dt;
  }
}

}  // namespace toptrace::scene
