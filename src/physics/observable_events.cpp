#include "physics/observable_events.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "physics/crossing.hpp"
#include "physics/euler_poisson.hpp"
#include "physics/sampling.hpp"

namespace toptrace::physics {

std::string_view event_type_name(EventType type) {
  switch (type) {
    case EventType::Max:
      return "max";
    case EventType::Min:
      return "min";
    case EventType::Crossing:
      break;
  }
  return "crossing";
}

namespace {

std::string_view trimmed_text(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return s;
}

// What the rate of a turning observable is read from.
enum class RateSource { None, AxisHeight, PhiDot, PsiDot, RotationDot, OmegaDot };

struct RateOf {
  RateSource source = RateSource::None;
  int i = 0, j = 0;  // the entry of Ṙ or Ω̇
};

RateOf rate_of(std::size_t observable) {
  const std::string_view name = observable_specs()[observable].name;
  if (name == "theta") return {RateSource::AxisHeight};
  if (name == "phi") return {RateSource::PhiDot};
  if (name == "psi") return {RateSource::PsiDot};
  if (name.size() == 3 && name[0] == 'R' && name[1] >= '1' && name[1] <= '3' && name[2] >= '1' &&
      name[2] <= '3')
    return {RateSource::RotationDot, name[1] - '1', name[2] - '1'};
  if (name.size() == 6 && name.substr(0, 5) == "Omega" && name[5] >= '1' && name[5] <= '3')
    return {RateSource::OmegaDot, name[5] - '1', 0};
  return {};
}

}  // namespace

bool has_turning_points(std::size_t observable) {
  return rate_of(observable).source != RateSource::None;
}

std::string turning_observable_names() {
  std::string out;
  for (std::size_t i = 0; i < observable_specs().size(); ++i)
    if (has_turning_points(i)) (out += out.empty() ? "" : ", ") += observable_specs()[i].name;
  return out;
}

std::optional<EventRequest> parse_event_request(std::string_view text, std::string& problem) {
  const std::string_view t = trimmed_text(text);
  const std::size_t colon = t.find(':');
  const std::string_view rule = colon == std::string_view::npos ? t : t.substr(0, colon);
  EventRequest r;
  if (rule == "turning") {
    r.rule = EventRule::Turning;
  } else if (rule == "crossing") {
    r.rule = EventRule::Crossing;
  } else {
    problem = "found '" + std::string(t) + "', expected turning:NAME or crossing:NAME";
    return std::nullopt;
  }
  const std::string_view name =
      colon == std::string_view::npos ? std::string_view() : trimmed_text(t.substr(colon + 1));
  const std::optional<std::size_t> index = find_observable(name);
  if (!index) {
    problem = "found '" + std::string(t) + "': '" + std::string(name) +
              "' is not an observable, expected one of: " + observable_names();
    return std::nullopt;
  }
  if (r.rule == EventRule::Turning && !has_turning_points(*index)) {
    problem = "found '" + std::string(t) + "': toptrace has no exact rate of " + std::string(name) +
              ", expected turning: of one of: " + turning_observable_names();
    return std::nullopt;
  }
  r.observable = *index;
  return r;
}

namespace {

// Walks [0, t_end] of an integrator in pieces no longer than `piece`, reading the observables
// `columns` about `axis` through one ObservableReader that has read every piece's start; the
// value of any function of (t, state, readings) anywhere inside the piece comes from a copy of
// it (φ, ψ unwrap from the piece's start), so a root finder may go back and forth.
class DenseWalk {
 public:
  DenseWalk(Integrator& integrator, const Model& model, const State& initial,
            std::vector<std::size_t> columns, const Eigen::Vector3d& axis)
      : integrator_(integrator), model_(model), axis_(axis), base_(model, initial, columns, axis) {
    const double omega_max = speed_bound(model, initial, axis).omega;
    piece_ = omega_max > 0 ? 0.5 / omega_max : std::numeric_limits<double>::infinity();
    base_.read(0, initial, start_values_);
  }

  // The readings at t inside the current piece, and the state there.
  const std::vector<double>& read(double t, State& state) {
    state = t == t_lo_ ? state_lo_ : integrator_.state_at(t);
    ObservableReader copy = base_;
    copy.read(t, state, scratch_);
    return scratch_;
  }

