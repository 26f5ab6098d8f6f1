#pragma once
// One motion, three ways (the paper's comment in Sect. IV on the textbook Lagrangian (ss7.1)):
// the frame-free equations (hb8, hb9) in the paper's lab frame (R(0) = 1, k = (0, k2, k3)), the
// paper's Euler-angle equations (ss6.1–ss6.3) in that frame, and the textbook ones from (ss7.1)
// in a lab frame whose e3 is k, each started from the same state; R3 is compared in the k frame.
#include "physics/body.hpp"
#include "physics/state.hpp"

namespace toptrace::physics {

struct EquivalenceOptions {
  double max_window = 2.0;     // s, longest comparison
  double sample_dt = 1e-3;     // s, R3 compared every sample_dt
  double tolerance = 1e-13;    // every integration, absolute and relative
  double min_sin_theta = 0.2;  // the Euler-angle systems are singular at sinθ = 0: the window
                               // keeps sinθ above this in both frames
};

struct EquivalenceReport {
  double t0 = 0;  // s, the window, on the frame-free run from t = 0 (Euler angles start at t0)
  double t1 = 0;
  int samples = 0;
  // max over the window of |R3 − R3(hb8, hb9)|, both in the k frame:
  double paper_vs_frame_free = 0;                 // (ss6) with k = (0, k2, k3): same motion
  double textbook_k_frame_vs_frame_free = 0;      // (ss7.1) in a frame with e3 = k
  double textbook_paper_frame_vs_frame_free = 0;  // (ss7.1)'s b cosθ used with k ≠ e3: the slip
};

// Needs a Lagrange top (lagrange_params) with k = (0, k2, k3), k2 ≠ 0.
EquivalenceReport compare_euler_forms(const Model& model, const State& initial,
                                      const EquivalenceOptions& options = {});

}  // namespace toptrace::physics
