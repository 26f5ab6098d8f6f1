#pragma once
// Events and summaries of a run, read from the registry's observables (observable_registry.hpp)
// on the integrator's dense output, never from samples: `toptrace simulate --events`, the
// summaries of a run (the sweep's θ extremes and first maximum, Table 1's events) and
// Scene.events in Python all come from find_events and summarize_run here.
//
// An event rule names an observable: `turning:NAME` (its maxima and minima: where its rate
// changes sign; event "max" or "min") or `crossing:NAME` (where it changes sign; event
// "crossing"). The run is walked step by step and each step split into pieces of at most
// 0.5/|Ω|max (speed_bound), so no piece holds two turning points of θ (half a nutation period
// apart or more) nor two sign changes of a component of Ω; a sign change of the function at the
// ends of a piece is located by TOMS 748 (crossing.hpp) to a relative 2^-49 in t (≤ 1e-13 s for
// t < 50 s).
#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "physics/integrator.hpp"
#include "physics/observable_registry.hpp"

namespace toptrace::physics {

enum class EventRule { Turning, Crossing };
enum class EventType { Max, Min, Crossing };
// "max", "min", "crossing": the `event` column of `simulate --events`.
std::string_view event_type_name(EventType type);

struct EventRequest {
  EventRule rule = EventRule::Crossing;
  std::size_t observable = 0;  // index into observable_specs()
};

// The rule "turning:NAME" or "crossing:NAME" (spaces around it ignored); nothing and `problem`
// set ("found 'x', expected ...") otherwise. Turning needs an observable whose rate toptrace
// has exactly (turning_observable_names).
std::optional<EventRequest> parse_event_request(std::string_view text, std::string& problem);
// Whether `turning:` applies to the observable: θ (its rate's sign is that of −d/dt (A, k)),
// φ, ψ (φ̇, ψ̇), the entries of R (hb9) and of Ω (hb8).
bool has_turning_points(std::size_t observable);
// "theta, phi, psi, R11, ...": for messages.
std::string turning_observable_names();

struct FoundEvent {
  double t = 0;  // s
  EventType type = EventType::Crossing;
  std::size_t request = 0;  // index into the requests
  double value = 0;         // the observable at t, SI (rad, rad/s, ...)
};

// The events of `requests` over (0, t_end] of `integrator` as it steps on (from t = 0),
// in time order (events at the same time in request order). `axis`: the body axis the of_axis
// observables (θ and its rates) describe, R3 by default; φ and ψ are R3's only
// (ObservableReader). An event exactly at t = 0 is not one (the run starts there).
std::vector<FoundEvent> find_events(Integrator& integrator, const Model& model,
                                    const State& initial, std::span<const EventRequest> requests,
                                    double t_end,
                                    const Eigen::Vector3d& axis = Eigen::Vector3d::UnitZ());

// The summaries (summary_specs() in observable_registry.hpp), asked for by name.
struct SummaryRequest {
  std::size_t summary = 0;     // index into summary_specs()
  std::size_t observable = 0;  // first_zero's NAME, index into observable_specs()
};
// "theta_max", "first_zero(Omega2)"; nothing and `problem` set otherwise.
std::optional<SummaryRequest> parse_summary_request(std::string_view text, std::string& problem);
// "theta_max", "first_zero(Omega2)": the name a request is written as (CSV, JSON).
std::string summary_request_name(const SummaryRequest& request);

// Every summary of one run over [0, t_end], from the dense output with events. θ, its extremes
// and φ̇ are of `axis`. Nothing where a summary does not exist for the run: nutation_period and
// precession_rate_mean need two minima (maxima) of θ in the duration, first_zero a sign change.
struct RunSummaries {
  double theta_min = 0;  // rad: at both ends and every turning point
  double theta_max = 0;
  std::optional<double> nutation_period;       // s
  std::optional<double> precession_rate_mean;  // rad/s
  double energy_error_max = 0;                 // at the piece ends and the events
  struct Maximum {
    double t = 0;      // s
    double theta = 0;  // rad
  };
  std::optional<Maximum> first_maximum;  // the first interior maximum of θ
  // first_zero of each observable asked for (index into observable_specs()), in that order.
  std::vector<std::pair<std::size_t, std::optional<double>>> first_zero;
};
RunSummaries summarize_run(Integrator& integrator, const Model& model, const State& initial,
                           double t_end, const Eigen::Vector3d& axis = Eigen::Vector3d::UnitZ(),
                           std::span<const std::size_t> first_zero_of = {});
// The value of one request of `summaries`, SI, or nothing where it does not exist for the run.
std::optional<double> summary_value(const RunSummaries& summaries, const SummaryRequest& request);

}  // namespace toptrace::physics