  // Calls piece(t_lo, t_hi) for every piece of (0, t_end], in order.
  template <typename Piece>
  void walk(const State& initial, double t_end, Piece&& piece) {
    t_lo_ = 0;
    state_lo_ = initial;
    while (t_lo_ < t_end) {
      while (integrator_.t_end() <= t_lo_) integrator_.step();
      const double step_lo = t_lo_;
      const double t_hi_step = std::min(integrator_.t_end(), t_end);
      const auto n = static_cast<long>(std::max(1.0, std::ceil((t_hi_step - step_lo) / piece_)));
      for (long i = 1; i <= n; ++i) {
        const double t =
            i == n ? t_hi_step : step_lo + (t_hi_step - step_lo) * static_cast<double>(i) / n;
        piece(t_lo_, t);
        const State s = integrator_.state_at(t);
        base_.read(t, s, start_values_);
        t_lo_ = t;
        state_lo_ = s;
      }
    }
  }

  const Model& model() const { return model_; }
  const Eigen::Vector3d& axis() const { return axis_; }

 private:
  Integrator& integrator_;
  Model model_;
  Eigen::Vector3d axis_;
  ObservableReader base_;
  double piece_ = 0;
  double t_lo_ = 0;
  State state_lo_;
  std::vector<double> start_values_, scratch_;
};

// The columns a set of requests reads, and where each request's function and value are.
struct EventColumns {
  std::vector<std::size_t> columns;  // observable indices for the reader
  struct Slot {
    std::size_t value = 0;  // the observable's position in columns
    RateOf rate;
    std::size_t rate_column = 0;  // φ̇ or ψ̇'s position, for PhiDot / PsiDot
  };
  std::vector<Slot> slots;

  std::size_t column(std::size_t observable) {
    const auto it = std::find(columns.begin(), columns.end(), observable);
    if (it != columns.end()) return static_cast<std::size_t>(it - columns.begin());
    columns.push_back(observable);
    return columns.size() - 1;
  }

  void add(const EventRequest& r) {
    Slot slot;
    slot.value = column(r.observable);
    if (r.rule == EventRule::Turning) {
      slot.rate = rate_of(r.observable);
      if (slot.rate.source == RateSource::PhiDot)
        slot.rate_column = column(*find_observable("phi_dot"));
      if (slot.rate.source == RateSource::PsiDot)
        slot.rate_column = column(*find_observable("psi_dot"));
    }
    slots.push_back(slot);
  }

