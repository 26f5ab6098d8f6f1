#pragma once
// The quantities a run can be read out as, by name: the one registry of observables. Each has
// its name (the `toptrace simulate --columns` header, the key plots name it by: y = ["theta",
// "phi_dot"]), its symbol (in the plot markup of plot/markup.hpp: "\dot{φ}", "Ω_{2}"), its kind
// of unit with the units it may be shown in (unit_choices), and how it is computed from the
// state, the model and the run so far (ObservableReader). `simulate`, the series and phase
// figures, the HUD, the inset chart, the page and its 3D viewer all read it; nothing else names
// or computes an observable (docs/style.md, "Add an observable").
//
// The Euler angles θ, φ, ψ are the z-x-z angles of (6.3) of the body relative to the lab frame
// with e3 along k (frame_along_k: the scene's lab frame turned by the smallest rotation taking
// e3 to k; the scene's own when k = e3). φ and ψ are unwrapped: continuous in time, each step
// taken as the branch nearest to what the rates φ̇, ψ̇ predict, starting in (−π, π] at the first
// sample. Where R3 is along ±k (1 − |cosθ| < kPoleTolerance) only φ ± ψ is defined: φ is then
// the azimuth the axis moves in (the limit as it leaves the pole), or kept from the sample
// before when it does not move, and ψ takes the rest of the turn; φ̇ is the pole limit of the
// precession rate (observables.hpp), 0 for a top asleep there, and ψ̇ = Ω3 − φ̇ cosθ.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "physics/body.hpp"
#include "physics/state.hpp"

