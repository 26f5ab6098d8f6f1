#include "app/simulate_command.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/exit_codes.hpp"
#include "app/sample_writer.hpp"
#include "options/checks.hpp"
#include "physics/body.hpp"
#include "physics/integrator.hpp"
#include "physics/invariants.hpp"
#include "physics/observable_events.hpp"
#include "physics/observable_registry.hpp"
#include "physics/sampling.hpp"
#include "scene/edit_distance.hpp"
#include "scene/scene.hpp"
#include "scene/work_estimate.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/interrupt.hpp"
#include "util/same_file.hpp"
#include "util/sample_grid.hpp"

namespace toptrace::app {
namespace {

// The columns of --columns LIST (names of physics::observable_specs(), comma-separated, each
// once), or the default ones. Refuses an unknown name with the nearest known one.
std::vector<std::size_t> parse_columns(const SimulateFlags& o) {
  const std::string_view list =
      o.columns_given ? std::string_view(o.columns) : physics::kDefaultSampleColumns;
  std::vector<std::string_view> known;
  for (const physics::ObservableSpec& spec : physics::observable_specs())
    known.push_back(spec.name);
  std::vector<std::size_t> columns;
  for (std::size_t start = 0; start <= list.size();) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    std::string_view name = list.substr(start, comma - start);
    while (!name.empty() && name.front() == ' ') name.remove_prefix(1);
    while (!name.empty() && name.back() == ' ') name.remove_suffix(1);
    start = comma + 1;
    const std::optional<std::size_t> index = physics::find_observable(name);
    if (!index) {
      const std::vector<std::string_view> near = scene::misspelt_key_candidates(name, known);
      std::string hint;
      if (near.size() == 1) hint = fmt::format(" (did you mean '{}'?)", near[0]);
      if (near.size() == 2) hint = fmt::format(" (did you mean '{}' or '{}'?)", near[0], near[1]);
      throw InputError(
          fmt::format("--columns: found '{}'{}, expected comma-separated names from: {}", name,
                      hint, physics::observable_names()));
    }
    if (std::find(columns.begin(), columns.end(), *index) != columns.end())
      throw InputError(fmt::format("--columns: found '{}' twice, expected each column once", name));
    columns.push_back(*index);
  }
  return columns;
}

constexpr std::size_t kChunk = 4096;  // samples integrated and written at a time

// The run's span and sample interval: the scene's, overridden by --duration and --dt, each
// through the validator its scene key passes ([simulation].duration, .dt, the step count).
void apply_overrides(const SimulateFlags& o, scene::Scene& s, double& dt) {
  const auto refuse = [](const std::string& where, const options::Problem& problem) {
    if (problem) throw InputError(where + ": " + *problem);
  };
  if (o.duration_given) {
    refuse("--duration", options::check_range("duration", o.duration, options::kDuration));
    s.simulation.duration = o.duration;
    if (physics::is_fixed_step(s.simulation.integrator.method))
      refuse("--duration",
             options::check_fixed_steps(s.simulation.duration, s.simulation.integrator.step));
  }
  dt = s.simulation.dt.value_or(options::kDefaultSampleInterval);
  std::string where = s.simulation.dt ? s.source.string() + ": simulation.dt" : "default dt";
  if (o.dt_given) {
    dt = o.dt;
    where = "--dt";
  }
  refuse(where, options::check_sample_interval(dt, s.simulation.duration));
}

void simulate(const scene::Scene& s, double dt, SampleFormat format,
              const std::vector<std::size_t>& columns, std::ostream& out, const std::string& kept) {
  const physics::Model model = physics::make_model(s.body, s.gravity);
  const std::unique_ptr<physics::Integrator> integrator =
      physics::make_integrator(model, s.initial, s.simulation.integrator);
  physics::InvariantTracker tracker(model, s.initial);
  physics::ObservableReader reader(model, s.initial, columns);

  const double duration = s.simulation.duration;
  SampleRunInfo info{s.source.string(),
                     s.title,
                     std::string(scene::motion_name(s.motion)),
                     std::string(physics::method_name(s.simulation.integrator.method)),
                     dt,
                     duration,
                     {}};
  for (const std::size_t c : columns)
    info.columns.emplace_back(physics::observable_specs()[c].name);
  SampleWriter writer(out, format, info);
  std::vector<double> row;
  const std::size_t n = sample_count(duration, dt);
  std::vector<double> times;
  times.reserve(kChunk);
  for (std::size_t begin = 0; begin < n; begin += kChunk) {
    throw_if_interrupted(kept);
    times.clear();
    for (std::size_t i = begin; i < std::min(n, begin + kChunk); ++i)
      times.push_back(sample_time(i, dt, duration));
    std::vector<physics::State> states;
    try {
      states = physics::sample_at(*integrator, times);
    } catch (const Interrupted&) {  // inside the integration: say what was kept
      throw_if_interrupted(kept);
      throw;
    }
    for (std::size_t i = 0; i < states.size(); ++i) {
      tracker.add(states[i]);
      reader.read(times[i], states[i], row);
      writer.add(row);
    }
  }
  writer.finish(tracker.drift());
  std::cerr << "invariant drift over " << n << " samples (" << info.integrator << "):\n"
            << tracker.summary();
  if (!tracker.summary().empty() && tracker.summary().back() != '\n') std::cerr << "\n";
}

// The requests of --events LIST (comma-separated turning:NAME / crossing:NAME, each once).
std::vector<physics::EventRequest> parse_events(const SimulateFlags& o) {
  std::vector<physics::EventRequest> requests;
  const std::string_view list = o.events;
  for (std::size_t start = 0; start <= list.size();) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    const std::string_view item = list.substr(start, comma - start);
    start = comma + 1;
    std::string problem;
    const std::optional<physics::EventRequest> r = physics::parse_event_request(item, problem);
    if (!r) throw InputError("--events: " + problem);
    for (const physics::EventRequest& seen : requests)
      if (seen.rule == r->rule && seen.observable == r->observable)
        throw InputError(fmt::format("--events: found '{}' twice, expected each rule once",
                                     std::string_view(item)));
    requests.push_back(*r);
  }
  return requests;
}

