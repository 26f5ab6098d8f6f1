// Runs that go wrong: a state that blows up, a step size that collapses, a run past its step
// budget, an event root finder at its iteration cap, an inclination of exactly 90°. Each must end
// with a clear error naming the simulated time reached (or the right answer), never a hang.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "physics/closed_forms.hpp"
#include "physics/integrator.hpp"
#include "physics/sampling.hpp"
#include "physics_test_util.hpp"

namespace toptrace::physics {
namespace {

// An asymmetric body with its centre of mass off every axis: no closed form, every integrator.
Model asymmetric_robust_model() {
  BodyDef body;
  body.inertia = Eigen::Vector3d(1e-3, 2e-3, 2.6e-3).asDiagonal();
  body.mass = 0.2;
  body.com = Eigen::Vector3d(0.01, -0.02, 0.05);
  return make_model(body, Gravity{});
}

// Steps until `t_stop` or `max_calls` steps, whichever first; returns how far it got.
double step_until(Integrator& integrator, double t_stop, int max_calls) {
  for (int i = 0; i < max_calls && integrator.t_end() < t_stop; ++i) integrator.step();
  return integrator.t_end();
}

std::string message_of(const std::exception& e) {
  return e.what();
}

// ---------------------------------------------------------------- blow-up: a non-finite state

class BlowUp : public ::testing::TestWithParam<Method> {};

TEST_P(BlowUp, NonFiniteStateStopsWithTheTimeReached) {
  // |Ω| = 1e160 rad/s: (IΩ) × Ω overflows to infinity in the first right-hand side.
  IntegratorOptions o;
  o.method = GetParam();
  State s;
  s.omega = Eigen::Vector3d(1e160, -1e160, 1e160);
  auto integrator = make_integrator(asymmetric_robust_model(), s, o);
  try {
    step_until(*integrator, 1.0, 100000);
    FAIL() << method_name(o.method) << ": reached t = " << integrator->t_end()
           << " without an error; state " << integrator->state().omega.transpose();
  } catch (const IntegrationError& e) {
    EXPECT_EQ(e.t(), 0.0) << e.what();  // the last good time: the start
    EXPECT_NE(message_of(e).find("at t = 0 s"), std::string::npos) << e.what();
    EXPECT_NE(message_of(e).find("not finite"), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(EveryMethod, BlowUp, ::testing::ValuesIn(kAllMethods),
                         [](const auto& info) { return std::string(method_name(info.param)); });

// ---------------------------------------------------------------- collapse: steps below the floor

TEST(Robustness, AdaptiveStepCollapseStopsInsteadOfCrawling) {
  // |Ω| ~ 1e9 rad/s with a tight tolerance: accepted steps are ~1e-10 s, so reaching even 1 ms
  // would take ~1e7 steps. The step floor must stop the run within its first steps. (The first
  // trial step is the shortest a scene allows: a longer one overflows the state instead.)
  for (Method m : {Method::Adaptive, Method::Dopri5}) {
    IntegratorOptions o;
    o.method = m;
    o.tolerance = 1e-12;
    o.step = 1e-7;
    State s;
    s.omega = Eigen::Vector3d(1e9, 3e8, -7e8);
    auto integrator = make_integrator(asymmetric_robust_model(), s, o);
    try {
      const double t = step_until(*integrator, 1e-3, 100000);
      FAIL() << method_name(m) << ": no error after 100000 steps, at t = " << t << " s";
    } catch (const IntegrationError& e) {
      EXPECT_GE(e.t(), 0.0);
      EXPECT_LT(e.t(), 1e-6) << e.what();
      EXPECT_NE(message_of(e).find("step size"), std::string::npos) << e.what();
      EXPECT_NE(message_of(e).find("at t = "), std::string::npos) << e.what();
    }
  }
}

TEST(Robustness, NormalRunsStayFarAboveTheStepFloor) {
  // The floor must never stop a real scene: a fast top (50 rev/s) at the tightest tolerance the
  // scene files allow takes steps many orders of magnitude above it.
  const Model m = testing::cone_model();
  const AwakenedTop top{lagrange_params(m), 0.2, 2 * std::numbers::pi * 50};
  IntegratorOptions o;
  o.tolerance = 1e-14;
  auto integrator = make_integrator(m, top.initial(), o);
  double shortest = std::numeric_limits<double>::infinity();
  while (integrator->t_end() < 2.0) {
    integrator->step();
    shortest = std::min(shortest, integrator->t_end() - integrator->t_begin());
  }
  EXPECT_GT(shortest, 1e4 * kMinAdaptiveStep);
}

// ---------------------------------------------------------------- the step budget

TEST(Robustness, StepBudgetStopsAtItsLimitNamingTheTime) {
  const Model m = testing::cone_model();
  const AwakenedTop top{lagrange_params(m), 0.2, 2 * std::numbers::pi * 10};
  IntegratorOptions o;
  o.max_step = 1e-3;
  o.max_steps = 500;
  auto integrator = make_integrator(m, top.initial(), o);
  try {
    step_until(*integrator, 100.0, 1000000);
    FAIL() << "ran " << integrator->steps() << " steps past a budget of 500";
  } catch (const IntegrationError& e) {
    EXPECT_EQ(integrator->steps(), 500);
    EXPECT_EQ(e.t(), integrator->t_end());
    EXPECT_GT(e.t(), 0.25);  // 500 steps of at most 1 ms, each at least 0.5 ms here
    EXPECT_LE(e.t(), 0.5);
    EXPECT_NE(message_of(e).find("500 steps"), std::string::npos) << e.what();
  }
}

TEST(Robustness, FixedStepMethodsHaveNoStepBudget) {
  // Their step count is duration/step, which the scene layer bounds (≤ 1e9).
  const Model m = testing::cone_model();
  IntegratorOptions o;
  o.method = Method::RK4;
  o.step = 1e-3;
  o.max_steps = 10;
  auto integrator = make_integrator(m, SleepingTop{30}.initial(), o);
  EXPECT_NO_THROW(step_until(*integrator, 1.0, 2000));
  EXPECT_EQ(integrator->steps(), 1000);
}

TEST(Robustness, TrajectoryTooFastToDrawIsRefusedBeforeFillingMemory) {
  // 1e5 rad/s for an hour at one sample per 0.02 rad: 1.8e10 samples (2 TB). Refused at once.
  const Model m = testing::cone_model();
  try {
    const Trajectory trajectory(m, SleepingTop{1e5}.initial(), {}, 3600);
    FAIL() << "built " << trajectory.times().size() << " samples";
  } catch (const IntegrationError& e) {
    EXPECT_EQ(e.t(), 0.0);
    EXPECT_NE(message_of(e).find("1.8e+10 trajectory samples"), std::string::npos) << e.what();
  }
  // Under the cap it is built: 1e4 rad/s for 0.1 s is 5e4 samples.
  const Trajectory fine(m, SleepingTop{1e4}.initial(), {}, 0.1);
  EXPECT_NEAR(static_cast<double>(fine.times().size()), 5e4, 5e2);
}

// ---------------------------------------------------------------- the event root finder

TEST(Robustness, EventRootFinderAtItsIterationCapFallsBackToBisection) {
  // TOMS 748 stopped after 2 evaluations leaves a wide bracket; the event time must still be
  // located to the same accuracy as with the full budget, and match the closed form (an16).
  const Model m = testing::cone_model();
  const AwakenedTop top{lagrange_params(m), 0.2, 2 * std::numbers::pi * 16};
  const auto height_rate = [&](const State& s) { return axis_height_rate(m, s); };
  auto full = make_integrator(m, top.initial(), {Method::Adaptive, 1e-12});
  const auto reference = find_first_rising(*full, height_rate, 10.0);
  ASSERT_TRUE(reference.has_value());
  for (int cap : {1, 2, 3}) {
    auto capped = make_integrator(m, top.initial(), {Method::Adaptive, 1e-12});
    EventOptions options;
    options.max_iterations = cap;
    const auto ev = find_first_rising(*capped, height_rate, 10.0, options);
    ASSERT_TRUE(ev.has_value());
    EXPECT_NEAR(ev->t, reference->t, 1e-13) << "cap " << cap;
    EXPECT_NEAR(ev->t, top.time_to_theta_max(), 1e-8) << "cap " << cap;
  }
}

TEST(Robustness, EventFunctionThatIsNotFiniteIsAnErrorNamingTheTime) {
  const Model m = testing::cone_model();
  auto integrator = make_integrator(m, SleepingTop{30}.initial(), {});
  const auto g = [&](const State&) { return std::numeric_limits<double>::quiet_NaN(); };
  try {
    find_first_rising(*integrator, g, 1.0);
    FAIL() << "a NaN event function was accepted";
  } catch (const IntegrationError& e) {
    EXPECT_EQ(e.t(), 0.0);
    EXPECT_NE(message_of(e).find("event function"), std::string::npos) << e.what();
  }
}

// ---------------------------------------------------------------- 90° is the horizontal case

TEST(Robustness, InclinationOfExactly90DegreesIsTheHorizontalCase) {
  const LagrangeParams p = lagrange_params(testing::cone_model());
  const double k3 = std::cos(std::numbers::pi / 2);  // 6.1e-17, not 0
  ASSERT_NE(k3, 0.0);
  const InclinedAnalysis a = analyse_inclined(p, k3);
  EXPECT_EQ(a.case_letter, 'H') << a.description;
  EXPECT_FALSE(a.gamma_crit.has_value());
  EXPECT_FALSE(a.alpha_crit.has_value());
  // (an37) degenerates to α = A/γ (an24): one root, not two of order 1e8.
  const double alpha = 3.0;
  const GammaRoots r = gammas_for_alpha(p, k3, alpha);
  EXPECT_EQ(r.count, 1);
  EXPECT_DOUBLE_EQ(r.plus, p.b / p.I3 / alpha);
  // Just outside the tolerance it is an inclined case again (the cone here is high: C > 0).
  EXPECT_EQ(analyse_inclined(p, 10 * kHorizontalK3).case_letter, 'C');
  EXPECT_EQ(analyse_inclined(p, -10 * kHorizontalK3).case_letter, 'B');
}

}  // namespace
}  // namespace toptrace::physics
