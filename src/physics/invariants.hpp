#pragma once
// Integrals of motion and constraint checks, reported for every run.
#include <string>

#include "physics/body.hpp"
#include "physics/state.hpp"

namespace toptrace::physics {

struct Invariants {
  double energy = 0;         // E = ½ Ωᵀ I Ω + b (K, z(0)) (hb13), J
  double k_dot_m = 0;        // (k, m) = (K, IΩ) (hb13), J s
  double K_norm = 0;         // |K| = |Rᵀk|, 1 in exact arithmetic (hb13)
  double orthogonality = 0;  // ‖RᵀR − 1‖ (Frobenius), 0 in exact arithmetic
  double omega3 = 0;         // Ω3, constant for the Lagrange top (hb16), rad/s
};

Invariants invariants(const Model& model, const State& s);

// Largest deviations from the initial invariants seen over a run.
struct InvariantDrift {
  double energy_rel = 0;     // max |E − E0| / max(|E0|, scale), where scale = ½ Ω0ᵀIΩ0 + |b|
  double k_dot_m_abs = 0;    // max |(k,m) − (k,m)0|, J s
  double K_norm_abs = 0;     // max ||K| − 1|
  double orthogonality = 0;  // max ‖RᵀR − 1‖
  double omega3_abs = 0;     // max |Ω3 − Ω3(0)|, rad/s
  bool omega3_invariant = true;  // omega3_conserved: otherwise omega3_abs is how far Ω3 moved
                                 // as it should, not a drift
};

// Ω3 is an integral of the motion only for a body symmetric about R3 (I = diag(I2, I2, I3) in
// body axes, within kEqualMomentsTolerance) whose centre of mass lies on the R3 line (z(0) = ±e3
// to 1e-12) or feels no torque (b = 0): then the third of (hb8) reads I3 Ω̇3 = 0 (hb16).
bool omega3_conserved(const Model& model);

class InvariantTracker {
 public:
  InvariantTracker(const Model& model, const State& initial);
  void add(const State& s);
  const InvariantDrift& drift() const { return drift_; }
  const Invariants& initial() const { return initial_; }
  // |E(s) − E0| / E_scale for one state, with the scale of InvariantDrift::energy_rel.
  double relative_energy_error(const State& s) const;
  double energy_scale() const { return energy_scale_; }  // E_scale, J
  // One line per invariant, for stderr.
  std::string summary() const;

 private:
  Model model_;
  Invariants initial_;
  double energy_scale_ = 1;
  InvariantDrift drift_;
};

}  // namespace toptrace::physics
