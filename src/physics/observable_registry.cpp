#include "physics/observable_registry.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "physics/euler_angles.hpp"
#include "physics/invariants.hpp"
#include "physics/observables.hpp"
#include "util/angles.hpp"

namespace toptrace::physics {
namespace {

// What one sample offers the value functions.
struct Sample {
  double t = 0;
  const State* state = nullptr;
  Invariants invariants;  // when an entry needs them
  double energy_error = 0;
  EulerReading euler;  // when an entry needs it
};

enum class Needs { Nothing, Invariants, Euler };

struct Entry {
  ObservableSpec spec;
  Needs needs;
  double (*value)(const Sample&);
};

template <int I, int J>
double r_entry(const Sample& s) {
  return s.state->R(I, J);
}
template <int I>
double omega_entry(const Sample& s) {
  return s.state->omega[I];
}

constexpr std::array kEntries = {
    Entry{{"t", ObservableKind::Time, "time", "t", false},
          Needs::Nothing,
          [](const Sample& s) { return s.t; }},
    Entry{{"theta", ObservableKind::Angle, "nutation angle θ: between R3 and k, in [0, π]", "θ",
           true},
          Needs::Euler,
          [](const Sample& s) { return s.euler.theta; }},
    Entry{{"phi", ObservableKind::Angle, "precession angle φ about k, unwrapped", "φ", false},
          Needs::Euler,
          [](const Sample& s) { return s.euler.phi; }},
    Entry{{"psi", ObservableKind::Angle, "proper rotation angle ψ about R3, unwrapped", "ψ", false},
          Needs::Euler,
          [](const Sample& s) { return s.euler.psi; }},
    Entry{{"theta_dot", ObservableKind::Rate, "nutation rate θ̇", "\\dot{θ}", true},
          Needs::Euler,
          [](const Sample& s) { return s.euler.theta_dot; }},
    Entry{{"phi_dot", ObservableKind::Rate, "precession rate φ̇ about k", "\\dot{φ}", true},
          Needs::Euler,
          [](const Sample& s) { return s.euler.phi_dot; }},
    Entry{
        {"psi_dot", ObservableKind::Rate, "proper rotation rate ψ̇ = Ω3 − φ̇ cosθ", "\\dot{ψ}", true},
        Needs::Euler,
        [](const Sample& s) { return s.euler.psi_dot; }},
    Entry{{"energy", ObservableKind::Energy, "E = ½ ΩᵀIΩ + b (Rᵀk, z(0)) (hb13)", "E", false},
          Needs::Invariants,
          [](const Sample& s) { return s.invariants.energy; }},
    Entry{{"energy_error", ObservableKind::Dimensionless, "relative energy error |E − E0|/|E0|",
           "|E − E_{0}|/|E_{0}|", false},
          Needs::Invariants,
          [](const Sample& s) { return s.energy_error; }},
    Entry{
        {"k_dot_m", ObservableKind::AngularMomentum, "(k, m) = (Rᵀk, IΩ) (hb13)", "(k, m)", false},
        Needs::Invariants,
        [](const Sample& s) { return s.invariants.k_dot_m; }},
    Entry{{"R11", ObservableKind::MatrixEntry, "R row 1, column 1", "R_{11}", false},
          Needs::Nothing,
          r_entry<0, 0>},
    Entry{{"R12", ObservableKind::MatrixEntry, "R row 1, column 2", "R_{12}", false},
          Needs::Nothing,
          r_entry<0, 1>},
    Entry{{"R13", ObservableKind::MatrixEntry, "R row 1, column 3", "R_{13}", false},
          Needs::Nothing,
          r_entry<0, 2>},
    Entry{{"R21", ObservableKind::MatrixEntry, "R row 2, column 1", "R_{21}", false},
          Needs::Nothing,
          r_entry<1, 0>},
    Entry{{"R22", ObservableKind::MatrixEntry, "R row 2, column 2", "R_{22}", false},
          Needs::Nothing,
          r_entry<1, 1>},
    Entry{{"R23", ObservableKind::MatrixEntry, "R row 2, column 3", "R_{23}", false},
          Needs::Nothing,
          r_entry<1, 2>},
    Entry{{"R31", ObservableKind::MatrixEntry, "R row 3, column 1", "R_{31}", false},
          Needs::Nothing,
          r_entry<2, 0>},
    Entry{{"R32", ObservableKind::MatrixEntry, "R row 3, column 2", "R_{32}", false},
          Needs::Nothing,
          r_entry<2, 1>},
    Entry{{"R33", ObservableKind::MatrixEntry, "R row 3, column 3", "R_{33}", false},
          Needs::Nothing,
          r_entry<2, 2>},
    Entry{{"Omega1", ObservableKind::Rate, "Ω1, body axes", "Ω_{1}", false},
          Needs::Nothing,
          omega_entry<0>},
    Entry{{"Omega2", ObservableKind::Rate, "Ω2, body axes", "Ω_{2}", false},
          Needs::Nothing,
          omega_entry<1>},
    Entry{{"Omega3", ObservableKind::Rate, "Ω3, body axes", "Ω_{3}", false},
          Needs::Nothing,
          omega_entry<2>},
};

constexpr std::array<ObservableSpec, kEntries.size()> kSpecs = [] {
  std::array<ObservableSpec, kEntries.size()> specs{};
  for (std::size_t i = 0; i < kEntries.size(); ++i) specs[i] = kEntries[i].spec;
  return specs;
}();

constexpr double kTwoPi = 2 * std::numbers::pi;

// The branch of `raw` (+ 2πn) nearest to `predicted`.
double nearest_branch(double raw, double predicted) {
  return raw + kTwoPi * std::round((predicted - raw) / kTwoPi);
}

}  // namespace

std::span<const ObservableSpec> observable_specs() {
  return kSpecs;
}

std::optional<std::size_t> find_observable(std::string_view name) {
  for (std::size_t i = 0; i < kSpecs.size(); ++i)
    if (kSpecs[i].name == name) return i;
  return std::nullopt;
}

std::string observable_names() {
  std::string out;
  for (const ObservableSpec& s : kSpecs) (out += out.empty() ? "" : ", ") += s.name;
  return out;
}

const ObservableSpec& observable(std::string_view name) {
  if (const std::optional<std::size_t> i = find_observable(name)) return kSpecs[*i];
  throw std::out_of_range("no observable \"" + std::string(name) + "\" in the registry");
}

namespace {

constexpr std::array kAngleUnits = {UnitChoice{"rad", 1.0, " rad", 4},
                                    UnitChoice{"deg", kDegPerRad, "°", 2}};
constexpr std::array kRateUnits = {UnitChoice{"rad/s", 1.0, " rad/s", 3},
                                   UnitChoice{"rev/s", kRevPerRad, " rev/s", 3},
                                   UnitChoice{"deg/s", kDegPerRad, " deg/s", 1}};
constexpr std::array kTimeUnits = {UnitChoice{"s", 1.0, " s", 3}};
constexpr std::array kEnergyUnits = {UnitChoice{"J", 1.0, " J", 6}};
constexpr std::array kMomentumUnits = {UnitChoice{"J s", 1.0, " J s", 6}};
constexpr std::array kNoUnits = {UnitChoice{"", 1.0, "", 6}};

}  // namespace

std::span<const UnitChoice> unit_choices(ObservableKind kind) {
  switch (kind) {
    case ObservableKind::Time:
      return kTimeUnits;
    case ObservableKind::Angle:
      return kAngleUnits;
    case ObservableKind::Rate:
      return kRateUnits;
    case ObservableKind::Energy:
      return kEnergyUnits;
    case ObservableKind::AngularMomentum:
      return kMomentumUnits;
    case ObservableKind::Dimensionless:
    case ObservableKind::MatrixEntry:
      break;
  }
  return kNoUnits;
}

std::optional<UnitChoice> find_unit(ObservableKind kind, std::string_view name) {
  for (const UnitChoice& u : unit_choices(kind))
    if (u.name == name) return u;
  return std::nullopt;
}

std::string unit_names(ObservableKind kind) {
  std::string out;
  for (const UnitChoice& u : unit_choices(kind))
    ((out += out.empty() ? "\"" : ", \"") += u.name) += '"';
  return out;
}

UnitChoice plotted_unit(ObservableKind kind) {
  return kind == ObservableKind::Angle ? kAngleUnits[1] : unit_choices(kind).front();
}

UnitChoice shown_unit(ObservableKind kind, std::string_view rate_unit) {
  if (kind == ObservableKind::Rate)
    if (const std::optional<UnitChoice> u = find_unit(kind, rate_unit)) return *u;
  return plotted_unit(kind);
}

std::string axis_label(const ObservableSpec& spec, const UnitChoice& unit) {
  std::string label(spec.symbol);
  if (!unit.name.empty()) ((label += " (") += unit.name) += ')';
  return label;
}

namespace {

// The Unicode subscript or superscript of one ASCII character, or nothing.
std::string_view script_character(char c, bool sub) {
  static constexpr std::array<std::string_view, 10> kSubDigits = {"₀", "₁", "₂", "₃", "₄",
                                                                  "₅", "₆", "₇", "₈", "₉"};
  static constexpr std::array<std::string_view, 10> kSupDigits = {"⁰", "¹", "²", "³", "⁴",
                                                                  "⁵", "⁶", "⁷", "⁸", "⁹"};
  if (c >= '0' && c <= '9')
    return (sub ? kSubDigits : kSupDigits)[static_cast<std::size_t>(c - '0')];
  if (c == '+') return sub ? "₊" : "⁺";
  if (c == '-') return sub ? "₋" : "⁻";
  return {};
}

}  // namespace

std::string plain_symbol(std::string_view markup) {
  std::string out;
  std::size_t i = 0;
  // One group "{...}" or one character after a command or script mark, as the markup reads it.
  const auto group = [&]() -> std::string_view {
    if (i < markup.size() && markup[i] == '{') {
      const std::size_t close = markup.find('}', i);
      const std::size_t end = close == std::string_view::npos ? markup.size() : close;
      const std::string_view g = markup.substr(i + 1, end - i - 1);
      i = std::min(markup.size(), end + 1);
      return g;
    }
    std::size_t n = 1;  // one UTF-8 character
    while (i + n < markup.size() && (static_cast<unsigned char>(markup[i + n]) & 0xC0) == 0x80) ++n;
    const std::string_view g = markup.substr(i, std::min(n, markup.size() - i));
    i += g.size();
    return g;
  };
  while (i < markup.size()) {
    const char c = markup[i];
    if (c == '\\' && markup.compare(i, 5, "\\dot{") == 0) {
      i += 4;
      (out += plain_symbol(group())) += "\u0307";  // combining dot above
    } else if (c == '\\' &&
               (markup.compare(i, 4, "\\it{") == 0 || markup.compare(i, 4, "\\bf{") == 0)) {
      i += 3;
      out += plain_symbol(group());
    } else if (c == '\\' && i + 1 < markup.size()) {
      out += markup[i + 1];  // \_ \^ \{ \} \\: the character itself
      i += 2;
    } else if (c == '_' || c == '^') {
      ++i;
      const std::string_view g = group();
      std::string scripted;
      bool all = true;
      for (const char x : g) {
        const std::string_view u = script_character(x, c == '_');
        if (u.empty()) all = false;
        scripted += u;
      }
      out += all ? scripted : plain_symbol(g);
    } else {
      out += c;
      ++i;
    }
  }
  return out;
}

namespace {

constexpr std::array kSummaryTable = {
    SummarySpec{SummaryId::ThetaMax, "theta_max", ObservableKind::Angle,
                "the largest θ of the traced axis over the run", "θ_{max}"},
    SummarySpec{SummaryId::ThetaMin, "theta_min", ObservableKind::Angle,
                "the least θ of the traced axis over the run", "θ_{min}"},
    SummarySpec{SummaryId::NutationPeriod, "nutation_period", ObservableKind::Time,
                "mean time between successive minima of θ", "T_{nut}"},
    SummarySpec{SummaryId::PrecessionRateMean, "precession_rate_mean", ObservableKind::Rate,
                "φ advance over whole nutation periods (first to last minimum of θ), per second",
                "⟨\\dot{φ}⟩"},
    SummarySpec{SummaryId::EnergyErrorMax, "energy_error_max", ObservableKind::Dimensionless,
                "the largest |E − E0|/|E0| over the run", "max |E − E_{0}|/|E_{0}|"},
    SummarySpec{SummaryId::FirstZero, "first_zero", ObservableKind::Time,
                "first_zero(NAME): the first time the observable NAME changes sign", "t_{0}"},
};

}  // namespace

std::span<const SummarySpec> summary_specs() {
  return kSummaryTable;
}

std::string summary_names() {
  std::string out;
  for (const SummarySpec& s : kSummaryTable) {
    (out += out.empty() ? "" : ", ") += s.name;
    if (s.id == SummaryId::FirstZero) out += "(NAME)";
  }
  return out;
}

std::string_view si_unit(ObservableKind kind) {
  return unit_choices(kind).front().name;
}

ObservableReader::ObservableReader(const Model& model, const State& initial,
                                   std::vector<std::size_t> columns, const Eigen::Vector3d& axis)
    : model_(model),
      frame_t_(frame_along_k(model.k).transpose()),
      columns_(std::move(columns)),
      axis_(axis),
      about_r3_(axis == Eigen::Vector3d::UnitZ()) {
  for (const std::size_t c : columns_) {
    if (!about_r3_ && kEntries.at(c).needs == Needs::Euler && !kEntries[c].spec.of_axis)
      throw std::invalid_argument(std::string(kEntries[c].spec.name) +
                                  " is an Euler angle of R3: it has no reading about another axis");
    needs_euler_ = needs_euler_ || kEntries.at(c).needs == Needs::Euler;
    needs_invariants_ = needs_invariants_ || kEntries.at(c).needs == Needs::Invariants;
  }
  const InvariantTracker tracker(model, initial);
  energy0_ = tracker.initial().energy;
  // |E0| as the issue of the column says; a run whose E0 is exactly 0 is measured against the
  // scale of InvariantDrift::energy_rel (½ Ω0ᵀIΩ0 + |b|) instead of dividing by zero.
  energy_scale_ = energy0_ != 0 ? std::abs(energy0_) : tracker.energy_scale();
}

void ObservableReader::update_euler(double t, const State& s) {
  const Eigen::Matrix3d Rk = frame_t_ * s.R;  // the body relative to the lab frame along k
  const Eigen::Vector3d A = Rk.col(2);        // R3 in that frame: (sθ sφ, −sθ cφ, cθ) (6.3)
  const Eigen::Vector3d A_dot = Rk * Eigen::Vector3d(s.omega.y(), -s.omega.x(), 0);  // (hb9)
  EulerReading e;
  e.theta = std::atan2(std::hypot(A.x(), A.y()), A.z());
  double phi = 0, psi = 0;
  const bool at_pole = 1 - std::abs(A.z()) < kPoleTolerance;
  // At the pole an axis slower than this is asleep: what moves it is the integration's round-off
  // (a sleeping top's Ω1, Ω2 of ~1e-15 |Ω|), whose direction means nothing.
  const bool asleep = at_pole && !(std::hypot(A_dot.x(), A_dot.y()) > 1e-10 * s.omega.norm());
  if (!at_pole) {
    phi = std::atan2(A.x(), -A.y());
    psi = std::atan2(Rk(2, 0), Rk(2, 1));
  } else {
    // Leaving (or passing) the pole, R3 moves along ∂R3/∂θ = ±(sφ, −cφ, 0): its azimuth is φ.
    phi = asleep ? (has_previous_ ? euler_.phi : 0) : std::atan2(A_dot.x(), -A_dot.y());
    if (A.z() > 0) {  // θ = 0: R = Rz(φ + ψ)
      psi = std::atan2(Rk(1, 0), Rk(0, 0)) - phi;
    } else {  // θ = π: R11 = cos(φ − ψ), R12 = sin(φ − ψ)
      psi = phi - std::atan2(Rk(0, 1), Rk(0, 0));
    }
  }
  const double phi_dot = asleep ? 0.0 : azimuth_rate(model_, s);
  e.phi_dot = std::isfinite(phi_dot) ? phi_dot : 0;  // asleep at the pole: φ stays put
  e.psi_dot = s.omega.z() - e.phi_dot * A.z();       // Ω3 = φ̇ cosθ + ψ̇ (6.3)
  if (has_previous_) {
    const double dt = t - t_previous_;
    e.phi = nearest_branch(phi, euler_.phi + 0.5 * (euler_.phi_dot + e.phi_dot) * dt);
    e.psi = nearest_branch(psi, euler_.psi + 0.5 * (euler_.psi_dot + e.psi_dot) * dt);
  } else {
    e.phi = std::remainder(phi, kTwoPi);
    e.psi = std::remainder(psi, kTwoPi);
  }
  // Ω1 cosψ − Ω2 sinψ = θ̇ by (6.3), for any θ once φ and ψ are fixed as above.
  e.theta_dot = s.omega.x() * std::cos(e.psi) - s.omega.y() * std::sin(e.psi);
  euler_ = e;
}

void ObservableReader::update_about_axis(const State& s) {
  const Eigen::Vector3d A = s.R * axis_;
  const Eigen::Vector3d A_dot = s.R * s.omega.cross(axis_);  // (hb9)
  EulerReading e;
  e.theta = nutation_angle(model_, s, axis_);
  const double phi_dot = azimuth_rate(model_, s, axis_);
  e.phi_dot = std::isfinite(phi_dot) ? phi_dot : 0;  // asleep at the pole: no azimuth turns
  e.psi_dot = spin_rate(model_, s, axis_);
  const double sin_theta = A.cross(model_.k).norm();
  // θ = acos (A, k): θ̇ = −(Ȧ, k)/sinθ; at the poles the axis leaves them at |Ȧ|.
  e.theta_dot = sin_theta > 1e-12 ? -A_dot.dot(model_.k) / sin_theta
                                  : (A.dot(model_.k) > 0 ? 1.0 : -1.0) * A_dot.norm();
  euler_ = e;
}

void ObservableReader::read(double t, const State& s, std::vector<double>& out) {
  Sample sample;
  sample.t = t;
  sample.state = &s;
  if (needs_invariants_) {
    sample.invariants = invariants(model_, s);
    sample.energy_error = std::abs(sample.invariants.energy - energy0_) / energy_scale_;
  }
  if (needs_euler_) {
    if (about_r3_)
      update_euler(t, s);
    else
      update_about_axis(s);
    sample.euler = euler_;
  }
  has_previous_ = true;
  t_previous_ = t;
  out.resize(columns_.size());
  for (std::size_t i = 0; i < columns_.size(); ++i) out[i] = kEntries[columns_[i]].value(sample);
}

}  // namespace toptrace::physics
