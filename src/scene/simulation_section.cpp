// [simulation]: how long, which integrator and its accuracy, how often to sample.
#include <array>
#include <cmath>
#include <string>

#include "options/checks.hpp"
#include "scene/sections.hpp"
#include "scene/value_readers.hpp"

namespace toptrace::scene {
namespace {

constexpr std::array<std::string_view, 7> kSimulationKeys = {
    "duration", "integrator", "tolerance", "step", "max_step", "order", "dt"};

double in_range(const TableReader& t, std::string_view key, Quantity q, const options::Range& r) {
  const double x = *t.optional_number(key, q);
  if (const options::Problem problem = options::check_range(key, x, r)) t.fail(key, *problem);
  return x;
}

physics::Method read_method(const TableReader& t) {
  const std::optional<std::size_t> i = optional_choice(t, "integrator", physics::kMethodNames);
  return physics::kAllMethods[*i];
}

}  // namespace

void read_simulation(const TableReader& root, Scene& scene) {
  const TableReader t = root.required_table("simulation", "duration and integrator options");
  t.refuse_unknown_keys(kSimulationKeys);
  Simulation& sim = scene.simulation;

  sim.duration = t.required_number("duration", Quantity::Time);
  if (const options::Problem problem =
          options::check_range("duration", sim.duration, options::kDuration))
    t.fail("duration", *problem);

  physics::IntegratorOptions& opt = sim.integrator;
  if (t.has("integrator")) opt.method = read_method(t);
  if (t.has("tolerance"))
    opt.tolerance = in_range(t, "tolerance", Quantity::Dimensionless, options::kTolerance);
  if (t.has("step")) opt.step = in_range(t, "step", Quantity::Time, options::kStep);
  if (physics::is_fixed_step(opt.method))
    if (const options::Problem problem = options::check_fixed_steps(sim.duration, opt.step))
      t.fail(t.has("step") ? "step" : "duration", *problem);
  if (t.has("max_step")) opt.max_step = in_range(t, "max_step", Quantity::Time, options::kMaxStep);
  if (const std::optional<std::int64_t> order = t.optional_integer("order")) {
    if (*order != 2 && *order != 4)
      t.fail("order", "found " + std::to_string(*order) +
                          ", expected 2 (Strang splitting) or 4 (Yoshida triple jump)");
    opt.order = static_cast<int>(*order);
  }

  if (t.has("dt")) {
    const double dt = *t.optional_number("dt", Quantity::Time);
    if (const options::Problem problem = options::check_sample_interval(dt, sim.duration))
      t.fail("dt", *problem);
    sim.dt = dt;
  }
}

}  // namespace toptrace::scene