  // The function whose sign changes are the request's events, at (state, readings).
  double function(const DenseWalk& walk, const Slot& slot, const State& s,
                  const std::vector<double>& values) const {
    switch (slot.rate.source) {
      case RateSource::None:
        return values[slot.value];
      case RateSource::AxisHeight:  // θ = acos (A, k): θ̇ has the sign of −d/dt (A, k)
        return -axis_height_rate(walk.model(), s, walk.axis());
      case RateSource::PhiDot:
      case RateSource::PsiDot:
        return values[slot.rate_column];
      case RateSource::RotationDot:
        return rotation_dot(s.R, s.omega)(slot.rate.i, slot.rate.j);
      case RateSource::OmegaDot:
        return omega_dot(walk.model(), s.R, s.omega)[slot.rate.i];
    }
    return values[slot.value];
  }
};

// Walks the run and reports each event of `requests` (time order within a piece) to `found`,
// after `piece_done(t_lo, t_hi)`'s caller has what it needs: `on_piece(t_lo, t_hi, events of
// the piece)` is called for every piece.
template <typename OnPiece>
void walk_events(Integrator& integrator, const Model& model, const State& initial,
                 std::span<const EventRequest> requests, double t_end, const Eigen::Vector3d& axis,
                 EventColumns& ec, OnPiece&& on_piece) {
  for (const EventRequest& r : requests) ec.add(r);
  DenseWalk walk(integrator, model, initial, ec.columns, axis);
  std::vector<double> g_prev(requests.size());
  {
    ObservableReader first(model, initial, ec.columns, axis);
    std::vector<double> values;
    first.read(0, initial, values);
    for (std::size_t k = 0; k < requests.size(); ++k)
      g_prev[k] = ec.function(walk, ec.slots[k], initial, values);
  }
  std::vector<double> g(requests.size());
  std::vector<FoundEvent> events;
  State s;
  walk.walk(initial, t_end, [&](double t_lo, double t_hi) {
    events.clear();
    const std::vector<double>& values = walk.read(t_hi, s);
    for (std::size_t k = 0; k < requests.size(); ++k)
      g[k] = ec.function(walk, ec.slots[k], s, values);
    for (std::size_t k = 0; k < requests.size(); ++k) {
      const bool rising = g_prev[k] < 0 && g[k] >= 0, falling = g_prev[k] > 0 && g[k] <= 0;
      if (!rising && !falling) continue;
      const EventColumns::Slot& slot = ec.slots[k];
      State at;
      const auto f = [&](double t) { return ec.function(walk, slot, at, walk.read(t, at)); };
      const double t = locate_crossing(f, t_lo, t_hi, g_prev[k], g[k]);
      FoundEvent e;
      e.t = t;
      e.request = k;
      e.value = walk.read(t, at)[slot.value];
      e.type = requests[k].rule == EventRule::Crossing ? EventType::Crossing
               : falling                               ? EventType::Max
                                                       : EventType::Min;
      events.push_back(e);
    }
    std::stable_sort(events.begin(), events.end(),
                     [](const FoundEvent& a, const FoundEvent& b) { return a.t < b.t; });
    // The readings at t_hi again: the root finder read others into the walk's scratch.
    on_piece(walk, t_lo, t_hi, events);
    g_prev = g;
  });
}

}  // namespace

std::vector<FoundEvent> find_events(Integrator& integrator, const Model& model,
                                    const State& initial, std::span<const EventRequest> requests,
                                    double t_end, const Eigen::Vector3d& axis) {
  std::vector<FoundEvent> out;
  EventColumns ec;
  walk_events(integrator, model, initial, requests, t_end, axis, ec,
              [&](const DenseWalk&, double, double, const std::vector<FoundEvent>& events) {
                out.insert(out.end(), events.begin(), events.end());
              });
  return out;
}

namespace {

// 8-point Gauss–Legendre on [−1, 1]: nodes and weights.
constexpr std::array<double, 4> kGaussNodes = {0.1834346424956498, 0.5255324099163290,
                                               0.7966664774136267, 0.9602898564975363};
constexpr std::array<double, 4> kGaussWeights = {0.3626837833783620, 0.3137066458778873,
                                                 0.2223810344533745, 0.1012285362903763};

}  // namespace

std::optional<SummaryRequest> parse_summary_request(std::string_view text, std::string& problem) {
  const std::string_view t = trimmed_text(text);
  const std::size_t open = t.find('(');
  const std::string_view name =
      trimmed_text(open == std::string_view::npos ? t : t.substr(0, open));
  for (std::size_t i = 0; i < summary_specs().size(); ++i) {
    if (summary_specs()[i].name != name) continue;
    SummaryRequest r;
    r.summary = i;
    if (summary_specs()[i].id != SummaryId::FirstZero) {
      if (open == std::string_view::npos) return r;
      problem = "found '" + std::string(t) + "', expected " + std::string(name) + " alone";
      return std::nullopt;
    }
    if (open == std::string_view::npos || t.back() != ')') {
      problem = "found '" + std::string(t) + "', expected first_zero(NAME), NAME an observable";
      return std::nullopt;
    }
    const std::string_view of = trimmed_text(t.substr(open + 1, t.size() - open - 2));
    const std::optional<std::size_t> o = find_observable(of);
    if (!o) {
      problem = "found '" + std::string(t) + "': '" + std::string(of) +
                "' is not an observable, expected one of: " + observable_names();
      return std::nullopt;
    }
    r.observable = *o;
    return r;
  }
  problem = "found '" + std::string(t) + "', expected one of: " + summary_names();
  return std::nullopt;
}

std::string summary_request_name(const SummaryRequest& r) {
  const SummarySpec& s = summary_specs()[r.summary];
  std::string out(s.name);
  if (s.id == SummaryId::FirstZero) ((out += '(') += observable_specs()[r.observable].name) += ')';
  return out;
}

RunSummaries summarize_run(Integrator& integrator, const Model& model, const State& initial,
                           double t_end, const Eigen::Vector3d& axis,
                           std::span<const std::size_t> first_zero_of) {
  const std::size_t theta = *find_observable("theta");
  std::vector<EventRequest> requests = {{EventRule::Turning, theta}};
  for (const std::size_t o : first_zero_of) requests.push_back({EventRule::Crossing, o});
  const std::size_t energy_error = *find_observable("energy_error");
  const std::size_t phi_dot = *find_observable("phi_dot");
  RunSummaries out;
  for (const std::size_t o : first_zero_of) out.first_zero.emplace_back(o, std::nullopt);
  EventColumns ec;
  // The columns beyond the requests': energy_error and φ̇ (added first so their places are
  // known before walk_events adds the requests' own).
  const std::size_t energy_column = ec.column(energy_error);
  const std::size_t phi_dot_column = ec.column(phi_dot);
  ObservableReader start(model, initial, {theta, energy_error}, axis);
  std::vector<double> v;
  start.read(0, initial, v);
  out.theta_min = out.theta_max = v[0];
  double phi_integral = 0;                        // ∫φ̇ dt from 0 to the current piece's start
  std::vector<std::pair<double, double>> minima;  // (t, ∫φ̇ dt up to t)
  State s;
  walk_events(
      integrator, model, initial, requests, t_end, axis, ec,
      [&](DenseWalk& walk, double t_lo, double t_hi, const std::vector<FoundEvent>& events) {
        // ∫ φ̇ dt over [t_lo, t] inside the piece: Gauss–Legendre on the dense output.
        const auto phi_advance = [&](double t) {
          const double mid = 0.5 * (t_lo + t), half = 0.5 * (t - t_lo);
          double sum = 0;
          for (std::size_t i = 0; i < kGaussNodes.size(); ++i)
            for (const double sign : {-1.0, 1.0})
              sum += kGaussWeights[i] *
                     walk.read(mid + sign * half * kGaussNodes[i], s)[phi_dot_column];
          return sum * half;
        };
        for (const FoundEvent& e : events) {
          out.energy_error_max = std::max(out.energy_error_max, walk.read(e.t, s)[energy_column]);
          if (e.request == 0) {
            out.theta_min = std::min(out.theta_min, e.value);
            out.theta_max = std::max(out.theta_max, e.value);
            if (e.type == EventType::Max && !out.first_maximum)
              out.first_maximum = RunSummaries::Maximum{e.t, e.value};
            if (e.type == EventType::Min) minima.emplace_back(e.t, phi_integral + phi_advance(e.t));
          } else if (auto& zero = out.first_zero[e.request - 1].second; !zero) {
            zero = e.t;
          }
        }
        const std::vector<double>& end = walk.read(t_hi, s);
        out.energy_error_max = std::max(out.energy_error_max, end[energy_column]);
        if (t_hi >= t_end) {
          out.theta_min = std::min(out.theta_min, end[ec.slots[0].value]);
          out.theta_max = std::max(out.theta_max, end[ec.slots[0].value]);
        }
        phi_integral += phi_advance(t_hi);
      });
  if (minima.size() >= 2) {
    const double span = minima.back().first - minima.front().first;
    out.nutation_period = span / static_cast<double>(minima.size() - 1);
    out.precession_rate_mean = (minima.back().second - minima.front().second) / span;
  }
  return out;
}

std::optional<double> summary_value(const RunSummaries& s, const SummaryRequest& r) {
  switch (summary_specs()[r.summary].id) {
    case SummaryId::ThetaMax:
      return s.theta_max;
    case SummaryId::ThetaMin:
      return s.theta_min;
    case SummaryId::NutationPeriod:
      return s.nutation_period;
    case SummaryId::PrecessionRateMean:
      return s.precession_rate_mean;
    case SummaryId::EnergyErrorMax:
      return s.energy_error_max;
    case SummaryId::FirstZero:
      for (const auto& [o, t] : s.first_zero)
        if (o == r.observable) return t;
      return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace toptrace::physics