namespace toptrace::physics {

// What an observable measures, for units and axes.
enum class ObservableKind {
  Time,             // s
  Angle,            // rad (plots show degrees)
  Rate,             // rad/s: Euler-angle rates and the components of Ω
  Energy,           // J
  AngularMomentum,  // J s
  Dimensionless,    // a ratio (energy_error)
  MatrixEntry,      // an entry of R, between −1 and 1
};

struct ObservableSpec {
  std::string_view name;     // "theta": the column header and the key plots name it by
  ObservableKind kind;       // its unit
  std::string_view meaning;  // one line for help and documentation
  // How pictures write it, in the plot markup (plot/markup.hpp): "θ", "\dot{φ}", "Ω_{1}",
  // "|E − E_{0}|/|E_{0}|". Text without markup (the HUD, HTML): plain_symbol().
  std::string_view symbol;
  // Of the traced body axis when ObservableReader is given one (θ and the rates of the Euler
  // angles about k); false: of the body as a whole (R, Ω, E, …) or only of R3 (φ, ψ).
  bool of_axis = false;
};

// Every observable, in the order users see them listed.
std::span<const ObservableSpec> observable_specs();
// Its index in observable_specs(), or nothing for an unknown name.
std::optional<std::size_t> find_observable(std::string_view name);
// "t, theta, phi, ...": for messages.
std::string observable_names();
// The SI unit of a kind as written beside numbers: "s", "rad", "rad/s", "J", "J s", "" (none).
std::string_view si_unit(ObservableKind kind);

// The spec called `name`; throws std::out_of_range for an unknown name (a caller that names an
// observable in code: validated input goes through find_observable).
const ObservableSpec& observable(std::string_view name);

// A unit an observable of some kind may be shown in: its name, the factor from the SI value and
// how a number is written with it (HUD, inset, figures).
struct UnitChoice {
  std::string_view name;    // "deg", "rev/s": as in axis labels ("θ (deg)") and [view.hud] units
  double per_si = 1;        // shown value = SI value × per_si
  std::string_view suffix;  // after a number: "°", " rev/s", "" (no unit)
  int decimals = 3;         // digits after the point in the HUD
};
// The units `kind` may be shown in, its SI unit first: rad and deg for angles; rad/s, rev/s and
// deg/s for rates; the SI unit alone for every other kind.
std::span<const UnitChoice> unit_choices(ObservableKind kind);
// The choice called `name` for `kind`; nothing where that kind has no such unit.
std::optional<UnitChoice> find_unit(ObservableKind kind, std::string_view name);
// "\"rad/s\", \"rev/s\", \"deg/s\"": the choices of a kind, for messages.
std::string unit_names(ObservableKind kind);
// The unit figures plot a kind in: degrees for angles, SI otherwise.
UnitChoice plotted_unit(ObservableKind kind);
// The unit the HUD and the inset show a kind in: `rate_unit` (a name of unit_choices(Rate),
// [view.hud] units) for rates, degrees for angles, SI otherwise.
UnitChoice shown_unit(ObservableKind kind, std::string_view rate_unit);
// The default of [view.hud] units: what the HUD and the inset have shown rates in since the first
// version.
inline constexpr std::string_view kDefaultHudRateUnit = "rev/s";

// An axis label: the symbol and, where the unit has a name, " (unit)": "θ (deg)", "\dot{φ}
// (rev/s)", "|E − E_{0}|/|E_{0}|".
std::string axis_label(const ObservableSpec& spec, const UnitChoice& unit);
// The symbol as plain Unicode text, for text drawn without markup (the HUD) and HTML: "\dot{φ}"
// → "φ̇" (φ and U+0307), "E_{0}" → "E₀" (subscript digits), "R_{11}" → "R₁₁"; a script without a
// Unicode form keeps its characters on the line.
std::string plain_symbol(std::string_view markup);

// The summaries of a run, registered beside the observables: what one number says of a whole
// run, computed from the dense output with events (observable_events.hpp: summarize_run).
enum class SummaryId {
  ThetaMax,            // theta_max: the largest θ of the traced axis, rad
  ThetaMin,            // theta_min: the least θ, rad
  NutationPeriod,      // nutation_period: mean time between successive minima of θ, s
  PrecessionRateMean,  // precession_rate_mean: ∫φ̇ dt over whole nutation periods / their time
  EnergyErrorMax,      // energy_error_max: the largest |E − E0|/|E0|
  FirstZero,           // first_zero(NAME): the first time NAME changes sign, s
};
struct SummarySpec {
  SummaryId id;
  std::string_view name;     // "theta_max", "first_zero" (written first_zero(NAME))
  ObservableKind kind;       // its unit
  std::string_view meaning;  // one line for help and documentation
  std::string_view symbol;   // plot markup: "θ_{max}"
};
std::span<const SummarySpec> summary_specs();
// "theta_max, theta_min, ..., first_zero(NAME)": for messages.
std::string summary_names();

// The default columns of `toptrace simulate` (its CSV header since the first version).
inline constexpr std::string_view kDefaultSampleColumns =
    "t,R11,R12,R13,R21,R22,R23,R31,R32,R33,Omega1,Omega2,Omega3,energy,k_dot_m";

// The Euler angles about k of one state and their rates, as ObservableReader reads them.
struct EulerReading {
  double theta = 0, phi = 0, psi = 0;              // rad, φ and ψ unwrapped
  double theta_dot = 0, phi_dot = 0, psi_dot = 0;  // rad/s
};

// Reads chosen observables from the states of one run, in time order (the unwrapping of φ and ψ
// and energy_error depend on the run so far). No allocation per sample.
class ObservableReader {
 public:
  // `initial`: the state at t = 0, for E0. `columns`: indices into observable_specs(). `axis`:
  // the body axis (unit, body axes) the of_axis observables describe; R3 = e3 by default, read
  // through the Euler angles above; another axis a through observables.hpp with A = R a (θ the
  // angle of A to k, φ̇ its azimuth rate about k, 0 where undefined, ψ̇ = (Ω, a) − φ̇ cosθ, θ̇ =
  // −(Ȧ, k)/sinθ). φ and ψ are R3's: asking for them with another axis throws
  // std::invalid_argument.
  ObservableReader(const Model& model, const State& initial, std::vector<std::size_t> columns,
                   const Eigen::Vector3d& axis = Eigen::Vector3d::UnitZ());
  // The values at (t, s), in column order, into `out` (resized to the column count). Times
  // must not decrease from one call to the next.
  void read(double t, const State& s, std::vector<double>& out);
  const std::vector<std::size_t>& columns() const { return columns_; }

 private:
  void update_euler(double t, const State& s);
  void update_about_axis(const State& s);

  Model model_;
  Eigen::Matrix3d frame_t_;  // Qᵀ: lab axes → the lab frame along k
  double energy0_ = 0;       // E(0), J
  double energy_scale_ = 1;  // |E0|, or the tracker's scale where E0 = 0
  std::vector<std::size_t> columns_;
  Eigen::Vector3d axis_ = Eigen::Vector3d::UnitZ();
  bool about_r3_ = true;  // axis_ is e3: the Euler angles of (6.3)
  bool needs_euler_ = false;
  bool needs_invariants_ = false;
  bool has_previous_ = false;
  double t_previous_ = 0;
  EulerReading euler_;
};

}  // namespace toptrace::physics