std::string_view rule_name(physics::EventRule rule) {
  return rule == physics::EventRule::Turning ? "turning" : "crossing";
}

// `simulate --events`: the events of the run on the dense output, in time order. CSV: the
// header t,event,observable,value, then one line per event (%.17g); JSON: the run's record and
// "events": [{"t", "event", "observable", "value"}, ...].
void simulate_events(const scene::Scene& s, SampleFormat format,
                     const std::vector<physics::EventRequest>& requests, std::ostream& out,
                     const std::string& kept) {
  const physics::Model model = physics::make_model(s.body, s.gravity);
  const std::unique_ptr<physics::Integrator> integrator =
      physics::make_integrator(model, s.initial, s.simulation.integrator);
  throw_if_interrupted(kept);
  std::vector<physics::FoundEvent> events;
  try {
    events = physics::find_events(*integrator, model, s.initial, requests, s.simulation.duration);
  } catch (const Interrupted&) {  // inside the integration: say what was kept
    throw_if_interrupted(kept);
    throw;
  }
  const auto name_of = [&](const physics::FoundEvent& e) {
    return physics::observable_specs()[requests[e.request].observable].name;
  };
  if (format == SampleFormat::Csv) {
    std::string text = std::string(kEventColumns) + "\n";
    for (const physics::FoundEvent& e : events)
      fmt::format_to(std::back_inserter(text), "{:.17g},{},{},{:.17g}\n", e.t,
                     physics::event_type_name(e.type), name_of(e), e.value);
    out << text;
  } else {
    using Json = nlohmann::ordered_json;
    Json rules = Json::array();
    for (const physics::EventRequest& r : requests)
      rules.push_back(
          fmt::format("{}:{}", rule_name(r.rule), physics::observable_specs()[r.observable].name));
    Json list = Json::array();
    for (const physics::FoundEvent& e : events)
      list.push_back({{"t", e.t},
                      {"event", std::string(physics::event_type_name(e.type))},
                      {"observable", std::string(name_of(e))},
                      {"value", e.value}});
    const Json doc = {
        {"scene", s.source.string()},
        {"title", s.title},
        {"motion", std::string(scene::motion_name(s.motion))},
        {"integrator", std::string(physics::method_name(s.simulation.integrator.method))},
        {"duration", s.simulation.duration},
        {"rules", rules},
        {"columns", Json::array({"t", "event", "observable", "value"})},
        {"events", list}};
    out << doc.dump(2) << "\n";
  }
  out.flush();
  std::cerr << fmt::format("{} events over {:g} s ({})\n", events.size(), s.simulation.duration,
                           physics::method_name(s.simulation.integrator.method));
}

}  // namespace

int SimulateCommand::run(const SimulateFlags& o) {
  scene::Scene s = scene::load_scene(o.scene);
  double dt = 0;
  apply_overrides(o, s, dt);
  scene::check_motion_work(s, s.simulation.duration, false);  // before any work (exit code 2)
  const SampleFormat format = o.format == "json" ? SampleFormat::Json : SampleFormat::Csv;
  if (o.events_given) {
    if (o.columns_given)
      throw InputError("--events writes events, not samples: --columns does not go with it");
    if (o.dt_given)
      throw InputError("--events writes events, not samples: --dt does not go with it");
  }
  const std::vector<std::size_t> columns =
      o.events_given ? std::vector<std::size_t>{} : parse_columns(o);
  const std::vector<physics::EventRequest> requests =
      o.events_given ? parse_events(o) : std::vector<physics::EventRequest>{};
  const auto write = [&](std::ostream& out, const std::string& kept) {
    if (o.events_given)
      simulate_events(s, format, requests, out, kept);
    else
      simulate(s, dt, format, columns, out, kept);
  };
  try {
    if (o.output.empty()) {
      write(std::cout, "the samples so far went to stdout");
      if (!std::cout) throw RuntimeError("cannot write the samples to stdout");
      return kExitSuccess;
    }
    refuse_output_among_inputs(o.output, {o.scene}, "-o");
    write_file_atomically(
        o.output, [&](std::ostream& out) { write(out, "nothing was written to " + o.output); },
        "-o");
  } catch (const physics::IntegrationError& e) {  // -o leaves nothing; stdout has what came
    throw RuntimeError(o.scene + ": " + e.what() +
                       fmt::format(" (of {:g} s)", s.simulation.duration));
  }
  return kExitSuccess;
}

}  // namespace toptrace::app
