#pragma once
// The quantities a run can be read out as, by name: one registry for `toptrace simulate
// --columns` and for every plot that names what it shows (y = ["theta", "phi_dot"]). Each name
// has a kind of unit and a way to be computed from the state, the model and the run so far.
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
};

// Every observable, in the order users see them listed.
std::span<const ObservableSpec> observable_specs();
// Its index in observable_specs(), or nothing for an unknown name.
std::optional<std::size_t> find_observable(std::string_view name);
// "t, theta, phi, ...": for messages.
std::string observable_names();
// The SI unit of a kind as written beside numbers: "s", "rad", "rad/s", "J", "J s", "" (none).
std::string_view si_unit(ObservableKind kind);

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
  // `initial`: the state at t = 0, for E0. `columns`: indices into observable_specs().
  ObservableReader(const Model& model, const State& initial, std::vector<std::size_t> columns);
  // The values at (t, s), in column order, into `out` (resized to the column count). Times
  // must not decrease from one call to the next.
  void read(double t, const State& s, std::vector<double>& out);
  const std::vector<std::size_t>& columns() const { return columns_; }

 private:
  void update_euler(double t, const State& s);

  Model model_;
  Eigen::Matrix3d frame_t_;  // Qᵀ: lab axes → the lab frame along k
  double energy0_ = 0;       // E(0), J
  double energy_scale_ = 1;  // |E0|, or the tracker's scale where E0 = 0
  std::vector<std::size_t> columns_;
  bool needs_euler_ = false;
  bool needs_invariants_ = false;
  bool has_previous_ = false;
  double t_previous_ = 0;
  EulerReading euler_;
};

}  // namespace toptrace::physics
