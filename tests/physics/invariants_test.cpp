// Conservation over long runs: energy and (k, m) (hb13), |K|, orthogonality of R, Ω3.
#include "physics/invariants.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "physics_test_util.hpp"

namespace toptrace::physics {
namespace {}

TEST(Invariants, AdaptiveKeepsEnergyOfAnAwakenedTopOver100s) {
  const Model m = testing::cone_model();
  const AwakenedTop top{lagrange_params(m), 0.2, 2 * std::numbers::pi * 10};
  auto integrator = make_integrator(m, top.initial(), {Method::Adaptive, 1e-13});
  InvariantTracker tracker(m, top.initial());
  while (integrator->t_end() < 100) {
    integrator->step();
    tracker.add(integrator->state());
  }
  const InvariantDrift& d = tracker.drift();
  EXPECT_LE(d.energy_rel, 1e-10);
  EXPECT_LE(d.k_dot_m_abs, 1e-10 * std::abs(tracker.initial().k_dot_m));
  EXPECT_LE(d.omega3_abs, 1e-9);
  EXPECT_LE(d.K_norm_abs, 1e-10);
}

// 10⁶ steps of the splitting on an asymmetric body with off-axis centre of mass: R stays
// orthogonal to round-off and the energy error does not grow (no secular drift).
TEST(Invariants, GeometricKeepsOrthogonalityAndBoundedEnergyOverAMillionSteps) {
  BodyDef body;
  body.inertia << 2.0e-3, 0.1e-3, 0, 0.1e-3, 1.5e-3, 0.05e-3, 0, 0.05e-3, 0.8e-3;
  body.mass = 0.2;
  body.com = {0.01, 0.0, 0.04};
  const Model m = make_model(body, Gravity{9.8, Eigen::Vector3d(0, 0.3, 1).normalized()});
  State s0;
  s0.omega = {1.0, 0.5, 30.0};
  auto integrator = make_integrator(m, s0, {Method::Geometric, 0, 1e-4});
  InvariantTracker tracker(m, s0);
  const Invariants inv0 = invariants(m, s0);
  const int steps = 1'000'000;
  double early = 0, late = 0;
  for (int i = 1; i <= steps; ++i) {
    integrator->step();
    if (i % 100 == 0) {
      const State s = integrator->state();
      tracker.add(s);
      const double dE = std::abs(invariants(m, s).energy - inv0.energy);
      (i <= steps / 10 ? early : late) = std::max(i <= steps / 10 ? early : late, dE);
    }
  }
  EXPECT_LE(invariants(m, integrator->state()).orthogonality, 1e-13);
  EXPECT_LE(tracker.drift().orthogonality, 1e-13);
  EXPECT_LE(tracker.drift().energy_rel, 1e-4);  // O(h²) and bounded
  EXPECT_LE(late, 3 * early) << "energy error grows: early " << early << ", late " << late;
}

TEST(Invariants, SummaryNamesEveryInvariant) {
  const Model m = testing::cone_model();
  InvariantTracker tracker(m, SleepingTop{10}.initial());
  const std::string s = tracker.summary();
  for (const char* word : {"E0", "(k,m)0", "Omega3", "|dE|", "||K|-1|", "R^T R - 1"})
    EXPECT_NE(s.find(word), std::string::npos) << word;
}

}  // namespace toptrace::physics
