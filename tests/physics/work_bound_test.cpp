// The lower bound on integration work (physics::integration_steps_bound, speed_floor) against
// the steps the integrators really take, and the integrators' own look at the interrupt flag.
#include <gtest/gtest.h>
#include <signal.h>

#include <cmath>
#include <string>

#include "physics/integrator.hpp"
#include "physics/sampling.hpp"
#include "util/error.hpp"
#include "util/interrupt.hpp"

namespace toptrace::physics {
namespace {

struct WorkCase {
  bool asymmetric;
  double omega;  // rad/s along e3 (and 0.3, 0.1 of it along e1, e2)
  Method method;
  double tolerance;
};

Model work_bound_model(bool asymmetric) {
  BodyDef body;
  body.inertia = Eigen::Vector3d(2e-4, asymmetric ? 3e-4 : 2e-4, 1e-4).asDiagonal();
  body.mass = 0.1;
  body.com = Eigen::Vector3d(0, 0, 0.03);
  return make_model(body, Gravity{9.8, Eigen::Vector3d(0, 0.342, 0.9397).normalized()});
}

State work_bound_initial(double omega) {
  State s;
  s.omega = Eigen::Vector3d(0.3 * omega, 0.1 * omega, omega);
  return s;
}

class StepsBound : public ::testing::TestWithParam<WorkCase> {};

// The bound is below the steps taken, and |Ω| never drops below speed_floor along the way: a
// motion refused for the bound would have run out of any budget it exceeds.
TEST_P(StepsBound, IsBelowTheStepsTaken) {
  const WorkCase c = GetParam();
  const Model model = work_bound_model(c.asymmetric);
  const State initial = work_bound_initial(c.omega);
  IntegratorOptions o;
  o.method = c.method;
  o.tolerance = c.tolerance;
  o.max_step = 10.0;  // the bound's other term out of the way: the angle term alone is tested
  const double duration = 1000.0 / c.omega;  // ~1000 rad of rotation
  const auto integrator = make_integrator(model, initial, o);
  const double floor = speed_floor(model, initial);
  double slowest = initial.omega.norm();
  while (integrator->t_end() < duration) {
    integrator->step();
    slowest = std::min(slowest, integrator->state().omega.norm());
  }
  EXPECT_LE(floor, slowest);
  const double bound = integration_steps_bound(model, initial, o, duration);
  EXPECT_LE(bound, static_cast<double>(integrator->steps()));
  // Not vacuous for a fast Lagrange top (the floor is |ω3|, gravity does not set the steps): the
  // bound is within a factor 50 of the steps (measured: 15 to 20 for Bulirsch–Stoer).
  if (!c.asymmetric && c.omega >= 1e3) {
    EXPECT_GT(bound, 0.02 * static_cast<double>(integrator->steps()));
  }
}

INSTANTIATE_TEST_SUITE_P(FreeAndHeavyTops, StepsBound,
                         ::testing::Values(WorkCase{false, 1.0, Method::Adaptive, 1e-3},
                                           WorkCase{false, 1e3, Method::Adaptive, 1e-3},
                                           WorkCase{false, 1e6, Method::Adaptive, 1e-3},
                                           WorkCase{false, 1e6, Method::Adaptive, 1e-10},
                                           WorkCase{false, 1e3, Method::Dopri5, 1e-3},
                                           WorkCase{true, 1.0, Method::Adaptive, 1e-3},
                                           WorkCase{true, 1e4, Method::Adaptive, 1e-3},
                                           WorkCase{true, 1e4, Method::Dopri5, 1e-6}));

TEST(StepsBound, FixedStepIsTheStepCount) {
  IntegratorOptions o;
  o.method = Method::RK4;
  o.step = 1e-3;
  EXPECT_DOUBLE_EQ(integration_steps_bound(work_bound_model(false), work_bound_initial(1), o, 2.0),
                   2000.0);
}

// A raised flag stops a long integration inside one sample interval, within
// kInterruptPollSteps steps, with Interrupted (exit code 130) naming the time reached.
TEST(IntegratorInterrupt, StopsWithinThePollInterval) {
  const InterruptGuard guard;
  IntegratorOptions o;
  o.max_steps = 0;
  const auto integrator = make_integrator(work_bound_model(false), work_bound_initial(1e6), o);
  ASSERT_EQ(::raise(SIGTERM), 0);  // the handler only sets the flag
  ASSERT_TRUE(interrupted());
  std::string message;
  try {
    sample_at(*integrator, std::vector<double>{3600.0});
  } catch (const Interrupted& e) {
    message = e.what();
  }
  EXPECT_LE(integrator->steps(), kInterruptPollSteps);
  EXPECT_NE(message.find("interrupted by SIGTERM at t = "), std::string::npos) << message;
  // A second signal is only counted: the process lives on to unwind.
  ASSERT_EQ(::raise(SIGTERM), 0);
  EXPECT_EQ(interrupt_signal(), SIGTERM);
}

}  // namespace
}  // namespace toptrace::physics
