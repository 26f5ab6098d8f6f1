// Events and summaries on the dense output (physics/observable_events.hpp): a Lagrange top's
// turning points of θ lie on the roots of its cubic, and the first sign change of a free
// body's Ω2 is where an independent integration (Boost.Odeint's Dormand–Prince, bisection on
// its own dense output) finds it.
#include "physics/observable_events.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <boost/numeric/odeint.hpp>
#include <numbers>

#include "physics/euler_angles.hpp"
#include "physics/nutation_bounds.hpp"
#include "physics/run_report.hpp"
#include "physics_test_util.hpp"

namespace toptrace::physics {
namespace {

constexpr double kEventDegPerRad = 180 / std::numbers::pi;
constexpr double kEventTolDeg = 1e-7;  // the tolerance on angles

std::vector<EventRequest> event_requests_of(std::initializer_list<const char*> rules) {
  std::vector<EventRequest> out;
  for (const char* r : rules) {
    std::string problem;
    const std::optional<EventRequest> q = parse_event_request(r, problem);
    EXPECT_TRUE(q.has_value()) << problem;
    if (q) out.push_back(*q);
  }
  return out;
}

State nutating_event_start() {
  State s;
  const EulerAngles e{0.3, 0.5, 0.0};
  const EulerRates r{0.5, 1.0, 2 * std::numbers::pi * 10};
  s.R = rotation_from_euler(e);
  s.omega = omega_from_euler_rates(e, r);
  return s;
}

TEST(ObservableEvents, RulesAreParsedAndRefusedWithTheExpected) {
  std::string problem;
  const auto turning = parse_event_request(" turning:theta ", problem);
  ASSERT_TRUE(turning.has_value());
  EXPECT_EQ(turning->rule, EventRule::Turning);
  EXPECT_EQ(observable_specs()[turning->observable].name, "theta");
  const auto crossing = parse_event_request("crossing:Omega2", problem);
  ASSERT_TRUE(crossing.has_value());
  EXPECT_EQ(crossing->rule, EventRule::Crossing);
  EXPECT_FALSE(parse_event_request("peak:theta", problem).has_value());
  EXPECT_EQ(problem, "found 'peak:theta', expected turning:NAME or crossing:NAME");
  EXPECT_FALSE(parse_event_request("crossing:thta", problem).has_value());
  EXPECT_NE(problem.find("'thta' is not an observable"), std::string::npos) << problem;
  EXPECT_FALSE(parse_event_request("turning:energy", problem).has_value());
  EXPECT_NE(problem.find("no exact rate of energy"), std::string::npos) << problem;
  EXPECT_NE(problem.find("theta, phi, psi, R11"), std::string::npos) << problem;
}

// The maxima and minima of θ of a nutating top are the roots of the cubic f(u), alternate, and
// are equally spaced in time (the nutation is periodic).
TEST(ObservableEvents, LagrangeTopTurningPointsOfThetaAreTheCubicsRoots) {
  const Model m = testing::cone_model();
  const State s = nutating_event_start();
  const AngleRange cubic = *lagrange_nutation_bounds(m, s);
  ASSERT_LT(cubic.min, cubic.max - 1e-3);
  auto integrator = make_integrator(m, s, {Method::Adaptive, 1e-13});
  const std::vector<EventRequest> req = event_requests_of({"turning:theta"});
  const std::vector<FoundEvent> events = find_events(*integrator, m, s, req, 3.0);
  ASSERT_GE(events.size(), 6u);
  std::vector<double> maxima;
  for (std::size_t i = 0; i < events.size(); ++i) {
    const FoundEvent& e = events[i];
    SCOPED_TRACE(i);
    ASSERT_NE(e.type, EventType::Crossing);
    EXPECT_NEAR(e.value * kEventDegPerRad,
                (e.type == EventType::Max ? cubic.max : cubic.min) * kEventDegPerRad, kEventTolDeg);
    if (i > 0) {
      EXPECT_NE(e.type, events[i - 1].type);  // max, min, max, ...
      EXPECT_GT(e.t, events[i - 1].t);
    }
    if (e.type == EventType::Max) maxima.push_back(e.t);
  }
  ASSERT_GE(maxima.size(), 3u);
  const double period = maxima[1] - maxima[0];
  for (std::size_t i = 2; i < maxima.size(); ++i)
    EXPECT_NEAR(maxima[i] - maxima[i - 1], period, 1e-9);
  // The summaries of the same run: its extremes, its period between minima.
  auto again = make_integrator(m, s, {Method::Adaptive, 1e-13});
  const RunSummaries sum = summarize_run(*again, m, s, 3.0);
  EXPECT_NEAR(sum.theta_max * kEventDegPerRad, cubic.max * kEventDegPerRad, kEventTolDeg);
  EXPECT_NEAR(sum.theta_min * kEventDegPerRad, cubic.min * kEventDegPerRad, kEventTolDeg);
  ASSERT_TRUE(sum.nutation_period.has_value());
  EXPECT_NEAR(*sum.nutation_period, period, 1e-9);
  ASSERT_TRUE(sum.precession_rate_mean.has_value());
  EXPECT_GT(*sum.precession_rate_mean, 0);
  EXPECT_LT(sum.energy_error_max, 1e-10);
  // The mean precession: φ's own advance (the registry's unwrapped φ, read every 1e-4 s) from the
  // first to the last minimum of θ, per second.
  std::vector<double> minima;
  for (const FoundEvent& e : events)
    if (e.type == EventType::Min) minima.push_back(e.t);
  std::vector<double> times;
  for (double t = 0; t < minima.back(); t += 1e-4) times.push_back(t);
  times.push_back(minima.back());
  times.insert(std::lower_bound(times.begin(), times.end(), minima.front()), minima.front());
  auto sampler = make_integrator(m, s, {Method::Adaptive, 1e-13});
  const std::vector<State> states = sample_at(*sampler, times);
  ObservableReader reader(m, s, {*find_observable("phi")});
  std::vector<double> phi;
  double phi_first = 0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    reader.read(times[i], states[i], phi);
    if (times[i] == minima.front()) phi_first = phi[0];
  }
  const double mean = (phi[0] - phi_first) / (minima.back() - minima.front());
  EXPECT_NEAR(*sum.precession_rate_mean, mean, 1e-9 * std::abs(mean));
  // The sweep's report reads the same summaries.
  const RunReport report = report_run(m, s, {Method::Adaptive, 1e-13}, 3.0, 0.01);
  EXPECT_EQ(report.theta_max, sum.theta_max);
  EXPECT_EQ(report.theta_min, sum.theta_min);
  ASSERT_TRUE(report.first_maximum.has_value());
  EXPECT_EQ(report.first_maximum->t, maxima[0]);
}

// A top asleep at the vertical has no nutation: its period and mean precession do not exist, nor
// a first zero of Ω1 (0 throughout), and they are said so, not made up.
TEST(ObservableEvents, SummariesThatDoNotExistAreNothing) {
  const Model m = testing::cone_model();
  const State asleep = SleepingTop{40}.initial();
  auto integrator = make_integrator(m, asleep, {Method::Adaptive, 1e-12});
  const std::array<std::size_t, 1> omega1 = {*find_observable("Omega1")};
  const RunSummaries sum =
      summarize_run(*integrator, m, asleep, 1.0, Eigen::Vector3d::UnitZ(), omega1);
  EXPECT_FALSE(sum.nutation_period.has_value());
  EXPECT_FALSE(sum.precession_rate_mean.has_value());
  EXPECT_FALSE(sum.first_maximum.has_value());
  ASSERT_EQ(sum.first_zero.size(), 1u);
  EXPECT_FALSE(sum.first_zero[0].second.has_value());
  std::string problem;
  const auto request = parse_summary_request("first_zero(Omega1)", problem);
  ASSERT_TRUE(request.has_value()) << problem;
  EXPECT_EQ(summary_request_name(*request), "first_zero(Omega1)");
  EXPECT_FALSE(summary_value(sum, *request).has_value());
  EXPECT_FALSE(parse_summary_request("theta_mx", problem).has_value());
  EXPECT_NE(problem.find("expected one of: theta_max, theta_min"), std::string::npos) << problem;
}

// A free asymmetric body spun near its middle axis (the tennis racket): the first sign change
// of Ω2, from find_events and from summarize_run, against Boost.Odeint's Dormand–Prince at
// 1e-14 and bisection on its dense output, on Euler's equations written out here.
TEST(ObservableEvents, FirstZeroOfAFreeBodysOmega2IsAnIndependentIntegrations) {
  BodyDef body;
  body.inertia = Eigen::Vector3d(1.0e-3, 2.0e-3, 3.0e-3).asDiagonal();
  body.mass = 0.1;
  body.com = Eigen::Vector3d::Zero();
  const Model m = make_model(body, Gravity{0.0, Eigen::Vector3d::UnitZ()});
  State s;
  s.omega = Eigen::Vector3d(0.02, 10.0, 0.01);
  const double t_end = 10.0;

  using Omega = std::array<double, 3>;
  const double I1 = 1.0e-3, I2 = 2.0e-3, I3 = 3.0e-3;
  const auto euler = [&](const Omega& w, Omega& dw, double) {
    dw[0] = (I2 - I3) / I1 * w[1] * w[2];
    dw[1] = (I3 - I1) / I2 * w[2] * w[0];
    dw[2] = (I1 - I2) / I3 * w[0] * w[1];
  };
  namespace odeint = boost::numeric::odeint;
  auto stepper = odeint::make_dense_output(1e-14, 1e-14, odeint::runge_kutta_dopri5<Omega>());
  stepper.initialize(Omega{0.02, 10.0, 0.01}, 0.0, 1e-4);
  std::optional<double> independent;
  while (!independent && stepper.current_time() < t_end) {
    const double t0 = stepper.current_time();
    const double w0 = stepper.current_state()[1];
    stepper.do_step(euler);
    const double t1 = stepper.current_time();
    if ((w0 > 0) == (stepper.current_state()[1] > 0)) continue;
    double lo = t0, hi = t1;
    Omega w{};
    for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
      const double mid = 0.5 * (lo + hi);
      stepper.calc_state(mid, w);
      ((w[1] > 0) == (w0 > 0) ? lo : hi) = mid;
    }
    independent = 0.5 * (lo + hi);
  }
  ASSERT_TRUE(independent.has_value());

  auto integrator = make_integrator(m, s, {Method::Adaptive, 1e-13});
  const std::vector<FoundEvent> events =
      find_events(*integrator, m, s, event_requests_of({"crossing:Omega2"}), t_end);
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events[0].type, EventType::Crossing);
  EXPECT_NEAR(events[0].t, *independent, 1e-9);
  EXPECT_NEAR(events[0].value, 0.0, 1e-9);
  auto again = make_integrator(m, s, {Method::Adaptive, 1e-13});
  const std::array<std::size_t, 1> omega2 = {*find_observable("Omega2")};
  const RunSummaries sum = summarize_run(*again, m, s, t_end, Eigen::Vector3d::UnitZ(), omega2);
  ASSERT_TRUE(sum.first_zero[0].second.has_value());
  EXPECT_EQ(*sum.first_zero[0].second, events[0].t);
  // The flips come back: Ω2 changes sign again, each crossing later than the last.
  ASSERT_GE(events.size(), 2u);
  EXPECT_GT(events[1].t, events[0].t + 0.1);
}

}  // namespace
}  // namespace toptrace::physics
